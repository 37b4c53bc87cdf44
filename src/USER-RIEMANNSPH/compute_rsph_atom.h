/* -*- c++ -*- ----------------------------------------------------------
   riemannsph: compute rsph/atom
   Per-atom array: 1 pressure p (EOS of rho; mirrored walls report 0),
   2 lambda (smallest eigenvalue of the renormalisation matrix B, the
   free-surface indicator), 3 sound speed c; for wall particles 4 the wall
   pressure p*_w (pair rsph; 0 when dry) and 5 its weight sum_k W_wk V_k.
------------------------------------------------------------------------- */
#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(rsph/atom,ComputeRsphAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_RSPH_ATOM_H
#define LMP_COMPUTE_RSPH_ATOM_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeRsphAtom : public Compute {
 public:
  ComputeRsphAtom(class LAMMPS *, int, char **);
  ~ComputeRsphAtom() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  int nmax;
  double **values;
  class PairRsph *pair;
  const struct RsphFluid *fluid;    // EOS per type and walls (the scheme's description)
};

}    // namespace LAMMPS_NS

#endif
#endif
