/* ----------------------------------------------------------------------
   riemannsph: fix rsph/shift (see fix_rsph_shift.h)
------------------------------------------------------------------------- */

#include "fix_rsph_shift.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "rsph_scheme.h"
#include "rsph_wall_normal.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* fix ID group rsph/shift [mach M | uref U] [cap C] [surface L1] [near L2] */
FixRsphShift::FixRsphShift(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), mach(0.1), uref(-1.0), cap(0.25), lam_surface(0.55), lam_near(0.9),
    fluid(nullptr), maxshift(0.0)
{
  scalar_flag = 1;
  global_freq = 1;
  extscalar = 0;
  int iarg = 3;
  while (iarg < narg) {
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, std::string("fix rsph/shift ") + arg[iarg], error);
    const double val = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (strcmp(arg[iarg], "mach") == 0) mach = val;    // uref, if given, still wins
    else if (strcmp(arg[iarg], "uref") == 0) uref = val;
    else if (strcmp(arg[iarg], "cap") == 0) cap = val;
    else if (strcmp(arg[iarg], "surface") == 0) lam_surface = val;
    else if (strcmp(arg[iarg], "near") == 0) lam_near = val;
    else
      error->all(FLERR, "fix rsph/shift: unknown keyword '{}' (known: mach, uref, cap, surface, near)",
                 arg[iarg]);
    if (val < 0.0) error->all(FLERR, "fix rsph/shift: {} must be >= 0, got {}", arg[iarg], val);
    iarg += 2;
  }
  if (lam_near < lam_surface)
    error->all(FLERR, "fix rsph/shift: near ({}) must not be below surface ({})", lam_near,
               lam_surface);
  // pair rsph calls transport_velocity() between its passes through the scheme's description
  description = &RsphScheme::attach(lmp);
  RsphScheme::add(description->transports, this);
}

FixRsphShift::~FixRsphShift()
{
  if (!description) return;
  RsphScheme::remove(description->transports, this);
  RsphScheme::detach(lmp);
}

int FixRsphShift::setmask()
{
  return 0;    // no per-step hook: pair rsph calls transport_velocity() inside each force evaluation
}

void FixRsphShift::init()
{
  if (!force->pair_match("rsph", 1, 0)) error->all(FLERR, "fix rsph/shift requires pair_style rsph");
  fluid = &description->fluid("fix rsph/shift");
  // only fluid particles are shifted: a wall particle, or one that fix rsph/integrate does not
  // move, in the group is a mistake in the group (the loop would skip it silently)
  tagint bad[2] = {MAXTAGINT, MAXTAGINT}, all[2];    // first wall atom, first not integrated
  const int *mask = atom->mask, *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (fluid->is_wall(type[i])) bad[0] = MIN(bad[0], atom->tag[i]);
    else if (!(mask[i] & fluid->groupbit)) bad[1] = MIN(bad[1], atom->tag[i]);
  }
  MPI_Allreduce(bad, all, 2, MPI_LMP_TAGINT, MPI_MIN, world);
  if (all[0] != MAXTAGINT)
    error->all(FLERR,
               "fix rsph/shift: group {} holds wall particles (atom {}, of a type given to 'wall' "
               "in fix rsph/integrate): shift only the fluid, e.g. 'group water type 1' and "
               "'fix ID water rsph/shift'",
               group->names[igroup], all[0]);
  if (all[1] != MAXTAGINT)
    error->all(FLERR,
               "fix rsph/shift: group {} holds atom {}, which is not in the group of fix "
               "rsph/integrate ({}) and does not move: shift only particles that fix "
               "rsph/integrate integrates",
               group->names[igroup], all[1], group->names[fluid->igroup]);
}

void FixRsphShift::transport_velocity(const RsphPass1 &p1)
{
  const int dim = domain->dimension;
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask, *type = atom->type;
  double **v = atom->v, **vest = atom->vest;
  const double *lambda = p1.lambda;
  const double *const *gradc = p1.gradc, *const *normal = p1.normal;
  maxshift = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const int t = type[i];
    // no shifting of the passive particles, nor next to them: the mass flux that shifting
    // drives into a passive particle would be lost (it takes its state by interpolation)
    if (fluid->is_wall(t) || p1.is_passive(i) || p1.nearpassive[i]) continue;
    const double lam = lambda[i];
    if (lam < lam_surface) continue;
    const double R = p1.support * p1.dx[t][t];
    const double U = uref >= 0.0 ? uref : mach * fluid->eos_of(t).c0;
    double dv[3] = {0.0, 0.0, 0.0};
    for (int a = 0; a < dim; a++) dv[a] = -U * R * gradc[i][a];
    if (lam < lam_near) {    // near the surface: tangential shifting only
      double dn = 0.0;
      for (int a = 0; a < dim; a++) dn += dv[a] * normal[i][a];
      for (int a = 0; a < dim; a++) dv[a] -= dn * normal[i][a];
    }
    // never towards a wall: the wall Riemann problem stops v at a wall, not the shift
    if (p1.faces) p1.faces[i].keep_out(dv);
    double s2 = 0.0, v2 = 0.0;
    for (int a = 0; a < dim; a++) s2 += dv[a] * dv[a], v2 += v[i][a] * v[i][a];
    const double smax = cap * sqrt(v2);
    double s = sqrt(s2);
    if (s > smax) {
      const double k = smax / s;
      for (int a = 0; a < dim; a++) dv[a] *= k;
      s = smax;
    }
    for (int a = 0; a < dim; a++) vest[i][a] += dv[a];
    if (s > maxshift) maxshift = s;
  }
}

double FixRsphShift::compute_scalar()
{
  double all = 0.0;
  MPI_Allreduce(&maxshift, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  return all;
}
