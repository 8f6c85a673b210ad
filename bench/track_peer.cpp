// dipole-track's peer for bench/track_vs_peer.sh: the same job assembled from ERFA and
// GeographicLib the way a user would, so that the two whole processes can be timed against each
// other. It reads the CSV ephemeris dipole-track reads (utc,x_km,y_km,z_km,vx_km_s,vy_km_s,
// vz_km_s; GCRF), and for each state: UTC -> TAI -> TT and UT1 (UT1 - UTC = 0, polar motion 0:
// dipole-track's defaults), ERFA's GCRS -> ITRS matrix, the position turned into ITRF, WGS84 geodetic coordinates and GeographicLib's MagneticModel "igrf14" at the
// sample's decimal year. It writes dipole-track's `--frame ned` columns,
// utc,t_s,x_itrf_km,y_itrf_km,z_itrf_km,lat_deg,lon_deg,alt_km,BN_T,BE_T,BD_T,B_T, every number
// shortest round-trip (std::to_chars), as dipole-track prints them.
//
// usage: dipole-track-peer [--nutation 2000a|2000b] EPHEMERIS.csv OUTPUT.csv [DATA_DIR]
//   --nutation 2000a  eraC2t06a: IAU 2006 precession, IAU 2000A nutation (the default; ERFA's
//                     full model, and the oracle of dipole's tests)
//   --nutation 2000b  eraC2t00b: IAU 2000 precession, IAU 2000B nutation (77 luni-solar terms
//                     instead of 1365: about ten times faster; dipole-track's nutation model)
//   DATA_DIR          holds igrf14.wmm [the repository's tests/data/geographiclib]
//
// Not a dipole program: it uses neither dipole's headers nor its apps' code. The output is
// written to OUTPUT.csv.tmp and renamed when complete; bad input is one line on stderr, exit 2.
#include <erfa.h>

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/MagneticModel.hpp>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#ifndef DIPOLE_BENCH_GEOGRAPHICLIB_DIR
#error "DIPOLE_BENCH_GEOGRAPHICLIB_DIR must name the directory holding igrf14.wmm"
#endif

namespace {

struct civil_utc {
  int year, month, day, hour, minute;
  double second;
};

struct ephemeris_state {
  civil_utc utc;
  double r_km[3];
};

[[noreturn]] void bad_input(const std::string& what) {
  std::fprintf(stderr, "dipole-track-peer: %s\n", what.c_str());
  std::exit(2);
}

bool leap_year(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

/// The decimal year of the IGRF: year + (days since 1 January 00:00) / days in the year.
double decimal_year(const civil_utc& t) {
  static const int days_before_month[12] = {0, 31, 59, 90, 120, 151, 181, 212, 243, 273, 304, 334};
  const int leap_day = t.month > 2 && leap_year(t.year) ? 1 : 0;
  const double day_of_year = days_before_month[t.month - 1] + leap_day + t.day - 1;
  const double seconds = t.hour * 3600.0 + t.minute * 60.0 + t.second;
  return t.year + (day_of_year + seconds / 86400.0) / (leap_year(t.year) ? 366.0 : 365.0);
}

/// "YYYY-MM-DDThh:mm:ss[.fraction]Z" -> its fields, or false.
bool parse_utc(std::string_view s, civil_utc& t) {
  const std::string z(s);
  int used = 0;
  if (std::sscanf(z.c_str(), "%4d-%2d-%2dT%2d:%2d:%lf%n", &t.year, &t.month, &t.day, &t.hour,
                  &t.minute, &t.second, &used) != 6)
    return false;
  return std::size_t(used) + 1 == z.size() && z.back() == 'Z';
}

std::vector<ephemeris_state> read_ephemeris(const char* path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) bad_input(std::string("cannot open the ephemeris '") + path + "'");
  std::ostringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  std::vector<ephemeris_state> states;
  std::size_t pos = text.find('\n');
  if (text.compare(0, pos, "utc,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s") != 0)
    bad_input("the ephemeris header must be utc,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s");
  std::size_t line_no = 1;
  while (pos != std::string::npos && pos + 1 < text.size()) {
    const std::size_t begin = pos + 1;
    pos = text.find('\n', begin);
    const std::string_view line(text.data() + begin,
                                (pos == std::string::npos ? text.size() : pos) - begin);
    ++line_no;
    const std::size_t comma = line.find(',');
    ephemeris_state s{};
    if (comma == std::string_view::npos || !parse_utc(line.substr(0, comma), s.utc))
      bad_input("line " + std::to_string(line_no) + ": utc must be YYYY-MM-DDThh:mm:ss[.f]Z");
    const char* p = line.data() + comma + 1;
    const char* end = line.data() + line.size();
    for (int i = 0; i < 3; ++i) {  // x, y, z [km]; the velocity is not needed at the epochs
      const auto r = std::from_chars(p, end, s.r_km[i]);
      if (r.ec != std::errc() || r.ptr == end || *r.ptr != ',')
        bad_input("line " + std::to_string(line_no) + ": x_km, y_km, z_km must be numbers");
      p = r.ptr + 1;
    }
    states.push_back(s);
  }
  if (states.empty()) bad_input("the ephemeris has no states");
  return states;
}

char* put(char* out, double v) {
  out = std::to_chars(out, out + 32, v).ptr;
  *out = ',';
  return out + 1;
}

}  // namespace

int main(int argc, char** argv) try {
  bool nutation_2000b = false;
  if (argc > 1 && std::string_view(argv[1]) == "--nutation") {
    const std::string model = argc > 2 ? argv[2] : "";
    if (model != "2000a" && model != "2000b")
      bad_input("--nutation must be 2000a or 2000b, not '" + model + "'");
    nutation_2000b = model == "2000b";
    argc -= 2, argv += 2;
  }
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr,
                 "usage: dipole-track-peer [--nutation 2000a|2000b] EPHEMERIS.csv OUTPUT.csv "
                 "[DATA_DIR]\n");
    return 2;
  }
  const std::vector<ephemeris_state> states = read_ephemeris(argv[1]);
  const GeographicLib::MagneticModel igrf("igrf14",
                                          argc == 4 ? argv[3] : DIPOLE_BENCH_GEOGRAPHICLIB_DIR);
  const GeographicLib::Geocentric& wgs84 = GeographicLib::Geocentric::WGS84();
  const double dut1_s = 0.0, xp_rad = 0.0, yp_rad = 0.0;  // dipole-track's defaults

  const std::string out_path = argv[2], tmp_path = out_path + ".tmp";
  std::FILE* out = std::fopen(tmp_path.c_str(), "wb");
  if (!out) bad_input("cannot write '" + tmp_path + "'");
  std::fputs("utc,t_s,x_itrf_km,y_itrf_km,z_itrf_km,lat_deg,lon_deg,alt_km,BN_T,BE_T,BD_T,B_T\n",
             out);
  double tai0_1 = 0, tai0_2 = 0;
  for (std::size_t k = 0; k < states.size(); ++k) {
    const ephemeris_state& s = states[k];
    const civil_utc& t = s.utc;
    double utc1, utc2, tai1, tai2, tt1, tt2, ut11, ut12;
    if (eraDtf2d("UTC", t.year, t.month, t.day, t.hour, t.minute, t.second, &utc1, &utc2) < 0 ||
        eraUtctai(utc1, utc2, &tai1, &tai2) < 0 || eraTaitt(tai1, tai2, &tt1, &tt2) < 0 ||
        eraUtcut1(utc1, utc2, dut1_s, &ut11, &ut12) < 0) {
      std::remove(tmp_path.c_str());
      bad_input("state " + std::to_string(k + 1) + ": ERFA refuses its UTC time");
    }
    if (k == 0) tai0_1 = tai1, tai0_2 = tai2;
    double c2t[3][3];
    if (nutation_2000b)
      eraC2t00b(tt1, tt2, ut11, ut12, xp_rad, yp_rad, c2t);
    else
      eraC2t06a(tt1, tt2, ut11, ut12, xp_rad, yp_rad, c2t);
    double r_m[3], itrf_m[3];
    for (int i = 0; i < 3; ++i) r_m[i] = s.r_km[i] * 1000.0;
    eraRxp(c2t, r_m, itrf_m);
    double lat_deg, lon_deg, h_m;
    wgs84.Reverse(itrf_m[0], itrf_m[1], itrf_m[2], lat_deg, lon_deg, h_m);
    double be_nT, bn_nT, bu_nT;
    igrf(decimal_year(t), lat_deg, lon_deg, h_m, be_nT, bn_nT, bu_nT);
    const double bn = bn_nT * 1e-9, be = be_nT * 1e-9, bd = -bu_nT * 1e-9;

    char line[512];
    char* p = line + std::snprintf(line, 64, "%04d-%02d-%02dT%02d:%02d:%09.6fZ,", t.year, t.month,
                                   t.day, t.hour, t.minute, t.second);
    p = put(p, ((tai1 - tai0_1) + (tai2 - tai0_2)) * 86400.0);  // SI seconds since the first
    for (double v : itrf_m) p = put(p, v / 1000.0);
    p = put(put(put(p, lat_deg), lon_deg), h_m / 1000.0);
    p = put(put(put(put(p, bn), be), bd), std::sqrt(bn * bn + be * be + bd * bd));
    p[-1] = '\n';
    std::fwrite(line, 1, std::size_t(p - line), out);
  }
  if (std::fclose(out) != 0 || std::rename(tmp_path.c_str(), out_path.c_str()) != 0) {
    std::remove(tmp_path.c_str());
    bad_input("cannot write '" + out_path + "'");
  }
  return 0;
} catch (const std::exception& e) {  // GeographicLib reports a missing data file by throwing
  std::fprintf(stderr, "dipole-track-peer: %s\n", e.what());
  return 2;
}
