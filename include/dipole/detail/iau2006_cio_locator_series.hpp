#pragma once
// DATA: the series for s + XY/2 of the CIO locator s, IAU 2006/2000A (Capitaine & Wallace 2006,
// Astron. Astrophys. 450, 855), as tabulated in the IERS Conventions (2010), IERS Technical Note
// 36, chapter 5, Table 5.2d (electronic table tab5.2d.txt), truncated here to the luni-solar
// terms of amplitude >= 0.5 microarcsecond (the dropped terms sum to < 6 microarcsecond, far
// inside the 2 mas budget of earth_orientation.hpp). Provenance: data/PROVENANCE.md.

namespace dipole::detail {

/// Polynomial part of s + XY/2 [microarcsecond, t in Julian centuries of TT since J2000.0]:
/// coefficients of t^0 .. t^5.
inline constexpr double cio_locator_polynomial_uas[6] = {94.00,     3808.65, -122.68,
                                                         -72574.11, 27.98,   15.62};

/// One periodic term: multipliers of (l, l', F, D, Omega), the power of t it multiplies, and the
/// sine and cosine amplitudes [microarcsecond].
struct cio_locator_term {
  signed char l, lp, f, d, om;
  unsigned char power;
  double sin_uas, cos_uas;
};

inline constexpr cio_locator_term cio_locator_terms[] = {
    // t^0
    {0, 0, 0, 0, 1, 0, -2640.73, 0.39},
    {0, 0, 0, 0, 2, 0, -63.53, 0.02},
    {0, 0, 2, -2, 3, 0, -11.75, -0.01},
    {0, 0, 2, -2, 1, 0, -11.21, -0.01},
    {0, 0, 2, -2, 2, 0, 4.57, 0.00},
    {0, 0, 2, 0, 3, 0, -2.02, 0.00},
    {0, 0, 2, 0, 1, 0, -1.98, 0.00},
    {0, 0, 0, 0, 3, 0, 1.72, 0.00},
    {0, 1, 0, 0, 1, 0, 1.41, 0.01},
    {0, 1, 0, 0, -1, 0, 1.26, 0.01},
    {1, 0, 0, 0, -1, 0, 0.63, 0.00},
    {1, 0, 0, 0, 1, 0, 0.63, 0.00},
    // t^1
    {0, 0, 0, 0, 2, 1, -0.07, 3.57},
    {0, 0, 0, 0, 1, 1, 1.73, -0.03},
    // t^2
    {0, 0, 0, 0, 1, 2, 743.52, -0.17},
    {0, 0, 2, -2, 2, 2, 56.91, 0.06},
    {0, 0, 2, 0, 2, 2, 9.84, -0.01},
    {0, 0, 0, 0, 2, 2, -8.85, 0.01},
    {0, 1, 0, 0, 0, 2, -6.38, -0.05},
    {1, 0, 0, 0, 0, 2, -3.07, 0.00},
    {0, 1, 2, -2, 2, 2, 2.23, 0.00},
    {0, 0, 2, 0, 1, 2, 1.67, 0.00},
    {1, 0, 2, 0, 2, 2, 1.30, 0.00},
    {0, 1, -2, 2, -2, 2, 0.93, 0.00},
    {1, 0, 0, -2, 0, 2, 0.68, 0.00},
    {0, 0, 2, -2, 1, 2, -0.55, 0.00},
    {1, 0, -2, 0, -2, 2, 0.53, 0.00},
    // t^3
    {0, 0, 0, 0, 1, 3, 0.30, -23.42},
    {0, 0, 2, -2, 2, 3, -0.03, -1.46},
};

}  // namespace dipole::detail
