// The definitions of flag_parser.hpp's functions, compiled once into dipole::io.
#include "dipole/io/flag_parser.hpp"

namespace dipole::io {

flag make_flag(std::string name, bool takes_value, std::string allowed,
               std::function<std::string(std::string_view)> store, std::string value_name) {
  flag f;
  f.name = std::move(name);
  f.takes_value = takes_value;
  f.allowed = std::move(allowed);
  f.store = std::move(store);
  f.value_name = std::move(value_name);
  return f;
}

std::vector<flag> flag_table(std::vector<std::vector<flag>> sections) {
  std::vector<flag> all;
  for (auto& s : sections)
    for (auto& f : s) all.push_back(std::move(f));
  return all;
}

}  // namespace dipole::io

namespace dipole::io {

namespace detail {

bool in_range(double v, double lo, bound lo_kind, double hi, bound hi_kind) noexcept {
  const bool lo_ok = lo_kind == bound::open ? v > lo : v >= lo;
  const bool hi_ok = hi_kind == bound::open ? v < hi : v <= hi;
  return lo_ok && hi_ok;
}

std::function<std::string(std::string_view)> real_store(double lo, bound lo_kind, double hi,
                                                        bound hi_kind,
                                                        const std::function<void(double)>& put) {
  return [=](std::string_view text) {
    double v = 0;
    if (!parse_finite_double(text, v)) return std::string("is not a finite number");
    if (!in_range(v, lo, lo_kind, hi, hi_kind)) return std::string("is out of range");
    put(v);
    return std::string();
  };
}

}  // namespace detail

}  // namespace dipole::io

namespace dipole::io {

flag integer_flag(std::string name, const std::string& unit, std::int64_t lo, std::int64_t hi,
                  std::int64_t& dst) {
  std::string allowed = integer_range_text(lo, hi, unit);
  flag f = make_flag(std::move(name), true, std::move(allowed), [=, &dst](std::string_view text) {
    std::int64_t v = 0;
    if (!parse_integer(text, v)) return std::string("is not an integer");
    if (v < lo || v > hi) return std::string("is out of range");
    dst = v;
    return std::string();
  });
  f.value_name = "N";
  f.default_text = std::to_string(dst);
  return f;
}

flag text_flag(std::string name, std::string allowed, std::string& dst) {
  flag f = make_flag(std::move(name), true, std::move(allowed), [&dst](std::string_view text) {
    if (text.empty()) return std::string("is empty");
    dst = std::string(text);
    return std::string();
  });
  f.value_name = "FILE";
  f.default_text = dst;
  return f;
}

flag switch_flag(std::string name, bool& dst) {
  return make_flag(std::move(name), false, "no value", [&dst](std::string_view) {
    dst = true;
    return std::string();
  });
}

parse_outcome parse_flags(int argc, const char* const* argv, const std::vector<flag>& flags,
                          std::vector<std::string>& given) {
  auto error = [](std::string text) { return parse_outcome{parse_status::error, std::move(text)}; };
  for (int k = 1; k < argc; ++k) {
    const std::string_view arg = argv[k] ? argv[k] : "";
    if (arg == "--help" || arg == "-h") return {parse_status::help, {}};
    if (arg == "--version") return {parse_status::version, {}};

    std::string_view name = arg;
    std::optional<std::string_view> value;
    bool aliased = false;
    for (const auto& candidate : flags)
      if (!candidate.short_name.empty() && arg == candidate.short_name) {
        name = candidate.name;
        aliased = true;
      }
    if (!aliased) {
      if (arg.size() <= 2 || arg.substr(0, 2) != "--")
        return error("unexpected argument '" + printable(arg) + "'; see --help");
      const auto eq = arg.find('=');
      if (eq != std::string_view::npos) {
        name = arg.substr(0, eq);
        value = arg.substr(eq + 1);
      }
    }
    const flag* f = nullptr;
    for (const auto& candidate : flags)
      if (name == candidate.name) f = &candidate;
    if (!f) return error("unknown option '" + printable(name) + "'; see --help");
    for (const auto& g : given)
      if (g == f->name) return error(f->name + " is given twice; allowed: once");
    given.push_back(f->name);

    if (!f->takes_value) {
      if (value) return error(f->name + " takes no value; allowed: " + f->name + " alone");
      f->store({});
      continue;
    }
    if (!value) {
      // A following "--word" is the next flag, not this one's value ("--flag=--x" passes one).
      const bool next_is_flag =
          k + 1 < argc && argv[k + 1] && std::string_view(argv[k + 1]).substr(0, 2) == "--";
      if (k + 1 >= argc || !argv[k + 1] || next_is_flag)
        return error(f->name + " needs a value; allowed: " + f->allowed);
      value = std::string_view(argv[++k]);
    }
    const std::string why = f->store(*value);
    if (!why.empty())
      return error(f->name + ": '" + printable(*value) + "' " + why + "; allowed: " + f->allowed);
  }
  return {};
}

bool was_given(const std::vector<std::string>& given, std::string_view name) {
  for (const auto& g : given)
    if (g == name) return true;
  return false;
}

}  // namespace dipole::io
