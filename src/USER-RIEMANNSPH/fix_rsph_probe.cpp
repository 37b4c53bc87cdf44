/* ----------------------------------------------------------------------
   riemannsph: fix rsph/probe (see fix_rsph_probe.h)
------------------------------------------------------------------------- */

#include "fix_rsph_probe.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "pair_rsph.h"
#include "rsph_scheme.h"
#include "rsph_kernel.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace RiemannSPH;

/* fix ID group rsph/probe [body BODY] edge x y z tangent tx ty tz normal nx ny nz
       length L [width W] probes N s1 ... sN (2D) | probes N s1 w1 ... sN wN (3D)
       | probes row s0 s1 ds [w] [row ...] (probes may repeat) [diameter D] [pstar yes|no]
       [pbody yes|no] [depth D] [every N | rate HZ] [filter HZ] file NAME
   fix ID group rsph/probe [body BODY] points N x1 y1 [z1] ... [every N | rate HZ] [filter HZ]
       file NAME */
FixRsphProbe::FixRsphProbe(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), body(nullptr), fluid(nullptr), pair(nullptr), length(0.0), width(0.0),
    diameter(0.0), nprobe(0), nsub(1), every_steps(1), free_points(0), want_pstar(0), want_pbody(0),
    rate(0.0), filter_rate(0.0), next_sample(0.0), depth(0.0), pwindow(0.0), nmax_atom(0),
    fnormal(nullptr), fp(nullptr)
{
  const int dim = domain->dimension;
  for (int a = 0; a < 3; a++) origin[a] = tangent[a] = normal[a] = binormal[a] = 0.0;
  bool have_edge = false, have_t = false, have_n = false;
  auto vec3 = [&](int iarg, double *v, const char *key) {
    if (iarg + 4 > narg) utils::missing_cmd_args(FLERR, std::string("fix rsph/probe ") + key, error);
    for (int a = 0; a < 3; a++) v[a] = utils::numeric(FLERR, arg[iarg + 1 + a], false, lmp);
  };
  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    auto need = [&](int n) {
      if (iarg + n + 1 > narg) utils::missing_cmd_args(FLERR, "fix rsph/probe " + key, error);
    };
    if (key == "body") {
      need(1);
      bodyid = arg[iarg + 1];
      iarg += 2;
    } else if (key == "edge") {
      vec3(iarg, origin, "edge");
      have_edge = true;
      iarg += 4;
    } else if (key == "tangent") {
      vec3(iarg, tangent, "tangent");
      have_t = true;
      iarg += 4;
    } else if (key == "normal") {
      vec3(iarg, normal, "normal");
      have_n = true;
      iarg += 4;
    } else if (key == "length") {
      need(1);
      length = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (key == "width") {
      need(1);
      width = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (key == "probes" && iarg + 1 < narg && strcmp(arg[iarg + 1], "row") == 0) {
      // rows: s0, s0 + ds, ... up to s1 (s1 itself when (s1 - s0)/ds is whole), at w in 3D
      iarg++;
      while (iarg < narg && strcmp(arg[iarg], "row") == 0) {
        const int per = (dim == 3) ? 4 : 3;
        if (iarg + per + 1 > narg)
          utils::missing_cmd_args(FLERR, dim == 3 ? "fix rsph/probe probes row s0 s1 ds w"
                                                  : "fix rsph/probe probes row s0 s1 ds", error);
        const double s0 = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        const double s1 = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
        const double ds = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
        const double w = dim == 3 ? utils::numeric(FLERR, arg[iarg + 4], false, lmp) : 0.0;
        if (ds <= 0.0 || s1 < s0)
          error->all(FLERR, "fix rsph/probe: probes row {} {} {} needs s1 >= s0 and a step ds > 0",
                     arg[iarg + 1], arg[iarg + 2], arg[iarg + 3]);
        const double steps = floor((s1 - s0) / ds + 1e-9);
        if (steps > 1e6)
          error->all(FLERR, "fix rsph/probe: probes row {} {} {} makes more than a million probes: "
                     "take a larger step ds", arg[iarg + 1], arg[iarg + 2], arg[iarg + 3]);
        for (int k = 0; k <= (int) steps; k++) {
          const double sk = s0 + k * ds;
          spos.push_back(fabs(sk - s1) < 1e-9 * ds ? s1 : sk);
          wpos.push_back(w);
        }
        iarg += per + 1;
      }
    } else if (key == "probes") {
      need(1);
      const int n = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (n < 1) error->all(FLERR, "fix rsph/probe: probes needs a count >= 1 or 'row s0 s1 ds'");
      const int per = (dim == 3) ? 2 : 1;
      need(1 + per * n);
      for (int k = 0; k < n; k++) {
        spos.push_back(utils::numeric(FLERR, arg[iarg + 2 + per * k], false, lmp));
        wpos.push_back(dim == 3 ? utils::numeric(FLERR, arg[iarg + 3 + per * k], false, lmp) : 0.0);
      }
      iarg += 2 + per * n;
    } else if (key == "points") {
      need(1);
      const int n = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (n < 1) error->all(FLERR, "fix rsph/probe: points needs a count >= 1");
      need(1 + dim * n);
      for (int k = 0; k < n; k++)
        for (int a = 0; a < 3; a++)
          free_xyz.push_back(a < dim ? utils::numeric(FLERR, arg[iarg + 2 + dim * k + a], false, lmp) : 0.0);
      iarg += 2 + dim * n;
    } else if (key == "pstar") {
      need(1);
      want_pstar = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (key == "pbody") {
      need(1);
      want_pbody = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (key == "depth") {
      need(1);
      depth = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (depth <= 0.0) error->all(FLERR, "fix rsph/probe: depth must be > 0 (into the wall)");
      iarg += 2;
    } else if (key == "diameter") {
      need(1);
      diameter = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (diameter < 0.0) error->all(FLERR, "fix rsph/probe: diameter must be >= 0");
      iarg += 2;
    } else if (key == "every") {
      need(1);
      every_steps = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (every_steps < 1) error->all(FLERR, "fix rsph/probe: every must be >= 1");
      iarg += 2;
    } else if (key == "rate") {
      need(1);
      rate = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (rate <= 0.0) error->all(FLERR, "fix rsph/probe: rate must be > 0 (samples per time unit)");
      iarg += 2;
    } else if (key == "filter") {
      need(1);
      filter_rate = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (filter_rate <= 0.0) error->all(FLERR, "fix rsph/probe: filter rate must be > 0");
      iarg += 2;
    } else if (key == "file") {
      need(1);
      filename = arg[iarg + 1];
      iarg += 2;
    } else
      error->all(FLERR,
                 "fix rsph/probe: unknown keyword '{}' (known: body, edge, tangent, normal, "
                 "length, width, probes, points, diameter, pstar, pbody, depth, every, rate, filter, "
                 "file)",
                 key);
  }
  if (filename.empty()) error->all(FLERR, "fix rsph/probe needs 'file NAME'");
  free_points = !free_xyz.empty();
  if (free_points) {
    // free points in the fluid: no face, so no sensor across it and no wall pressure
    if (have_edge || have_t || have_n || !spos.empty() || length > 0.0 || width > 0.0)
      error->all(FLERR, "fix rsph/probe: 'points' are free points in the fluid; a face takes edge, "
                 "tangent, normal, length and probes: define one fix for each");
    if (diameter > 0.0)
      error->all(FLERR, "fix rsph/probe: a free point has no face to average a sensor over: drop "
                 "'diameter' with 'points'");
    if (want_pstar)
      error->all(FLERR, "fix rsph/probe: the wall pressure (pstar) is read on a face: drop 'pstar' "
                 "with 'points'");
    if (want_pbody || depth > 0.0)
      error->all(FLERR, "fix rsph/probe: the body's stress (pbody, depth) is read on a face: drop "
                 "'pbody' and 'depth' with 'points'");
    nprobe = free_xyz.size() / 3;
    init_vectors();
    return;
  }
  nprobe = spos.size();
  if (!have_edge || !have_t || !have_n || nprobe == 0 || length <= 0.0)
    error->all(FLERR, "fix rsph/probe needs edge, tangent, normal, length and probes (and body BODY "
               "for a face that moves with a fix rsph/body), or free points 'points N x y ...'");
  if (dim == 3 && width <= 0.0) error->all(FLERR, "fix rsph/probe: 3D needs 'width W' of the face");
  if (depth > 0.0 && !want_pbody)
    error->all(FLERR, "fix rsph/probe: 'depth' selects the wall particles of 'pbody yes': add it or "
               "drop 'depth'");
  auto unit = [&](double *v, const char *what) {
    const double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (n == 0.0) error->all(FLERR, "fix rsph/probe: {} must not be zero", what);
    for (int a = 0; a < 3; a++) v[a] /= n;
  };
  unit(tangent, "tangent");
  unit(normal, "normal");
  if (fabs(tangent[0] * normal[0] + tangent[1] * normal[1] + tangent[2] * normal[2]) > 1e-6)
    error->all(FLERR, "fix rsph/probe: tangent and normal must be perpendicular");
  binormal[0] = normal[1] * tangent[2] - normal[2] * tangent[1];
  binormal[1] = normal[2] * tangent[0] - normal[0] * tangent[2];
  binormal[2] = normal[0] * tangent[1] - normal[1] * tangent[0];
  for (int k = 0; k < nprobe; k++) {
    if (spos[k] < 0.0 || spos[k] > length)
      error->all(FLERR, "fix rsph/probe: probe {} at s = {} is not on the body's face (0 <= s <= {})",
                 k + 1, spos[k], length);
    if (dim == 3 && fabs(wpos[k]) > 0.5 * width)
      error->all(FLERR, "fix rsph/probe: probe {} at w = {} is off the face (|w| <= {})", k + 1,
                 wpos[k], 0.5 * width);
  }
  init_vectors();
}

// global vector: per probe the sensor (or point) value, then with pstar the wall pressures, then
// with pbody the body's stress; with pbody also a per-atom vector
void FixRsphProbe::init_vectors()
{
  vector_flag = 1;
  size_vector = nprobe * (1 + want_pstar + want_pbody);
  if (want_pbody) {
    peratom_flag = 1;
    size_peratom_cols = 0;
    peratom_freq = 1;
  }
  global_freq = 1;
  extvector = 0;
  nevery = 1;
  point.assign(nprobe, 0.0);
  sensor.assign(nprobe, 0.0);
  filtered.assign(nprobe, 0.0);
  pstar.assign(nprobe, 0.0);
  pbody.assign(nprobe, 0.0);
}

FixRsphProbe::~FixRsphProbe()
{
  if (fp) fclose(fp);
  memory->destroy(fnormal);
}

int FixRsphProbe::setmask()
{
  return END_OF_STEP | (want_pbody ? POST_FORCE : 0);
}

void FixRsphProbe::init()
{
  body = nullptr;
  if (!bodyid.empty()) {
    auto f = modify->get_fix_by_id(bodyid);
    body = dynamic_cast<RsphBody *>(f);
    if (body) bodybit = f->groupbit;
    if (!body) error->all(FLERR, "fix rsph/probe: body {} is not a fix rsph/body", bodyid);
  }
  pair = PairRsph::require(lmp, "fix rsph/probe");
  fluid = &RsphScheme::of(lmp).fluid("fix rsph/probe");
  if (want_pstar) pair->request_wall_pressure();

  // sensor resolution: sub-points every quarter of the finest fluid spacing
  double dxmin = 1e300;
  for (int t = 1; t <= atom->ntypes; t++)
    if (!fluid->is_wall(t) && pair->dx[t][t] > 0.0) dxmin = MIN(dxmin, pair->dx[t][t]);
  if (diameter > 0.0 && diameter < dxmin && comm->me == 0)
    error->warning(FLERR, "fix rsph/probe: sensor diameter {} is smaller than the particle spacing "
                   "{}: the sensor average is close to the point value", diameter, dxmin);
  nsub = diameter > 0.0 ? MAX(5, (int) ceil(diameter / (0.25 * dxmin))) : 1;
  if (want_pbody) {
    // a wall particle deeper than the kernel radius of its pairs with the fluid meets no fluid
    // across the face
    rwall.assign(atom->ntypes + 1, 0.0);
    for (int t = 1; t <= atom->ntypes; t++)
      if (fluid->is_wall(t))
        for (int j = 1; j <= atom->ntypes; j++)
          if (!fluid->is_wall(j)) rwall[t] = MAX(rwall[t], pair->cut[t][j]);
    // the window: the sensor, but at least two wall spacings (see body_stress)
    double dxw = 0.0, all = 0.0;
    for (int i = 0; i < atom->nlocal; i++)
      if (fluid->is_wall(atom->type[i]) && (atom->mask[i] & groupbit) &&
          (!body || (atom->mask[i] & bodybit)))
        dxw = MAX(dxw, pair->dx[atom->type[i]][atom->type[i]]);
    MPI_Allreduce(&dxw, &all, 1, MPI_DOUBLE, MPI_MAX, world);
    if (all == 0.0)
      error->all(FLERR, "fix rsph/probe: pbody reads the forces on wall particles, but the group{} "
                 "holds none: use a group with the wall", body ? " and the body" : "");
    pwindow = MAX(diameter, 2.0 * all);
    if (pwindow > length || (domain->dimension == 3 && pwindow > width))
      error->all(FLERR, "fix rsph/probe: the pbody window {:.6g} (the larger of the sensor diameter "
                 "and two wall spacings) is wider than the face ({:.6g}{}): give a face at least "
                 "that long (and wide), or a smaller diameter", pwindow, length,
                 domain->dimension == 3 ? fmt::format(" x {:.6g}", width) : "");
  }
  if (comm->me == 0 && !fp) {
    fp = fopen(filename.c_str(), "w");
    if (!fp) error->one(FLERR, "fix rsph/probe: cannot open file {}", filename);
    const int dim = domain->dimension;
    if (free_points) {
      fprintf(fp, "# fix rsph/probe %s: Shepard-interpolated fluid pressure at free points", id);
      if (body) fprintf(fp, " moving with body %s", bodyid.c_str());
      fprintf(fp, "\n# probes (x, y%s):", dim == 3 ? ", z" : "");
      for (int k = 0; k < nprobe; k++) {
        const double *c = &free_xyz[3 * k];
        if (dim == 3) fprintf(fp, " (%g,%g,%g)", c[0], c[1], c[2]);
        else fprintf(fp, " (%g,%g)", c[0], c[1]);
      }
    } else {
      if (body)
        fprintf(fp, "# fix rsph/probe %s: Shepard-interpolated fluid pressure on the face of body %s\n",
                id, bodyid.c_str());
      else
        fprintf(fp, "# fix rsph/probe %s: Shepard-interpolated fluid pressure on a fixed wall face\n", id);
      if (want_pstar)
        fprintf(fp, "# pstarK: wall pressure p* of pair rsph at face point K (its force evaluation at "
                "the start of the step)\n");
      if (want_pbody) {
        fprintf(fp, "# pbodyK: normal stress on the body at face point K: the forces of the force "
                "evaluation at the start of the step on the wall particles within ");
        if (depth > 0.0) fprintf(fp, "%g", depth);
        else fprintf(fp, "a kernel radius");
        fprintf(fp, " of the face, into the wall, averaged over a window %g wide%s\n", pwindow,
                dim == 3 ? " (a square)" : "");
      }
      fprintf(fp, "# probes (s%s):", dim == 3 ? ", w" : "");
      for (int k = 0; k < nprobe; k++) {
        if (dim == 3) fprintf(fp, " (%g,%g)", spos[k], wpos[k]);
        else fprintf(fp, " %g", spos[k]);
      }
    }
    fprintf(fp, "\n# time");
    for (int k = 0; k < nprobe; k++) fprintf(fp, " p%d", k + 1);
    if (diameter > 0.0)
      for (int k = 0; k < nprobe; k++) fprintf(fp, " sensor%d", k + 1);
    if (filter_rate > 0.0)
      for (int k = 0; k < nprobe; k++) fprintf(fp, " filtered%d", k + 1);
    if (want_pstar)
      for (int k = 0; k < nprobe; k++) fprintf(fp, " pstar%d", k + 1);
    if (want_pbody)
      for (int k = 0; k < nprobe; k++) fprintf(fp, " pbody%d", k + 1);
    fprintf(fp, "\n");
  }
}

void FixRsphProbe::setup(int)
{
  if (rate > 0.0 && rate * update->dt > 1.0 + 1e-12)
    error->all(FLERR, "fix rsph/probe: sampling rate {:.6g} is above the step rate 1/dt = {:.6g}: "
               "lower 'rate' or use 'every 1'", rate, 1.0 / update->dt);
  check_face();
  const double time = update->atime + (update->ntimestep - update->atimestep) * update->dt;
  if (rate > 0.0 && next_sample <= 0.0) next_sample = time;
  if (want_pbody) body_stress(true);    // the forces of the setup's force evaluation
  sample(time);
}

/* every probe centre inside the domain and on a wall's face: the face lies half a wall
   spacing outside the outer row of wall particles, so a centre on it has a wall particle
   within (sqrt(d)/2) dx_wall; one farther than a wall spacing from every wall particle is
   off the wall (a wrong edge or normal) */
void FixRsphProbe::check_face()
{
  std::vector<double> xyz;
  const int saved = nsub;
  nsub = 1;    // the centres only
  points(xyz);
  nsub = saved;
  const int dim = domain->dimension;
  for (int k = 0; k < nprobe; k++) {
    const double *c = &xyz[3 * k];
    bool inside = true;
    for (int a = 0; a < dim; a++)
      if (c[a] < domain->boxlo[a] || c[a] > domain->boxhi[a]) inside = false;
    if (!inside)
      error->all(FLERR, "fix rsph/probe: probe {} at ({:.6g}, {:.6g}, {:.6g}) is outside the "
                 "simulation box: check {}", k + 1, c[0], c[1], c[2],
                 free_points ? "its coordinates in 'points'" : "edge, tangent and s");
  }
  if (free_points) return;    // a free point lies anywhere in the box
  double **x = atom->x;
  const int *type = atom->type;
  std::vector<double> near(nprobe, 1e300), all(nprobe);
  double dxw = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = type[i];
    if (!fluid->is_wall(t)) continue;
    dxw = MAX(dxw, pair->dx[t][t]);
    for (int k = 0; k < nprobe; k++) {
      double r2 = 0.0;
      for (int a = 0; a < dim; a++) r2 += (x[i][a] - xyz[3 * k + a]) * (x[i][a] - xyz[3 * k + a]);
      near[k] = MIN(near[k], r2);
    }
  }
  double dxall = 0.0;
  MPI_Allreduce(&dxw, &dxall, 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(near.data(), all.data(), nprobe, MPI_DOUBLE, MPI_MIN, world);
  for (int k = 0; k < nprobe; k++)
    if (dxall == 0.0 || sqrt(all[k]) > dxall * (1.0 + 1e-6))
      error->all(FLERR, "fix rsph/probe: probe {} at ({:.6g}, {:.6g}, {:.6g}) is not on a wall's "
                 "face (nearest wall particle {:.4g} away, wall spacing {:.4g}): the face lies half "
                 "a spacing outside the outer row of wall particles", k + 1, xyz[3 * k],
                 xyz[3 * k + 1], xyz[3 * k + 2], dxall == 0.0 ? 0.0 : sqrt(all[k]), dxall);
}

// sample points: per probe, nsub points across the sensor (the centre if no sensor)
void FixRsphProbe::points(std::vector<double> &xyz) const
{
  double disp[3] = {0.0, 0.0, 0.0};
  if (body) body->displacement(disp);
  const int dim = domain->dimension;
  xyz.clear();
  if (free_points) {
    for (int k = 0; k < nprobe; k++)
      for (int a = 0; a < 3; a++) xyz.push_back(free_xyz[3 * k + a] + disp[a]);
    return;
  }
  for (int k = 0; k < nprobe; k++) {
    double c[3];
    for (int a = 0; a < 3; a++)
      c[a] = origin[a] + disp[a] + spos[k] * tangent[a] + wpos[k] * binormal[a];
    xyz.insert(xyz.end(), c, c + 3);    // the centre first, then the sensor points
    if (nsub == 1) continue;
    if (dim == 2) {
      for (int q = 0; q < nsub; q++) {
        const double u = diameter * ((q + 0.5) / nsub - 0.5);
        for (int a = 0; a < 3; a++) xyz.push_back(c[a] + u * tangent[a]);
      }
    } else {    // a disc: square grid clipped to the circle
      for (int q = 0; q < nsub; q++)
        for (int r = 0; r < nsub; r++) {
          const double u = diameter * ((q + 0.5) / nsub - 0.5), w = diameter * ((r + 0.5) / nsub - 0.5);
          if (u * u + w * w > 0.25 * diameter * diameter) continue;
          for (int a = 0; a < 3; a++) xyz.push_back(c[a] + u * tangent[a] + w * binormal[a]);
        }
    }
  }
}

void FixRsphProbe::sample(double time)
{
  std::vector<double> xyz;
  points(xyz);
  const int npt = xyz.size() / 3;
  std::vector<double> loc(2 * npt, 0.0), all(2 * npt, 0.0);
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (int q = 0; q < npt; q++)
    for (int a = 0; a < 3; a++) lo[a] = MIN(lo[a], xyz[3 * q + a]), hi[a] = MAX(hi[a], xyz[3 * q + a]);
  double Rmax = 0.0;
  for (int t = 1; t <= atom->ntypes; t++) Rmax = MAX(Rmax, pair->cut[t][t]);
  const int dim = domain->dimension;
  double **x = atom->x;
  const int *type = atom->type, *mask = atom->mask;
  const double *rho = atom->rho, *vol = atom->vfrac;
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = type[i];
    if (!(mask[i] & groupbit) || fluid->is_wall(t) || pair->is_passive(i)) continue;
    bool near = true;
    for (int a = 0; a < dim; a++)
      if (x[i][a] < lo[a] - Rmax || x[i][a] > hi[a] + Rmax) near = false;
    if (!near) continue;
    const double R = pair->cut[t][t];
    const double p = fluid->eos_of(t).pressure(rho[i]);
    for (int q = 0; q < npt; q++) {
      double r2 = 0.0;
      for (int a = 0; a < dim; a++) {
        const double d = x[i][a] - xyz[3 * q + a];
        r2 += d * d;
      }
      if (r2 >= R * R) continue;
      const double r = sqrt(r2);
      const double w = (dim == 2 ? wendland_w<2>(r, R) : wendland_w<3>(r, R)) * vol[i];
      loc[2 * q] += p * w;
      loc[2 * q + 1] += w;
    }
  }
  MPI_Allreduce(loc.data(), all.data(), 2 * npt, MPI_DOUBLE, MPI_SUM, world);
  // a dry point (no fluid within the kernel) reads 0
  auto val = [&](int q) { return all[2 * q + 1] > 0.0 ? all[2 * q] / all[2 * q + 1] : 0.0; };
  const int per = npt / nprobe;
  for (int k = 0; k < nprobe; k++) {
    point[k] = val(k * per);
    if (per == 1) {
      sensor[k] = point[k];
      continue;
    }
    double s = 0.0;
    for (int q = k * per + 1; q < (k + 1) * per; q++) s += val(q);
    sensor[k] = s / (per - 1);
  }
  if (want_pstar) wall_pressure(xyz, per);
  if (filter_rate > 0.0) {
    window.emplace_back(time, diameter > 0.0 ? sensor : point);
    while (!window.empty() && window.front().first < time - 1.0 / filter_rate) window.pop_front();
    for (int k = 0; k < nprobe; k++) {
      double s = 0.0;
      for (auto &w : window) s += w.second[k];
      filtered[k] = s / window.size();
    }
  }
  if (fp) {
    fprintf(fp, "%.10g", time);
    for (int k = 0; k < nprobe; k++) fprintf(fp, " %.8g", point[k]);
    if (diameter > 0.0)
      for (int k = 0; k < nprobe; k++) fprintf(fp, " %.8g", sensor[k]);
    if (filter_rate > 0.0)
      for (int k = 0; k < nprobe; k++) fprintf(fp, " %.8g", filtered[k]);
    if (want_pstar)
      for (int k = 0; k < nprobe; k++) fprintf(fp, " %.8g", pstar[k]);
    if (want_pbody)
      for (int k = 0; k < nprobe; k++) fprintf(fp, " %.8g", pbody[k]);
    fprintf(fp, "\n");
    fflush(fp);
  }
}

// this step is sampled (end_of_step and post_force agree: the time of the step is the same in
// both, a new dt set in between by fix rsph/integrate comes with update->update_time())
bool FixRsphProbe::due(double time) const
{
  if (rate > 0.0) return time + 1e-12 / rate >= next_sample;
  return update->ntimestep % every_steps == 0;
}

// the forces of LAMMPS's own force evaluation of the step (Runge-Kutta stage 1, the forces fix
// rsph/body sums; fix rsph/integrate's later stages overwrite them before end_of_step)
void FixRsphProbe::post_force(int)
{
  const double time = update->atime + (update->ntimestep - update->atimestep) * update->dt;
  body_stress(due(time));
}

void FixRsphProbe::end_of_step()
{
  const double time = update->atime + (update->ntimestep - update->atimestep) * update->dt;
  if (!due(time)) return;
  if (rate > 0.0)
    while (next_sample <= time + 1e-12 / rate) next_sample += 1.0 / rate;
  sample(time);
}

/* wall pressure at each face point (the centres, every per-th of xyz): the wall particles of
   the group in the kernel of their type, each with its p*_w (pair rsph) weighted by W V_w and
   by its wetness S_w = sum_k W_wk V_k, so that p* is the mean of the pairs' p* around the point
   in both kernels; a wall particle that meets no fluid drops out, a point with none reads 0 */
void FixRsphProbe::wall_pressure(const std::vector<double> &xyz, int per)
{
  std::vector<double> loc(2 * nprobe, 0.0), all(2 * nprobe, 0.0);
  const int dim = domain->dimension;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300}, Rmax = 0.0;
  for (int k = 0; k < nprobe; k++)
    for (int a = 0; a < 3; a++) lo[a] = MIN(lo[a], xyz[3 * k * per + a]), hi[a] = MAX(hi[a], xyz[3 * k * per + a]);
  for (int t = 1; t <= atom->ntypes; t++) Rmax = MAX(Rmax, pair->cut[t][t]);
  double **x = atom->x;
  const int *type = atom->type, *mask = atom->mask;
  const double *vol = atom->vfrac;
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = type[i];
    if (!(mask[i] & groupbit) || !fluid->is_wall(t)) continue;
    const double S = pair->wall_wetness(i);
    if (S <= 0.0) continue;
    bool near = true;
    for (int a = 0; a < dim; a++)
      if (x[i][a] < lo[a] - Rmax || x[i][a] > hi[a] + Rmax) near = false;
    if (!near) continue;
    const double R = pair->cut[t][t], ps = pair->wall_pressure(i);
    for (int k = 0; k < nprobe; k++) {
      const double *c = &xyz[3 * k * per];
      double r2 = 0.0;
      for (int a = 0; a < dim; a++) r2 += (x[i][a] - c[a]) * (x[i][a] - c[a]);
      if (r2 >= R * R) continue;
      const double r = sqrt(r2);
      const double w = (dim == 2 ? wendland_w<2>(r, R) : wendland_w<3>(r, R)) * vol[i] * S;
      loc[2 * k] += ps * w;
      loc[2 * k + 1] += w;
    }
  }
  MPI_Allreduce(loc.data(), all.data(), 2 * nprobe, MPI_DOUBLE, MPI_SUM, world);
  for (int k = 0; k < nprobe; k++) pstar[k] = all[2 * k + 1] > 0.0 ? all[2 * k] / all[2 * k + 1] : 0.0;
}

/* the normal stress the body feels at each face probe. The wall particles of the face: those of
   the group (and of the body) whose centre lies under the face (0 <= s <= L, |w| <= W/2) and
   within the depth (the kernel radius of their pairs with the fluid, or 'depth') into the wall.
   Each carries its force's component into the wall, F_n = -f.n, over its face cell (dx_w along
   s, and along w in 3D, clipped to the face), and the probe at s reads the mean of that
   force density over a window [s - h, s + h] (a square in 3D), folded back into the face at its
   ends (the mirror images of the window): the window's weights of a particle then integrate
   over the face to 1 exactly, so that the face integral of pbody is sum F_n, whatever the
   ends. The window is the sensor diameter, but at least two wall spacings: a narrower one reads
   the forces of single wall columns, which alternate with where the fluid particles sit.
   Per atom: F_n / dx_w^(d-1), 0 for every other atom. MPI: the owned atoms, then a sum. */
void FixRsphProbe::body_stress(bool spread)
{
  if (atom->nmax > nmax_atom) {
    memory->destroy(fnormal);
    nmax_atom = atom->nmax;
    memory->create(fnormal, nmax_atom, "rsph/probe:fnormal");
    vector_atom = fnormal;
  }
  const int dim = domain->dimension;
  double disp[3] = {0.0, 0.0, 0.0}, c0[3];
  if (body) body->displacement(disp);
  for (int a = 0; a < 3; a++) c0[a] = origin[a] + disp[a];
  const double h = 0.5 * pwindow, hw = 0.5 * width, L = length;
  // overlap of the cell [a0, a1] with the window at u and its mirror images about lo and hi
  auto folded = [h](double a0, double a1, double u, double lo, double hi) {
    auto ov = [&](double c) { return MAX(0.0, MIN(a1, c + h) - MAX(a0, c - h)); };
    return ov(u) + (u < lo + h ? ov(2.0 * lo - u) : 0.0) + (u > hi - h ? ov(2.0 * hi - u) : 0.0);
  };
  std::vector<double> loc(nprobe, 0.0);
  double **x = atom->x, **f = atom->f;
  const int *type = atom->type, *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    fnormal[i] = 0.0;
    const int t = type[i];
    if (!fluid->is_wall(t) || !(mask[i] & groupbit) || (body && !(mask[i] & bodybit))) continue;
    double s = 0.0, w = 0.0, d = 0.0;
    for (int a = 0; a < dim; a++) {
      const double r = x[i][a] - c0[a];
      s += r * tangent[a], w += r * binormal[a], d -= r * normal[a];
    }
    if (s < 0.0 || s > L || d <= 0.0 || d > (depth > 0.0 ? depth : rwall[t])) continue;
    if (dim == 3 && fabs(w) > hw) continue;
    const double dxw = pair->dx[t][t];
    double Fn = 0.0;
    for (int a = 0; a < dim; a++) Fn -= f[i][a] * normal[a];
    fnormal[i] = dim == 3 ? Fn / (dxw * dxw) : Fn / dxw;
    if (!spread) continue;
    const double s0 = MAX(0.0, s - 0.5 * dxw), s1 = MIN(L, s + 0.5 * dxw);
    const double w0 = MAX(-hw, w - 0.5 * dxw), w1 = MIN(hw, w + 0.5 * dxw);
    for (int k = 0; k < nprobe; k++) {
      if (fabs(spos[k] - s) >= h + dxw && spos[k] >= h && spos[k] <= L - h) continue;
      double wk = folded(s0, s1, spos[k], 0.0, L) / ((s1 - s0) * pwindow);
      if (wk == 0.0) continue;
      if (dim == 3) wk *= folded(w0, w1, wpos[k], -hw, hw) / ((w1 - w0) * pwindow);
      loc[k] += Fn * wk;
    }
  }
  if (spread) MPI_Allreduce(loc.data(), pbody.data(), nprobe, MPI_DOUBLE, MPI_SUM, world);
}

// latest sensor value (point value without a sensor diameter), then with pstar the wall
// pressures, then with pbody the body's stress
double FixRsphProbe::compute_vector(int n)
{
  const int block = n / nprobe, k = n % nprobe;
  if (block == 0) return diameter > 0.0 ? sensor[k] : point[k];
  if (block == 1 && want_pstar) return pstar[k];
  return pbody[k];
}

double FixRsphProbe::memory_usage()
{
  return (double) nmax_atom * sizeof(double);
}
