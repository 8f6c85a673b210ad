// ns per point of the IGRF-14 synthesis at degree 13, float and double, against GeographicLib's
// MagneticModel::FieldGeocentric on the same points in the same run (the baseline).
//
//   cmake --preset bench && cmake --build --preset bench -j2
//   build/bench/bench/dipole_bench_igrf --benchmark_enable_random_interleaving=true
// (bench/run runs it too, with the other dipole_bench* programs, and tabulates the "vs=" ratios.)
//
// Each benchmark evaluates the same 4096 Earth-fixed points (radius 6500-7500 km, uniform on the
// sphere) per iteration and is repeated (9 times unless --benchmark_repetitions is given); the
// summary at the end gives the median ns per point, real and CPU, and the ratios to
// GeographicLib. Like for like: FieldGeocentric
// interpolates in time on every call (two syntheses, one per epoch, and the rates), while our
// model is built once per year. "build_and_field" builds our model at every point's own year
// (make_igrf_model: the fold of every coefficient), "series_and_field" takes it from an
// igrf_series (the pre-folded epochs interpolated): the cost of a call with the time rule
// included, to compare with "FieldGeocentric_own_year" (random years 1900-2035);
// "series_field_E" is the series' field_E, which makes no model (one recursion weighing the
// segment's two folded columns), against "series_model_at+field_E".
// "field_and_gradient_E" adds the nine gradient entries from the same recursion (to degree
// N + 2), "field_gradient_sv" the secular variation too (a second recursion on the rate
// weights); their "vs=" is the field alone in the same scalar, so the summary's ratio is
// field / (field + gradient).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

#include "dipole/epoch_dipole.hpp"
#include "dipole/igrf.hpp"
#include "dipole/igrf_batch.hpp"
#include "dipole/io/field_evaluator.hpp"
#include "vs_labels.hpp"

#ifdef DIPOLE_BENCH_GEOGRAPHICLIB_DIR
#include <GeographicLib/MagneticModel.hpp>
#endif

namespace {

constexpr int num_points = 4096;
constexpr double year = 2025.3;

constexpr const char* field_E_double = "igrf/field_E/double";
constexpr const char* field_E_float = "igrf/field_E/float";
constexpr const char* batch_double = "igrf/field_E_batch/double";
constexpr const char* batch_float = "igrf/field_E_batch/float";
constexpr const char* build_double = "igrf/make_model+field_E/double";
constexpr const char* series_double = "igrf/series_model_at+field_E/double";
// The baselines' labels are "vs=" + name: the name starts 3 characters in.
constexpr const char* gl_same_year = "vs=igrf/geographiclib_FieldGeocentric/double";
constexpr const char* gl_own_year = "vs=igrf/geographiclib_FieldGeocentric_own_year/double";

using dipole::bench::labels;

struct point_set {
  std::vector<Eigen::Vector3d> r_E_m;
  std::vector<Eigen::Vector3f> r_E_m_float;
  std::vector<double> x_m, y_m, z_m;  // r_E_m as structure of arrays, for the batch
  std::vector<float> x_m_float, y_m_float, z_m_float;
  std::vector<double> radius_m, colat_rad, lon_rad, years;
  std::vector<double> track_years;  // 1 Hz from 2025.3: one segment, as a day's track has
};

const point_set& points() {
  static const point_set set = [] {
    point_set s;
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < num_points; ++k) {
      const double r = 6.5e6 + 1.0e6 * u(rng);
      const double colat = std::acos(2.0 * u(rng) - 1.0);
      const double lon = 6.283185307179586 * u(rng);
      s.radius_m.push_back(r);
      s.colat_rad.push_back(colat);
      s.lon_rad.push_back(lon);
      s.years.push_back(1900.0 + 135.0 * u(rng));
      s.track_years.push_back(2025.3 + k / (365.25 * 86400.0));
      s.r_E_m.emplace_back(r * std::sin(colat) * std::cos(lon), r * std::sin(colat) * std::sin(lon),
                           r * std::cos(colat));
      s.r_E_m_float.push_back(s.r_E_m.back().cast<float>());
      s.x_m.push_back(s.r_E_m.back()[0]);
      s.y_m.push_back(s.r_E_m.back()[1]);
      s.z_m.push_back(s.r_E_m.back()[2]);
      s.x_m_float.push_back(s.r_E_m_float.back()[0]);
      s.y_m_float.push_back(s.r_E_m_float.back()[1]);
      s.z_m_float.push_back(s.r_E_m_float.back()[2]);
    }
    return s;
  }();
  return set;
}

void per_point(benchmark::State& state) {
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * num_points);
  state.counters["ns_per_point"] = benchmark::Counter(
      num_points, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void igrf_field_E_double(benchmark::State& state) {
  const auto model = dipole::make_igrf_model<double>(year, 13).value;
  const auto& p = points().r_E_m;
  for (auto _ : state) {
    for (const auto& r : p) {
      Eigen::Vector3d B = model.field_E(r);
      benchmark::DoNotOptimize(B);
    }
  }
  per_point(state);
}

void igrf_field_E_float(benchmark::State& state) {
  const auto model = dipole::make_igrf_model<float>(static_cast<float>(year), 13).value;
  const auto& p = points().r_E_m_float;
  for (auto _ : state) {
    for (const auto& r : p) {
      Eigen::Vector3f B = model.field_E(r);
      benchmark::DoNotOptimize(B);
    }
  }
  per_point(state);
}

template <class S>
const std::vector<Eigen::Matrix<S, 3, 1>>& points_of() {
  if constexpr (std::is_same_v<S, float>) {
    return points().r_E_m_float;
  } else {
    return points().r_E_m;
  }
}

template <class S>
void igrf_field_and_gradient_E(benchmark::State& state) {
  const auto model = dipole::make_igrf_derivative_model<S>(year, 13, dipole::igrf14, {false, true});
  const auto& p = points_of<S>();
  for (auto _ : state) {
    for (const auto& r : p) {
      dipole::field_and_gradient<S> f = model.field_and_gradient_E(r);
      benchmark::DoNotOptimize(f);
    }
  }
  per_point(state);
}

template <class S>
void igrf_field_gradient_sv_E(benchmark::State& state) {
  const auto model = dipole::make_igrf_derivative_model<S>(year, 13);
  const auto& p = points_of<S>();
  for (auto _ : state) {
    for (const auto& r : p) {
      dipole::field_and_gradient<S> f = model.field_and_gradient_E(r);
      Eigen::Matrix<S, 3, 1> sv = model.secular_variation_E_T_per_yr(r);
      benchmark::DoNotOptimize(f);
      benchmark::DoNotOptimize(sv);
    }
  }
  per_point(state);
}

/// The batch kernels measured: the portable one at Lanes (lanes_kernel), a simd_level's
/// (level_kernel), and what a user's igrf_field_E_batch call runs (dispatched_kernel).
template <class S, int Lanes>
struct lanes_kernel {
  static void run(const dipole::igrf_model<S>& m, std::size_t n, const S* x, const S* y, const S* z,
                  S* bx, S* by, S* bz) {
    dipole::igrf_field_E_batch_lanes<S, Lanes>(m, n, x, y, z, bx, by, bz);
  }
};
template <class S, dipole::simd_level Level>
struct level_kernel {
  static void run(const dipole::igrf_model<S>& m, std::size_t n, const S* x, const S* y, const S* z,
                  S* bx, S* by, S* bz) {
    if (!dipole::igrf_field_E_batch_at(Level, m, n, x, y, z, bx, by, bz)) std::abort();
  }
};
template <class S>
struct dispatched_kernel {
  static void run(const dipole::igrf_model<S>& m, std::size_t n, const S* x, const S* y, const S* z,
                  S* bx, S* by, S* bz) {
    dipole::igrf_field_E_batch(m, n, x, y, z, bx, by, bz);
  }
};

/// A batch kernel over the same points, into arrays allocated once.
template <class S, class Kernel>
void igrf_field_E_batch(benchmark::State& state) {
  const auto model = dipole::make_igrf_model<S>(year, 13).value;
  const auto& p = points();
  const std::vector<S>& x = [&]() -> const std::vector<S>& {
    if constexpr (std::is_same_v<S, float>)
      return p.x_m_float;
    else
      return p.x_m;
  }();
  const std::vector<S>& y = [&]() -> const std::vector<S>& {
    if constexpr (std::is_same_v<S, float>)
      return p.y_m_float;
    else
      return p.y_m;
  }();
  const std::vector<S>& z = [&]() -> const std::vector<S>& {
    if constexpr (std::is_same_v<S, float>)
      return p.z_m_float;
    else
      return p.z_m;
  }();
  std::vector<S> bx(num_points), by(num_points), bz(num_points);
  for (auto _ : state) {
    Kernel::run(model, num_points, x.data(), y.data(), z.data(), bx.data(), by.data(), bz.data());
    benchmark::DoNotOptimize(bx.data());
    benchmark::DoNotOptimize(by.data());
    benchmark::DoNotOptimize(bz.data());
    benchmark::ClobberMemory();
  }
  per_point(state);
}

/// What dipole.field (python/src/module.cpp) and dipole-field run, here for one year, without
/// Python or text: km and degrees in, geocentric NED out, through the apps'
/// field_evaluator::field_NED_years.
void igrf_field_NED_years_deg(benchmark::State& state) {
  static const auto series = dipole::io::field_evaluator::make_series(13);
  dipole::io::field_evaluator eval(dipole::io::model_kind::igrf, series, false);
  const auto& p = points();
  const std::vector<double> years(num_points, year);
  std::vector<double> r_km(num_points), colat_deg(num_points), lon_deg(num_points);
  for (std::size_t k = 0; k < r_km.size(); ++k) {
    r_km[k] = p.radius_m[k] / 1000.0;
    colat_deg[k] = p.colat_rad[k] * 57.29577951308232;
    lon_deg[k] = p.lon_rad[k] * 57.29577951308232;
  }
  std::vector<double> B(3 * num_points);
  for (auto _ : state) {
    eval.field_NED_years(num_points, years.data(), r_km.data(), colat_deg.data(), lon_deg.data(),
                         B.data());
    benchmark::DoNotOptimize(B.data());
    benchmark::ClobberMemory();
  }
  per_point(state);
}

void igrf_field_spherical_double(benchmark::State& state) {
  const auto model = dipole::make_igrf_model<double>(year, 13).value;
  const auto& p = points();
  for (auto _ : state) {
    for (int k = 0; k < num_points; ++k) {
      const auto i = static_cast<std::size_t>(k);
      dipole::geocentric_ned_field<double> f =
          model.field(p.radius_m[i], p.colat_rad[i], p.lon_rad[i]);
      benchmark::DoNotOptimize(f);
    }
  }
  per_point(state);
}

void igrf_build_and_field_E_double(benchmark::State& state) {
  const auto& p = points();
  for (auto _ : state) {
    for (int k = 0; k < num_points; ++k) {
      const auto i = static_cast<std::size_t>(k);
      const auto built = dipole::make_igrf_model<double>(p.years[i], 13);
      Eigen::Vector3d B = built.value.field_E(p.r_E_m[i]);
      benchmark::DoNotOptimize(B);
    }
  }
  per_point(state);
}

void igrf_series_and_field_E_double(benchmark::State& state) {
  static const dipole::igrf_series<double> series(13);  // 250 KB: static storage
  dipole::igrf_model<double> model;
  const auto& p = points();
  for (auto _ : state) {
    for (int k = 0; k < num_points; ++k) {
      const auto i = static_cast<std::size_t>(k);
      series.model_at(p.years[i], model);
      Eigen::Vector3d B = model.field_E(p.r_E_m[i]);
      benchmark::DoNotOptimize(B);
    }
  }
  per_point(state);
}

// The series' own field_E at each point's year: no model made, one recursion weighing the two
// folded columns of the year's segment.
template <class S>
void igrf_series_field_E(benchmark::State& state) {
  static const dipole::igrf_series<S> series(13);  // 250 KB (float: more): static storage
  const auto& p = points();
  const auto& r_E = [&p]() -> const auto& {
    if constexpr (std::is_same_v<S, float>) {
      return p.r_E_m_float;
    } else {
      return p.r_E_m;
    }
  }
  ();
  for (auto _ : state) {
    for (int k = 0; k < num_points; ++k) {
      const auto i = static_cast<std::size_t>(k);
      dipole::Vector3<S> B = series.field_E(p.years[i], r_E[i]);
      benchmark::DoNotOptimize(B);
    }
  }
  per_point(state);
}

// igrf_series_field_E_batch at each point's year: the years of a 1 Hz track (Track, one
// segment: every block one two-set kernel call) or uniform over 1900-2035 (in blocks of 32, a
// segment per point, mostly the one-point path; in dipole-field's 512, ~20 points a segment).
template <class S, bool Track, std::size_t Block = 32>
void igrf_series_field_E_batch(benchmark::State& state) {
  static const dipole::igrf_series<S> series(13);  // static storage
  const auto& p = points();
  const std::vector<double>& years = Track ? p.track_years : p.years;
  std::vector<S> x(p.x_m.begin(), p.x_m.end()), y(p.y_m.begin(), p.y_m.end()),
      z(p.z_m.begin(), p.z_m.end());
  std::vector<S> bx(x.size()), by(x.size()), bz(x.size());
  for (auto _ : state) {
    dipole::igrf_series_field_E_batch<Block>(series, x.size(), years.data(), x.data(), y.data(),
                                             z.data(), bx.data(), by.data(), bz.data());
    benchmark::DoNotOptimize(bx.data());
    benchmark::ClobberMemory();
  }
  per_point(state);
}

void igrf_build_and_field_E_float(benchmark::State& state) {
  const auto& p = points();
  for (auto _ : state) {
    for (int k = 0; k < num_points; ++k) {
      const auto i = static_cast<std::size_t>(k);
      const auto built = dipole::make_igrf_model<float>(p.years[i], 13);
      Eigen::Vector3f B = built.value.field_E(p.r_E_m_float[i]);
      benchmark::DoNotOptimize(B);
    }
  }
  per_point(state);
}

void igrf_series_and_field_E_float(benchmark::State& state) {
  static const dipole::igrf_series<float> series(13);  // static storage
  dipole::igrf_model<float> model;
  const auto& p = points();
  for (auto _ : state) {
    for (int k = 0; k < num_points; ++k) {
      const auto i = static_cast<std::size_t>(k);
      series.model_at(p.years[i], model);
      Eigen::Vector3f B = model.field_E(p.r_E_m_float[i]);
      benchmark::DoNotOptimize(B);
    }
  }
  per_point(state);
}

void epoch_dipole_field_E_double(benchmark::State& state) {
  const auto d = dipole::make_epoch_dipole<double>(year).value.vector();  // a vector_dipole
  const auto& p = points().r_E_m;
  for (auto _ : state) {
    for (const auto& r : p) {
      Eigen::Vector3d B = d.field_E(r);
      benchmark::DoNotOptimize(B);
    }
  }
  per_point(state);
}

#ifdef DIPOLE_BENCH_GEOGRAPHICLIB_DIR
void geographiclib_FieldGeocentric(benchmark::State& state) {
  const GeographicLib::MagneticModel mag("igrf14", DIPOLE_BENCH_GEOGRAPHICLIB_DIR);
  const auto& p = points().r_E_m;
  for (auto _ : state) {
    for (const auto& r : p) {
      double B[6];
      mag.FieldGeocentric(year, r[0], r[1], r[2], B[0], B[1], B[2], B[3], B[4], B[5]);
      benchmark::DoNotOptimize(B);
    }
  }
  per_point(state);
}

void geographiclib_FieldGeocentric_own_year(benchmark::State& state) {
  const GeographicLib::MagneticModel mag("igrf14", DIPOLE_BENCH_GEOGRAPHICLIB_DIR);
  const auto& p = points();
  for (auto _ : state) {
    for (int k = 0; k < num_points; ++k) {
      const auto i = static_cast<std::size_t>(k);
      double B[6];
      mag.FieldGeocentric(p.years[i], p.r_E_m[i][0], p.r_E_m[i][1], p.r_E_m[i][2], B[0], B[1], B[2],
                          B[3], B[4], B[5]);
      benchmark::DoNotOptimize(B);
    }
  }
  per_point(state);
}
#endif

/// The console reporter, which also keeps each benchmark's median time for the summary.
class summary_reporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& reports) override {
    for (const Run& run : reports)
      if (run.aggregate_name == "median")
        median_ns_[run.run_name.function_name] = {run.GetAdjustedRealTime() / num_points,
                                                  run.GetAdjustedCPUTime() / num_points};
    ConsoleReporter::ReportRuns(reports);
  }
  void print_summary() const {
    std::printf("\nmedians over the repetitions, ns per point (degree 13, %d points):\n",
                num_points);
    std::printf("  %-52s %10s %10s\n", "", "real", "cpu");
    for (const auto& [name, ns] : median_ns_)
      std::printf("  %-52s %10.1f %10.1f\n", name.c_str(), ns.first, ns.second);
    std::printf("ratios of the medians, baseline / ours (real, cpu):\n");
    for (const auto& [name, vs] : labels())
      for (const std::string& baseline : dipole::bench::baselines_of(vs)) {  // a row each
        const auto b = median_ns_.find(baseline), o = median_ns_.find(name);
        if (b != median_ns_.end() && o != median_ns_.end())
          std::printf("  %-52s %6.2f %6.2f  (vs %s)\n", name.c_str(),
                      b->second.first / o->second.first, b->second.second / o->second.second,
                      baseline.c_str());
      }
  }

 private:
  std::map<std::string, std::pair<double, double>> median_ns_;  // real, cpu
};

}  // namespace

int main(int argc, char** argv) {
  // Time is reported per iteration in ns; each iteration is num_points evaluations.
  // Names "igrf/<what>/<scalar>"; a label "vs=<baseline>" names the ratio bench/run prints.
  auto reg = [](const char* name, void (*fn)(benchmark::State&), const char* vs) {
    const std::string label = vs;
    benchmark::RegisterBenchmark(name, [fn, label](benchmark::State& state) {
      fn(state);
      state.SetLabel(label);
    })->Unit(benchmark::kNanosecond);
    labels()[name] = vs;
  };
  reg(field_E_double, igrf_field_E_double, gl_same_year);
  reg(field_E_float, igrf_field_E_float, gl_same_year);
  // The batch against GeographicLib and against the one-point path, in the same run.
  static const std::string batch_double_vs = std::string(gl_same_year) + "," + field_E_double;
  static const std::string batch_float_vs = std::string(gl_same_year) + "," + field_E_float;
  // The default call (the widest level this processor runs), each level's kernel (the ones the
  // processor lacks are not registered), and the portable kernel at other lane widths.
  using dipole::simd_level;
  reg(batch_double, igrf_field_E_batch<double, dispatched_kernel<double>>, batch_double_vs.c_str());
  reg(batch_float, igrf_field_E_batch<float, dispatched_kernel<float>>, batch_float_vs.c_str());
  reg("igrf/field_E_batch_baseline/double",
      igrf_field_E_batch<double, level_kernel<double, simd_level::baseline>>,
      batch_double_vs.c_str());
  reg("igrf/field_E_batch_baseline/float",
      igrf_field_E_batch<float, level_kernel<float, simd_level::baseline>>, batch_float_vs.c_str());
  if (dipole::igrf_batch_supports(simd_level::avx2)) {
    reg("igrf/field_E_batch_avx2/double",
        igrf_field_E_batch<double, level_kernel<double, simd_level::avx2>>,
        batch_double_vs.c_str());
    reg("igrf/field_E_batch_avx2/float",
        igrf_field_E_batch<float, level_kernel<float, simd_level::avx2>>, batch_float_vs.c_str());
  }
  if (dipole::igrf_batch_supports(simd_level::avx512)) {
    reg("igrf/field_E_batch_avx512/double",
        igrf_field_E_batch<double, level_kernel<double, simd_level::avx512>>,
        batch_double_vs.c_str());
    reg("igrf/field_E_batch_avx512/float",
        igrf_field_E_batch<float, level_kernel<float, simd_level::avx512>>, batch_float_vs.c_str());
  }
  std::printf("igrf_field_E_batch runs the %s kernel on this processor\n",
              dipole::simd_level_name(dipole::igrf_batch_level()));
  reg("igrf/field_E_batch_lanes2/double", igrf_field_E_batch<double, lanes_kernel<double, 2>>,
      batch_double_vs.c_str());
  reg("igrf/field_E_batch_lanes4/double", igrf_field_E_batch<double, lanes_kernel<double, 4>>,
      batch_double_vs.c_str());
  reg("igrf/field_E_batch_lanes8/double", igrf_field_E_batch<double, lanes_kernel<double, 8>>,
      batch_double_vs.c_str());
  reg("igrf/field_E_batch_lanes4/float", igrf_field_E_batch<float, lanes_kernel<float, 4>>,
      batch_float_vs.c_str());
  reg("igrf/field_E_batch_lanes8/float", igrf_field_E_batch<float, lanes_kernel<float, 8>>,
      batch_float_vs.c_str());
  reg("igrf/field_E_batch_lanes16/float", igrf_field_E_batch<float, lanes_kernel<float, 16>>,
      batch_float_vs.c_str());
  reg("igrf/field_NED_years_deg/double", igrf_field_NED_years_deg,
      "vs=igrf/field_spherical/double");
  reg("igrf/field_spherical/double", igrf_field_spherical_double, gl_same_year);
  reg("igrf/field_and_gradient_E/double", igrf_field_and_gradient_E<double>,
      "vs=igrf/field_E/double");
  reg("igrf/field_and_gradient_E/float", igrf_field_and_gradient_E<float>, "vs=igrf/field_E/float");
  reg("igrf/field_gradient_sv_E/double", igrf_field_gradient_sv_E<double>,
      "vs=igrf/field_E/double");
  reg("igrf/field_gradient_sv_E/float", igrf_field_gradient_sv_E<float>, "vs=igrf/field_E/float");
  reg(build_double, igrf_build_and_field_E_double, gl_own_year);
  reg(series_double, igrf_series_and_field_E_double, gl_own_year);
  reg("igrf/make_model+field_E/float", igrf_build_and_field_E_float, "");
  reg("igrf/series_model_at+field_E/float", igrf_series_and_field_E_float, "");
  // The series' field_E against its model_at + field_E (and GeographicLib's own-year call).
  static const std::string series_field_vs = std::string(gl_own_year) + "," + series_double;
  reg("igrf/series_field_E/double", igrf_series_field_E<double>, series_field_vs.c_str());
  reg("igrf/series_field_E/float", igrf_series_field_E<float>,
      "vs=igrf/series_model_at+field_E/float");
  // The series batch against the series' one-point field_E (random years, as the batch's).
  reg("igrf/series_field_E_batch_track/double", igrf_series_field_E_batch<double, true>,
      "vs=igrf/series_field_E/double");
  reg("igrf/series_field_E_batch_track/float", igrf_series_field_E_batch<float, true>,
      "vs=igrf/series_field_E/float");
  reg("igrf/series_field_E_batch_random_years/double", igrf_series_field_E_batch<double, false>,
      "vs=igrf/series_field_E/double");
  reg("igrf/series_field_E_batch512_random_years/double",
      igrf_series_field_E_batch<double, false, 512>, "vs=igrf/series_field_E/double");
  reg("igrf/epoch_dipole_field_E/double", epoch_dipole_field_E_double, "");
#ifdef DIPOLE_BENCH_GEOGRAPHICLIB_DIR
  reg(gl_same_year + 3, geographiclib_FieldGeocentric, "");
  reg(gl_own_year + 3, geographiclib_FieldGeocentric_own_year, "");
#else
  std::printf("GeographicLib not found at build time: no baseline in this run\n");
#endif
  // 9 repetitions, medians only, unless the caller (e.g. bench/run) says otherwise.
  std::vector<char*> args(argv, argv + argc);
  static char reps_flag[] = "--benchmark_repetitions=9";
  static char aggregates_flag[] = "--benchmark_report_aggregates_only=true";
  bool has_reps = false;
  for (int k = 1; k < argc; ++k)
    has_reps = has_reps || std::string(argv[k]).rfind("--benchmark_repetitions", 0) == 0;
  if (!has_reps) {
    args.push_back(reps_flag);
    args.push_back(aggregates_flag);
  }
  args.push_back(nullptr);
  int n_args = static_cast<int>(args.size()) - 1;
  benchmark::Initialize(&n_args, args.data());
  if (benchmark::ReportUnrecognizedArguments(n_args, args.data())) return 1;
  summary_reporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_summary();
  benchmark::Shutdown();
  return 0;
}
