/* -*- c++ -*- ----------------------------------------------------------
   riemannsph: 1D Riemann solvers for a barotropic (stiffened-gas) fluid.
   Left state = particle i, right state = particle j, velocities are the
   components along e_ij = (x_j - x_i)/|x_j - x_i|, so u_L - u_R > 0 means
   the pair approaches (compression).
------------------------------------------------------------------------- */
#ifndef RSPH_RIEMANN_H
#define RSPH_RIEMANN_H

#include "rsph_eos.h"

#include <algorithm>
#include <cmath>

namespace RiemannSPH {

struct StarState {
  double u, p;
};

// Linearised acoustic solver, impedances Z = rho c, from the two acoustic jump
// relations p* - p_L = Z_L (u_L - u*) and p* - p_R = Z_R (u* - u_R).
inline StarState acoustic_star(double uL, double pL, double ZL, double uR, double pR, double ZR)
{
  const double iz = 1.0 / (ZL + ZR);
  return {(ZL * uL + ZR * uR + pL - pR) * iz, (ZR * pL + ZL * pR + ZL * ZR * (uL - uR)) * iz};
}

// The same with the dissipative term Z_L Z_R (u_L - u_R)/(Z_L + Z_R) of p* scaled by beta:
// beta = 1 is the acoustic solver above.
inline StarState acoustic_star(double uL, double pL, double ZL, double uR, double pR, double ZR,
                               double beta)
{
  const double iz = 1.0 / (ZL + ZR);
  return {(ZL * uL + ZR * uR + pL - pR) * iz, (ZR * pL + ZL * pR + beta * ZL * ZR * (uL - uR)) * iz};
}

// Dissipation limiter of Zhang, Hu & Adams (JCP 2017, the low-dissipation Riemann solver of
// SPHinXsys): beta = min(eta max(u_L - u_R, 0) / c, 1). A separating pair (u_L < u_R) gets no
// dissipation, so p* is not pulled below the mean pressure; an approaching one gets a share
// that grows with the jump's Mach number up to the full acoustic value. Branch-free.
constexpr double DISSIPATION_ETA = 3.0;
inline double dissipation_beta(double uL, double uR, double c)
{
  const double b = DISSIPATION_ETA * std::max(uL - uR, 0.0) / c;
  return b < 1.0 ? b : 1.0;
}

// Wall (mirror) problem: the fluid state mirrored across a wall moving at uw
// (normal speed, positive from fluid into wall): u* = uw, p* = pL + Z (uL - uw).
inline StarState acoustic_wall_star(double uL, double pL, double Z, double uw)
{
  return {uw, pL + Z * (uL - uw)};
}

// Exact solver for the barotropic stiffened EOS (shock or rarefaction on each
// side, Newton iteration on p*). Used by the unit tests as the reference.
struct ExactRiemann {
  const StiffenedEOS &eos;
  explicit ExactRiemann(const StiffenedEOS &e) : eos(e) {}

  // Velocity change across the K-wave when the pressure goes from pK to p:
  // f(p) such that u* = uL - fL(p*) = uR + fR(p*). Also returns df/dp.
  void wave(double p, double rhoK, double &f, double &df) const
  {
    const double pK = eos.pressure(rhoK);
    const double rho = eos.density(p);
    if (p > pK) {    // shock: mass and momentum jumps
      const double m2 = (p - pK) * (rho - rhoK) / (rho * rhoK);
      f = std::sqrt(m2);
      const double c = eos.sound_speed(rho);
      const double drho = 1.0 / (c * c);
      const double dm2 = ((rho - rhoK) + (p - pK) * drho) / (rho * rhoK) -
          (p - pK) * (rho - rhoK) * drho / (rho * rho * rhoK);
      df = f > 0.0 ? 0.5 * dm2 / f : 1.0 / (rho * c);
    } else {         // rarefaction: integral of c/rho drho = 2 (c - cK)/(gamma - 1)
      const double g = eos.gamma;
      const double c = eos.sound_speed(rho), cK = eos.sound_speed(rhoK);
      f = (std::fabs(g - 1.0) < 1e-12) ? eos.c0 * std::log(rho / rhoK) : 2.0 * (c - cK) / (g - 1.0);
      df = 1.0 / (rho * c);
    }
  }

  StarState solve(double rhoL, double uL, double rhoR, double uR) const
  {
    const double pL = eos.pressure(rhoL), pR = eos.pressure(rhoR);
    const double ZL = rhoL * eos.sound_speed(rhoL), ZR = rhoR * eos.sound_speed(rhoR);
    double p = acoustic_star(uL, pL, ZL, uR, pR, ZR).p;
    const double pmin = eos.p0 - eos.rho0 * eos.c0 * eos.c0 / eos.gamma;
    for (int it = 0; it < 100; ++it) {
      double fL, dfL, fR, dfR;
      wave(p, rhoL, fL, dfL);
      wave(p, rhoR, fR, dfR);
      const double res = fL + fR - (uL - uR);
      double pn = p - res / (dfL + dfR);
      if (pn <= pmin) pn = 0.5 * (p + pmin);
      if (std::fabs(pn - p) <= 1e-14 * (std::fabs(p) + eos.rho0 * eos.c0 * eos.c0)) {
        p = pn;
        break;
      }
      p = pn;
    }
    double fL, dfL, fR, dfR;
    wave(p, rhoL, fL, dfL);
    wave(p, rhoR, fR, dfR);
    return {0.5 * (uL - fL + uR + fR), p};
  }
};

}    // namespace RiemannSPH
#endif
