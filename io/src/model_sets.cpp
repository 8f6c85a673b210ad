// The definitions of model_sets.hpp's functions, compiled once into dipole::io.
#include "dipole/io/model_sets.hpp"

namespace dipole::io {

const igrf_coefficient_set& set_of(model_kind model) noexcept {
#if defined(DIPOLE_HAS_WMMHR2025)
  if (model == model_kind::wmmhr) return wmmhr2025;
#endif
  return model == model_kind::wmm ? wmm2025 : igrf14;
}

std::string built_in_models_text() {
  std::string s;
  for (const named_model_set& m : model_sets)
    s += std::string(s.empty() ? "" : ", ") + m.set->display_name + " (" + m.word + ")";
  return s;
}

std::string wmmhr_help(const std::string& note) {
#if defined(DIPOLE_HAS_WMMHR2025)
  return std::string("; wmmhr: ") + wmmhr2025.display_name + " (degree " +
         std::to_string(wmmhr2025.max_degree) + "), in " + years_text(wmmhr2025) + note;
#else
  (void)note;
  return {};
#endif
}

std::string years_by_model_text() {
  std::string s;
  for (const named_model_set& m : model_sets)
    s += std::string(s.empty() ? "" : ", ") + m.word + " " + years_text(*m.set);
  return s;
}

std::string degrees_by_model_text() {
  std::string s;
  for (const named_model_set& m : model_sets)
    s += std::string(s.empty() ? "" : ", ") + m.word + " " + degrees_text(*m.set);
  return s;
}

igrf_year_range years_of_all_models() noexcept {
  igrf_year_range r = allowed_years(*model_sets[0].set);
  for (const named_model_set& m : model_sets) {
    r.first_year = std::min(r.first_year, allowed_years(*m.set).first_year);
    r.last_year = std::max(r.last_year, allowed_years(*m.set).last_year);
  }
  return r;
}

int max_degree_of_all_models() noexcept {
  int n = 1;
  for (const named_model_set& m : model_sets) n = std::max(n, allowed_degrees(*m.set).max_degree);
  return n;
}

std::string model_year_error(const char* flag, double year, const igrf_coefficient_set& set) {
  const igrf_status st = check_igrf_request(static_cast<long double>(year), 1, set);
  if (st.ok()) return {};
  return std::string(flag) + " " + shortest(year) + ": " + to_string(st.problem) +
         "; allowed: " + years_text(set) + " for " + set.display_name;
}

std::string model_degree_error(const char* flag, long long degree,
                               const igrf_coefficient_set& set) {
  const igrf_degree_range d = allowed_degrees(set);
  if (degree >= d.min_degree && degree <= d.max_degree) return {};
  return std::string(flag) + " " + std::to_string(degree) + ": " +
         to_string(igrf_problem::degree_out_of_range) + "; allowed: " + degrees_text(set) +
         " for " + set.display_name;
}

}  // namespace dipole::io
