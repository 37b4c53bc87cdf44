/* -*- c++ -*- ----------------------------------------------------------
   riemannsph: the scheme's description, read by every style
   What the scene is made of, in one place, so that the styles depend on
   it and not on each other:
     RsphFluid      per atom type the EOS or 'wall', gravity, the group
                    integrated (fix rsph/integrate's arguments)
     RsphLevels     the refinement level of each atom type, the per-atom
                    flags and the passive particles' interpolation (fix rsph/apr)
     RsphBody       a rigid body of wall particles: its wall types and their
                    acceleration over the step, its placement at a stage time,
                    its displacement (fix rsph/body)
     RsphTransport  the transport velocity, made between the pair style's
                    two passes (fix rsph/shift)
     spacing        the particle spacing per type pair and the kernel support
                    R/dx (pair rsph's pair_coeff and pair_style)
   Each style that owns a part registers it here in its constructor and
   takes it back in its destructor; one RsphScheme per LAMMPS instance,
   made on first use and gone with the last style that uses it.
------------------------------------------------------------------------- */
#ifndef RSPH_SCHEME_H
#define RSPH_SCHEME_H

#include "error.h"
#include "lammps.h"
#include "rsph_eos.h"
#include "rsph_wall_normal.h"

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace LAMMPS_NS {

struct RsphFluid {
  std::vector<RiemannSPH::StiffenedEOS> eos;    // per atom type
  std::vector<int> eos_set, wall;               // per atom type: 1 if given
  double gravity[3] = {0.0, 0.0, 0.0};
  int igroup = 0, groupbit = 0;    // the group that fix rsph/integrate integrates
  const RiemannSPH::StiffenedEOS &eos_of(int itype) const { return eos[itype]; }
  bool is_wall(int itype) const { return wall[itype] != 0; }
  bool has_eos(int itype) const { return eos_set[itype] != 0; }
};

// the neighbour list and kernel of pair rsph, handed to the passive interpolation
struct RsphKernel {
  class NeighList *list;
  const double *const *cutsq, *const *cut, *const *knorm;    // per type pair: R^2, R, W's norm
};

class RsphLevels {
 public:
  std::vector<int> level;    // per atom type, -1: not a refined fluid type
  int iflag = -1;            // index of i_rsph_apr in atom->ivector (-1 before fix rsph/apr's init)
  int level_of_type(int t) const { return t < (int) level.size() ? level[t] : -1; }
  // per atom (owned + ghost), made with each neighbour list by interpolate_passive: 1 for the
  // active fluid particles and for the passive ones that an active particle of their level has
  // in its list, 0 for the rest. The passive flags change only on reneighbouring steps and no
  // particle moves half a skin between two builds, so an unseen passive particle enters no
  // active kernel of its level before the next list: pair rsph's pass 1 skips its pairs with
  // other unseen ones, whose sums only they would read
  std::vector<int> seen;
  // the passive particles take rho and v from the active ones around them: made by pair rsph
  // at the start of each of its force evaluations, on its neighbour list and kernel
  virtual void interpolate_passive(const RsphKernel &) = 0;

 protected:
  ~RsphLevels() = default;
};

class RsphBody {
 public:
  std::vector<int> types;                  // the wall types of the body
  double accel[3] = {0.0, 0.0, 0.0};       // its acceleration over the step (pair rsph)
  // called by fix rsph/integrate within each step
  virtual void begin_step() = 0;           // positions at t_n, acceleration over the step
  virtual void place(double h) = 0;        // move to t_n + h
  // displacement since its first setup (probes and refinement boxes ride on it)
  virtual void displacement(double *d) const = 0;

 protected:
  ~RsphBody() = default;
};

// what pass 1 of pair rsph leaves for the transport velocity (owned atoms)
struct RsphPass1 {
  const double *lambda;                 // smallest eigenvalue of B (free-surface indicator)
  const double *const *gradc;           // grad C
  const double *const *normal;          // unit free-surface normal, out of the fluid
  const int *nearpassive;               // 1: a passive particle of the same level is near
  const int *pflag;                     // refinement flags (bit 0: passive), nullptr without
  const RiemannSPH::FaceSet *faces;     // wall faces in the kernel, nullptr without walls
  const double *const *dx;              // particle spacing per type pair
  double support;                       // R / dx
  bool is_passive(int i) const { return pflag && (pflag[i] & 1); }
};

class RsphTransport {
 public:
  // adds the shift to atom->vest of owned atoms, from the pass-1 results
  virtual void transport_velocity(const RsphPass1 &) = 0;
 protected:
  ~RsphTransport() = default;
};

class RsphScheme {
 public:
  // the scheme of this LAMMPS instance; attach/detach count the styles that hold it
  static RsphScheme &of(LAMMPS *lmp)
  {
    auto &s = registry()[lmp];
    s.lmp = lmp;
    return s;
  }
  static RsphScheme &attach(LAMMPS *lmp)
  {
    RsphScheme &s = of(lmp);
    s.users++;
    return s;
  }
  static void detach(LAMMPS *lmp)
  {
    auto it = registry().find(lmp);
    if (it != registry().end() && --it->second.users <= 0) registry().erase(it);
  }

  // the fluid of fix rsph/integrate; an error naming 'who' unless there is exactly one
  const RsphFluid &fluid(const std::string &who) const
  {
    if (fluids.size() != 1)
      lmp->error->all(FLERR, "{} requires exactly one fix rsph/integrate (it defines the EOS of each "
                      "atom type), found {}", who, fluids.size());
    return *fluids[0];
  }
  // the refinement of fix rsph/apr; nullptr without one
  RsphLevels *levels() const
  {
    if (refinements.size() > 1) lmp->error->all(FLERR, "Only one fix rsph/apr may be defined");
    return refinements.empty() ? nullptr : refinements[0];
  }
  // fix rsph/shift's transport velocity; nullptr without one
  RsphTransport *transport() const
  {
    if (transports.size() > 1) lmp->error->all(FLERR, "Only one fix rsph/shift may be defined");
    return transports.empty() ? nullptr : transports[0];
  }
  const std::vector<RsphBody *> &bodies() const { return movers; }

  // a style adds its part in its constructor and takes it out in its destructor
  template <class T> static void add(std::vector<T> &v, typename std::vector<T>::value_type p)
  {
    v.push_back(p);
  }
  template <class T> static void remove(std::vector<T> &v, typename std::vector<T>::value_type p)
  {
    v.erase(std::remove(v.begin(), v.end(), p), v.end());
  }
  // pair rsph's spacing per type pair and support R/dx, set in its init_style (nullptr before)
  const double *const *spacing = nullptr;
  double support = 0.0;
  std::vector<const RsphFluid *> fluids;
  std::vector<RsphLevels *> refinements;
  std::vector<RsphTransport *> transports;
  std::vector<RsphBody *> movers;

 private:
  LAMMPS *lmp = nullptr;
  int users = 0;
  static std::map<LAMMPS *, RsphScheme> &registry()
  {
    static std::map<LAMMPS *, RsphScheme> r;
    return r;
  }
};

}    // namespace LAMMPS_NS

#endif
