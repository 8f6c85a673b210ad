// Time per point of the run-time model (dipole/sh_model.hpp) of WMMHR2025 at degree 133, field
// and field with its rate (secular variation), against GeographicLib's MagneticModel on the
// same model (its conversion in tests/data/geographiclib/) and the same points, in the same run:
//   - scattered points: the one-point path (field_E, field_and_rate_E) and the batch (the lane
//     kernel, field_E_batch, field_and_rate_E_batch) against MagneticModel's operator();
//   - a grid row (1440 longitudes, 0.25 degrees apart, on one circle of latitude): the circle
//     synthesis (field_circle_E, field_and_rate_circle_E, the longitudes' cos and sin included)
//     against MagneticModel's operator() on the same points and against its MagneticCircle
//     (GeographicLib's own circle engine, the Circle() set-up included), one row per iteration.
//
//   cmake --preset bench && cmake --build --preset bench -j2 --target dipole_bench_sh_model
//   build/bench/bench/dipole_bench_sh_model --benchmark_repetitions=9
// bench/run runs it with the other dipole_bench* programs and tabulates the "vs=" ratios of the
// medians; this program also prints them at the end.
//
// Like for like: MagneticModel's operator() takes a geodetic point (a geodetic to Earth-fixed
// conversion, ~0.1 us, and a rotation to east/north/up, against its ~80 us synthesis), ours an
// Earth-fixed one; both give Earth-fixed or local components of the same field. The model is
// built once (the year fixed), as MagneticModel interpolates its two epochs on every call.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/MagneticCircle.hpp>
#include <GeographicLib/MagneticModel.hpp>

#include "dipole/io/sh_coefficient_file.hpp"
#include "dipole/sh_model.hpp"
#include "vs_labels.hpp"

namespace {

constexpr std::size_t num_points = 1024;  // scattered points per iteration
constexpr std::size_t row_points = 1440;  // a 0.25-degree row
constexpr double year = 2026.5;
constexpr double deg = 3.14159265358979323846 / 180.0;

constexpr const char* gl_field = "vs=sh/geographiclib_MagneticModel_field/double";
constexpr const char* gl_rate = "vs=sh/geographiclib_MagneticModel_field_and_rate/double";
constexpr const char* gl_row_field = "vs=sh/geographiclib_MagneticModel_row_field/double";
constexpr const char* gl_row_rate = "vs=sh/geographiclib_MagneticModel_row_field_and_rate/double";

using dipole::bench::labels;

const dipole::sh_model<double>& model() {
  static const dipole::sh_model<double> m = [] {
    dipole::sh_coefficient_table table;
    std::string why;
    if (!dipole::io::read_sh_coefficient_file(DIPOLE_BENCH_DATA_DIR "/WMMHR2025.COF", table, why)) {
      std::fprintf(stderr, "%s\n", why.c_str());
      std::exit(1);
    }
    auto built = dipole::make_sh_model<double>(year, table.set());
    if (!built.ok() || built.value.max_degree() != 133) std::exit(1);
    return std::move(built.value);
  }();
  return m;
}

const GeographicLib::MagneticModel& geographiclib() {
  static const GeographicLib::MagneticModel m("wmmhr2025", DIPOLE_BENCH_GEOGRAPHICLIB_DIR);
  return m;
}

/// Random geodetic points (height 0-1000 km), their Earth-fixed positions, and one grid row at
/// 37.25 degrees north, height 0 (its circle: rho, z).
struct point_set {
  std::vector<double> lat_deg, lon_deg, h_m, x, y, z;
  std::vector<double> row_lon_deg;
  double row_lat_deg = 37.25, row_rho = 0, row_z = 0;
};

const point_set& points() {
  static const point_set set = [] {
    point_set s;
    const GeographicLib::Geocentric& wgs84 = GeographicLib::Geocentric::WGS84();
    std::mt19937_64 rng(133);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::size_t k = 0; k < num_points; ++k) {
      s.lat_deg.push_back(std::asin(2 * u(rng) - 1) / deg);
      s.lon_deg.push_back(-180 + 360 * u(rng));
      s.h_m.push_back(1e6 * u(rng));
      double X = 0, Y = 0, Z = 0;
      wgs84.Forward(s.lat_deg.back(), s.lon_deg.back(), s.h_m.back(), X, Y, Z);
      s.x.push_back(X);
      s.y.push_back(Y);
      s.z.push_back(Z);
    }
    for (std::size_t k = 0; k < row_points; ++k)
      s.row_lon_deg.push_back(0.25 * static_cast<double>(k));
    double Y = 0;
    wgs84.Forward(s.row_lat_deg, 0.0, 0.0, s.row_rho, Y, s.row_z);  // longitude 0: (rho, 0, z)
    return s;
  }();
  return set;
}

void per_item(benchmark::State& state, std::size_t items) {
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(items));
}

void sh_field_E(benchmark::State& state) {
  const auto& m = model();
  const auto& p = points();
  for (auto _ : state)
    for (std::size_t k = 0; k < num_points; ++k) {
      Eigen::Vector3d B = m.field_E(Eigen::Vector3d(p.x[k], p.y[k], p.z[k]));
      benchmark::DoNotOptimize(B);
    }
  per_item(state, num_points);
}

void sh_field_and_rate_E(benchmark::State& state) {
  const auto& m = model();
  const auto& p = points();
  for (auto _ : state)
    for (std::size_t k = 0; k < num_points; ++k) {
      dipole::sh_field_and_rate<double> f =
          m.field_and_rate_E(Eigen::Vector3d(p.x[k], p.y[k], p.z[k]));
      benchmark::DoNotOptimize(f);
    }
  per_item(state, num_points);
}

void sh_field_and_gradient_E(benchmark::State& state) {
  const auto& m = model();
  const auto& p = points();
  for (auto _ : state)
    for (std::size_t k = 0; k < num_points; ++k) {
      dipole::field_and_gradient<double> f =
          m.field_and_gradient_E(Eigen::Vector3d(p.x[k], p.y[k], p.z[k]));
      benchmark::DoNotOptimize(f);
    }
  per_item(state, num_points);
}

void sh_field_E_batch(benchmark::State& state) {
  const auto& m = model();
  const auto& p = points();
  std::vector<double> b[3];
  for (auto& v : b) v.resize(num_points);
  for (auto _ : state) {
    m.field_E_batch(num_points, p.x.data(), p.y.data(), p.z.data(), b[0].data(), b[1].data(),
                    b[2].data());
    benchmark::DoNotOptimize(b[0].data());
    benchmark::ClobberMemory();
  }
  per_item(state, num_points);
}

void sh_field_and_rate_E_batch(benchmark::State& state) {
  const auto& m = model();
  const auto& p = points();
  std::vector<double> b[6];
  for (auto& v : b) v.resize(num_points);
  for (auto _ : state) {
    m.field_and_rate_E_batch(num_points, p.x.data(), p.y.data(), p.z.data(), b[0].data(),
                             b[1].data(), b[2].data(), b[3].data(), b[4].data(), b[5].data());
    benchmark::DoNotOptimize(b[0].data());
    benchmark::ClobberMemory();
  }
  per_item(state, num_points);
}

/// One grid row through the circle synthesis, the longitudes' cos and sin included.
template <bool Rate>
void sh_circle(benchmark::State& state) {
  const auto& m = model();
  const auto& p = points();
  std::vector<double> c(row_points), s(row_points), b[6];
  for (auto& v : b) v.resize(row_points);
  for (auto _ : state) {
    for (std::size_t k = 0; k < row_points; ++k) {
      c[k] = std::cos(p.row_lon_deg[k] * deg);
      s[k] = std::sin(p.row_lon_deg[k] * deg);
    }
    if constexpr (Rate)
      m.field_and_rate_circle_E(p.row_rho, p.row_z, row_points, c.data(), s.data(), b[0].data(),
                                b[1].data(), b[2].data(), b[3].data(), b[4].data(), b[5].data());
    else
      m.field_circle_E(p.row_rho, p.row_z, row_points, c.data(), s.data(), b[0].data(), b[1].data(),
                       b[2].data());
    benchmark::DoNotOptimize(b[0].data());
    benchmark::ClobberMemory();
  }
  per_item(state, row_points);
}

void gl_model_field(benchmark::State& state) {
  const auto& g = geographiclib();
  const auto& p = points();
  for (auto _ : state)
    for (std::size_t k = 0; k < num_points; ++k) {
      double bx = 0, by = 0, bz = 0;
      g(year, p.lat_deg[k], p.lon_deg[k], p.h_m[k], bx, by, bz);
      benchmark::DoNotOptimize(bx + by + bz);
    }
  per_item(state, num_points);
}

void gl_model_field_and_rate(benchmark::State& state) {
  const auto& g = geographiclib();
  const auto& p = points();
  for (auto _ : state)
    for (std::size_t k = 0; k < num_points; ++k) {
      double bx = 0, by = 0, bz = 0, bxt = 0, byt = 0, bzt = 0;
      g(year, p.lat_deg[k], p.lon_deg[k], p.h_m[k], bx, by, bz, bxt, byt, bzt);
      benchmark::DoNotOptimize(bx + by + bz + bxt + byt + bzt);
    }
  per_item(state, num_points);
}

/// MagneticModel's operator() along the grid row, point by point.
template <bool Rate>
void gl_model_row(benchmark::State& state) {
  const auto& g = geographiclib();
  const auto& p = points();
  for (auto _ : state)
    for (std::size_t k = 0; k < row_points; ++k) {
      double b[6] = {};
      if constexpr (Rate)
        g(year, p.row_lat_deg, p.row_lon_deg[k], 0.0, b[0], b[1], b[2], b[3], b[4], b[5]);
      else
        g(year, p.row_lat_deg, p.row_lon_deg[k], 0.0, b[0], b[1], b[2]);
      benchmark::DoNotOptimize(b[0] + b[1] + b[2] + b[3]);
    }
  per_item(state, row_points);
}

/// GeographicLib's circle engine along the grid row (its set-up, Circle(), in every iteration).
template <bool Rate>
void gl_circle_row(benchmark::State& state) {
  const auto& g = geographiclib();
  const auto& p = points();
  for (auto _ : state) {
    const GeographicLib::MagneticCircle circle = g.Circle(year, p.row_lat_deg, 0.0);
    for (std::size_t k = 0; k < row_points; ++k) {
      double b[6] = {};
      if constexpr (Rate)
        circle(p.row_lon_deg[k], b[0], b[1], b[2], b[3], b[4], b[5]);
      else
        circle(p.row_lon_deg[k], b[0], b[1], b[2]);
      benchmark::DoNotOptimize(b[0] + b[1] + b[2] + b[3]);
    }
  }
  per_item(state, row_points);
}

/// The console reporter, which also keeps each benchmark's median time per item.
class summary_reporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& reports) override {
    for (const Run& run : reports)
      if (run.aggregate_name == "median" && run.counters.count("items_per_second"))
        median_ns_[run.run_name.function_name] = 1e9 / run.counters.at("items_per_second");
    ConsoleReporter::ReportRuns(reports);
  }
  void print_summary() const {
    std::printf("\nmedians over the repetitions, ns per point (WMMHR2025, degree 133):\n");
    for (const auto& [name, ns] : median_ns_) std::printf("  %-56s %10.1f\n", name.c_str(), ns);
    std::printf("ratios of the medians, baseline / ours:\n");
    for (const auto& [name, vs] : labels())
      for (const std::string& baseline : dipole::bench::baselines_of(vs)) {
        const auto b = median_ns_.find(baseline), o = median_ns_.find(name);
        if (b != median_ns_.end() && o != median_ns_.end())
          std::printf("  %-56s %8.2f  (vs %s)\n", name.c_str(), b->second / o->second,
                      baseline.c_str());
      }
  }

 private:
  std::map<std::string, double> median_ns_;
};

}  // namespace

int main(int argc, char** argv) {
  // Names "sh/<what>/double"; a label "vs=<baseline>[,<another>]" names the ratios.
  auto reg = [](const char* name, void (*fn)(benchmark::State&), const std::string& vs) {
    benchmark::RegisterBenchmark(name, [fn, vs](benchmark::State& state) {
      fn(state);
      state.SetLabel(vs);
    })->Unit(benchmark::kMicrosecond);
    labels()[name] = vs;
  };
  const std::string scalar_field = "sh/field_E/double", scalar_rate = "sh/field_and_rate_E/double";
  reg(gl_field + 3, gl_model_field, "");
  reg(gl_rate + 3, gl_model_field_and_rate, "");
  reg(gl_row_field + 3, gl_model_row<false>, "");
  reg(gl_row_rate + 3, gl_model_row<true>, "");
  reg("sh/geographiclib_MagneticCircle_row_field/double", gl_circle_row<false>, "");
  reg("sh/geographiclib_MagneticCircle_row_field_and_rate/double", gl_circle_row<true>, "");
  reg(scalar_field.c_str(), sh_field_E, gl_field);
  reg(scalar_rate.c_str(), sh_field_and_rate_E, gl_rate);
  reg("sh/field_and_gradient_E/double", sh_field_and_gradient_E, "vs=" + scalar_field);
  reg("sh/field_E_batch/double", sh_field_E_batch, std::string(gl_field) + "," + scalar_field);
  reg("sh/field_and_rate_E_batch/double", sh_field_and_rate_E_batch,
      std::string(gl_rate) + "," + scalar_rate);
  reg("sh/field_circle_E_row/double", sh_circle<false>,
      std::string(gl_row_field) + ",sh/geographiclib_MagneticCircle_row_field/double");
  reg("sh/field_and_rate_circle_E_row/double", sh_circle<true>,
      std::string(gl_row_rate) + ",sh/geographiclib_MagneticCircle_row_field_and_rate/double");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  summary_reporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_summary();
  benchmark::Shutdown();
  return 0;
}
