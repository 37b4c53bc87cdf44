/* -*- c++ -*- ----------------------------------------------------------
   riemannsph: stiffened (Tait/Cole) equation of state, seed eq. (1)
     p(rho) = c0^2 rho0 / gamma [ (rho/rho0)^gamma - 1 ] + p0
------------------------------------------------------------------------- */
#ifndef RSPH_EOS_H
#define RSPH_EOS_H

#include <cmath>

namespace RiemannSPH {

struct StiffenedEOS {
  double rho0 = 1000.0, c0 = 0.0, gamma = 7.0, p0 = 0.0;

  double pressure(double rho) const
  {
    const double r = rho / rho0;
    const double rg = (gamma == 7.0) ? r * r * r * r * r * r * r : std::pow(r, gamma);
    return c0 * c0 * rho0 / gamma * (rg - 1.0) + p0;
  }
  // c^2 = dp/drho = c0^2 (rho/rho0)^(gamma-1)
  double sound_speed(double rho) const
  {
    const double r = rho / rho0;
    return c0 * ((gamma == 7.0) ? r * r * r : std::pow(r, 0.5 * (gamma - 1.0)));
  }
  // inverse of pressure(); returns 0 below the cavitation limit p <= p0 - rho0 c0^2/gamma
  double density(double p) const
  {
    const double a = gamma * (p - p0) / (rho0 * c0 * c0) + 1.0;
    return a > 0.0 ? rho0 * std::pow(a, 1.0 / gamma) : 0.0;
  }
  bool valid() const { return rho0 > 0.0 && c0 > 0.0 && gamma >= 1.0; }
};

}    // namespace RiemannSPH
#endif
