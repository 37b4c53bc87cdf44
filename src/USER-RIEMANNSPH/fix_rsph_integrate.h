/* -*- c++ -*- ----------------------------------------------------------
   riemannsph: fix rsph/integrate
   Puts the per-type stiffened EOS, the wall types and gravity into the
   scheme's description (rsph_scheme.h), adds gravity, and advances
   {x, V, m, m v} with an explicit Runge-Kutta scheme (RK2 Heun
   by default, classical RK4 or forward Euler on request). Stage 1 uses the
   rates of LAMMPS's own force evaluation; the other stages re-run the pair
   style inside final_integrate on the same neighbour list. The time step
   follows the acoustic CFL condition dt = cfl * min R_i/(c_i + |v_i|).
   Every N steps it counts the fluid particles past a wall's face and warns.
   Every step it checks the state (finite x, v; positive rho, V, m): a bad
   state stops the run after a restart file of the step before is written.
------------------------------------------------------------------------- */
#ifdef FIX_CLASS
// clang-format off
FixStyle(rsph/integrate,FixRsphIntegrate);
// clang-format on
#else

#ifndef LMP_FIX_RSPH_INTEGRATE_H
#define LMP_FIX_RSPH_INTEGRATE_H

#include "fix.h"
#include "rsph_scheme.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixRsphIntegrate : public Fix {
 public:
  FixRsphIntegrate(class LAMMPS *, int, char **);
  ~FixRsphIntegrate() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void final_integrate() override;
  void end_of_step() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  double memory_usage() override;

  double cfl_limit_dt(bool *state_good = nullptr);    // largest stable dt now (collective)

 private:
  enum Scheme { EULER, RK2, RK4 };
  Scheme scheme;
  double cfl;
  int adaptive;
  double dtmax;
  std::string failfile;    // restart file of the last good step when the state goes bad
  RsphFluid fluid_;    // EOS, walls, gravity: registered in the scheme's description
  class RsphScheme *description;
  std::vector<class RsphBody *> bodies;    // fix rsph/body: placed at every stage time

  int nmax;
  double **x0, *vol0, *m0, **mom0;    // state at the start of the step
  double **kx, *kvol, *km, **kmom;    // weighted sum of the stage rates
  double last_dt_limit;
  int wallcheck;            // count fluid particles past a wall's face every N steps (0: never)
  bigint past_walls;        // the latest count
  bigint past_warned;       // the count of the latest warning

  class PairRsph *pair;    // for the passive particles of fix rsph/apr
  bool integrated(int i) const;
  bool advected(int i) const;
  void grow(int);
  void accumulate(double weight);
  void set_stage(double a);
  void stage_force();
  void update_primitives(int i);
  void set_timestep(double limit);

  // the state check: first (lowest ID) bad atom, its field and value, how many are bad
  struct BadState {
    tagint tag;
    int field;
    double value;
    bigint count;
  };
  bool state_ok() const;                 // local fast pass, no communication
  void state_terms(int i, double &z, double &pmin) const;    // its terms for atom i
  BadState find_bad() const;             // collective
  void close_pair(tagint &a, tagint &b, double &r_dx) const;    // collective
  void check_state(bool at_setup);       // collective; an error if the state is bad
};

}    // namespace LAMMPS_NS

#endif
#endif
