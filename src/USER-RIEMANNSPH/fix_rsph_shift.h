/* -*- c++ -*- ----------------------------------------------------------
   riemannsph: fix rsph/shift
   ALE transport velocity v0 = v + dv (particle shifting). Default law of
   Oger et al. (2016): dv = -U_ref R grad C, |dv| <= cap |v|, with
   U_ref = mach * c0. Free surface (lambda = min eig B): dv = 0 where
   lambda < surface; the normal component is removed where
   surface <= lambda < near, so particles are never pushed out through it.
   Called by pair rsph between its two passes (grad C and lambda come
   from pass 1); without this fix the particles move with v.
------------------------------------------------------------------------- */
#ifdef FIX_CLASS
// clang-format off
FixStyle(rsph/shift,FixRsphShift);
// clang-format on
#else

#ifndef LMP_FIX_RSPH_SHIFT_H
#define LMP_FIX_RSPH_SHIFT_H

#include "fix.h"
#include "rsph_scheme.h"

namespace LAMMPS_NS {

class FixRsphShift : public Fix, public RsphTransport {
 public:
  FixRsphShift(class LAMMPS *, int, char **);
  ~FixRsphShift() override;
  int setmask() override;
  void init() override;
  double compute_scalar() override;
  void transport_velocity(const RsphPass1 &) override;    // adds dv to atom->vest (owned, group)

 private:
  double mach, uref, cap, lam_surface, lam_near;
  class RsphScheme *description = nullptr;
  const struct RsphFluid *fluid;
  double maxshift;    // largest |dv| of the last call (this rank)
};

}    // namespace LAMMPS_NS

#endif
#endif
