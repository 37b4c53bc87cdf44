/* -*- c++ -*- ----------------------------------------------------------
   riemannsph: atom_style rsph
   Conservative Riemann-ALE state per particle: volume V (vfrac), mass
   m = V rho (rmass, changes under ALE), momentum m v; plus the density rho
   (= m/V), the transport velocity v0 (vest) and the rates dm/dt (drho),
   dV/dt (desph) and d(mv)/dt (f). Only LAMMPS's built-in per-atom names are
   used, so Atom::extract, compute property/atom, set and dump know them.
------------------------------------------------------------------------- */
#ifdef ATOM_CLASS
// clang-format off
AtomStyle(rsph,AtomVecRsph);
// clang-format on
#else

#ifndef LMP_ATOM_VEC_RSPH_H
#define LMP_ATOM_VEC_RSPH_H

#include "atom_vec.h"

namespace LAMMPS_NS {

class AtomVecRsph : virtual public AtomVec {
 public:
  AtomVecRsph(class LAMMPS *);

  void grow_pointers() override;
  void force_clear(int, size_t) override;
  void create_atom_post(int) override;
  void data_atom_post(int) override;
  int property_atom(const std::string &) override;
  void pack_property_atom(int, double *, int, int) override;

 private:
  double *rho, *drho, *vfrac, *desph, *rmass;
  double **vest;
};

}    // namespace LAMMPS_NS

#endif
#endif
