/* -*- c++ -*- ----------------------------------------------------------
   riemannsph: fix rsph/apr
   Adaptive particle refinement in the manner of Barcarolo et al. (2014)
   and Chiron et al. (2018): nested boxes, level l with spacing dx0/2^l
   (one atom type per level), each box fixed, moving with a constant
   velocity, or riding on a fix rsph/body; axis-aligned, or turned by a
   fixed angle about z (a box along a pitched plate's face).
   * A level-l particle exists inside box l plus its buffer (width
     'buffer' x the kernel radius of level l-1, plus one of level l,
     around box l).
   * It is active inside box l and outside box l+1; elsewhere (in its
     buffer, or inside the finer box) it is passive: pair rsph does not
     pair levels, so that every level is its own SPH system, and a passive
     particle takes rho and v from a Shepard interpolation of the active
     particles (of any level) around it and moves with that velocity: this
     fix makes the interpolation, on pair rsph's neighbour list, when pair
     rsph asks at the start of each force evaluation.
   * A mother entering box l+1 plus its buffer, less one fine spacing,
     splits into 2^d daughters
     (square/cube at +-dx_{l+1}/2, each V/2^d, same rho and v); it stays
     and turns passive inside box l+1, and active again when it leaves
     (derefinement). Daughters leaving box l+1 plus buffer are deleted.
   Insertion and deletion run every N steps in pre_exchange, on a forced
   reneighbouring step. Per-atom state lives in a fix property/atom
   (i_rsph_apr, with ghosts), so it migrates and goes to restart files.
------------------------------------------------------------------------- */
#ifdef FIX_CLASS
// clang-format off
FixStyle(rsph/apr,FixRsphApr);
// clang-format on
#else

#ifndef LMP_FIX_RSPH_APR_H
#define LMP_FIX_RSPH_APR_H

#include "fix.h"
#include "rsph_scheme.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixRsphApr : public Fix, public RsphLevels {
 public:
  enum { PASSIVE = 1, SPLIT = 2 };
  FixRsphApr(class LAMMPS *, int, char **);
  ~FixRsphApr() override;
  int setmask() override;
  void post_constructor() override;
  void init() override;
  void setup_pre_exchange() override;
  void pre_exchange() override;
  double compute_vector(int) override;
  double memory_usage() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  void interpolate_passive(const RsphKernel &) override;

 private:
  struct Box {
    double lo[3], hi[3];       // at time 0 (or where the body was at its first setup), in
                               // the box's own axes: rotated by 'angle' about z
    double angle;              // radians (0: axis-aligned)
    double ca, sa;             // its cosine and sine
    double vel[3];
    std::string bodyid;
    class RsphBody *body;
    double buffer;             // width of the buffer around the box (level l particles)
  };
  std::vector<int> types;      // atom type of each level
  class RsphScheme *description = nullptr;    // holds this fix's levels (RsphLevels)
  const RsphFluid *fluid = nullptr;
  std::vector<Box> boxes;      // boxes[l] for level l >= 1 (boxes[0] unused)
  std::vector<double> dxl;     // spacing per level
  int every, dim;
  double buffer_factor;
  std::string id_prop;
  int nlevel;
  bigint count_split, count_delete;
  std::vector<bigint> census;  // active, passive particles of each level after the last update

  struct Placed {               // box l where it is now: its displacement d since it was given,
    double d[3], lo[3], hi[3];   // and its limits lo + d, hi + d (used when it is not turned)
  };
  Placed placed(int l) const;
  bool inside(const double *x, const double *lo, const double *hi, double grow) const;
  bool inside_box(int l, const double *x, const Placed &p, double grow) const;
  void to_box_axes(int l, const double *x, const double *d, double *xr) const;
  void refine();
  // the passive interpolation: the active-passive fluid pairs of pair rsph's neighbour list,
  // the only ones it reads: rows mixrow (atom i) with partners mixj[mixstart[r]..mixstart[r+1]),
  // in list order. Rebuilt with the list: the flags change only where it is rebuilt (refine()
  // runs in pre_exchange); the same loop marks the seen passive particles (RsphLevels::seen)
  std::vector<int> mixrow, mixstart, mixj;
  bigint mix_built = -1;    // neighbor->ncalls when the list was made (-1: make it at the next call)
  std::vector<double> shep;    // 5 Shepard sums per atom (owned + ghost): weight, rho, v
  enum { COMM_SHEPARD, COMM_SEEN };
  int commmode = COMM_SHEPARD;    // what the comm functions carry
  template <int DIM> void shepard(const RsphKernel &);
};

}    // namespace LAMMPS_NS

#endif
#endif
