// The Earth-orientation readers (io/include/dipole/io/eop_reader.hpp) and the series they make,
// against astropy reading the same files (tests/data/gen_eop_astropy.py wrote the reference
// values with astropy.utils.iers: IERS_A for finals2000A, IERS_B for EOP 20 C04), and every
// refusal naming the file, line and column.
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "dipole/eop_series.hpp"
#include "dipole/instant.hpp"
#include "dipole/io/eop_reader.hpp"
#include "support/catch.hpp"
#include "support/text_file.hpp"

namespace {

const std::string data_dir = DIPOLE_TEST_DATA_DIR;
const std::string finals_path = data_dir + "/finals2000A_1992_2027.all";
const std::string c04_path = data_dir + "/eopc04_2016_2017.txt";
const std::string celestrak_path = data_dir + "/eop_celestrak_2016_2017.csv";

dipole::io::eop_table read(const std::string& path) {
  dipole::io::eop_table t;
  std::string why;
  INFO(why);
  const bool ok = dipole::io::read_eop_file(path, t, why);
  INFO(why);
  REQUIRE(ok);
  return t;
}

struct reference_row {
  std::string utc;
  double ut1_utc_s, x_arcsec, y_arcsec;
  bool predicted;
};

std::vector<reference_row> astropy_rows(const std::string& name) {
  std::vector<reference_row> rows;
  for (const std::string& line :
       dipole::test::lines_of(dipole::test::slurp(data_dir + "/" + name))) {
    if (line.empty() || line[0] == '#' || line.compare(0, 4, "utc,") == 0) continue;
    reference_row r;
    const std::size_t a = line.find(','), b = line.find(',', a + 1), c = line.find(',', b + 1),
                      d = line.find(',', c + 1);
    r.utc = line.substr(0, a);
    r.ut1_utc_s = std::strtod(line.c_str() + a + 1, nullptr);
    r.x_arcsec = std::strtod(line.c_str() + b + 1, nullptr);
    r.y_arcsec = std::strtod(line.c_str() + c + 1, nullptr);
    r.predicted = line.substr(d + 1) == "1";
    rows.push_back(r);
  }
  return rows;
}

struct worst_difference {
  double ut1_s = 0, pm_arcsec = 0;
  std::size_t leap_rows = 0;
};

worst_difference compare_with_astropy(const dipole::eop_series& series,
                                      const std::vector<reference_row>& rows) {
  worst_difference w;
  for (const reference_row& r : rows) {
    dipole::tai_instant t;
    REQUIRE(dipole::parse_instant(r.utc, dipole::time_scale::utc, {}, t).ok());
    const auto v = dipole::eop_values_at(series, t);
    INFO(r.utc);
    REQUIRE(v.ok());
    w.ut1_s = std::max(w.ut1_s, std::fabs(v.value.dut1_s - r.ut1_utc_s));
    w.pm_arcsec =
        std::max(w.pm_arcsec, std::fabs(v.value.pm.xp_rad / dipole::rad_per_arcsec - r.x_arcsec));
    w.pm_arcsec =
        std::max(w.pm_arcsec, std::fabs(v.value.pm.yp_rad / dipole::rad_per_arcsec - r.y_arcsec));
    if (r.utc.find("T23:59:60") != std::string::npos) ++w.leap_rows;
    // astropy marks a value predicted from its later entry's flag; ours is predicted where
    // either entry is.
    if (r.predicted) CHECK(v.value.predicted);
  }
  return w;
}

}  // namespace

TEST_CASE("eop reader: finals2000A 1992-2027 against astropy's IERS_A at 1099 times",
          "[eop][astropy]") {
  const dipole::io::eop_table t = read(finals_path);
  CHECK(t.format == dipole::io::eop_format::iers_finals);
  CHECK(t.entries.front().mjd == 48622);  // 1992-01-01
  CHECK(t.entries.back().mjd == 61436);   // 2027-01-31
  CHECK(t.entries.size() == 61436 - 48622 + 1);
  // The first predicted day: the first line whose Bulletin A UT1 flag (column 58) is P, found
  // in the text here.
  long first_p = 0;
  for (const std::string& line : dipole::test::lines_of(dipole::test::slurp(finals_path)))
    if (line.size() > 58 && line[57] == 'P') {
      first_p = std::atol(line.substr(7, 5).c_str());
      break;
    }
  REQUIRE(t.predicted_from < t.entries.size());
  CHECK(t.entries[t.predicted_from].mjd == first_p);
  const std::vector<reference_row> rows = astropy_rows("eop_astropy_finals.csv");
  REQUIRE(rows.size() == 1099);
  const worst_difference w = compare_with_astropy(t.series(), rows);
  std::printf(
      "eop vs astropy IERS_A over %zu times (%zu in leap seconds): UT1-UTC %.3g s, "
      "polar motion %.3g arcsec\n",
      rows.size(), w.leap_rows, w.ut1_s, w.pm_arcsec);
  CHECK(w.leap_rows == 22);  // two in each of the 11 leap seconds since 1992
  // The same linear interpolation of the same parsed values: what differs is the time's
  // fraction of the day (astropy's from a two-part JD, ~1e-16 day; ours from the instant) times
  // the daily change (< 4 ms, < 30 mas: < 1e-17), and the rounding of u0 + f (u1 - u0) and of
  // the step's removal (values below 1 s and 1 arcsec: a few ulp(1) = 2.2e-16; the arcsec ->
  // rad -> arcsec trip: 2 ulps more). 1e-15 is about four such ulps; the issue's bound is 1 us
  // and 1 uas (measured: 1.1e-16 s and 1.1e-16 arcsec).
  CHECK(w.ut1_s <= 1e-15);
  CHECK(w.pm_arcsec <= 1e-15);
}

TEST_CASE("eop reader: EOP 20 C04 2016-2017 against astropy's IERS_B", "[eop][astropy]") {
  const dipole::io::eop_table t = read(c04_path);
  CHECK(t.format == dipole::io::eop_format::iers_c04);
  CHECK(t.predicted_from == t.entries.size());  // final values
  CHECK(t.entries.front().mjd == 57570);
  CHECK(t.entries.back().mjd == 57935);
  const std::vector<reference_row> rows = astropy_rows("eop_astropy_c04.csv");
  REQUIRE(rows.size() >= 95);
  const worst_difference w = compare_with_astropy(t.series(), rows);
  std::printf(
      "eop vs astropy IERS_B (C04) over %zu times: UT1-UTC %.3g s, polar motion %.3g "
      "arcsec\n",
      rows.size(), w.ut1_s, w.pm_arcsec);
  CHECK(w.leap_rows == 2);
  // As for the finals above.
  CHECK(w.ut1_s <= 1e-15);
  CHECK(w.pm_arcsec <= 1e-15);
  // dX, dY in arcsec here (C04's unit): 2017-01-01 has dX = 0.000120", dY = -0.000168".
  const auto v = dipole::eop_values_at(t.series(), dipole::julian_date{2400000.5 + 57754, 0.0});
  REQUIRE(v.ok());
  CHECK(v.value.has_dxy);
  // The parse's rounding, then one multiplication: 2 ulps relative.
  CHECK(v.value.dxy.dx_rad == Approx(0.000120 * dipole::rad_per_arcsec).epsilon(1e-15));
  CHECK(v.value.dxy.dy_rad == Approx(-0.000168 * dipole::rad_per_arcsec).epsilon(1e-15));
  CHECK(v.value.lod_s == Approx(0.0009962).epsilon(1e-15));
}

TEST_CASE("eop reader: CelesTrak's CSV layout gives the finals' values", "[eop]") {
  const dipole::io::eop_table csv = read(celestrak_path);
  CHECK(csv.format == dipole::io::eop_format::celestrak_csv);
  const dipole::io::eop_table finals = read(finals_path);
  REQUIRE(csv.entries.size() == 101);
  const std::size_t k0 = std::size_t(csv.entries.front().mjd - finals.entries.front().mjd);
  for (std::size_t k = 0; k < csv.entries.size(); ++k) {
    const dipole::eop_entry &a = csv.entries[k], &b = finals.entries[k0 + k];
    REQUIRE(a.mjd == b.mjd);
    // UT1-UTC and x, y: the same decimal text (astropy's repr of the parsed value): the same
    // double, then the same multiplication.
    CHECK(a.dut1_s == b.dut1_s);
    CHECK(a.xp_rad == b.xp_rad);
    CHECK(a.yp_rad == b.yp_rad);
    // dX, dY: mas * (mas in rad) against arcsec * (arcsec in rad): two roundings each side.
    CHECK(a.dx_rad == Approx(b.dx_rad).epsilon(1e-15).margin(1e-25));
    CHECK(a.dy_rad == Approx(b.dy_rad).epsilon(1e-15).margin(1e-25));
    CHECK(a.lod_s == Approx(b.lod_s).epsilon(1e-15));
    CHECK(a.predicted == b.predicted);
  }
}

namespace {

std::string refusal(const std::string& text, const std::string& name) {
  dipole::io::eop_table t;
  std::string why;
  CHECK_FALSE(dipole::io::read_eop_text(text, name, t, why));
  CHECK(why.find('\n') == std::string::npos);
  return why;
}

// The first two lines of the finals snapshot.
std::vector<std::string> finals_lines() {
  std::vector<std::string> lines = dipole::test::lines_of(dipole::test::slurp(finals_path));
  lines.resize(2);
  return lines;
}

std::string with(std::string line, std::size_t column, const std::string& text) {
  line.replace(column - 1, text.size(), text);
  return line;
}

}  // namespace

TEST_CASE("eop reader: a malformed finals line names the file, line and column", "[eop]") {
  const std::vector<std::string> l = finals_lines();
  const std::string name = "finals2000A.all";
  REQUIRE(l[0].substr(0, 15) == "92 1 1 48622.00");
  REQUIRE(l[1].substr(0, 15) == "92 1 2 48623.00");
  struct bad {
    std::size_t column;
    std::string text;
    std::size_t line;
    const char* said;
  };
  const bad cases[] = {
      {17, "X", 2, "column 17: the polar-motion flag 'X'"},
      {20, "a", 2, "column 19: x_p (Bulletin A)"},
      {58, " ", 2, "column 58: the UT1-UTC flag"},
      {60, "x", 2, "column 59: UT1-UTC (Bulletin A)"},
      {155, " 0.9500000", 2, "column 155: UT1-UTC 0.95 s; allowed: |UT1-UTC| < 0.9 s"},
      {14, "50", 2, "column 8: MJD 48623.5 is not a whole day"},
      {5, " 3", 2, "column 1: the date 1992-1-3 is not MJD 48623"},
      {96, "X", 2, "column 96: the nutation flag"},
      {7, "x", 2, "column 7"},
  };
  for (const bad& c : cases) {
    const std::string why = refusal(l[0] + "\n" + with(l[1], c.column, c.text) + "\n", name);
    INFO(why);
    CHECK(why.find(name + " line " + std::to_string(c.line) + " " + c.said) == 0);
  }
  CHECK(refusal(l[0] + "\n" + l[0] + "\n", name)
            .find(name + " line 2 column 8: MJD 48622 does not follow MJD 48622") == 0);
  // Beyond column 188.
  CHECK(refusal(l[0] + "   xyz\n", name).find("line 1 column 189: characters after") !=
        std::string::npos);
  // Date-only lines at the end are left out; values after one are refused.
  const std::string tail = l[1].substr(0, 16) + std::string(171, ' ');
  dipole::io::eop_table t;
  std::string why;
  CHECK(dipole::io::read_eop_text(l[0] + "\n" + tail + "\n", name, t, why));
  CHECK(t.entries.size() == 1);
  CHECK(refusal(tail + "\n" + l[1] + "\n", name).find("line 2 column 16: values after") !=
        std::string::npos);
  // A name without 2000A: columns 98-125 are not dX, dY.
  REQUIRE(dipole::io::read_eop_text(l[0] + "\n", "finals.all", t, why));
  CHECK(std::isnan(t.entries[0].dx_rad));
  REQUIRE(dipole::io::read_eop_text(l[0] + "\n", name, t, why));
  // Bulletin B's dX 0.129 mas (columns 166-175).
  CHECK(t.entries[0].dx_rad == Approx(0.129e-3 * dipole::rad_per_arcsec).epsilon(1e-15));
  // Nothing to read, or no format known.
  CHECK(refusal("", name).find("not an Earth-orientation file") != std::string::npos);
  CHECK(refusal("hello\n", name).find("not an Earth-orientation file") != std::string::npos);
}

TEST_CASE("eop reader: malformed C04 and CelesTrak lines, and days before 1972", "[eop]") {
  std::vector<std::string> c04 = dipole::test::lines_of(dipole::test::slurp(c04_path));
  std::string header, first;
  for (const std::string& line : c04) {
    if (line[0] == '#')
      header += line + "\n";
    else if (first.empty())
      first = line;
  }
  REQUIRE(first.substr(0, 26) == "2016   7   1   0  57570.00");
  const std::string name = "eopc04.1962-now";
  CHECK(refusal(header + with(first, 15, "12") + "\n", name)
            .find(name + " line 7 column 13: hour 12") == 0);
  CHECK(refusal(header + with(first, 30, "z") + "\n", name).find(name + " line 7 column 27: x_p") ==
        0);
  CHECK(refusal(header + first.substr(0, 110) + "\n", name).find("column 111: LOD is missing") !=
        std::string::npos);
  // A 1962 line first: left out (no UTC before 1972), the 2016 line read.
  const std::string old =
      "1962   1   1   0  37665.00   -0.012700    0.213000   0.0326338    0.000000    0.000000"
      "    0.000000    0.000000   0.0017230    0.030000    0.030000   0.0020000    0.004774"
      "    0.002000    0.000000    0.000000   0.0014000";
  dipole::io::eop_table t;
  std::string why;
  REQUIRE(dipole::io::read_eop_text(header + old + "\n" + first + "\n", name, t, why));
  REQUIRE(t.entries.size() == 1);
  CHECK(t.entries[0].mjd == 57570);
  // Only days before 1972: nothing left.
  CHECK(refusal(header + old + "\n", name).find("no day on or after 1972-01-01") !=
        std::string::npos);

  const std::vector<std::string> csv = dipole::test::lines_of(dipole::test::slurp(celestrak_path));
  const std::string h = csv[0] + "\n", row = csv[1];
  REQUIRE(row.substr(0, 17) == "2016-11-08,57700,");
  const std::string file = "EOP-All.csv";
  CHECK(refusal("DATE,MJD,X,Y\n" + row + "\n", file).find(file + " line 1 column 1: the header") ==
        0);
  const std::size_t dat_column = row.rfind(",36,") + 2;
  std::string newer = row;
  newer.replace(dat_column - 1, 2, "37");
  CHECK(refusal(h + newer + "\n", file)
            .find(file + " line 2 column " + std::to_string(dat_column) +
                  ": DAT 37 s, where the leap-second table has 36 s") == 0);
  CHECK(refusal(h + row.substr(0, row.size() - 1) + "X\n", file).find("DATA_TYPE 'X'") !=
        std::string::npos);
  CHECK(refusal(h + row.substr(0, row.rfind(',')) + "\n", file).find("11 fields") !=
        std::string::npos);
  CHECK(refusal(h + "2016-11-08,57701" + row.substr(16) + "\n", file)
            .find("line 2 column 12: MJD '57701'") != std::string::npos);
  CHECK(refusal(h + row + "\n" + row + "\n", file)
            .find("line 3 column 12: MJD 57700 does not follow") != std::string::npos);
}

TEST_CASE("eop reader: the EOP 14 C04 layout gives the same days as the 20 C04 file", "[eop]") {
  // eopc04_14_2016_2017.txt holds EOP 20 C04's values for 2016-12-01 .. 2017-01-31 in the
  // 14 C04 columns (gen_eopc04_14.py; the same decimal text): the same doubles, day by day.
  const dipole::io::eop_table t = read(data_dir + "/eopc04_14_2016_2017.txt");
  CHECK(t.format == dipole::io::eop_format::iers_c04_14);
  CHECK(t.predicted_from == t.entries.size());  // final values
  REQUIRE(t.entries.size() == 62);              // 31 + 31 days
  const dipole::io::eop_table c20 = read(c04_path);
  std::size_t k20 = 0;
  for (const dipole::eop_entry& e : t.entries) {
    while (k20 < c20.entries.size() && c20.entries[k20].mjd < e.mjd) ++k20;
    REQUIRE(k20 < c20.entries.size());
    const dipole::eop_entry& f = c20.entries[k20];
    INFO(e.mjd);
    CHECK(f.mjd == e.mjd);
    CHECK(e.dut1_s == f.dut1_s);
    CHECK(e.xp_rad == f.xp_rad);
    CHECK(e.yp_rad == f.yp_rad);
    CHECK(e.dx_rad == f.dx_rad);
    CHECK(e.dy_rad == f.dy_rad);
    CHECK(e.lod_s == f.lod_s);
  }
  CHECK(t.entries.front().mjd == 57723);  // 2016-12-01
  CHECK(t.entries.back().mjd == 57784);   // 2017-01-31
  // The day before the leap second, by hand from the file's line "2016  12  31  57753 ...".
  const std::string text = dipole::test::slurp(data_dir + "/eopc04_14_2016_2017.txt");
  const std::size_t at = text.find("2016  12  31  57753");
  REQUIRE(at != std::string::npos);
  const std::string line = text.substr(at, 155);
  CHECK(t.entries[30].mjd == 57753);
  CHECK(t.entries[30].dut1_s == std::strtod(line.substr(41, 12).c_str(), nullptr));
  CHECK(t.entries[30].xp_rad ==
        std::strtod(line.substr(19, 11).c_str(), nullptr) * dipole::rad_per_arcsec);
  CHECK(t.entries[30].lod_s == std::strtod(line.substr(53, 12).c_str(), nullptr));
}

TEST_CASE("eop reader: malformed EOP 14 C04 lines name the file, line and column", "[eop]") {
  const std::vector<std::string> all =
      dipole::test::lines_of(dipole::test::slurp(data_dir + "/eopc04_14_2016_2017.txt"));
  std::string header;
  std::size_t first_data = 0;
  while (all[first_data].empty() || !(all[first_data][0] >= '0' && all[first_data][0] <= '9'))
    header += all[first_data++] + "\n";
  const std::string first = all[first_data], second = all[first_data + 1];
  const std::string n1 = std::to_string(first_data + 1), n2 = std::to_string(first_data + 2);
  REQUIRE(first.substr(0, 19) == "2016  12   1  57723");
  const std::string name = "eopc04_14_IAU2000.62-now";
  struct bad {
    std::size_t column;
    std::string text;
    std::string said;
  };
  const bad cases[] = {
      {25, "x", "column 20: x_p '   0.x29928' is not a number"},
      {45, "?", "column 42: UT1-UTC"},
      {60, "z", "column 54: LOD"},
      {70, "a", "column 66: dX"},
      {150, "#", "column 144: dY error"},
      {19, "4", "column 1: the date 2016-12-1 is not MJD 57724"},
      {13, "x", "column 13: MJD"},
      {156, "9", "column 156: characters after column 155"},
      {42, "     0.95000", "column 42: UT1-UTC 0.95 s; allowed: |UT1-UTC| < 0.9 s"},
      {20, "   3.000000", "column 20: x_p 3 arcsec; allowed: |x_p| <= 2 arcsec"},
  };
  for (const bad& c : cases) {
    std::string line = first + (c.column > first.size() ? std::string(" ") : std::string());
    line.replace(c.column - 1, c.text.size(), c.text);
    const std::string why = refusal(header + line + "\n", name);
    INFO(why);
    CHECK(why.find(name + " line " + n1 + " " + c.said) == 0);
  }
  // A line cut short, the days out of order, a blank line among the data.
  CHECK(refusal(header + first.substr(0, 131) + "\n", name).find("column 132: dX error") !=
        std::string::npos);
  CHECK(refusal(header + second + "\n" + first + "\n", name)
            .find(name + " line " + n2 + " column 13: MJD 57723 does not follow MJD 57724") == 0);
  CHECK(refusal(header + first + "\n\n" + second + "\n", name)
            .find(name + " line " + n2 + " column 1: year") == 0);
  // The IAU 1980 file (its column header names dPsi, dEps): those columns are not dX, dY.
  std::string iau1980 = header;
  iau1980.replace(iau1980.find("dX        dY"), 12, "dPsi      dEps");
  dipole::io::eop_table t;
  std::string why;
  REQUIRE(dipole::io::read_eop_text(iau1980 + first + "\n", name, t, why));
  CHECK(t.format == dipole::io::eop_format::iers_c04_14);
  CHECK(std::isnan(t.entries[0].dx_rad));
  CHECK(std::isnan(t.entries[0].dy_rad));
  REQUIRE(dipole::io::read_eop_text(header + first + "\n", name, t, why));
  CHECK(t.entries[0].dx_rad == 0.000026 * dipole::rad_per_arcsec);
  // Without the 14 C04 header, the reader refuses; the detection does not take it for one.
  CHECK_FALSE(dipole::io::read_iers_c04_14(first + "\n", name, t, why));
  CHECK(why.find(name + " line 1 column 1: no 'EOP (IERS) 14 C04' header") == 0);
}
