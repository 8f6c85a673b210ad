// The typed requests (dipole/io/csv_request.hpp, field_request.hpp, track_request.hpp): every field named once in
// each name table (the members', the flags'), validate() refusing a bad field by naming it, the
// flags in degrees and km filling the request's radians and metres at the ends of their ranges,
// and the command line's message equal to the request's own with the flags put in.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "dipole/io/csv_cli.hpp"
#include "dipole/io/csv_request.hpp"
#include "dipole/io/field_cli.hpp"
#include "dipole/io/field_request.hpp"
#include "dipole/io/request.hpp"
#include "dipole/io/tle_source.hpp"
#include "dipole/io/track_cli.hpp"
#include "dipole/io/track_request.hpp"
#include "support/catch.hpp"

namespace io = dipole::io;

namespace {

/// Every value of an enum 0..last has exactly one name in `table`.
template <class E, std::size_t N>
void require_each_named_once(const io::named<E> (&table)[N], E last) {
  for (int k = 0; k <= int(last); ++k) {
    int count = 0;
    for (const auto& n : table) count += n.value == E(k) ? 1 : 0;
    INFO("field " << k);
    CHECK(count == 1);
  }
  CHECK(N == std::size_t(int(last) + 1));
}

/// The flag named `name` in `flags`.
const io::flag* flag_named(const std::vector<io::flag>& flags, const std::string& name) {
  for (const auto& f : flags)
    if (f.name == name) return &f;
  return nullptr;
}

/// Runs the csv parser on `args`: the outcome, and the request it filled.
io::parse_outcome parse_csv(std::vector<std::string> args, io::csv_request& r) {
  std::vector<const char*> argv = {"dipole-csv"};
  for (const auto& a : args) argv.push_back(a.c_str());
  return io::parse_csv_args(int(argv.size()), argv.data(), r);
}

}  // namespace

TEST_CASE("csv_request: every field has one member name and one flag, each a flag of the table",
          "[requests]") {
  require_each_named_once(io::csv_field_names, io::csv_field::sync);
  require_each_named_once(io::csv_flag_names, io::csv_field::sync);
  io::csv_request r;
  const std::vector<io::flag> flags = io::csv_flags(r);
  for (const auto& n : io::csv_flag_names) {
    INFO(n.name);
    CHECK(flag_named(flags, n.name) != nullptr);
  }
  CHECK(flags.size() == std::size(io::csv_flag_names));  // and no flag without a field
}

TEST_CASE("field_request: every field has one member name and one flag", "[requests]") {
  require_each_named_once(io::field_request_field_names, io::field_request_field::output);
  require_each_named_once(io::field_flag_names, io::field_request_field::output);
  io::field_request r;
  const std::vector<io::flag> flags = io::field_flags(r);
  for (const auto& n : io::field_flag_names) {
    INFO(n.name);
    CHECK(flag_named(flags, n.name) != nullptr);
  }
  CHECK(flags.size() == std::size(io::field_flag_names));
}

TEST_CASE("csv_request: the default is the report's run and valid", "[requests]") {
  const io::csv_request r;
  CHECK(r.validate().ok());
  const dipole::orbit_params<double> p = io::orbit_params_of(r);
  const dipole::orbit_params<double> report = dipole::report_case<double>(20);
  CHECK(p.radius_m == report.radius_m);
  CHECK(p.inclination_rad == report.inclination_rad);
  CHECK(p.moment_Wbm == report.moment_Wbm);
  CHECK(r.samples == 54000);
  CHECK(r.dt_s == 0.1);
}

TEST_CASE("csv_request: a bad field is refused by its name, in the caller's names", "[requests]") {
  struct bad_case {
    void (*spoil)(io::csv_request&);
    io::csv_field field;
    const char* member_message;  // the start of message(e, csv_field_names)
    const char* flag_message;    // the start of message(e, csv_flag_names)
  };
  const bad_case cases[] = {
      {[](io::csv_request& r) { r.inclination_rad = 4.0; }, io::csv_field::inclination,
       "inclination_rad: '4' is out of range; allowed: 0 <= X <= 3.14159265358979",
       "--inclination-deg: "},
      {[](io::csv_request& r) { r.tilt_rad = std::nan(""); }, io::csv_field::tilt,
       "tilt_rad: 'nan' is not a finite number", "--tilt-deg: "},
      {[](io::csv_request& r) { r.radius_m = 6378140.0; }, io::csv_field::radius,
       "radius_m: '6378140' is out of range; allowed: 6378140 < X <= 1e+10 (m from the Earth's",
       "--r0-km: "},
      {[](io::csv_request& r) { r.dt_s = 0.0; }, io::csv_field::dt,
       "dt_s: '0' is out of range; allowed: 1e-09 <= X <= 1e+06 (seconds)",
       "--dt: '0' is out of range; allowed: 1e-09 <= X <= 1e+06 (seconds)"},
      {[](io::csv_request& r) { r.samples = 0; }, io::csv_field::samples,
       "samples: '0' is out of range; allowed: an integer 1 <= N <= 10000000000 (rows)",
       "--samples: '0'"},
      {[](io::csv_request& r) { r.threads = 65; }, io::csv_field::threads, "threads: '65'",
       "--threads: '65'"},
      {[](io::csv_request& r) { r.max_degree = 3; }, io::csv_field::max_degree,
       "max_degree applies to igrf and wmm; allowed: with model igrf, model wmm or compare",
       "--max-degree applies to igrf and wmm; allowed: with --model igrf, --model wmm or "
       "--compare"},
      {[](io::csv_request& r) { r.compare_series = "x.csv"; }, io::csv_field::compare_series,
       "compare_series goes with compare; allowed: compare compare_series FILE",
       "--compare-series goes with --compare"},
      {[](io::csv_request& r) { r.epoch_year = 2031.0, r.model = io::model_kind::wmm; },
       io::csv_field::epoch, "epoch_year 2031: ", "--epoch 2031: "},
      {[](io::csv_request& r) { r.t0_s = 1e9; }, io::csv_field::t0,
       "t0_s, dt_s, samples: the last time t0 + (N-1) dt = ",
       "--t0, --dt, --samples: the last time"},
      {[](io::csv_request& r) { r.mu_m3_s2 = 1e-300, r.moment_Wbm = 1e-300; },
       io::csv_field::moment, "moment_Wbm (or epoch_year): the model's moment_Wbm",
       "--moment (or --epoch): the model's moment_Wbm"},
  };
  for (const bad_case& c : cases) {
    io::csv_request r;
    c.spoil(r);
    const io::request_error<io::csv_field> e = r.validate();
    INFO(c.member_message);
    REQUIRE(!e.ok());
    REQUIRE(!e.fields.empty());
    CHECK(e.fields[0] == c.field);
    const std::string member = io::message(e, io::csv_field_names);
    const std::string flag = io::message(e, io::csv_flag_names);
    CHECK(member.rfind(c.member_message, 0) == 0);
    CHECK(flag.rfind(c.flag_message, 0) == 0);
    CHECK(member.find('{') == std::string::npos);
    CHECK(flag.find('\n') == std::string::npos);
  }
}

TEST_CASE("csv_request: the degree and km flags fill radians and metres, ends of range included",
          "[requests]") {
  // Each flag at the ends its --help states: the request's value is the flag's number through
  // the same conversion (rad_of_deg, m_of_km), and it passes validate().
  struct converted {
    const char* flag;
    const char* lo;
    const char* hi;
    std::optional<double> io::csv_request::*field;
    double (*to_si)(double);
  };
  const converted flags[] = {
      {"--inclination-deg", "0", "180", &io::csv_request::inclination_rad, io::rad_of_deg},
      {"--tilt-deg", "0", "180", &io::csv_request::tilt_rad, io::rad_of_deg},
      {"--raan-deg", "-360", "360", &io::csv_request::raan_rad, io::rad_of_deg},
      {"--arg-lat-deg", "-360", "360", &io::csv_request::arg_lat_rad, io::rad_of_deg},
      {"--gmst-deg", "-360", "360", &io::csv_request::gmst_rad, io::rad_of_deg},
      {"--pole-lon-deg", "-360", "360", &io::csv_request::pole_lon_rad, io::rad_of_deg},
      {"--r0-km", "7000", "1e7", &io::csv_request::radius_m, io::m_of_km},
      {"--altitude-km", "0.001", "1e7", &io::csv_request::altitude_m, io::m_of_km},
  };
  for (const converted& c : flags)
    for (const char* text : {c.lo, c.hi}) {
      INFO(c.flag << " " << text);
      io::csv_request r;
      const io::parse_outcome out = parse_csv({c.flag, text, "--samples", "1"}, r);
      // At 1e7 km the orbit's K and w0 leave the normal doubles for no value; the rest run.
      CHECK((out.status == io::parse_status::run ||
             out.message.find("K and w0") != std::string::npos));
      REQUIRE((r.*c.field).has_value());
      CHECK(*(r.*c.field) == c.to_si(std::strtod(text, nullptr)));
    }
  // 180 deg is pi rounded once, and 1 km is 1000 m exactly.
  CHECK(io::rad_of_deg(180.0) == 3.141592653589793);
  CHECK(io::m_of_km(6378.137) == 6378137.0);
}

TEST_CASE("csv_request: the command line's refusals are the request's, with the flags' names",
          "[requests]") {
  io::csv_request by_flags;
  const io::parse_outcome out =
      parse_csv({"--r0-km", "7000", "--altitude-km", "500", "--compare-model", "wmm"}, by_flags);
  REQUIRE(out.status == io::parse_status::error);
  io::csv_request by_hand;
  by_hand.radius_m = 7e6, by_hand.altitude_m = 5e5, by_hand.compare_model = io::model_kind::wmm;
  const io::request_error<io::csv_field> e = by_hand.validate();
  CHECK(e.problem == io::request_problem::combination);
  CHECK(out.message == io::message(e, io::csv_flag_names));
  CHECK(out.message == "--r0-km and --altitude-km both set the orbit radius; allowed: one of them");
  CHECK(io::message(e, io::csv_field_names) ==
        "radius_m and altitude_m both set the orbit radius; allowed: one of them");
}

TEST_CASE("field_request: max_degree is checked against the model, and named by the caller",
          "[requests]") {
  io::field_request r;
  CHECK(r.validate().ok());
  r.max_degree = 13;
  CHECK(r.validate().ok());  // IGRF-14's full degree
  r.model = io::model_kind::wmm;
  io::request_error<io::field_request_field> e = r.validate();
  REQUIRE(!e.ok());
  CHECK(e.problem == io::request_problem::model_range);
  CHECK(io::message(e, io::field_request_field_names).rfind("max_degree 13: ", 0) == 0);
  CHECK(io::message(e, io::field_request_field_names).find("for WMM2025") != std::string::npos);
  r.model = io::model_kind::dipole;
  e = r.validate();
  CHECK(io::message(e, io::field_flag_names) ==
        "--max-degree applies to igrf and wmm; allowed: with --model igrf or --model wmm");
  r.model = io::model_kind::igrf, r.max_degree = 0;
  e = r.validate();
  CHECK(e.problem == io::request_problem::out_of_range);
#if defined(DIPOLE_HAS_WMMHR2025)  // the built-in sets are listed, wmmhr where built in
  const std::string wmmhr_range = "wmmhr [1, 133], ";
#else
  const std::string wmmhr_range;
#endif
  CHECK(io::message(e, io::field_request_field_names) ==
        "max_degree: '0' is out of range; allowed: an integer 1 <= N <= 140 (degree; igrf [1, 13], "
        "wmm [1, 12], " +
            wmmhr_range + "a model file [1, its degree])");
}

TEST_CASE("request messages: a field no table names keeps its place, and the fallback names it",
          "[requests]") {
  const io::request_error<io::csv_field> e = io::refuse(
      io::request_problem::combination, {io::csv_field::rate, io::csv_field::sync}, "{0} and {1}");
  constexpr io::named<io::csv_field> only_rate[] = {{"RATE", io::csv_field::rate}};
  CHECK(io::message(e, only_rate) == "RATE and {1}");
  CHECK(io::message(e, only_rate, io::csv_field_names) == "RATE and sync");
  CHECK(io::message(e, io::csv_flag_names) == "--rate and --sync");
}

TEST_CASE("track_request: every field has one member name and one flag of the table",
          "[requests]") {
  require_each_named_once(io::track_field_names, io::track_field::format);
  require_each_named_once(io::track_flag_names, io::track_field::format);
  io::track_request r;
  io::track_time_text times;
  const std::vector<io::flag> flags = io::track_flags(r, times);
  for (const auto& n : io::track_flag_names) {
    INFO(n.name);
    CHECK(flag_named(flags, n.name) != nullptr);
  }
}

TEST_CASE("track_request: the flags fill SI fields and enums, and validate() names the field",
          "[requests]") {
  io::track_request r;
  io::track_time_text times;
  const std::vector<io::flag> flags = io::track_flags(r, times);
  std::vector<std::string> given;
  const std::vector<const char*> argv = {
      "dipole-track", "--frame", "body",     "--model", "wmm",     "--xp-arcsec",         "2",
      "--yp-arcsec",  "-0.5",    "--format", "npy",     "--start", "2025-01-01T00:00:00Z"};
  REQUIRE(io::parse_flags(int(argv.size()), argv.data(), flags, given).status ==
          io::parse_status::run);
  CHECK(r.frame == io::track_frame::body);
  CHECK(io::field_frame_of(r.frame) == dipole::field_frame::gcrf);  // turned by the attitude
  CHECK(r.model == io::model_kind::wmm);
  CHECK(r.format == io::table_format::npy);
  // 2 arcsec = 2 pi / 648000 rad, one rounding; -0.5 arcsec likewise.
  CHECK(r.xp_rad == 2.0 * dipole::rad_per_arcsec);
  CHECK(r.yp_rad == -0.5 * dipole::rad_per_arcsec);
  CHECK(r.xp_rad == io::track_ranges::polar_motion().hi);  // the flag's end is the range's
  CHECK(times.start == "2025-01-01T00:00:00Z");            // an instant once the input is read
  CHECK(r.validate().ok());

  io::track_request bad;
  bad.dut1_s = 0.9;
  io::request_error<io::track_field> e = bad.validate();
  CHECK(io::message(e, io::track_flag_names) ==
        "--dut1: '0.9' is out of range; allowed: -0.9 < X < 0.9 (s)");
  CHECK(io::message(e, io::track_field_names).rfind("dut1_s: '0.9'", 0) == 0);
  bad = io::track_request{};
  bad.model = io::model_kind::dipole, bad.max_degree = 3;
  e = bad.validate();
  CHECK(e.problem == io::request_problem::combination);
  CHECK(io::message(e, io::track_flag_names) ==
        "--max-degree applies to igrf and wmm; allowed: with --model igrf or --model wmm");
  bad = io::track_request{};
  bad.xp_rad = 1e-5;  // ~2.06 arcsec
  e = bad.validate();
  CHECK(e.fields == std::vector<io::track_field>{io::track_field::xp});
  CHECK(io::message(e, io::track_flag_names).rfind("--xp-arcsec: '1e-05' is out of range", 0) == 0);
}
