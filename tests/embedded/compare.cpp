// The host's half of the embedded proof: reads what the Cortex-M4F program printed
// (tests/embedded/main.cpp), recomputes every case in double on this machine, and checks the
// target's float results against the bounds the library states, and its double SGP4 states
// against the ulp budget below. Prints one summary line per kind (worst error / bound) and
// exits 1 on any mismatch, 2 on unreadable input.
//   usage: embedded_compare TARGET_OUTPUT [LABEL]
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "cases.hpp"
#include "dipole/direction.hpp"
#include "dipole/igrf.hpp"
#include "dipole/magnetometer.hpp"
#include "dipole/orbit_field.hpp"
#include "dipole/params.hpp"
#include "dipole/sgp4.hpp"
#include "dipole/tle.hpp"
#include "dipole/wmm2025.hpp"
#include "support/igrf_scales.hpp"
#include "support/igrf_tolerance.hpp"
#include "support/tolerance.hpp"

namespace {

namespace c = embedded_cases;
namespace t = dipole::test;

/// SGP4 in double on the target against the host, per component, relative to |r| (|v|): the
/// same code and the same IEEE double arithmetic (newlib's soft double is correctly rounded),
/// so only the libm results differ (newlib's fdlibm against glibc: each within 1 ulp, about
/// 20 sin/cos/atan2/pow calls per propagation). Their 1-ulp differences reach the state scaled
/// by at most the arguments' size over the result's (~100 rad of mean anomaly in a day on
/// 6700 km: ~15 eps) and by Kepler's equation (1 / (1 - e) = 3.4 for Molniya); 64 eps.
constexpr double sgp4_target_rel = 64 * t::eps<double>;

/// The float gradient against the double one, per entry, two ways. (1) The bound
/// tests/test_igrf_gradient.cpp states ("gradient in float"), on gradient_scale_T_m: the float
/// weights are the double ones rounded once and the synthesis to degree N + 2 rounds like the
/// field's, 2 x igrf_synthesis_rel<float> (igrf_two_syntheses_rel<float>), plus the double
/// reference's own rounding. The scale sums |g| + |h| without cancellation, so this bound is
/// safe but loose (the scale is 4.5-9.1 |G| at these points).
constexpr double gradient_scale_target_rel =
    double(t::igrf_two_syntheses_rel<float>) + t::igrf_two_syntheses_rel<double>;
/// (2) Relative to |G| itself (Frobenius), as the field's bound is to |B|. igrf_model.hpp states
/// none for the gradient in float, so it is measured the way the field's was: the worst of
/// max_ik |G_float - G_double| over 10^6 random points (r in [0.9 a, 1.3 a], poles included)
/// and years 1900-2035 is 11.3 eps_float |G| (embedded_gradient_rounding 100 10000); the
/// field's 32 eps (igrf_synthesis_rel<float>) gives it a factor 2.8 of margin. Plus the double
/// reference's own (32 eps_double |G|).
constexpr double gradient_target_rel = double(t::igrf_synthesis_rel<float>) + 32 * t::eps<double>;

float as_float(const std::string& hex) {
  const auto bits = static_cast<std::uint32_t>(std::stoul(hex, nullptr, 16));
  float x;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}
double as_double(const std::string& hex) {
  const std::uint64_t bits = std::stoull(hex, nullptr, 16);
  double x;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

struct worst {
  const char* what;
  int count = 0;
  int failures = 0;
  double ratio = 0;  // worst error / bound
  double error = 0, bound = 0;
  void add(double e, double b) {
    ++count;
    if (!(e <= b)) ++failures;
    if (!(e / b <= ratio)) {  // NaN errors are kept as the worst
      ratio = e / b;
      error = e;
      bound = b;
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: embedded_compare TARGET_OUTPUT [LABEL]\n");
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::fprintf(stderr, "embedded_compare: cannot read '%s'\n", argv[1]);
    return 2;
  }
  const char* label = argc > 2 ? argv[2] : "target";

  const dipole::orbit_params<double> pd = dipole::report_case<double>();
  const dipole::orbit_field_model<double> dip(pd);
  const double K = dip.field_scale_T(), rate = dip.mean_motion_rad_s() + pd.earth_rate_rad_s;
  dipole::igrf_model<double> igrf_d[2], wmm_d[2];
  for (int i = 0; i < 2; ++i) {
    if (!igrf_d[i].rebuild(double(c::igrf_year), c::igrf_degrees[i]).ok()) return 2;
    if (!wmm_d[i].rebuild(double(c::wmm_year), c::wmm_degrees[i], dipole::wmm2025).ok()) return 2;
  }
  dipole::igrf_derivative_model<double> gradient_d;
  if (!gradient_d.rebuild(double(c::igrf_year), c::gradient_degree, dipole::igrf14, {false, true})
           .ok())
    return 2;
  dipole::sgp4 sats[c::num_sgp4_sets] = {dipole::sgp4(dipole::tle{}), dipole::sgp4(dipole::tle{})};
  for (int s = 0; s < c::num_sgp4_sets; ++s) {
    dipole::tle tl;
    if (!dipole::parse_tle(c::sgp4_sets[s].line1, c::sgp4_sets[s].line2, tl).ok()) return 2;
    sats[s] = dipole::sgp4(tl);
  }

  // The magnetometer on the host, float as on the target, and its outputs sample by sample.
  dipole::Vector3<float> mag_host[2][c::magnetometer_samples];
  for (int noisy = 0; noisy < 2; ++noisy) {
    const auto built = dipole::make_magnetometer<float>(
        c::magnetometer_case<dipole::magnetometer_params<float>>(noisy != 0));
    if (!built.ok()) return 2;
    dipole::magnetometer_drift drift = built.value.drift_start();
    for (int k = 0; k < c::magnetometer_samples; ++k) {
      const c::field_sample f = c::magnetometer_field_T(k);
      mag_host[noisy][k] = built.value.measure_S(dipole::Vector3<float>(f.x, f.y, f.z), drift);
      built.value.advance(drift);
    }
  }
  // Reported, not judged: random.hpp's normals and the noisy sensor built on them depend on a
  // fused double fma, which newlib does not have (docs/embedded.md).
  int normals = 0, normals_identical = 0, noisy_components = 0, noisy_identical = 0;
  double normals_worst = 0, noisy_worst_lsb = 0;

  worst field{"dipole field_O, |dH_i| / (field_bound_over_K<float> K)"};
  worst unit{"dipole unit_vector, |du| / unit_vector_bound<float>"};
  worst igrf{"IGRF-14 field_E deg 13 and 6, |dB| / (igrf_synthesis_rel<float> |B|)"};
  worst flight{"IGRF flight set against full table, bits differing"};
  worst wmm{"WMM2025 field_E deg 12 and 6, |dB| / (igrf_synthesis_rel<float> |B|)"};
  worst grad_B{"IGRF-14 field_and_gradient_E deg 13, B: |dB| / (igrf_synthesis_rel<float> |B|)"};
  worst grad_G{"IGRF-14 field_and_gradient_E deg 13, G: |dG_ik| / (igrf_synthesis_rel<float> |G|)"};
  worst grad_G_scale{
      "IGRF-14 field_and_gradient_E deg 13, G: |dG_ik| / (igrf_two_syntheses_rel<float> scale)"};
  worst mag_ideal{"magnetometer<float> without noise, components differing in bits"};
  worst sgp4_r{"SGP4 position, |dr_i| / (64 eps |r|)"};
  worst sgp4_v{"SGP4 velocity, |dv_i| / (64 eps |v|)"};
  int seen_done = 0, lines = 0, sgp4_components = 0, sgp4_identical = 0;
  std::string full_igrf[2][c::num_igrf_points];

  std::string text;
  while (std::getline(in, text)) {
    std::istringstream ls(text);
    std::string tag;
    ls >> tag;
    ++lines;
    if (tag == "dipole") {
      int k;
      std::string h[6];
      ls >> k >> h[0] >> h[1] >> h[2] >> h[3] >> h[4] >> h[5];
      const double tt = double(c::dipole_time_s(k));
      const dipole::Vector3<double> H = dip.field_O(tt);
      const dipole::Vector3<double> u = dipole::unit_vector(H);
      // Float's stated bound, plus double's own (the host's reference is not exact).
      const double b = (double(t::field_bound_over_K<float>(float(rate), float(tt))) +
                        t::field_bound_over_K<double>(rate, tt)) *
                       K;
      for (int i = 0; i < 3; ++i) field.add(std::abs(double(as_float(h[i])) - H[i]), b);
      const dipole::Vector3<double> uf(as_float(h[3]), as_float(h[4]), as_float(h[5]));
      // A per-component bound b is a vector bound sqrt(3) b.
      unit.add((uf - u).norm(),
               double(t::unit_vector_bound<float>(float(std::sqrt(3.0) * b), float(H.norm()))));
    } else if (tag == "igrf" || tag == "igrf_flight") {
      int d, k;
      std::string h[3];
      ls >> d >> k >> h[0] >> h[1] >> h[2];
      const int which = d == c::igrf_degrees[0] ? 0 : 1;
      const c::point& q = c::igrf_points[k];
      const dipole::Vector3<double> B =
          igrf_d[which].field_E(dipole::Vector3<double>(q.x, q.y, q.z));
      const dipole::Vector3<double> Bf(as_float(h[0]), as_float(h[1]), as_float(h[2]));
      igrf.add((Bf - B).norm(),
               double(t::igrf_synthesis_rel<float>) * B.norm() + 32 * t::eps<double> * B.norm());
      const std::string bits = h[0] + h[1] + h[2];
      if (tag == "igrf") {
        full_igrf[which][k] = bits;
      } else if (!full_igrf[which][k].empty()) {  // an image with both sets
        // Same time rule, same fold, same numbers: the same bits (bound 0).
        flight.add(full_igrf[which][k] == bits ? 0.0 : 1.0, 0.0);
      }
    } else if (tag == "wmm") {
      int d, k;
      std::string h[3];
      ls >> d >> k >> h[0] >> h[1] >> h[2];
      const int which = d == c::wmm_degrees[0] ? 0 : 1;
      const c::point& q = c::igrf_points[k];
      const dipole::Vector3<double> B =
          wmm_d[which].field_E(dipole::Vector3<double>(q.x, q.y, q.z));
      const dipole::Vector3<double> Bf(as_float(h[0]), as_float(h[1]), as_float(h[2]));
      // The same synthesis on another table: the field's stated bound, plus double's own.
      wmm.add((Bf - B).norm(),
              double(t::igrf_synthesis_rel<float>) * B.norm() + 32 * t::eps<double> * B.norm());
    } else if (tag == "gradient") {
      int d, k;
      std::string h[12];
      ls >> d >> k;
      for (std::string& w : h) ls >> w;
      const c::point& q = c::igrf_points[k];
      const dipole::Vector3<double> r(q.x, q.y, q.z);
      const dipole::field_and_gradient<double> fg = gradient_d.field_and_gradient_E(r);
      const dipole::Vector3<double> Bf(as_float(h[0]), as_float(h[1]), as_float(h[2]));
      grad_B.add((Bf - fg.B_E).norm(), double(t::igrf_synthesis_rel<float>) * fg.B_E.norm() +
                                           32 * t::eps<double> * fg.B_E.norm());
      const double scale = t::gradient_scale_T_m(gradient_d.model(), r.norm());
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          const double e = std::abs(double(as_float(h[3 + 3 * i + j])) - fg.G_E(i, j));
          grad_G.add(e, gradient_target_rel * fg.G_E.norm());
          grad_G_scale.add(e, gradient_scale_target_rel * scale);
        }
    } else if (tag == "sgp4") {
      int s, k;
      std::string h[6];
      ls >> s >> k >> h[0] >> h[1] >> h[2] >> h[3] >> h[4] >> h[5];
      const dipole::sgp4_result r = sats[s].propagate_minutes(c::sgp4_minutes[k]);
      if (!r.ok()) return 2;
      const dipole::Vector3<double>& p = r.value.position_m;
      const dipole::Vector3<double>& v = r.value.velocity_m_s;
      for (int i = 0; i < 3; ++i) {
        sgp4_components += 2;
        sgp4_identical += (as_double(h[i]) == p[i]) + (as_double(h[3 + i]) == v[i]);
        sgp4_r.add(std::abs(as_double(h[i]) - p[i]), sgp4_target_rel * p.norm());
        sgp4_v.add(std::abs(as_double(h[3 + i]) - v[i]), sgp4_target_rel * v.norm());
      }
    } else if (tag == "mag_ideal" || tag == "mag_noisy") {
      int k;
      std::string h[3];
      ls >> k >> h[0] >> h[1] >> h[2];
      const int noisy = tag == "mag_noisy" ? 1 : 0;
      for (int i = 0; i < 3; ++i) {
        const float target = as_float(h[i]), host = mag_host[noisy][k][i];
        if (!noisy) {
          // random.hpp's promise: the same bytes on every IEEE-754 platform (bound 0).
          mag_ideal.add(std::memcmp(&target, &host, sizeof target) == 0 ? 0.0 : 1.0, 0.0);
        } else {
          ++noisy_components;
          noisy_identical += std::memcmp(&target, &host, sizeof target) == 0;
          noisy_worst_lsb =
              std::max(noisy_worst_lsb, std::abs(double(target) - double(host)) / 0x1p-26);
        }
      }
    } else if (tag == "normal") {
      int k;
      std::string h;
      ls >> k >> h;
      const double target = as_double(h);
      const double host = dipole::standard_normal(20261216u, 0, static_cast<std::uint64_t>(k), 0);
      ++normals;
      normals_identical += target == host;
      normals_worst =
          std::max(normals_worst, std::abs(target - host) / (t::eps<double> * std::abs(host)));
    } else if (tag == "probe") {
      // Facts about the target's C library, reported, not judged (docs/embedded.md).
      std::string what, verdict;
      ls >> what >> verdict;
      std::printf("%s  libm probe: %s %s\n", label, what.c_str(), verdict.c_str());
    } else if (tag == "done") {
      ++seen_done;
    } else if (tag == "FAIL" || tag == "FAULT:") {
      std::fprintf(stderr, "embedded_compare: the target reported: %s\n", text.c_str());
      return 1;
    }
  }
  int failures = 0;
  std::printf("%s: %d lines\n", label, lines);
  for (const worst* w : {&field, &unit, &igrf, &flight, &wmm, &grad_B, &grad_G, &grad_G_scale,
                         &mag_ideal, &sgp4_r, &sgp4_v}) {
    if (w->count == 0) continue;
    failures += w->failures;
    std::printf("%s  %-88s n=%-5d worst %.3g (bound %.3g; ratio %.3g)%s\n", label, w->what,
                w->count, w->error, w->bound, w->bound > 0 ? w->ratio : w->error,
                w->failures ? "  FAIL" : "");
  }
  if (sgp4_components > 0)
    std::printf("%s  SGP4 components bit-identical to the host: %d of %d\n", label, sgp4_identical,
                sgp4_components);
  if (normals > 0)
    std::printf(
        "%s  (reported) random.hpp standard_normal bit-identical: %d of %d, worst %.3g eps "
        "relative\n",
        label, normals_identical, normals, normals_worst);
  if (noisy_components > 0)
    std::printf(
        "%s  (reported) magnetometer<float> with noise bit-identical: %d of %d, worst %.3g "
        "LSB\n",
        label, noisy_identical, noisy_components, noisy_worst_lsb);
  if (seen_done != 1) {
    std::fprintf(stderr, "embedded_compare: %s: the program did not finish ('done' missing)\n",
                 label);
    return 1;
  }
  if (failures) {
    std::fprintf(stderr, "embedded_compare: %s: %d results outside their bounds\n", label,
                 failures);
    return 1;
  }
  return 0;
}
