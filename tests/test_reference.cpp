// Known values: every row of the 50-digit mpmath reference (tests/data/seed_visible.csv).
#include <cmath>

#include "dipole/dipole.hpp"
#include "support/catch.hpp"
#include "support/reference_csv.hpp"
#include "support/tolerance.hpp"

using namespace dipole;
using dipole::test::read_reference_csv;

namespace {
template <class S>
orbit_params<S> params_from_row(const dipole::test::csv_row& row) {
  orbit_params<S> p{
      S(row.number("Me")),   S(row.number("mu")), deg_to_rad<S>(std::stold(row.text("i_deg"))),
      S(row.number("r0_m")), S(row.number("we")), deg_to_rad<S>(std::stold(row.text("eps_deg")))};
  return p;
}
}  // namespace

TEMPLATE_TEST_CASE("closed form matches the 50-digit reference, every row", "[reference]", float,
                   double) {
  using S = TestType;
  const auto rows = read_reference_csv("seed_visible.csv");
  REQUIRE(rows.size() == 10);
  for (const auto& row : rows) {
    INFO("case " << row.text("case"));
    const orbit_params<S> p = params_from_row<S>(row);
    REQUIRE(validate(p).ok());
    const orbit_field_model<S> model(p);
    const S t = S(row.number("t_s"));
    const Vector3<S> H = model.field_O(t);
    const Eigen::Vector3d H_ref(row.number("H1"), row.number("H2"), row.number("H3"));
    const Eigen::Vector3d u_ref(row.number("u1"), row.number("u2"), row.number("u3"));
    const double K_ref = row.number("K");

    const double bound_H = double(test::field_bound_over_K<S>(
                               model.mean_motion_rad_s() + model.earth_rate_rad_s(), t)) *
                           K_ref;
    CHECK((H.template cast<double>() - H_ref).norm() <= bound_H);

    const Vector3<S> u = unit_vector(H);
    CHECK((u.template cast<double>() - u_ref).norm() <=
          double(test::unit_vector_bound<S>(S(bound_H), S(K_ref))));
    CHECK(std::abs(double(H.norm()) - row.number("Hnorm")) <= bound_H);

    CHECK(std::abs(double(model.field_scale_T()) - K_ref) <=
          double(test::derived_scale_rel_bound<S>) * K_ref);
    CHECK(std::abs(double(model.mean_motion_rad_s()) - row.number("w0")) <=
          double(test::derived_scale_rel_bound<S>) * row.number("w0"));
  }
}

TEST_CASE("the report's printed eq. (3) differs from ours by the docs/errata.md, E2 term",
          "[reference]") {
  // The listing's rows (t = k s) share H1 and H2 with the corrected model; H3 differs by
  // ours - printed = 2K sin(eps) sin(we t) (cos(w0 t) + 2 sin(w0 t)) (docs/errata.md, E2). Pinning the
  // difference keeps anyone from "fixing" eq. (3) back to the printed form.
  const auto rows = read_reference_csv("seed_report_matlab_literal.csv");
  REQUIRE(rows.size() == 8);
  const orbit_params<double> p = report_case<double>(20);
  const orbit_field_model<double> model(p);
  const double K = model.field_scale_T(), w0 = model.mean_motion_rad_s();
  for (const auto& row : rows) {
    INFO("case " << row.text("case"));
    const double t = row.number("t_s");
    const Eigen::Vector3d H = model.field_O(t);
    const double bound = test::field_bound_over_K<double>(w0 + p.earth_rate_rad_s, t) * K;
    CHECK(std::abs(H[0] - row.number("H1")) <= bound);
    CHECK(std::abs(H[1] - row.number("H2")) <= bound);
    const double e2 = 2 * K * std::sin(p.tilt_rad) * std::sin(p.earth_rate_rad_s * t) *
                      (std::cos(w0 * t) + 2 * std::sin(w0 * t));
    CHECK(std::abs(e2) > 100 * bound);  // the erratum is visible at every row
    CHECK(std::abs(H[2] - row.number("H3") - e2) <= 2 * bound);  // ours and e2 both err
  }
}
