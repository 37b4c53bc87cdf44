/* ----------------------------------------------------------------------
   riemannsph: fix rsph/integrate (see fix_rsph_integrate.h)
------------------------------------------------------------------------- */

#include "fix_rsph_integrate.h"

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "output.h"
#include "pair.h"
#include "pair_rsph.h"
#include "rsph_scheme.h"
#include "timer.h"
#include "update.h"
#include "write_restart.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using RiemannSPH::StiffenedEOS;

namespace {
// the fields of the state check, in the order they are tested
enum { F_X = 1, F_V, F_RHO, F_VOL, F_MASS };
const char *const field_name[] = {"", "a position (x)", "a velocity (v)", "density (sph/rho)",
                                  "volume (vfrac)", "mass (rmass)"};
// two particles closer than this fraction of their spacing count as one point
constexpr double CLOSE = 1e-6;
// largest cfl of each scheme (euler, rk2, rk4) in 2D and 3D: the largest measured to give the
// results of small steps, below the first one that went unstable (doc/src/fix_rsph_integrate.rst)
constexpr double CFL_MAX[2][3] = {{0.075, 0.45, 0.6}, {0.075, 0.4, 0.5}};
}    // namespace

/* fix ID group rsph/integrate eos I rho0 c0 gamma p0 [eos ...] [wall I]
       [gravity gx gy gz] [scheme rk4|rk2|euler] [cfl C] [dt adaptive|fixed] [dtmax T]
       [wallcheck N] [failrestart FILE|none] */
FixRsphIntegrate::FixRsphIntegrate(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), scheme(RK2), cfl(0.375), adaptive(1), dtmax(0.0),
    nmax(0), x0(nullptr), vol0(nullptr), m0(nullptr), mom0(nullptr), kx(nullptr),
    kvol(nullptr), km(nullptr), kmom(nullptr), last_dt_limit(0.0), wallcheck(100), past_walls(0),
    past_warned(0), description(nullptr), pair(nullptr)
{
  failfile = "rsph_failed.*.restart";
  time_integrate = 1;
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 5;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;
  const int nt = atom->ntypes + 1;
  fluid_.eos.assign(nt, StiffenedEOS());
  fluid_.eos_set.assign(nt, 0);
  fluid_.wall.assign(nt, 0);
  fluid_.igroup = igroup;
  fluid_.groupbit = groupbit;

  int iarg = 3;
  auto need = [&](int n) {
    if (iarg + n + 1 > narg)
      utils::missing_cmd_args(FLERR, std::string("fix rsph/integrate ") + arg[iarg], error);
  };
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "eos") {
      need(5);
      int lo, hi;
      utils::bounds(FLERR, arg[iarg + 1], 1, atom->ntypes, lo, hi, error);
      StiffenedEOS e;
      e.rho0 = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      e.c0 = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
      e.gamma = utils::numeric(FLERR, arg[iarg + 4], false, lmp);
      e.p0 = utils::numeric(FLERR, arg[iarg + 5], false, lmp);
      if (e.rho0 <= 0.0)
        error->all(FLERR, "fix rsph/integrate: eos rho0 must be > 0 (reference density), got {}",
                   e.rho0);
      if (e.c0 <= 0.0)
        error->all(FLERR, "fix rsph/integrate: eos c0 must be > 0 (sound speed), got {}", e.c0);
      if (e.gamma < 1.0)
        error->all(FLERR, "fix rsph/integrate: eos gamma must be >= 1, got {}", e.gamma);
      for (int t = lo; t <= hi; t++) {
        if (fluid_.eos_set[t])
          error->all(FLERR,
                     "fix rsph/integrate: atom type {} has two 'eos' entries: give each type one "
                     "(a range such as '1*3' covers several types)",
                     t);
        fluid_.eos[t] = e, fluid_.eos_set[t] = 1;
      }
      iarg += 6;
    } else if (key == "wall") {
      need(1);
      int lo, hi;
      utils::bounds(FLERR, arg[iarg + 1], 1, atom->ntypes, lo, hi, error);
      for (int t = lo; t <= hi; t++) fluid_.wall[t] = 1;
      iarg += 2;
    } else if (key == "gravity") {
      need(3);
      for (int a = 0; a < 3; a++) fluid_.gravity[a] = utils::numeric(FLERR, arg[iarg + 1 + a], false, lmp);
      iarg += 4;
    } else if (key == "scheme") {
      need(1);
      const std::string s = arg[iarg + 1];
      if (s == "rk4") scheme = RK4;
      else if (s == "rk2") scheme = RK2;
      else if (s == "euler") scheme = EULER;
      else error->all(FLERR, "fix rsph/integrate: unknown scheme '{}' (use rk4, rk2 or euler)", s);
      iarg += 2;
    } else if (key == "cfl") {
      need(1);
      cfl = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (cfl <= 0.0) error->all(FLERR, "fix rsph/integrate: cfl must be > 0, got {}", cfl);
      iarg += 2;
    } else if (key == "dt") {
      need(1);
      const std::string s = arg[iarg + 1];
      if (s == "adaptive") adaptive = 1;
      else if (s == "fixed") adaptive = 0;
      else error->all(FLERR, "fix rsph/integrate: dt must be 'adaptive' or 'fixed', got '{}'", s);
      iarg += 2;
    } else if (key == "dtmax") {
      need(1);
      dtmax = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (dtmax < 0.0) error->all(FLERR, "fix rsph/integrate: dtmax must be >= 0 (0: no bound), got {}", dtmax);
      iarg += 2;
    } else if (key == "wallcheck") {
      need(1);
      wallcheck = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (wallcheck < 0)
        error->all(FLERR, "fix rsph/integrate: wallcheck must be >= 0 (steps; 0: never), got {}",
                   wallcheck);
      iarg += 2;
    } else if (key == "failrestart") {
      need(1);
      failfile = arg[iarg + 1];
      if (failfile == "none") failfile.clear();
      iarg += 2;
    } else
      error->all(FLERR,
                 "fix rsph/integrate: unknown keyword '{}' (known: eos, wall, gravity, scheme, "
                 "cfl, dt, dtmax, wallcheck, failrestart)",
                 key);
  }
  // above these the run goes unstable (NaN, lost atoms) or, just below that, gives wrong fronts
  const double *lim = CFL_MAX[domain->dimension == 3 ? 1 : 0];
  const int k = scheme == RK4 ? 2 : scheme == RK2 ? 1 : 0;
  if (cfl > lim[k])
    error->all(FLERR,
               "fix rsph/integrate: cfl {} is above the stability limit {} of scheme {} in {}D: "
               "use 'cfl {}' or less (the limits: rk2 {}, rk4 {}, euler {})",
               cfl, lim[k], k == 2 ? "rk4" : k == 1 ? "rk2" : "euler", domain->dimension, lim[k],
               lim[1], lim[2], lim[0]);
  if (domain->dimension == 2 && fluid_.gravity[2] != 0.0)
    error->all(FLERR, "fix rsph/integrate: gravity z component must be 0 in 2D");
  // the EOS, walls and gravity are the scheme's description: every style reads them there
  description = &RsphScheme::attach(lmp);
  RsphScheme::add(description->fluids, &fluid_);
}

FixRsphIntegrate::~FixRsphIntegrate()
{
  if (description) {
    RsphScheme::remove(description->fluids, &fluid_);
    RsphScheme::detach(lmp);
  }
  memory->destroy(x0);
  memory->destroy(vol0);
  memory->destroy(m0);
  memory->destroy(mom0);
  memory->destroy(kx);
  memory->destroy(kvol);
  memory->destroy(km);
  memory->destroy(kmom);
}

int FixRsphIntegrate::setmask()
{
  return FINAL_INTEGRATE | END_OF_STEP;
}

void FixRsphIntegrate::init()
{
  if (!atom->style_match("rsph"))
    error->all(FLERR, "fix rsph/integrate requires atom_style rsph (found atom_style {})",
               atom->get_style());
  if (!force->pair_match("rsph", 1, 0)) error->all(FLERR, "fix rsph/integrate requires pair_style rsph");
  pair = PairRsph::require(lmp, "fix rsph/integrate");
  if (modify->get_fix_by_style("^rsph/integrate$").size() > 1)
    error->all(FLERR, "Only one fix rsph/integrate may be defined");
  bodies = description->bodies();

  // every fluid type present in the group needs an EOS
  int missing = 0;
  const int *type = atom->type, *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if ((mask[i] & groupbit) && !fluid_.wall[type[i]] && !fluid_.eos_set[type[i]]) missing = MAX(missing, type[i]);
  int all = 0;
  MPI_Allreduce(&missing, &all, 1, MPI_INT, MPI_MAX, world);
  if (all)
    error->all(FLERR,
               "fix rsph/integrate: atom type {} has no EOS: add 'eos {} rho0 c0 gamma p0' or "
               "declare it 'wall {}'",
               all, all, all);
}

bool FixRsphIntegrate::integrated(int i) const
{
  return (atom->mask[i] & groupbit) && !fluid_.wall[atom->type[i]] && !(pair && pair->is_passive(i));
}

// passive particles of the refinement only move, with their interpolated velocity
bool FixRsphIntegrate::advected(int i) const
{
  return pair && pair->is_passive(i) && (atom->mask[i] & groupbit) && !fluid_.wall[atom->type[i]];
}

void FixRsphIntegrate::setup(int /*vflag*/)
{
  // m = rho V where the mass is not set yet (create_atoms + set), then rho = m/V
  double *rho = atom->rho, *vol = atom->vfrac, *m = atom->rmass;
  // the first fluid atom without a positive density (1) or volume (2), or whose volume does
  // not fit its spacing (4)
  tagint badtag = MAXTAGINT;
  // and the first (and count) with a density other than m/V: sph/rho or volume set after the
  // mass was fixed by a run or a data file, which m/V overwrites
  tagint resettag = MAXTAGINT;
  double resetbuf[2] = {0.0, 0.0};    // rho, m/V
  bigint nreset = 0;
  double badbuf[4] = {0.0, 0.0, 0.0, 0.0};    // what, value, m/V, type
  auto bad = [&](int i, int what, double val) {
    if (atom->tag[i] >= badtag) return;
    badtag = atom->tag[i];
    badbuf[0] = what, badbuf[1] = val, badbuf[2] = vol[i] > 0.0 ? m[i] / vol[i] : 0.0;
    badbuf[3] = atom->type[i];
  };
  for (int i = 0; i < atom->nlocal; i++) {
    // walls get m = rho V too (unused, but consistent with data files)
    if (!integrated(i)) {
      if ((atom->mask[i] & groupbit) && m[i] <= 0.0) m[i] = rho[i] * vol[i];
      continue;
    }
    if (!(std::isfinite(vol[i]) && vol[i] > 0.0)) {
      bad(i, 2, vol[i]);
      continue;
    }
    if (m[i] <= 0.0) {
      if (!(std::isfinite(rho[i]) && rho[i] > 0.0)) {
        bad(i, 1, rho[i]);
        continue;
      }
      m[i] = rho[i] * vol[i];
    } else if (std::fabs(rho[i] - m[i] / vol[i]) > 1e-9 * std::fabs(m[i] / vol[i])) {
      nreset++;
      if (atom->tag[i] < resettag) resettag = atom->tag[i], resetbuf[0] = rho[i], resetbuf[1] = m[i] / vol[i];
    }
    rho[i] = m[i] / vol[i];
    // the volume must fit the spacing of pair_coeff: a volume typo otherwise makes every
    // kernel sum wrong (lambda ~ 0: all free surface) and fails nowhere
    const double side = pow(vol[i], 1.0 / domain->dimension) / pair->dx[atom->type[i]][atom->type[i]];
    if (side < 0.5 || side > 2.0) bad(i, 4, vol[i]);
  }
  tagint first = MAXTAGINT;
  MPI_Allreduce(&badtag, &first, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  if (first != MAXTAGINT) {
    double all[4];
    if (badtag != first) badbuf[0] = badbuf[1] = badbuf[2] = badbuf[3] = 0.0;
    MPI_Allreduce(badbuf, all, 4, MPI_DOUBLE, MPI_SUM, world);
    const int what = (int) all[0];
    if (what == 1)
      error->all(FLERR,
                 "fix rsph/integrate: atom {} has density {}: the density of a fluid particle must "
                 "be finite and > 0: give it 'set ... sph/rho RHO' with RHO > 0 (or a data file) before the run",
                 first, all[1]);
    if (what == 2)
      error->all(FLERR,
                 "fix rsph/integrate: atom {} has volume {}: the volume of a fluid particle must be "
                 "finite and > 0: give it 'set ... volume V' with V > 0 (or a data file) before the run",
                 first, all[1]);
    if (what == 4) {
      const int tt = (int) all[3];
      const double d = pair->dx[tt][tt];
      error->all(FLERR,
                 "fix rsph/integrate: atom {} has volume {} but pair_coeff gives its type {} the "
                 "spacing dx = {} (volume dx^{} = {}): the volume must be about dx^{} ('set ... "
                 "volume'), or pair_coeff dx the particle spacing",
                 first, all[1], tt, d, domain->dimension, pow(d, domain->dimension),
                 domain->dimension);
    }
  }
  bigint nall = 0;
  MPI_Allreduce(&nreset, &nall, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nall) {    // a warning: a run may set them on purpose and rely on m/V (as before)
    tagint t;
    MPI_Allreduce(&resettag, &t, 1, MPI_LMP_TAGINT, MPI_MIN, world);
    double all[2];
    if (resettag != t) resetbuf[0] = resetbuf[1] = 0.0;
    MPI_Allreduce(resetbuf, all, 2, MPI_DOUBLE, MPI_SUM, world);
    if (comm->me == 0)
      error->warning(FLERR,
                     "fix rsph/integrate: atom {} has density {} but mass/volume {} ({} fluid atoms "
                     "differ): the mass is the integrated quantity, fixed by an earlier run or the "
                     "data file, so the density is reset to m/V; to change the density set the "
                     "mass too ('set ... mass M', M = rho V)",
                     t, all[0], all[1], nall);
  }
  check_state(true);
  const double limit = cfl_limit_dt();
  if (adaptive) {
    set_timestep(limit);
  } else if (update->dt > limit * (1.0 + 1e-12)) {
    error->all(FLERR,
               "fix rsph/integrate: timestep {:.6g} is above the acoustic CFL limit {:.6g} "
               "(cfl {} * R/(c+|v|)): use 'timestep {:.6g}' or smaller, or 'dt adaptive'",
               update->dt, limit, cfl, limit);
  }
  grow(atom->nlocal);    // the stage arrays now, so that the run's memory count has them
}

// the CFL step, and with state_good the fast state check (see state_ok) in the same pass over
// the particles and the same reduction: one loop and one collective per step for both
double FixRsphIntegrate::cfl_limit_dt(bool *state_good)
{
  double dtmin = 1e300, z = 0.0, pmin = 1.0;
  const int *type = atom->type;
  double **v = atom->v, *rho = atom->rho;
  double **cut = force->pair->cutsq;
  for (int i = 0; i < atom->nlocal; i++) {
    if (state_good) state_terms(i, z, pmin);
    if (!integrated(i)) continue;
    const int t = type[i];
    const double R = sqrt(cut[t][t]);
    const double c = fluid_.eos[t].sound_speed(rho[i]);
    const double vv = sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    dtmin = MIN(dtmin, cfl * R / (c + vv));
  }
  double in[2] = {dtmin, (z == 0.0 && pmin > 0.0) ? 1.0 : 0.0}, all[2];
  MPI_Allreduce(in, all, 2, MPI_DOUBLE, MPI_MIN, world);
  last_dt_limit = all[0];
  if (state_good) *state_good = all[1] > 0.5;
  return all[0];
}

// fast pass: a sum of 0*value is NaN exactly where a value is NaN or infinite (a plain,
// branch-light loop); the densities, volumes and masses of the fluid must stay > 0. The terms
// of atom i, added to z and pmin (the state is good where z == 0 and pmin > 0)
void FixRsphIntegrate::state_terms(int i, double &z, double &pmin) const
{
  if (!(atom->mask[i] & groupbit)) return;
  const double *x = atom->x[i], *v = atom->v[i];
  z += 0.0 * (x[0] + x[1] + x[2]) + 0.0 * (v[0] + v[1] + v[2]);
  if (fluid_.wall[atom->type[i]]) return;
  const double rho = atom->rho[i], vol = atom->vfrac[i], m = atom->rmass[i];
  z += 0.0 * (rho + vol + m);
  pmin = MIN(pmin, MIN(rho, MIN(vol, m)));
}

bool FixRsphIntegrate::state_ok() const
{
  double z = 0.0, pmin = 1.0;
  for (int i = 0; i < atom->nlocal; i++) state_terms(i, z, pmin);
  return z == 0.0 && pmin > 0.0;
}

// slow pass, only once the fast one failed somewhere: the bad atom of lowest ID
FixRsphIntegrate::BadState FixRsphIntegrate::find_bad() const
{
  const int *mask = atom->mask, *type = atom->type;
  double **x = atom->x, **v = atom->v, *rho = atom->rho, *vol = atom->vfrac, *m = atom->rmass;
  tagint mine = MAXTAGINT;
  int field = 0;
  double value = 0.0;
  bigint count = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    int f = 0;
    double val = 0.0;
    for (int a = 0; a < 3 && !f; a++) {
      if (!std::isfinite(x[i][a])) f = F_X, val = x[i][a];
      else if (!std::isfinite(v[i][a])) f = F_V, val = v[i][a];
    }
    if (!f && !fluid_.wall[type[i]]) {
      if (!(std::isfinite(rho[i]) && rho[i] > 0.0)) f = F_RHO, val = rho[i];
      else if (!(std::isfinite(vol[i]) && vol[i] > 0.0)) f = F_VOL, val = vol[i];
      else if (!(std::isfinite(m[i]) && m[i] > 0.0)) f = F_MASS, val = m[i];
    }
    if (!f) continue;
    count++;
    if (atom->tag[i] < mine) mine = atom->tag[i], field = f, value = val;
  }
  BadState b;
  MPI_Allreduce(&mine, &b.tag, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  MPI_Allreduce(&count, &b.count, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  double buf[2] = {0.0, 0.0}, all[2];
  if (b.tag != MAXTAGINT && mine == b.tag) buf[0] = field, buf[1] = value;
  MPI_Allreduce(buf, all, 2, MPI_DOUBLE, MPI_SUM, world);
  b.field = (int) all[0];
  b.value = all[1];
  return b;
}

// the closest pair with a fluid particle closer than CLOSE spacings (the pair style's list:
// owned and ghost positions as the list saw them); a = b = 0 if none
void FixRsphIntegrate::close_pair(tagint &a, tagint &b, double &r_dx) const
{
  double best = CLOSE;
  tagint ta = 0, tb = 0;
  NeighList *list = force->pair->list;
  const int *type = atom->type;
  double **x = atom->x;
  if (list && pair)
    for (int ii = 0; ii < list->inum; ii++) {
      const int i = list->ilist[ii];
      const int *jl = list->firstneigh[i];
      for (int jj = 0; jj < list->numneigh[i]; jj++) {
        const int j = jl[jj] & NEIGHMASK;
        if (fluid_.wall[type[i]] && fluid_.wall[type[j]]) continue;
        double r2 = 0.0;
        for (int c = 0; c < 3; c++) r2 += (x[i][c] - x[j][c]) * (x[i][c] - x[j][c]);
        const double r = sqrt(r2) / pair->dx[type[i]][type[j]];
        const tagint lo = MIN(atom->tag[i], atom->tag[j]), hi = MAX(atom->tag[i], atom->tag[j]);
        if (r < best || (r == best && r < CLOSE && (lo < ta || (lo == ta && hi < tb))))
          best = r, ta = lo, tb = hi;
      }
    }
  // the closest pair over all ranks: its distance, then its IDs from a rank that has it
  double all;
  MPI_Allreduce(&best, &all, 1, MPI_DOUBLE, MPI_MIN, world);
  r_dx = all;
  a = b = 0;
  if (all >= CLOSE) return;
  // of the pairs at that distance (a duplicated region has many at 0) the one of lowest first ID
  tagint mine = best == all ? ta : MAXTAGINT;
  MPI_Allreduce(&mine, &a, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  mine = (best == all && ta == a) ? tb : MAXTAGINT;
  MPI_Allreduce(&mine, &b, 1, MPI_LMP_TAGINT, MPI_MIN, world);
}

/* a non-finite field or a non-positive density, volume or mass stops the run; in a run the
   state of the start of the step (finite: it was checked then) is restored and written to a
   restart file first, so that nothing done up to there is lost */
void FixRsphIntegrate::check_state(bool at_setup)
{
  int bad = state_ok() ? 0 : 1, any = 0;
  MPI_Allreduce(&bad, &any, 1, MPI_INT, MPI_MAX, world);
  if (!any) {
    if (!at_setup) return;
    tagint a, b;
    double r;
    close_pair(a, b, r);
    if (a)
      error->all(FLERR,
                 "fix rsph/integrate: atoms {} and {} are at the same point ({:.3g} spacings "
                 "apart): two particles at one point make NaN of every field (0/0 direction): "
                 "remove one of them (e.g. 'delete_atoms overlap')",
                 a, b, r);
    return;
  }
  BadState s = find_bad();
  if (s.tag == MAXTAGINT) return;    // the fast sum overflowed on finite values: nothing is bad
  const std::string what = fmt::format("atom {} has {} = {}{}", s.tag, field_name[s.field], s.value,
                                       s.count > 1 ? fmt::format(" ({} atoms have a bad value)", s.count)
                                                   : std::string());
  if (at_setup) {
    tagint a, b;
    double r;
    close_pair(a, b, r);
    error->all(FLERR,
               "fix rsph/integrate: before the run (step {}) {}{}: every particle needs a finite "
               "position and velocity, every fluid particle a finite density, volume and mass > 0",
               update->ntimestep, what,
               a ? fmt::format("; atoms {} and {} are at the same point", a, b) : std::string());
  }

  // back to the start of the step: all positions (walls too), the fluid's state, the bodies
  double **x = atom->x, **v = atom->v, *m = atom->rmass, *vol = atom->vfrac;
  for (int i = 0; i < atom->nlocal; i++) {
    for (int c = 0; c < 3; c++) x[i][c] = x0[i][c];
    if (!integrated(i)) continue;
    vol[i] = vol0[i];
    m[i] = m0[i];
    for (int c = 0; c < 3; c++) v[i][c] = mom0[i][c] / m[i];
    update_primitives(i);
  }
  for (auto body : bodies) body->place(0.0);
  comm->forward_comm();
  tagint a, b;
  double r;
  close_pair(a, b, r);
  const std::string pairnote = a ? fmt::format("; at the step before atoms {} and {} were at the "
                                               "same point ({:.3g} spacings apart): remove one "
                                               "of them", a, b, r)
                                 : std::string();
  std::string saved = "no restart file written ('failrestart none')";
  if (!failfile.empty()) {
    bad = state_ok() ? 0 : 1;
    MPI_Allreduce(&bad, &any, 1, MPI_INT, MPI_MAX, world);
    if (any) {
      saved = "no restart file written: the state at the start of the step was bad already "
              "(changed between steps by another command or fix)";
    } else {
      update->ntimestep--;
      std::string file = failfile;
      const std::size_t star = file.find('*');
      if (star != std::string::npos) file.replace(star, 1, fmt::format("{}", update->ntimestep));
      WriteRestart wr(lmp);
      wr.multiproc_options(0, 0, nullptr);
      wr.write(file);
      saved = fmt::format("wrote restart file {} with the state of step {}, the last one with "
                          "every field finite (read_restart it to go on, e.g. with a smaller cfl)",
                          file, update->ntimestep);
      update->ntimestep++;
    }
  }
  error->all(FLERR, "fix rsph/integrate: at step {} {}{}; {}", update->ntimestep, what, pairnote,
             saved);
}

// doubles per atom that grow() makes: for x, V, m and m v (3 + 1 + 1 + 3) the stage copy and the
// rate sum
static constexpr int STAGE_DOUBLES = 2 * (3 + 1 + 1 + 3);

void FixRsphIntegrate::grow(int n)
{
  if (n <= nmax) return;
  nmax = atom->nmax;
  memory->grow(x0, nmax, 3, "rsph/integrate:x0");
  memory->grow(vol0, nmax, "rsph/integrate:vol0");
  memory->grow(m0, nmax, "rsph/integrate:m0");
  memory->grow(mom0, nmax, 3, "rsph/integrate:mom0");
  memory->grow(kx, nmax, 3, "rsph/integrate:kx");
  memory->grow(kvol, nmax, "rsph/integrate:kvol");
  memory->grow(km, nmax, "rsph/integrate:km");
  memory->grow(kmom, nmax, 3, "rsph/integrate:kmom");
}

// the arrays of grow(), owned and ghost rows
double FixRsphIntegrate::memory_usage()
{
  return (double) nmax * STAGE_DOUBLES * sizeof(double);
}

// ksum += w * (current rates)
void FixRsphIntegrate::accumulate(double w)
{
  double **f = atom->f, **vest = atom->vest, *m = atom->rmass;
  double *dm = atom->drho, *dvol = atom->desph;
  for (int i = 0; i < atom->nlocal; i++) {
    if (advected(i))
      for (int a = 0; a < 3; a++) kx[i][a] += w * vest[i][a];
    if (!integrated(i)) continue;
    for (int a = 0; a < 3; a++) {
      kx[i][a] += w * vest[i][a];
      kmom[i][a] += w * (f[i][a] + m[i] * fluid_.gravity[a]);
    }
    kvol[i] += w * dvol[i];
    km[i] += w * dm[i];
  }
}

// y = y_n + a dt (current rates)
void FixRsphIntegrate::set_stage(double a)
{
  const double h = a * update->dt;
  double **x = atom->x, **f = atom->f, **vest = atom->vest, **v = atom->v;
  double *m = atom->rmass, *vol = atom->vfrac, *dm = atom->drho, *dvol = atom->desph;
  for (int i = 0; i < atom->nlocal; i++) {
    if (advected(i))
      for (int c = 0; c < 3; c++) x[i][c] = x0[i][c] + h * vest[i][c];
    if (!integrated(i)) continue;
    double mom[3];
    for (int c = 0; c < 3; c++) mom[c] = mom0[i][c] + h * (f[i][c] + m[i] * fluid_.gravity[c]);
    for (int c = 0; c < 3; c++) x[i][c] = x0[i][c] + h * vest[i][c];
    vol[i] = vol0[i] + h * dvol[i];
    m[i] = m0[i] + h * dm[i];
    for (int c = 0; c < 3; c++) v[i][c] = mom[c] / m[i];
    update_primitives(i);
  }
}

void FixRsphIntegrate::update_primitives(int i)
{
  atom->rho[i] = atom->rmass[i] / atom->vfrac[i];
}

// the later stages' force evaluations are booked to LAMMPS's Pair and Comm timers, as the
// first one is by the integrator, not to Modify (where the fix that makes them runs)
void FixRsphIntegrate::stage_force()
{
  timer->stamp(Timer::MODIFY);
  comm->forward_comm();    // ghosts: x, v, rho, V, v0
  timer->stamp(Timer::COMM);
  const int nall = force->newton ? atom->nlocal + atom->nghost : atom->nlocal;
  memset(&atom->f[0][0], 0, sizeof(double) * 3 * nall);
  memset(atom->drho, 0, sizeof(double) * nall);
  memset(atom->desph, 0, sizeof(double) * nall);
  force->pair->compute(0, 0);
  timer->stamp(Timer::PAIR);
  if (force->newton) {
    comm->reverse_comm();
    timer->stamp(Timer::COMM);
  }
}

void FixRsphIntegrate::final_integrate()
{
  const int nlocal = atom->nlocal;
  grow(nlocal);
  double **x = atom->x, **v = atom->v;
  double *m = atom->rmass, *vol = atom->vfrac;
  for (int i = 0; i < nlocal; i++) {
    for (int c = 0; c < 3; c++) {
      x0[i][c] = x[i][c];
      mom0[i][c] = m[i] * v[i][c];
      kx[i][c] = kmom[i][c] = 0.0;
    }
    vol0[i] = vol[i];
    m0[i] = m[i];
    kvol[i] = km[i] = 0.0;
  }

  static const double a_rk2[] = {1.0}, b_rk2[] = {0.5, 0.5};
  static const double a_rk4[] = {0.5, 0.5, 1.0}, b_rk4[] = {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6};
  static const double b_eul[] = {1.0};
  const double *a = nullptr, *b = b_eul;
  int nstage = 1;
  if (scheme == RK2) a = a_rk2, b = b_rk2, nstage = 2;
  if (scheme == RK4) a = a_rk4, b = b_rk4, nstage = 4;

  for (auto body : bodies) body->begin_step();
  accumulate(b[0]);    // k1: LAMMPS's own force evaluation at y_n
  for (int s = 1; s < nstage; s++) {
    set_stage(a[s - 1]);
    for (auto body : bodies) body->place(a[s - 1] * update->dt);
    stage_force();
    accumulate(b[s]);
  }

  const double dt = update->dt;
  for (int i = 0; i < nlocal; i++) {
    if (advected(i))
      for (int c = 0; c < 3; c++) x[i][c] = x0[i][c] + dt * kx[i][c];
    if (!integrated(i)) continue;
    for (int c = 0; c < 3; c++) x[i][c] = x0[i][c] + dt * kx[i][c];
    vol[i] = vol0[i] + dt * kvol[i];
    m[i] = m0[i] + dt * km[i];
    for (int c = 0; c < 3; c++) v[i][c] = (mom0[i][c] + dt * kmom[i][c]) / m[i];
    update_primitives(i);
  }
  for (auto body : bodies) body->place(dt);
}

void FixRsphIntegrate::end_of_step()
{
  bool good = true;
  const double limit = cfl_limit_dt(&good);
  if (!good) check_state(false);    // stops the run (after a restart file)
  if (wallcheck && update->ntimestep % wallcheck == 0) {
    past_walls = pair->count_past_walls();
    if (past_walls != past_warned && past_walls > 0 && comm->me == 0)
      error->warning(FLERR, "fix rsph/integrate: at step {} {} fluid particles are more than a "
                     "quarter spacing past a wall's face (inside the wall)", update->ntimestep,
                     past_walls);
    past_warned = past_walls;
  }
  if (!adaptive) {
    if (update->dt > limit * (1.0 + 1e-12))
      error->all(FLERR,
                 "fix rsph/integrate: at step {} the timestep {:.6g} exceeds the acoustic CFL limit "
                 "{:.6g}: lower 'timestep' or use 'dt adaptive'",
                 update->ntimestep, update->dt, limit);
    return;
  }
  set_timestep(limit);
}

// the CFL step (bounded by dtmax), told to every class that depends on dt, as fix dt/reset does
void FixRsphIntegrate::set_timestep(double limit)
{
  double dt = limit;
  if (dtmax > 0.0) dt = MIN(dt, dtmax);
  if (dt == update->dt) return;
  update->update_time();
  update->dt = dt;
  update->dt_default = 0;
  if (force->pair) force->pair->reset_dt();
  for (auto &ifix : modify->get_fix_list()) ifix->reset_dt();
  output->reset_dt();
}

double FixRsphIntegrate::compute_scalar()
{
  return last_dt_limit;
}

// 1: total mass of the integrated particles, 2-4: their total momentum, 5: the fluid
// particles past a wall's face at the latest check
double FixRsphIntegrate::compute_vector(int n)
{
  if (n == 4) return (double) past_walls;
  double local = 0.0;
  double *m = atom->rmass;
  double **v = atom->v;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!integrated(i)) continue;
    local += (n == 0) ? m[i] : m[i] * v[i][n - 1];
  }
  double all = 0.0;
  MPI_Allreduce(&local, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}
