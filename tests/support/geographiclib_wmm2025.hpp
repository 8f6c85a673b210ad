#pragma once
// GeographicLib's magnetic-model files for WMM2025, written from NOAA's data/WMM2025.COF (no
// GeographicLib data file is copied or downloaded): the .wmm metadata and the .wmm.cof binary
// layout described in tests/data/PROVENANCE.md for igrf14.wmm. Tests that use GeographicLib
// as WMM2025's independent implementation call write_geographiclib_wmm2025().

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "support/catch.hpp"

#ifndef DIPOLE_WMM_TABLE
#error "DIPOLE_WMM_TABLE must name data/WMM2025.COF"
#endif

namespace dipole::test {

/// GeographicLib's files for WMM2025, written from NOAA's WMM2025.COF into a directory of this
/// process (so that parallel test processes never share one).
inline std::string write_geographiclib_wmm2025() {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("dipole_wmm2025_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ifstream cof(DIPOLE_WMM_TABLE);
  REQUIRE(cof);
  constexpr int N = 12;
  std::vector<double> g((N + 1) * (N + 1), 0.0), h(g), dg(g), dh(g);  // index n (N + 1) + m
  std::string line;
  std::getline(cof, line);  // "2025.0  WMM-2025  11/13/2024"
  int rows = 0;
  while (std::getline(cof, line)) {
    if (line.rfind("9999", 0) == 0) break;
    std::istringstream in(line);
    int n = 0, m = 0;
    double gv, hv, dgv, dhv;
    REQUIRE(static_cast<bool>(in >> n >> m >> gv >> hv >> dgv >> dhv));
    const auto i = static_cast<std::size_t>(n * (N + 1) + m);
    g[i] = gv, h[i] = hv, dg[i] = dgv, dh[i] = dhv;
    ++rows;
  }
  REQUIRE(rows == 90);  // n = 1..12, m = 0..n
  {
    std::ofstream meta(dir / "wmm2025.wmm");
    meta << "WMMF-2\nName wmm2025\nDescription WMM2025 from NOAA's WMM2025.COF\n"
            "Radius 6371200\nType Linear\nEpoch 2025\nDeltaEpoch 5\nNumModels 1\n"
            "NumConstants 0\nMinTime 2025\nMaxTime 2030\nMinHeight -1000\nMaxHeight 1000000\n"
            "Normalization Schmidt\nByteOrder Little\nID WMM2025A\n";
  }
  std::ofstream bin(dir / "wmm2025.wmm.cof", std::ios::binary);
  bin.write("WMM2025A", 8);
  // Each set: int32 N, M, then g (m = 0..M, n = m..N) and h (m = 1..M, n = m..N) as doubles in
  // the host's byte order, which the metadata declares Little (a big-endian host would fail the
  // comparisons below, not pass them).
  const auto write_set = [&](const std::vector<double>& gs, const std::vector<double>& hs) {
    const std::int32_t NM[2] = {N, N};
    bin.write(reinterpret_cast<const char*>(NM), sizeof NM);
    for (int m = 0; m <= N; ++m)
      for (int n = m; n <= N; ++n)
        bin.write(reinterpret_cast<const char*>(&gs[static_cast<std::size_t>(n * (N + 1) + m)]),
                  sizeof(double));
    for (int m = 1; m <= N; ++m)
      for (int n = m; n <= N; ++n)
        bin.write(reinterpret_cast<const char*>(&hs[static_cast<std::size_t>(n * (N + 1) + m)]),
                  sizeof(double));
  };
  write_set(g, h);    // the 2025.0 model
  write_set(dg, dh);  // its secular variation
  bin.close();
  REQUIRE(bin);
  return dir.string();
}

}  // namespace dipole::test
