/* -*- c++ -*- ----------------------------------------------------------
   riemannsph: Wendland C2 kernel, written in terms of the support radius R
   (W = 0 for r >= R; R = 2h in the usual h notation).
------------------------------------------------------------------------- */
#ifndef RSPH_KERNEL_H
#define RSPH_KERNEL_H

#include <cmath>

namespace RiemannSPH {

// Normalisation constant alpha_d / R^d of Wendland C2 for a support radius R.
template <int DIM> inline double wendland_norm(double R);
template <> inline double wendland_norm<2>(double R) { return 7.0 / (M_PI * R * R); }
template <> inline double wendland_norm<3>(double R) { return 21.0 / (2.0 * M_PI * R * R * R); }

// W(r) = a (1-q)^4 (1+4q), q = r/R.
// With the normalisation a = wendland_norm<DIM>(R) given, for loops that take it out.
inline double wendland_w_normed(double r, double R, double a)
{
  const double q = r / R;
  if (q >= 1.0) return 0.0;
  const double s = 1.0 - q;
  return a * s * s * s * s * (1.0 + 4.0 * q);
}
template <int DIM> inline double wendland_w(double r, double R)
{
  return wendland_w_normed(r, R, wendland_norm<DIM>(R));
}

// F(r) = W'(r)/r = -20 a (1-q)^3 / R^2, so that grad_i W_ij = F (x_i - x_j).
// Branch-free inside the support: the caller guarantees r < R.
template <int DIM> inline double wendland_f(double r, double R)
{
  const double s = 1.0 - r / R;
  return -20.0 * wendland_norm<DIM>(R) * s * s * s / (R * R);
}

}    // namespace RiemannSPH
#endif
