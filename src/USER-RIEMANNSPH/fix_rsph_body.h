/* -*- c++ -*- ----------------------------------------------------------
   riemannsph: fix rsph/body
   A rigid body made of wall (boundary) particles moving with a prescribed
   velocity (constants or equal-style variables, evaluated once per step
   at its end time t_{n+1}: the body moves with constant acceleration
   over the step). fix rsph/integrate places the body at every Runge-Kutta stage
   time, so fluid and body stay synchronous; pair rsph applies the wall
   Riemann condition with the body velocity. Output: the hydrodynamic force
   and moment on the body (about its moving reference point) at the start
   of the step, as a global vector of 6 values.
------------------------------------------------------------------------- */
#ifdef FIX_CLASS
// clang-format off
FixStyle(rsph/body,FixRsphBody);
// clang-format on
#else

#ifndef LMP_FIX_RSPH_BODY_H
#define LMP_FIX_RSPH_BODY_H

#include "fix.h"
#include "rsph_scheme.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixRsphBody : public Fix, public RsphBody {
 public:
  FixRsphBody(class LAMMPS *, int, char **);
  ~FixRsphBody() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  // called by fix rsph/integrate within each step
  void begin_step() override;         // positions at t_n, acceleration over the step
  void place(double h) override;      // move to t_n + h
  void evaluate(double *v);  // prescribed velocity at LAMMPS's current time
  const double *velocity() const { return vel; }
  // displacement of the body since its first setup (probes and refinement boxes ride on
  // it); zero before that setup, since fix rsph/apr refines in setup_pre_exchange, earlier
  void displacement(double *d) const override
  {
    for (int a = 0; a < 3; a++) d[a] = ref_init ? ref[a] - ref_first[a] : 0.0;
  }

 private:
  std::string vstr[3];
  int vvar[3];
  double vconst[3], vel[3];
  double ref[3], ref0[3], ref_user[3], ref_first[3];    // moment reference now, at t_n, as given
  bool ref_set, ref_init;
  class RsphScheme *description;
  double fm[6];
  int nmax;
  double **xstart;
};

}    // namespace LAMMPS_NS

#endif
#endif
