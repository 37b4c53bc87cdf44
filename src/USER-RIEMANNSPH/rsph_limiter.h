/* -*- c++ -*- ----------------------------------------------------------
   riemannsph: slope limiters for the MUSCL reconstruction to the pair midpoint.
   a = grad(phi)_i . (x_j - x_i) (the gradient-based slope),
   b = phi_j - phi_i             (the pair difference).
   The reconstructed left state is phi_i + 1/2 limit(a, b).
   All limiters are branch-free so that the pair loop vectorises.
------------------------------------------------------------------------- */
#ifndef RSPH_LIMITER_H
#define RSPH_LIMITER_H

#include <cmath>
#include <algorithm>

namespace RiemannSPH {

enum class Limiter { NONE = 0, MINMOD = 1, VANLEER = 2, FIRSTORDER = 3 };

// minmod: the smaller slope when a and b agree in sign, else 0.
inline double minmod(double a, double b)
{
  const double s = 0.5 * (std::copysign(1.0, a) + std::copysign(1.0, b));
  const double fa = std::fabs(a), fb = std::fabs(b);
  return s * (fa < fb ? fa : fb);    // not std::fmin: it is a libm call, this is one minsd
}

// van Leer (harmonic mean): 2ab/(a+b) when ab > 0, else 0.
inline double vanleer(double a, double b)
{
  const double ab = a * b;
  return ab > 0.0 ? 2.0 * ab / (a + b) : 0.0;
}

inline double limit(Limiter l, double a, double b)
{
  switch (l) {
    case Limiter::MINMOD: return minmod(a, b);
    case Limiter::VANLEER: return vanleer(a, b);
    case Limiter::FIRSTORDER: return 0.0;
    default: return a;    // NONE: unlimited gradient-based slope
  }
}

}    // namespace RiemannSPH
#endif
