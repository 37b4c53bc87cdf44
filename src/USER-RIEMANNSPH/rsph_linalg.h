/* -*- c++ -*- ----------------------------------------------------------
   riemannsph: small symmetric-matrix helpers for the renormalisation matrix
   B = sum_j (x_j - x_i) (x) grad_i W_ij V_j (stored as its upper triangle:
   2D: xx xy yy; 3D: xx xy xz yy yz zz) and its smallest eigenvalue lambda,
   the free-surface indicator of Marrone et al. (2010).
------------------------------------------------------------------------- */
#ifndef RSPH_LINALG_H
#define RSPH_LINALG_H

#include <algorithm>
#include <cmath>

namespace RiemannSPH {

template <int DIM> struct Sym;
template <> struct Sym<2> { static constexpr int N = 3; };
template <> struct Sym<3> { static constexpr int N = 6; };

// Smallest eigenvalue of a symmetric matrix (closed forms).
inline double sym_min_eigen(const double *b, int dim)
{
  if (dim == 2) {
    const double m = 0.5 * (b[0] + b[2]);
    const double d = std::sqrt(0.25 * (b[0] - b[2]) * (b[0] - b[2]) + b[1] * b[1]);
    return m - d;
  }
  // 3x3: trigonometric method (Smith 1961)
  const double a11 = b[0], a12 = b[1], a13 = b[2], a22 = b[3], a23 = b[4], a33 = b[5];
  const double p1 = a12 * a12 + a13 * a13 + a23 * a23;
  const double q = (a11 + a22 + a33) / 3.0;
  if (p1 <= 1e-30 * (q * q + 1e-300)) return std::min(a11, std::min(a22, a33));
  const double p2 = (a11 - q) * (a11 - q) + (a22 - q) * (a22 - q) + (a33 - q) * (a33 - q) + 2.0 * p1;
  const double p = std::sqrt(p2 / 6.0);
  const double c11 = (a11 - q) / p, c22 = (a22 - q) / p, c33 = (a33 - q) / p;
  const double c12 = a12 / p, c13 = a13 / p, c23 = a23 / p;
  const double r = 0.5 * (c11 * (c22 * c33 - c23 * c23) - c12 * (c12 * c33 - c23 * c13) +
                          c13 * (c12 * c23 - c22 * c13));
  const double phi = (r <= -1.0) ? M_PI / 3.0 : (r >= 1.0 ? 0.0 : std::acos(r) / 3.0);
  return q + 2.0 * p * std::cos(phi + 2.0 * M_PI / 3.0);
}

// Inverse of a symmetric matrix, full row-major output (dim x dim).
// Returns false (and leaves out untouched) when det is not positive enough.
inline bool sym_inverse(const double *b, int dim, double *out, double min_det)
{
  if (dim == 2) {
    const double det = b[0] * b[2] - b[1] * b[1];
    if (!(det > min_det)) return false;
    const double id = 1.0 / det;
    out[0] = b[2] * id;
    out[1] = -b[1] * id;
    out[2] = -b[1] * id;
    out[3] = b[0] * id;
    return true;
  }
  const double a = b[0], bb = b[1], c = b[2], d = b[3], e = b[4], f = b[5];
  const double A = d * f - e * e, B = c * e - bb * f, C = bb * e - c * d;
  const double det = a * A + bb * B + c * C;
  if (!(det > min_det)) return false;
  const double id = 1.0 / det;
  out[0] = A * id;
  out[1] = B * id;
  out[2] = C * id;
  out[3] = B * id;
  out[4] = (a * f - c * c) * id;
  out[5] = (bb * c - a * e) * id;
  out[6] = C * id;
  out[7] = (bb * c - a * e) * id;
  out[8] = (a * d - bb * bb) * id;
  return true;
}

}    // namespace RiemannSPH
#endif
