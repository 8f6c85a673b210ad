#pragma once
// GENERATED from data/WMM2025.COF by scripts/gen_wmm_header.cmake: do not edit.
// ctest (wmm2025_header_is_current) regenerates it and fails if it differs.
//
// The World Magnetic Model 2025 Gauss coefficients, Schmidt semi-normalised, in nT, and their
// secular variation in nT/yr, exactly as printed in NOAA's coefficient file (NOAA NCEI and BGS,
// WMM2025 release of 11/13/2024, public domain; provenance in data/PROVENANCE.md). One epoch,
// 2025.0; reference radius 6371.2 km. Laid out as the IGRF table: one row per g or h.

// The layout below is the generator's; clang-format leaves it alone.
// clang-format off
namespace dipole::detail {

/// Number of rows: g and h for n = 1..12, m = 0..n (h only for m > 0).
inline constexpr int wmm2025_num_rows = 168;
/// One model epoch, 2025.0; each row holds its value [nT] then its SV [nT/yr].
inline constexpr int wmm2025_num_epochs = 1;
inline constexpr int wmm2025_num_columns = 2;
inline constexpr int wmm2025_epoch_year = 2025;
/// Highest degree in the table.
inline constexpr int wmm2025_max_degree = 12;

/// 'g' or 'h' for each row.
inline constexpr char wmm2025_kind[wmm2025_num_rows] = {
    'g', 'g', 'h', 'g', 'g', 'h', 'g', 'h', 'g', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'g', 'h',
    'g', 'h', 'g', 'h', 'g', 'h', 'g', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g',
    'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'g', 'h', 'g', 'h', 'g',
    'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h',
    'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g',
    'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h',
    'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'g', 'h', 'g', 'h', 'g',
    'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g',
    'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h', 'g', 'h',
    'g', 'h', 'g', 'h', 'g', 'h',
};
/// Degree n of each row.
inline constexpr unsigned char wmm2025_degree[wmm2025_num_rows] = {
    1, 1, 1, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5, 5, 5,
    5, 5, 5, 5, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7,
    7, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9,
    9, 9, 9, 9, 9, 9, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10,
    10, 10, 10, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11,
    11, 11, 11, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12,
    12, 12, 12, 12, 12,
};
/// Order m of each row.
inline constexpr unsigned char wmm2025_order[wmm2025_num_rows] = {
    0, 1, 1, 0, 1, 1, 2, 2, 0, 1, 1, 2, 2, 3, 3, 0, 1, 1, 2, 2, 3, 3, 4, 4, 0, 1, 1, 2, 2, 3, 3,
    4, 4, 5, 5, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7,
    7, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6,
    7, 7, 8, 8, 9, 9, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10, 0, 1, 1,
    2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 0, 1, 1, 2, 2, 3, 3, 4, 4,
    5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12,
};

/// Row-major, two per row: the value at 2025.0 [nT], then the SV [nT/yr].
inline constexpr long double wmm2025_values_nT[wmm2025_num_rows * wmm2025_num_columns] = {
    -29351.8L, 12.0L,  // g 1 0
    -1410.8L, 9.7L,  // g 1 1
    4545.4L, -21.5L,  // h 1 1
    -2556.6L, -11.6L,  // g 2 0
    2951.1L, -5.2L,  // g 2 1
    -3133.6L, -27.7L,  // h 2 1
    1649.3L, -8.0L,  // g 2 2
    -815.1L, -12.1L,  // h 2 2
    1361.0L, -1.3L,  // g 3 0
    -2404.1L, -4.2L,  // g 3 1
    -56.6L, 4.0L,  // h 3 1
    1243.8L, 0.4L,  // g 3 2
    237.5L, -0.3L,  // h 3 2
    453.6L, -15.6L,  // g 3 3
    -549.5L, -4.1L,  // h 3 3
    895.0L, -1.6L,  // g 4 0
    799.5L, -2.4L,  // g 4 1
    278.6L, -1.1L,  // h 4 1
    55.7L, -6.0L,  // g 4 2
    -133.9L, 4.1L,  // h 4 2
    -281.1L, 5.6L,  // g 4 3
    212.0L, 1.6L,  // h 4 3
    12.1L, -7.0L,  // g 4 4
    -375.6L, -4.4L,  // h 4 4
    -233.2L, 0.6L,  // g 5 0
    368.9L, 1.4L,  // g 5 1
    45.4L, -0.5L,  // h 5 1
    187.2L, 0.0L,  // g 5 2
    220.2L, 2.2L,  // h 5 2
    -138.7L, 0.6L,  // g 5 3
    -122.9L, 0.4L,  // h 5 3
    -142.0L, 2.2L,  // g 5 4
    43.0L, 1.7L,  // h 5 4
    20.9L, 0.9L,  // g 5 5
    106.1L, 1.9L,  // h 5 5
    64.4L, -0.2L,  // g 6 0
    63.8L, -0.4L,  // g 6 1
    -18.4L, 0.3L,  // h 6 1
    76.9L, 0.9L,  // g 6 2
    16.8L, -1.6L,  // h 6 2
    -115.7L, 1.2L,  // g 6 3
    48.8L, -0.4L,  // h 6 3
    -40.9L, -0.9L,  // g 6 4
    -59.8L, 0.9L,  // h 6 4
    14.9L, 0.3L,  // g 6 5
    10.9L, 0.7L,  // h 6 5
    -60.7L, 0.9L,  // g 6 6
    72.7L, 0.9L,  // h 6 6
    79.5L, -0.0L,  // g 7 0
    -77.0L, -0.1L,  // g 7 1
    -48.9L, 0.6L,  // h 7 1
    -8.8L, -0.1L,  // g 7 2
    -14.4L, 0.5L,  // h 7 2
    59.3L, 0.5L,  // g 7 3
    -1.0L, -0.8L,  // h 7 3
    15.8L, -0.1L,  // g 7 4
    23.4L, 0.0L,  // h 7 4
    2.5L, -0.8L,  // g 7 5
    -7.4L, -1.0L,  // h 7 5
    -11.1L, -0.8L,  // g 7 6
    -25.1L, 0.6L,  // h 7 6
    14.2L, 0.8L,  // g 7 7
    -2.3L, -0.2L,  // h 7 7
    23.2L, -0.1L,  // g 8 0
    10.8L, 0.2L,  // g 8 1
    7.1L, -0.2L,  // h 8 1
    -17.5L, 0.0L,  // g 8 2
    -12.6L, 0.5L,  // h 8 2
    2.0L, 0.5L,  // g 8 3
    11.4L, -0.4L,  // h 8 3
    -21.7L, -0.1L,  // g 8 4
    -9.7L, 0.4L,  // h 8 4
    16.9L, 0.3L,  // g 8 5
    12.7L, -0.5L,  // h 8 5
    15.0L, 0.2L,  // g 8 6
    0.7L, -0.6L,  // h 8 6
    -16.8L, -0.0L,  // g 8 7
    -5.2L, 0.3L,  // h 8 7
    0.9L, 0.2L,  // g 8 8
    3.9L, 0.2L,  // h 8 8
    4.6L, -0.0L,  // g 9 0
    7.8L, -0.1L,  // g 9 1
    -24.8L, -0.3L,  // h 9 1
    3.0L, 0.1L,  // g 9 2
    12.2L, 0.3L,  // h 9 2
    -0.2L, 0.3L,  // g 9 3
    8.3L, -0.3L,  // h 9 3
    -2.5L, -0.3L,  // g 9 4
    -3.3L, 0.3L,  // h 9 4
    -13.1L, 0.0L,  // g 9 5
    -5.2L, 0.2L,  // h 9 5
    2.4L, 0.3L,  // g 9 6
    7.2L, -0.1L,  // h 9 6
    8.6L, -0.1L,  // g 9 7
    -0.6L, -0.2L,  // h 9 7
    -8.7L, 0.1L,  // g 9 8
    0.8L, 0.4L,  // h 9 8
    -12.9L, -0.1L,  // g 9 9
    10.0L, 0.1L,  // h 9 9
    -1.3L, 0.1L,  // g 10 0
    -6.4L, 0.0L,  // g 10 1
    3.3L, 0.0L,  // h 10 1
    0.2L, 0.1L,  // g 10 2
    0.0L, -0.0L,  // h 10 2
    2.0L, 0.1L,  // g 10 3
    2.4L, -0.2L,  // h 10 3
    -1.0L, -0.0L,  // g 10 4
    5.3L, 0.1L,  // h 10 4
    -0.6L, -0.3L,  // g 10 5
    -9.1L, -0.1L,  // h 10 5
    -0.9L, 0.0L,  // g 10 6
    0.4L, 0.1L,  // h 10 6
    1.5L, -0.1L,  // g 10 7
    -4.2L, 0.0L,  // h 10 7
    0.9L, -0.1L,  // g 10 8
    -3.8L, -0.1L,  // h 10 8
    -2.7L, -0.0L,  // g 10 9
    0.9L, 0.2L,  // h 10 9
    -3.9L, -0.0L,  // g 10 10
    -9.1L, -0.0L,  // h 10 10
    2.9L, 0.0L,  // g 11 0
    -1.5L, -0.0L,  // g 11 1
    0.0L, -0.0L,  // h 11 1
    -2.5L, 0.0L,  // g 11 2
    2.9L, 0.1L,  // h 11 2
    2.4L, 0.0L,  // g 11 3
    -0.6L, -0.0L,  // h 11 3
    -0.6L, 0.0L,  // g 11 4
    0.2L, 0.1L,  // h 11 4
    -0.1L, -0.1L,  // g 11 5
    0.5L, -0.0L,  // h 11 5
    -0.6L, 0.0L,  // g 11 6
    -0.3L, -0.0L,  // h 11 6
    -0.1L, -0.0L,  // g 11 7
    -1.2L, 0.1L,  // h 11 7
    1.1L, -0.1L,  // g 11 8
    -1.7L, -0.0L,  // h 11 8
    -1.0L, -0.1L,  // g 11 9
    -2.9L, 0.0L,  // h 11 9
    -0.2L, -0.1L,  // g 11 10
    -1.8L, 0.0L,  // h 11 10
    2.6L, -0.1L,  // g 11 11
    -2.3L, 0.0L,  // h 11 11
    -2.0L, 0.0L,  // g 12 0
    -0.2L, 0.0L,  // g 12 1
    -1.3L, -0.0L,  // h 12 1
    0.3L, -0.0L,  // g 12 2
    0.7L, 0.0L,  // h 12 2
    1.2L, -0.0L,  // g 12 3
    1.0L, -0.1L,  // h 12 3
    -1.3L, -0.0L,  // g 12 4
    -1.4L, 0.1L,  // h 12 4
    0.6L, -0.0L,  // g 12 5
    -0.0L, -0.0L,  // h 12 5
    0.6L, 0.1L,  // g 12 6
    0.6L, -0.0L,  // h 12 6
    0.5L, -0.0L,  // g 12 7
    -0.1L, -0.0L,  // h 12 7
    -0.1L, 0.0L,  // g 12 8
    0.8L, 0.0L,  // h 12 8
    -0.4L, 0.0L,  // g 12 9
    0.1L, -0.0L,  // h 12 9
    -0.2L, -0.1L,  // g 12 10
    -1.0L, -0.0L,  // h 12 10
    -1.3L, -0.0L,  // g 12 11
    0.1L, 0.0L,  // h 12 11
    -0.7L, -0.1L,  // g 12 12
    0.2L, -0.1L,  // h 12 12
};

}  // namespace dipole::detail
// clang-format on
