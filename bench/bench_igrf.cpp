// ns per point of the IGRF-14 synthesis at degree 13, float and double, against GeographicLib's
// MagneticModel::FieldGeocentric on the same points in the same run (the baseline).
//
//   cmake --preset release -DDIPOLE_BUILD_BENCH=ON && cmake --build --preset release -j2
//   build/release/bench/bench_igrf --benchmark_enable_random_interleaving=true
//
// Each benchmark evaluates the same 4096 Earth-fixed points (radius 6500-7500 km, uniform on the
// sphere) per iteration and is repeated (9 times by default); the summary at the end gives the
// median ns per point and the ratios to GeographicLib. Like for like: FieldGeocentric
// interpolates in time on every call (two syntheses, one per epoch, and the rates), while our
// model is built once per year. "build_and_field" builds our model at every point's own year
// (make_igrf_model: the fold of every coefficient), "series_and_field" takes it from an
// igrf_series (the pre-folded epochs interpolated): the cost of a call with the time rule
// included, to compare with "FieldGeocentric_own_year" (random years 1900-2035).
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

#include "dipole/epoch_dipole.hpp"
#include "dipole/igrf.hpp"

#ifdef DIPOLE_BENCH_GEOGRAPHICLIB_DIR
#include <GeographicLib/MagneticModel.hpp>
#endif

namespace {

constexpr int num_points = 4096;
constexpr double year = 2025.3;
constexpr int repetitions = 9;

struct point_set {
  std::vector<Eigen::Vector3d> r_E_m;
  std::vector<Eigen::Vector3f> r_E_m_float;
  std::vector<double> radius_m, colat_rad, lon_rad, years;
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
      s.r_E_m.emplace_back(r * std::sin(colat) * std::cos(lon), r * std::sin(colat) * std::sin(lon),
                           r * std::cos(colat));
      s.r_E_m_float.push_back(s.r_E_m.back().cast<float>());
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
  const auto model = dipole::make_igrf_model<double>(year, 13).model;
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
  const auto model = dipole::make_igrf_model<float>(static_cast<float>(year), 13).model;
  const auto& p = points().r_E_m_float;
  for (auto _ : state) {
    for (const auto& r : p) {
      Eigen::Vector3f B = model.field_E(r);
      benchmark::DoNotOptimize(B);
    }
  }
  per_point(state);
}

void igrf_field_spherical_double(benchmark::State& state) {
  const auto model = dipole::make_igrf_model<double>(year, 13).model;
  const auto& p = points();
  for (auto _ : state) {
    for (int k = 0; k < num_points; ++k) {
      const auto i = static_cast<std::size_t>(k);
      dipole::igrf_field<double> f = model.field(p.radius_m[i], p.colat_rad[i], p.lon_rad[i]);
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
      Eigen::Vector3d B = built.model.field_E(p.r_E_m[i]);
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

void epoch_dipole_field_E_double(benchmark::State& state) {
  const auto d = dipole::make_epoch_dipole<double>(year).dipole;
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
    std::printf("\nmedian of %d repetitions, ns per point (degree 13, %d points):\n", repetitions,
                num_points);
    std::printf("  %-40s %10s %10s\n", "", "real", "cpu");
    for (const auto& [name, ns] : median_ns_)
      std::printf("  %-40s %10.1f %10.1f\n", name.c_str(), ns.first, ns.second);
    std::printf("ratios of the medians (real, cpu):\n");
    auto ratio = [&](const char* base, const char* ours) {
      const auto b = median_ns_.find(base), o = median_ns_.find(ours);
      if (b != median_ns_.end() && o != median_ns_.end())
        std::printf("  %s / %s = %.2f, %.2f\n", base, ours, b->second.first / o->second.first,
                    b->second.second / o->second.second);
    };
    ratio("geographiclib_FieldGeocentric", "igrf_field_E_double");
    ratio("geographiclib_FieldGeocentric", "igrf_field_E_float");
    ratio("geographiclib_FieldGeocentric_own_year", "igrf_build_and_field_E_double");
    ratio("geographiclib_FieldGeocentric_own_year", "igrf_series_and_field_E_double");
  }

 private:
  std::map<std::string, std::pair<double, double>> median_ns_;  // real, cpu
};

}  // namespace

int main(int argc, char** argv) {
  // Time is reported per iteration in ns; each iteration is num_points evaluations.
  auto reg = [](const char* name, void (*fn)(benchmark::State&)) {
    benchmark::RegisterBenchmark(name, fn)
        ->Repetitions(repetitions)
        ->ReportAggregatesOnly(true)
        ->Unit(benchmark::kNanosecond);
  };
  reg("igrf_field_E_double", igrf_field_E_double);
  reg("igrf_field_E_float", igrf_field_E_float);
  reg("igrf_field_spherical_double", igrf_field_spherical_double);
  reg("igrf_build_and_field_E_double", igrf_build_and_field_E_double);
  reg("igrf_series_and_field_E_double", igrf_series_and_field_E_double);
  reg("epoch_dipole_field_E_double", epoch_dipole_field_E_double);
#ifdef DIPOLE_BENCH_GEOGRAPHICLIB_DIR
  reg("geographiclib_FieldGeocentric", geographiclib_FieldGeocentric);
  reg("geographiclib_FieldGeocentric_own_year", geographiclib_FieldGeocentric_own_year);
#else
  std::printf("GeographicLib not found at build time: no baseline in this run\n");
#endif
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  summary_reporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_summary();
  benchmark::Shutdown();
  return 0;
}
