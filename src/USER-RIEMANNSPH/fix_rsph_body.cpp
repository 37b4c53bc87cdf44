/* ----------------------------------------------------------------------
   riemannsph: fix rsph/body (see fix_rsph_body.h)
------------------------------------------------------------------------- */

#include "fix_rsph_body.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "update.h"
#include "variable.h"

#include "rsph_scheme.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* fix ID group rsph/body vel vx vy vz [ref x y z]
   vx, vy, vz: numbers or v_name (equal-style variables) */
FixRsphBody::FixRsphBody(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), ref_set(false), ref_init(false), description(nullptr), nmax(0), xstart(nullptr)
{
  for (int a = 0; a < 3; a++) ref[a] = ref0[a] = ref_user[a] = ref_first[a] = accel[a] = vel[a] = 0.0;
  vector_flag = 1;
  size_vector = 6;
  global_freq = 1;
  extvector = 0;
  restart_global = 1;
  for (int a = 0; a < 3; a++) vvar[a] = -1, vconst[a] = vel[a] = ref[a] = ref0[a] = ref_user[a] = 0.0;
  for (int a = 0; a < 6; a++) fm[a] = 0.0;
  accel[0] = accel[1] = accel[2] = 0.0;
  bool have_vel = false;
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "vel") == 0) {
      if (iarg + 4 > narg) utils::missing_cmd_args(FLERR, "fix rsph/body vel", error);
      for (int a = 0; a < 3; a++) {
        const char *s = arg[iarg + 1 + a];
        if (strncmp(s, "v_", 2) == 0) vstr[a] = s + 2;
        else vconst[a] = utils::numeric(FLERR, s, false, lmp);
      }
      have_vel = true;
      iarg += 4;
    } else if (strcmp(arg[iarg], "ref") == 0) {
      if (iarg + 4 > narg) utils::missing_cmd_args(FLERR, "fix rsph/body ref", error);
      for (int a = 0; a < 3; a++) ref_user[a] = utils::numeric(FLERR, arg[iarg + 1 + a], false, lmp);
      ref_set = true;
      iarg += 4;
    } else
      error->all(FLERR, "fix rsph/body: unknown keyword '{}' (known: vel, ref)", arg[iarg]);
  }
  if (!have_vel) error->all(FLERR, "fix rsph/body needs 'vel vx vy vz' (numbers or v_name)");
  if (domain->dimension == 2 && (vconst[2] != 0.0 || !vstr[2].empty()))
    error->all(FLERR, "fix rsph/body: the z velocity must be 0 in 2D");
  // pair rsph reads the body's wall types and their acceleration from the scheme's description
  description = &RsphScheme::attach(lmp);
  RsphScheme::add(description->movers, this);
}

FixRsphBody::~FixRsphBody()
{
  if (description) {
    RsphScheme::remove(description->movers, this);
    RsphScheme::detach(lmp);
  }
  memory->destroy(xstart);
}

int FixRsphBody::setmask()
{
  return POST_FORCE;
}

void FixRsphBody::init()
{
  for (int a = 0; a < 3; a++) {
    if (vstr[a].empty()) continue;
    vvar[a] = input->variable->find(vstr[a].c_str());
    if (vvar[a] < 0)
      error->all(FLERR, "fix rsph/body: velocity variable v_{} does not exist: define it with "
                 "'variable {} equal ...'", vstr[a], vstr[a]);
    if (!input->variable->equalstyle(vvar[a]))
      error->all(FLERR, "fix rsph/body: velocity variable v_{} must be equal-style", vstr[a]);
  }
  const RsphFluid &fluid = description->fluid("fix rsph/body");
  int bad = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && !fluid.is_wall(atom->type[i])) bad = 1;
  int any = 0;
  MPI_Allreduce(&bad, &any, 1, MPI_INT, MPI_MAX, world);
  if (any)
    error->all(FLERR, "fix rsph/body: group {} holds atoms of a non-wall type: declare the body's "
               "types with 'wall' in fix rsph/integrate", group->names[igroup]);
  if (!force->pair_match("rsph", 1, 0)) error->all(FLERR, "fix rsph/body requires pair_style rsph");
  // the wall types of this body: they carry its acceleration in the wall condition
  std::vector<int> mine(atom->ntypes + 1, 0), all(atom->ntypes + 1, 0);
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) mine[atom->type[i]] = 1;
  MPI_Allreduce(mine.data(), all.data(), atom->ntypes + 1, MPI_INT, MPI_MAX, world);
  types.clear();
  for (int t = 1; t <= atom->ntypes; t++)
    if (all[t]) types.push_back(t);
}

void FixRsphBody::setup(int vflag)
{
  // the body must start inside the box
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300}, c[4] = {0, 0, 0, 0};
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    for (int a = 0; a < 3; a++) lo[a] = MIN(lo[a], x[i][a]), hi[a] = MAX(hi[a], x[i][a]), c[a] += x[i][a];
    c[3] += 1.0;
  }
  double glo[3], ghi[3], gc[4];
  MPI_Allreduce(lo, glo, 3, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(hi, ghi, 3, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(c, gc, 4, MPI_DOUBLE, MPI_SUM, world);
  if (gc[3] == 0.0) error->all(FLERR, "fix rsph/body: group {} is empty", group->names[igroup]);
  for (int a = 0; a < domain->dimension; a++)
    if (!domain->periodicity[a] && (glo[a] < domain->boxlo[a] || ghi[a] > domain->boxhi[a]))
      error->all(FLERR, "fix rsph/body: the body spans [{:.6g}, {:.6g}] in dimension {} but the box "
                 "is [{:.6g}, {:.6g}]: place the body inside the box", glo[a], ghi[a], a,
                 domain->boxlo[a], domain->boxhi[a]);
  if (!ref_init) {    // moment reference: the 'ref' point, else the centroid at the first run
    for (int a = 0; a < 3; a++) ref[a] = ref_set ? ref_user[a] : gc[a] / gc[3];
    for (int a = 0; a < 3; a++) ref_first[a] = ref[a];
    ref_init = true;
  }
  evaluate(vel);    // at setup LAMMPS's clock reads t_n
  for (int a = 0; a < 3; a++) accel[a] = 0.0;
  // body particles carry the body velocity from the start
  double **v = atom->v, **vest = atom->vest;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit)
      for (int a = 0; a < 3; a++) v[i][a] = vest[i][a] = vel[a];
  post_force(vflag);
}

// prescribed velocity now (numbers or equal-style variables of the current time)
void FixRsphBody::evaluate(double *v)
{
  for (int a = 0; a < 3; a++) {
    if (vvar[a] >= 0) {
      modify->clearstep_compute();
      v[a] = input->variable->compute_equal(vvar[a]);
      modify->addstep_compute(update->ntimestep + 1);
    } else
      v[a] = vconst[a];
  }
  if (domain->dimension == 2) v[2] = 0.0;
}

// called from fix rsph/integrate once the step's first force evaluation is done; LAMMPS's clock
// then reads t_{n+1}, so the velocity at the end of the step is known and the body moves with
// constant acceleration (v_{n+1} - v_n)/dt over the step
void FixRsphBody::begin_step()
{
  double vend[3];
  evaluate(vend);
  for (int a = 0; a < 3; a++) accel[a] = (vend[a] - vel[a]) / update->dt;
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(xstart);
    memory->create(xstart, nmax, 3, "rsph/body:xstart");
  }
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit)
      for (int a = 0; a < 3; a++) xstart[i][a] = x[i][a];
  for (int a = 0; a < 3; a++) ref0[a] = ref[a];
}

void FixRsphBody::place(double h)
{
  // constant acceleration over the step (the backward difference of the prescribed velocity),
  // so that position and velocity are those of t_n + h at every stage
  double **x = atom->x, **v = atom->v, **vest = atom->vest;
  double vh[3], dxh[3];
  for (int a = 0; a < 3; a++) {
    vh[a] = vel[a] + h * accel[a];
    dxh[a] = h * vel[a] + 0.5 * h * h * accel[a];
  }
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit)
      for (int a = 0; a < 3; a++) {
        x[i][a] = xstart[i][a] + dxh[a];
        v[i][a] = vest[i][a] = vh[a];
      }
  for (int a = 0; a < 3; a++) ref[a] = ref0[a] + dxh[a];
  if (h == update->dt)    // end of the step: the velocity of t_{n+1}
    for (int a = 0; a < 3; a++) vel[a] = vh[a];
}

// hydrodynamic force and moment at the start of the step (LAMMPS's own force evaluation)
void FixRsphBody::post_force(int)
{
  double loc[6] = {0, 0, 0, 0, 0, 0};
  double **x = atom->x, **f = atom->f;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    double r[3];
    for (int a = 0; a < 3; a++) r[a] = x[i][a] - ref[a], loc[a] += f[i][a];
    loc[3] += r[1] * f[i][2] - r[2] * f[i][1];
    loc[4] += r[2] * f[i][0] - r[0] * f[i][2];
    loc[5] += r[0] * f[i][1] - r[1] * f[i][0];
  }
  MPI_Allreduce(loc, fm, 6, MPI_DOUBLE, MPI_SUM, world);
}

double FixRsphBody::compute_vector(int n)
{
  return fm[n];
}

void FixRsphBody::write_restart(FILE *fp)
{
  double buf[6] = {ref[0], ref[1], ref[2], ref_first[0], ref_first[1], ref_first[2]};
  int n = 6 * sizeof(double);
  if (comm->me == 0) {
    fwrite(&n, sizeof(int), 1, fp);
    fwrite(buf, sizeof(double), 6, fp);
  }
}

void FixRsphBody::restart(char *buf)
{
  auto d = (double *) buf;
  for (int a = 0; a < 3; a++) ref[a] = ref0[a] = d[a];
  for (int a = 0; a < 3; a++) ref_first[a] = d[a + 3];
  ref_init = true;
}
