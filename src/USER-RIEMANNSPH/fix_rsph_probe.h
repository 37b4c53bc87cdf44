/* -*- c++ -*- ----------------------------------------------------------
   riemannsph: fix rsph/probe
   Pressure probes, as a sensor sees them, on the wetted face of a body or
   of a fixed wall, or at free points in the fluid. A face is given at the
   first run (an edge point, the unit tangent along the face, the unit normal
   into the fluid); probes sit at s along the face from the edge point (the
   edge's middle in 3D) and, in 3D, at a signed offset w across it, listed or
   in rows of equal steps; free points are given by their coordinates. They
   move with a body (body BODY) or stay where they are.
   The pressure is the Shepard interpolation of the fluid particles'
   pressure at the point, sum p_j W_j V_j / sum W_j V_j over the active
   fluid particles of the fix's group (walls and passive particles left
   out, so the face value is the fluid's); with a sensor diameter it is also
   averaged over the sensor (segment in 2D, disc in 3D) of a face probe.
   With pstar, a face probe also reads the wall pressure p* of pair rsph
   (its wall Riemann problem) at the face point, from the wall particles of
   the group. With pbody, a face probe also reads the normal stress the body
   feels: the forces of the step's first force evaluation (the one fix
   rsph/body sums) on the wall particles under the face, their components
   into the wall spread along the face over a window, so that the face
   integral of pbody is their sum; per atom, that force per face area.
   Samples are taken every N steps or at a given rate, optionally also
   through a trailing moving average of a target rate, and written to a
   file: time, then per probe point [sensor] [filtered] [pstar] [pbody].
------------------------------------------------------------------------- */
#ifdef FIX_CLASS
// clang-format off
FixStyle(rsph/probe,FixRsphProbe);
// clang-format on
#else

#ifndef LMP_FIX_RSPH_PROBE_H
#define LMP_FIX_RSPH_PROBE_H

#include "fix.h"

#include <deque>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixRsphProbe : public Fix {
 public:
  FixRsphProbe(class LAMMPS *, int, char **);
  ~FixRsphProbe() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void end_of_step() override;
  double compute_vector(int) override;
  double memory_usage() override;

 private:
  std::string bodyid, filename;
  class RsphBody *body;    // fix rsph/body, or nullptr
  int bodybit = 0;         // its group
  const struct RsphFluid *fluid;    // EOS per type and walls (the scheme's description)
  class PairRsph *pair;
  double origin[3], tangent[3], normal[3], binormal[3], length, width, diameter;
  std::vector<double> spos, wpos;    // probe coordinates along (and across) the face
  std::vector<double> free_xyz;      // or: free points, 3 per probe (at the first run)
  int nprobe, nsub, every_steps, free_points, want_pstar, want_pbody;
  double rate, filter_rate, next_sample;
  double depth, pwindow;    // pbody: wall particles within depth of the face (0: the kernel
                           // radius of their pairs), spread over a window of this width
  std::vector<double> rwall;    // per type: the largest kernel radius of its pairs with fluid
  std::vector<double> point, sensor, filtered, pstar, pbody;    // latest values per probe
  int nmax_atom;
  double *fnormal;    // per atom: normal force per face area of the face's wall particles
  std::deque<std::pair<double, std::vector<double>>> window;
  FILE *fp;

  void sample(double time);
  void points(std::vector<double> &xyz) const;
  void check_face();
  void wall_pressure(const std::vector<double> &xyz, int per);
  void init_vectors();
  bool due(double time) const;
  void body_stress(bool spread);
};

}    // namespace LAMMPS_NS

#endif
#endif
