#pragma once
// SDP4's deep-space part (orbits of period >= 225 min): the lunar-solar secular rates and long-
// period periodics, and the 12-hour and 24-hour resonance integrator. Internal to dipole/sgp4.hpp.
//
// References (equation names follow them):
//   [HR80] Hoots & Roehrich, Spacetrack Report #3, 1980, section 10 (DEEP: its entries DPINIT,
//          DPSEC, DPPER) and the FORTRAN listing of DEEP given there.
//   [V06]  Vallado, Crawford, Hujsak & Kelso, "Revisiting Spacetrack Report #3", AIAA 2006-6753,
//          sections on the deep-space corrections and appendix B (the lunar-solar terms "dscom",
//          the periodics "dpper", the resonance set-up "dsinit" and integrator "dspace").
// Units inside: Earth radii, minutes, radians (the theory's own units).

#include <cmath>

namespace dipole::detail::sgp4 {

inline constexpr double two_pi = 6.283185307179586476925286766559;
inline constexpr double pi = 3.14159265358979323846264338327950;

/// The lunar and solar coefficients of the long-period periodics and secular rates, built once
/// from the epoch elements ([HR80] §10 DPINIT; [V06] "dscom").
struct lunar_solar_terms {
  // Solar (s*) and lunar (l*) periodic coefficients of e, i, M (l), omega (gh) and Omega (h).
  double se2 = 0, se3 = 0, si2 = 0, si3 = 0, sl2 = 0, sl3 = 0, sl4 = 0, sgh2 = 0, sgh3 = 0,
         sgh4 = 0, sh2 = 0, sh3 = 0;
  double ee2 = 0, e3 = 0, xi2 = 0, xi3 = 0, xl2 = 0, xl3 = 0, xl4 = 0, xgh2 = 0, xgh3 = 0, xgh4 = 0,
         xh2 = 0, xh3 = 0;
  double zmol = 0;  ///< lunar mean anomaly at epoch [rad]
  double zmos = 0;  ///< solar mean anomaly at epoch [rad]
};

/// The intermediate products of the lunar-solar set-up that the secular rates need.
struct lunar_solar_setup {
  lunar_solar_terms periodic;
  // The solar (ss*, sz*) and lunar (s*, z*) series coefficients ([HR80] §10, DPINIT).
  double s1 = 0, s2 = 0, s3 = 0, s4 = 0, s5 = 0;
  double ss1 = 0, ss2 = 0, ss3 = 0, ss4 = 0, ss5 = 0;
  double z1 = 0, z3 = 0, z11 = 0, z13 = 0, z21 = 0, z23 = 0, z31 = 0, z33 = 0;
  double sz1 = 0, sz3 = 0, sz11 = 0, sz13 = 0, sz21 = 0, sz23 = 0, sz31 = 0, sz33 = 0;
};

/// Lunar-solar set-up at the epoch, for epoch elements e, omega, i, Omega and mean motion n
/// [rad/min]; epoch_1950 in days since 1950 Jan 0.0 ([V06] "dscom", [HR80] §10).
inline lunar_solar_setup lunar_solar_coefficients(double epoch_1950, double ecc, double argp,
                                                  double incl, double node,
                                                  double n_rad_min) noexcept {
  // Solar and lunar constants: eccentricities, perturbation strengths (c1ss, c1l) and the
  // orientation of the ecliptic (zsinis, zcosis: obliquity) and solar perigee (zsings, zcosgs).
  constexpr double zes = 0.01675, zel = 0.05490;
  constexpr double c1ss = 2.9864797e-6, c1l = 4.7968065e-7;
  constexpr double zsinis = 0.39785416, zcosis = 0.91744867;
  constexpr double zcosgs = 0.1945905, zsings = -0.98088458;

  lunar_solar_setup out;
  const double snodm = std::sin(node), cnodm = std::cos(node);
  const double sinomm = std::sin(argp), cosomm = std::cos(argp);
  const double sinim = std::sin(incl), cosim = std::cos(incl);
  const double emsq = ecc * ecc;
  const double betasq = 1.0 - emsq;
  const double rtemsq = std::sqrt(betasq);

  // The Moon's node and orbit orientation at the epoch (days from 1900 Jan 0.5).
  const double day = epoch_1950 + 18261.5;
  const double xnodce = std::fmod(4.5236020 - 9.2422029e-4 * day, two_pi);
  const double stem = std::sin(xnodce), ctem = std::cos(xnodce);
  const double zcosil = 0.91375164 - 0.03568096 * ctem;
  const double zsinil = std::sqrt(1.0 - zcosil * zcosil);
  const double zsinhl = 0.089683511 * stem / zsinil;
  const double zcoshl = std::sqrt(1.0 - zsinhl * zsinhl);
  const double gam = 5.8351514 + 0.0019443680 * day;
  double zx = 0.39785416 * stem / zsinil;
  const double zy = zcoshl * ctem + 0.91744867 * zsinhl * stem;
  zx = std::atan2(zx, zy);
  zx = gam + zx - xnodce;
  const double zcosgl = std::cos(zx), zsingl = std::sin(zx);

  // Two passes of the same series: the Sun (perturber elements zcosg.. of the ecliptic), then
  // the Moon (its orbit relative to the satellite's node).
  double zcosg = zcosgs, zsing = zsings, zcosi = zcosis, zsini = zsinis;
  double zcosh = cnodm, zsinh = snodm, cc = c1ss;
  const double xnoi = 1.0 / n_rad_min;
  for (int body = 0; body < 2; ++body) {
    const double a1 = zcosg * zcosh + zsing * zcosi * zsinh;
    const double a3 = -zsing * zcosh + zcosg * zcosi * zsinh;
    const double a7 = -zcosg * zsinh + zsing * zcosi * zcosh;
    const double a8 = zsing * zsini;
    const double a9 = zsing * zsinh + zcosg * zcosi * zcosh;
    const double a10 = zcosg * zsini;
    const double a2 = cosim * a7 + sinim * a8;
    const double a4 = cosim * a9 + sinim * a10;
    const double a5 = -sinim * a7 + cosim * a8;
    const double a6 = -sinim * a9 + cosim * a10;

    const double x1 = a1 * cosomm + a2 * sinomm;
    const double x2 = a3 * cosomm + a4 * sinomm;
    const double x3 = -a1 * sinomm + a2 * cosomm;
    const double x4 = -a3 * sinomm + a4 * cosomm;
    const double x5 = a5 * sinomm;
    const double x6 = a6 * sinomm;
    const double x7 = a5 * cosomm;
    const double x8 = a6 * cosomm;

    const double z31 = 12.0 * x1 * x1 - 3.0 * x3 * x3;
    const double z32 = 24.0 * x1 * x2 - 6.0 * x3 * x4;
    const double z33 = 12.0 * x2 * x2 - 3.0 * x4 * x4;
    double z1 = 3.0 * (a1 * a1 + a2 * a2) + z31 * emsq;
    double z2 = 6.0 * (a1 * a3 + a2 * a4) + z32 * emsq;
    double z3 = 3.0 * (a3 * a3 + a4 * a4) + z33 * emsq;
    const double z11 = -6.0 * a1 * a5 + emsq * (-24.0 * x1 * x7 - 6.0 * x3 * x5);
    const double z12 = -6.0 * (a1 * a6 + a3 * a5) +
                       emsq * (-24.0 * (x2 * x7 + x1 * x8) - 6.0 * (x3 * x6 + x4 * x5));
    const double z13 = -6.0 * a3 * a6 + emsq * (-24.0 * x2 * x8 - 6.0 * x4 * x6);
    const double z21 = 6.0 * a2 * a5 + emsq * (24.0 * x1 * x5 - 6.0 * x3 * x7);
    const double z22 =
        6.0 * (a4 * a5 + a2 * a6) + emsq * (24.0 * (x2 * x5 + x1 * x6) - 6.0 * (x4 * x7 + x3 * x8));
    const double z23 = 6.0 * a4 * a6 + emsq * (24.0 * x2 * x6 - 6.0 * x4 * x8);
    z1 = z1 + z1 + betasq * z31;
    z2 = z2 + z2 + betasq * z32;
    z3 = z3 + z3 + betasq * z33;
    const double s3 = cc * xnoi;
    const double s2 = -0.5 * s3 / rtemsq;
    const double s4 = s3 * rtemsq;
    const double s1 = -15.0 * ecc * s4;
    const double s5 = x1 * x3 + x2 * x4;
    const double s6 = x2 * x3 + x1 * x4;
    const double s7 = x2 * x4 - x1 * x3;

    lunar_solar_terms& p = out.periodic;
    if (body == 0) {  // the Sun
      out.ss1 = s1, out.ss2 = s2, out.ss3 = s3, out.ss4 = s4, out.ss5 = s5;
      out.sz1 = z1, out.sz3 = z3, out.sz11 = z11, out.sz13 = z13;
      out.sz21 = z21, out.sz23 = z23, out.sz31 = z31, out.sz33 = z33;
      p.se2 = 2.0 * s1 * s6;
      p.se3 = 2.0 * s1 * s7;
      p.si2 = 2.0 * s2 * z12;
      p.si3 = 2.0 * s2 * (z13 - z11);
      p.sl2 = -2.0 * s3 * z2;
      p.sl3 = -2.0 * s3 * (z3 - z1);
      p.sl4 = -2.0 * s3 * (-21.0 - 9.0 * emsq) * zes;
      p.sgh2 = 2.0 * s4 * z32;
      p.sgh3 = 2.0 * s4 * (z33 - z31);
      p.sgh4 = -18.0 * s4 * zes;
      p.sh2 = -2.0 * s2 * z22;
      p.sh3 = -2.0 * s2 * (z23 - z21);
      // The Moon's orbit, seen from the satellite's node.
      zcosg = zcosgl, zsing = zsingl, zcosi = zcosil, zsini = zsinil;
      zcosh = zcoshl * cnodm + zsinhl * snodm;
      zsinh = snodm * zcoshl - cnodm * zsinhl;
      cc = c1l;
    } else {  // the Moon
      out.s1 = s1, out.s2 = s2, out.s3 = s3, out.s4 = s4, out.s5 = s5;
      out.z1 = z1, out.z3 = z3, out.z11 = z11, out.z13 = z13;
      out.z21 = z21, out.z23 = z23, out.z31 = z31, out.z33 = z33;
      p.ee2 = 2.0 * s1 * s6;
      p.e3 = 2.0 * s1 * s7;
      p.xi2 = 2.0 * s2 * z12;
      p.xi3 = 2.0 * s2 * (z13 - z11);
      p.xl2 = -2.0 * s3 * z2;
      p.xl3 = -2.0 * s3 * (z3 - z1);
      p.xl4 = -2.0 * s3 * (-21.0 - 9.0 * emsq) * zel;
      p.xgh2 = 2.0 * s4 * z32;
      p.xgh3 = 2.0 * s4 * (z33 - z31);
      p.xgh4 = -18.0 * s4 * zel;
      p.xh2 = -2.0 * s2 * z22;
      p.xh3 = -2.0 * s2 * (z23 - z21);
    }
  }
  out.periodic.zmol = std::fmod(4.7199672 + 0.22997150 * day - gam, two_pi);
  out.periodic.zmos = std::fmod(6.2565837 + 0.017201977 * day, two_pi);
  return out;
}

/// Osculating-to-mean elements handed between the steps of the propagation.
struct mean_elements {
  double ecc, incl, node, argp, mean_anomaly;
};

/// Adds the lunar-solar long-period periodics at t minutes from epoch ([HR80] §10 DPPER; [V06]
/// "dpper", with its choice of the perturbed inclination for the Lyddane switch at 0.2 rad).
/// afspc: the node is kept in [0, 2 pi) as the AFSPC code does in the Lyddane branch.
inline void add_lunar_solar_periodics(const lunar_solar_terms& k, double t, bool afspc,
                                      mean_elements& el) noexcept {
  constexpr double zns = 1.19459e-5, zes = 0.01675;    // solar mean motion [rad/min], ecc
  constexpr double znl = 1.5835218e-4, zel = 0.05490;  // lunar mean motion [rad/min], ecc

  // Solar terms, as functions of the Sun's true anomaly approximated to first order in e.
  double zm = k.zmos + zns * t;
  double zf = zm + 2.0 * zes * std::sin(zm);
  double sinzf = std::sin(zf);
  double f2 = 0.5 * sinzf * sinzf - 0.25;
  double f3 = -0.5 * sinzf * std::cos(zf);
  const double ses = k.se2 * f2 + k.se3 * f3;
  const double sis = k.si2 * f2 + k.si3 * f3;
  const double sls = k.sl2 * f2 + k.sl3 * f3 + k.sl4 * sinzf;
  const double sghs = k.sgh2 * f2 + k.sgh3 * f3 + k.sgh4 * sinzf;
  const double shs = k.sh2 * f2 + k.sh3 * f3;
  // Lunar terms.
  zm = k.zmol + znl * t;
  zf = zm + 2.0 * zel * std::sin(zm);
  sinzf = std::sin(zf);
  f2 = 0.5 * sinzf * sinzf - 0.25;
  f3 = -0.5 * sinzf * std::cos(zf);
  const double sel = k.ee2 * f2 + k.e3 * f3;
  const double sil = k.xi2 * f2 + k.xi3 * f3;
  const double sll = k.xl2 * f2 + k.xl3 * f3 + k.xl4 * sinzf;
  const double sghl = k.xgh2 * f2 + k.xgh3 * f3 + k.xgh4 * sinzf;
  const double shll = k.xh2 * f2 + k.xh3 * f3;

  const double pe = ses + sel;
  const double pinc = sis + sil;
  const double pl = sls + sll;
  double pgh = sghs + sghl;
  double ph = shs + shll;

  el.incl += pinc;
  el.ecc += pe;
  const double sinip = std::sin(el.incl), cosip = std::cos(el.incl);
  if (el.incl >= 0.2) {
    // Direct form: the node and perigee periodics divided by sin i.
    ph /= sinip;
    pgh -= cosip * ph;
    el.argp += pgh;
    el.node += ph;
    el.mean_anomaly += pl;
  } else {
    // Lyddane's form for small inclinations: perturb (sin i sin Omega, sin i cos Omega) and the
    // mean longitude instead, which stay regular as i -> 0 ([V06], Lyddane modification).
    const double sinop = std::sin(el.node), cosop = std::cos(el.node);
    double alfdp = sinip * sinop;
    double betdp = sinip * cosop;
    const double dalf = ph * cosop + pinc * cosip * sinop;
    const double dbet = -ph * sinop + pinc * cosip * cosop;
    alfdp += dalf;
    betdp += dbet;
    el.node = std::fmod(el.node, two_pi);
    if (afspc && el.node < 0.0) el.node += two_pi;
    double xls = el.mean_anomaly + el.argp + cosip * el.node;
    const double dls = pl + pgh - pinc * el.node * sinip;
    xls += dls;
    const double xnoh = el.node;
    el.node = std::atan2(alfdp, betdp);
    if (afspc && el.node < 0.0) el.node += two_pi;
    // Keep the new node on the same branch as the old one.
    if (std::fabs(xnoh - el.node) > pi) el.node += el.node < xnoh ? two_pi : -two_pi;
    el.mean_anomaly += pl;
    el.argp = xls - el.mean_anomaly - cosip * el.node;
  }
}

/// Which resonance the orbit is in.
enum class resonance { none, synchronous_24h, half_day_12h };

/// Secular lunar-solar rates and the resonance constants ([HR80] §10 DPINIT; [V06] "dsinit").
struct deep_space_secular {
  // Secular rates from the Sun and Moon [1/min, rad/min].
  double dedt = 0, didt = 0, dmdt = 0, dnodt = 0, domdt = 0;
  resonance kind = resonance::none;
  // 24-h resonance coefficients.
  double del1 = 0, del2 = 0, del3 = 0;
  // 12-h resonance coefficients.
  double d2201 = 0, d2211 = 0, d3210 = 0, d3222 = 0, d4410 = 0, d4422 = 0, d5220 = 0, d5232 = 0,
         d5421 = 0, d5433 = 0;
  double xfact = 0;  ///< rate of the resonant angle's drift, less the mean motion [rad/min]
  double xlamo = 0;  ///< resonant angle at epoch [rad]
};

/// Everything deep_space_secular needs from the near-Earth initialisation.
struct deep_space_inputs {
  double gsto;                                 ///< Greenwich sidereal angle at epoch [rad]
  double ecc, incl, node, argp, mean_anomaly;  ///< epoch mean elements
  double n;                                    ///< un-Kozai'd mean motion [rad/min]
  double mdot, nodedot, xpidot;                ///< near-Earth secular rates [rad/min]
  double xke;                                  ///< sqrt(mu) in Earth radii^1.5 / min
};

/// Earth's rotation rate [rad/min] used by the resonance terms.
inline constexpr double earth_rate_rad_min = 4.37526908801129966e-3;

inline deep_space_secular deep_space_secular_terms(const lunar_solar_setup& c,
                                                   const deep_space_inputs& in) noexcept {
  constexpr double zns = 1.19459e-5, znl = 1.5835218e-4;
  // Tesseral harmonic strengths of the resonance terms (J22, J31, J33 and combinations).
  constexpr double q22 = 1.7891679e-6, q31 = 2.1460748e-6, q33 = 2.2123015e-7;
  constexpr double root22 = 1.7891679e-6, root44 = 7.3636953e-9, root54 = 2.1765803e-9;
  constexpr double root32 = 3.7393792e-7, root52 = 1.1428639e-7;
  constexpr double low_inclination = 5.2359877e-2;  // 3 degrees

  deep_space_secular out;
  const double ecc = in.ecc;
  const double emsq = ecc * ecc;
  const double sinim = std::sin(in.incl), cosim = std::cos(in.incl);
  const double nm = in.n;

  // Resonance class from the mean motion [rad/min]: 24-h band (period 1200..1800 min), 12-h
  // band with e >= 0.5 (period 680..760 min).
  if (nm < 0.0052359877 && nm > 0.0034906585) out.kind = resonance::synchronous_24h;
  if (nm >= 8.26e-3 && nm <= 9.24e-3 && ecc >= 0.5) out.kind = resonance::half_day_12h;

  // Solar secular rates.
  const double ses = c.ss1 * zns * c.ss5;
  const double sis = c.ss2 * zns * (c.sz11 + c.sz13);
  const double sls = -zns * c.ss3 * (c.sz1 + c.sz3 - 14.0 - 6.0 * emsq);
  const double sghs = c.ss4 * zns * (c.sz31 + c.sz33 - 6.0);
  double shs = -zns * c.ss2 * (c.sz21 + c.sz23);
  // The node rate is dropped near i = 0 and 180 deg, where it is singular.
  if (in.incl < low_inclination || in.incl > pi - low_inclination) shs = 0.0;
  if (sinim != 0.0) shs /= sinim;
  const double sgs = sghs - cosim * shs;
  // Lunar secular rates.
  out.dedt = ses + c.s1 * znl * c.s5;
  out.didt = sis + c.s2 * znl * (c.z11 + c.z13);
  out.dmdt = sls - znl * c.s3 * (c.z1 + c.z3 - 14.0 - 6.0 * emsq);
  const double sghl = c.s4 * znl * (c.z31 + c.z33 - 6.0);
  double shll = -znl * c.s2 * (c.z21 + c.z23);
  if (in.incl < low_inclination || in.incl > pi - low_inclination) shll = 0.0;
  out.domdt = sgs + sghl;
  out.dnodt = shs;
  if (sinim != 0.0) {
    out.domdt -= cosim / sinim * shll;
    out.dnodt += shll / sinim;
  }

  if (out.kind == resonance::none) return out;
  const double theta = std::fmod(in.gsto, two_pi);
  const double aonv = std::pow(nm / in.xke, 2.0 / 3.0);  // 1 / a

  if (out.kind == resonance::half_day_12h) {
    // Eccentricity functions G_lmpq of the 12-h terms, fitted polynomials in e ([HR80] §10).
    const double cosisq = cosim * cosim;
    const double eoc = ecc * emsq;
    const double g201 = -0.306 - (ecc - 0.64) * 0.440;
    double g211, g310, g322, g410, g422, g520, g521, g532, g533;
    if (ecc <= 0.65) {
      g211 = 3.616 - 13.2470 * ecc + 16.2900 * emsq;
      g310 = -19.302 + 117.3900 * ecc - 228.4190 * emsq + 156.5910 * eoc;
      g322 = -18.9068 + 109.7927 * ecc - 214.6334 * emsq + 146.5816 * eoc;
      g410 = -41.122 + 242.6940 * ecc - 471.0940 * emsq + 313.9530 * eoc;
      g422 = -146.407 + 841.8800 * ecc - 1629.014 * emsq + 1083.4350 * eoc;
      g520 = -532.114 + 3017.977 * ecc - 5740.032 * emsq + 3708.2760 * eoc;
    } else {
      g211 = -72.099 + 331.819 * ecc - 508.738 * emsq + 266.724 * eoc;
      g310 = -346.844 + 1582.851 * ecc - 2415.925 * emsq + 1246.113 * eoc;
      g322 = -342.585 + 1554.908 * ecc - 2366.899 * emsq + 1215.972 * eoc;
      g410 = -1052.797 + 4758.686 * ecc - 7193.992 * emsq + 3651.957 * eoc;
      g422 = -3581.690 + 16178.110 * ecc - 24462.770 * emsq + 12422.520 * eoc;
      if (ecc > 0.715) {
        g520 = -5149.66 + 29936.92 * ecc - 54087.36 * emsq + 31324.56 * eoc;
      } else {
        g520 = 1464.74 - 4664.75 * ecc + 3763.64 * emsq;
      }
    }
    if (ecc < 0.7) {
      g533 = -919.22770 + 4988.6100 * ecc - 9064.7700 * emsq + 5542.21 * eoc;
      g521 = -822.71072 + 4568.6173 * ecc - 8491.4146 * emsq + 5337.524 * eoc;
      g532 = -853.66600 + 4690.2500 * ecc - 8624.7700 * emsq + 5341.4 * eoc;
    } else {
      g533 = -37995.780 + 161616.52 * ecc - 229838.20 * emsq + 109377.94 * eoc;
      g521 = -51752.104 + 218913.95 * ecc - 309468.16 * emsq + 146349.42 * eoc;
      g532 = -40023.880 + 170470.89 * ecc - 242699.48 * emsq + 115605.82 * eoc;
    }
    // Inclination functions F_lmp.
    const double sini2 = sinim * sinim;
    const double f220 = 0.75 * (1.0 + 2.0 * cosim + cosisq);
    const double f221 = 1.5 * sini2;
    const double f321 = 1.875 * sinim * (1.0 - 2.0 * cosim - 3.0 * cosisq);
    const double f322 = -1.875 * sinim * (1.0 + 2.0 * cosim - 3.0 * cosisq);
    const double f441 = 35.0 * sini2 * f220;
    const double f442 = 39.3750 * sini2 * sini2;
    const double f522 = 9.84375 * sinim *
                        (sini2 * (1.0 - 2.0 * cosim - 5.0 * cosisq) +
                         0.33333333 * (-2.0 + 4.0 * cosim + 6.0 * cosisq));
    const double f523 = sinim * (4.92187512 * sini2 * (-2.0 - 4.0 * cosim + 10.0 * cosisq) +
                                 6.56250012 * (1.0 + 2.0 * cosim - 3.0 * cosisq));
    const double f542 =
        29.53125 * sinim * (2.0 - 8.0 * cosim + cosisq * (-12.0 + 8.0 * cosim + 10.0 * cosisq));
    const double f543 =
        29.53125 * sinim * (-2.0 - 8.0 * cosim + cosisq * (12.0 + 8.0 * cosim - 10.0 * cosisq));
    const double xno2 = nm * nm;
    const double ainv2 = aonv * aonv;
    double temp1 = 3.0 * xno2 * ainv2;
    double temp = temp1 * root22;
    out.d2201 = temp * f220 * g201;
    out.d2211 = temp * f221 * g211;
    temp1 *= aonv;
    temp = temp1 * root32;
    out.d3210 = temp * f321 * g310;
    out.d3222 = temp * f322 * g322;
    temp1 *= aonv;
    temp = 2.0 * temp1 * root44;
    out.d4410 = temp * f441 * g410;
    out.d4422 = temp * f442 * g422;
    temp1 *= aonv;
    temp = temp1 * root52;
    out.d5220 = temp * f522 * g520;
    out.d5232 = temp * f523 * g532;
    temp = 2.0 * temp1 * root54;
    out.d5421 = temp * f542 * g521;
    out.d5433 = temp * f543 * g533;
    out.xlamo = std::fmod(in.mean_anomaly + in.node + in.node - theta - theta, two_pi);
    out.xfact = in.mdot + out.dmdt + 2.0 * (in.nodedot + out.dnodt - earth_rate_rad_min) - in.n;
  } else {
    // 24-h (geosynchronous) resonance.
    const double g200 = 1.0 + emsq * (-2.5 + 0.8125 * emsq);
    const double g310 = 1.0 + 2.0 * emsq;
    const double g300 = 1.0 + emsq * (-6.0 + 6.60937 * emsq);
    const double f220 = 0.75 * (1.0 + cosim) * (1.0 + cosim);
    const double f311 = 0.9375 * sinim * sinim * (1.0 + 3.0 * cosim) - 0.75 * (1.0 + cosim);
    double f330 = 1.0 + cosim;
    f330 = 1.875 * f330 * f330 * f330;
    const double del1 = 3.0 * nm * nm * aonv * aonv;
    out.del2 = 2.0 * del1 * f220 * g200 * q22;
    out.del3 = 3.0 * del1 * f330 * g300 * q33 * aonv;
    out.del1 = del1 * f311 * g310 * q31 * aonv;
    out.xlamo = std::fmod(in.mean_anomaly + in.node + in.argp - theta, two_pi);
    out.xfact = in.mdot + in.xpidot - earth_rate_rad_min + out.dmdt + out.domdt + out.dnodt - in.n;
  }
  return out;
}

/// Applies the deep-space secular rates and, in resonance, integrates the mean motion and the
/// resonant angle from the epoch to t [min] ([HR80] §10 DPSEC; [V06] "dspace"). The integration
/// always restarts at the epoch, so the result depends on t alone, not on earlier calls; the
/// fixed 720-min steps make that the same sequence of steps as a cached integrator takes.
/// Updates the elements and n [rad/min].
inline void apply_deep_space_secular(const deep_space_secular& k, double gsto, double argpo,
                                     double argpdot, double n0, double t, mean_elements& el,
                                     double& n) noexcept {
  // Phase constants of the resonance terms [rad].
  constexpr double fasx2 = 0.13130908, fasx4 = 2.8843198, fasx6 = 0.37448087;
  constexpr double g22 = 5.7686396, g32 = 0.95240898, g44 = 1.8014998, g52 = 1.0508330,
                   g54 = 4.4108898;
  constexpr double step_min = 720.0;
  constexpr double half_step_sq = 259200.0;  // step^2 / 2 [min^2]

  el.ecc += k.dedt * t;
  el.incl += k.didt * t;
  el.argp += k.domdt * t;
  el.node += k.dnodt * t;
  el.mean_anomaly += k.dmdt * t;
  if (k.kind == resonance::none) return;

  const double theta = std::fmod(gsto + t * earth_rate_rad_min, two_pi);
  // Second-order Taylor (Euler-Maclaurin) steps of the resonant angle xli and mean motion xni.
  const double delt = t > 0.0 ? step_min : -step_min;
  double atime = 0.0, xli = k.xlamo, xni = n0;
  double xndt = 0, xldot = 0, xnddt = 0, ft = 0;
  for (;;) {
    if (k.kind == resonance::synchronous_24h) {
      xndt = k.del1 * std::sin(xli - fasx2) + k.del2 * std::sin(2.0 * (xli - fasx4)) +
             k.del3 * std::sin(3.0 * (xli - fasx6));
      xldot = xni + k.xfact;
      xnddt = k.del1 * std::cos(xli - fasx2) + 2.0 * k.del2 * std::cos(2.0 * (xli - fasx4)) +
              3.0 * k.del3 * std::cos(3.0 * (xli - fasx6));
      xnddt *= xldot;
    } else {
      const double xomi = argpo + argpdot * atime;
      const double x2omi = xomi + xomi;
      const double x2li = xli + xli;
      xndt = k.d2201 * std::sin(x2omi + xli - g22) + k.d2211 * std::sin(xli - g22) +
             k.d3210 * std::sin(xomi + xli - g32) + k.d3222 * std::sin(-xomi + xli - g32) +
             k.d4410 * std::sin(x2omi + x2li - g44) + k.d4422 * std::sin(x2li - g44) +
             k.d5220 * std::sin(xomi + xli - g52) + k.d5232 * std::sin(-xomi + xli - g52) +
             k.d5421 * std::sin(xomi + x2li - g54) + k.d5433 * std::sin(-xomi + x2li - g54);
      xldot = xni + k.xfact;
      xnddt =
          k.d2201 * std::cos(x2omi + xli - g22) + k.d2211 * std::cos(xli - g22) +
          k.d3210 * std::cos(xomi + xli - g32) + k.d3222 * std::cos(-xomi + xli - g32) +
          k.d5220 * std::cos(xomi + xli - g52) + k.d5232 * std::cos(-xomi + xli - g52) +
          2.0 * (k.d4410 * std::cos(x2omi + x2li - g44) + k.d4422 * std::cos(x2li - g44) +
                 k.d5421 * std::cos(xomi + x2li - g54) + k.d5433 * std::cos(-xomi + x2li - g54));
      xnddt *= xldot;
    }
    if (std::fabs(t - atime) < step_min) {
      ft = t - atime;
      break;
    }
    xli += xldot * delt + xndt * half_step_sq;
    xni += xndt * delt + xnddt * half_step_sq;
    atime += delt;
  }
  n = xni + xndt * ft + xnddt * ft * ft * 0.5;
  const double xl = xli + xldot * ft + xndt * ft * ft * 0.5;
  if (k.kind == resonance::synchronous_24h) {
    el.mean_anomaly = xl - el.node - el.argp + theta;
  } else {
    el.mean_anomaly = xl - 2.0 * el.node + 2.0 * theta;
  }
}

}  // namespace dipole::detail::sgp4
