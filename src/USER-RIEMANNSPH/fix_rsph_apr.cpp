/* ----------------------------------------------------------------------
   riemannsph: fix rsph/apr (see fix_rsph_apr.h)
------------------------------------------------------------------------- */

#include "fix_rsph_apr.h"

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "math_const.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include "rsph_kernel.h"
#include "rsph_scheme.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using MathConst::MY_PI;
using RiemannSPH::wendland_w_normed;

/* fix ID group rsph/apr types T0 T1 ... TL [every N] [buffer F]
       box L xlo xhi ylo yhi [zlo zhi] [angle A] [vel vx vy vz | body BODYID]   (one per level 1..L)
   with angle A the limits are along the axes turned by A degrees about z (a pitched plate's) */
FixRsphApr::FixRsphApr(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), every(10), buffer_factor(1.0), nlevel(0), count_split(0),
    count_delete(0)
{
  dim = domain->dimension;
  std::vector<char> given;    // which box levels the command gave
  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "types") {
      iarg++;
      while (iarg < narg && utils::is_integer(arg[iarg])) {
        const int t = utils::inumeric(FLERR, arg[iarg], false, lmp);
        if (t < 1 || t > atom->ntypes)
          error->all(FLERR, "fix rsph/apr: atom type {} does not exist (1..{})", t, atom->ntypes);
        types.push_back(t);
        iarg++;
      }
    } else if (key == "every") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix rsph/apr every", error);
      every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (every < 1) error->all(FLERR, "fix rsph/apr: every must be >= 1, got {}", every);
      iarg += 2;
    } else if (key == "buffer") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix rsph/apr buffer", error);
      buffer_factor = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (buffer_factor < 1.0)
        error->all(FLERR, "fix rsph/apr: buffer must be >= 1 (kernel radii of the coarser level), got {}",
                   buffer_factor);
      iarg += 2;
    } else if (key == "box") {
      const int nb = 2 * dim;
      if (iarg + 2 + nb > narg)
        utils::missing_cmd_args(FLERR, "fix rsph/apr box", error);
      const int l = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (l < 1) error->all(FLERR, "fix rsph/apr: box levels start at 1 (level 0 is everywhere), got {}", l);
      if ((int) boxes.size() <= l) boxes.resize(l + 1), given.resize(l + 1, 0);
      given[l] = 1;
      Box &b = boxes[l];
      b.bodyid.clear();
      b.body = nullptr;
      for (int a = 0; a < 3; a++) b.lo[a] = -1e300, b.hi[a] = 1e300, b.vel[a] = 0.0;
      for (int a = 0; a < dim; a++) {
        b.lo[a] = utils::numeric(FLERR, arg[iarg + 2 + 2 * a], false, lmp);
        b.hi[a] = utils::numeric(FLERR, arg[iarg + 3 + 2 * a], false, lmp);
        if (b.hi[a] <= b.lo[a])
          error->all(FLERR, "fix rsph/apr: box {} has hi <= lo along axis {}", l, a);
      }
      iarg += 2 + nb;
      b.angle = 0.0;
      bool moves = false;
      // optional, in any order: angle A, vel vx vy vz | body BODYID
      while (iarg < narg) {
        if (strcmp(arg[iarg], "angle") == 0) {
          if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix rsph/apr box angle", error);
          const double deg = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
          if (fabs(deg) > 90.0)
            error->all(FLERR, "fix rsph/apr: box {} angle must be within [-90, 90] degrees, got {}", l,
                       deg);
          b.angle = deg * MY_PI / 180.0;
          iarg += 2;
        } else if (strcmp(arg[iarg], "vel") == 0 || strcmp(arg[iarg], "body") == 0) {
          if (moves) error->all(FLERR, "fix rsph/apr: box {} takes one of vel and body, once", l);
          moves = true;
          const bool vel = strcmp(arg[iarg], "vel") == 0;
          if (iarg + (vel ? 4 : 2) > narg)
            utils::missing_cmd_args(FLERR, std::string("fix rsph/apr box ") + arg[iarg], error);
          if (vel)
            for (int a = 0; a < 3; a++) b.vel[a] = utils::numeric(FLERR, arg[iarg + 1 + a], false, lmp);
          else
            b.bodyid = arg[iarg + 1];
          iarg += vel ? 4 : 2;
        } else
          break;
      }
      b.ca = cos(b.angle);
      b.sa = sin(b.angle);
    } else
      error->all(FLERR, "fix rsph/apr: unknown keyword '{}' (known: types, every, buffer, box)",
                 key);
  }
  nlevel = (int) types.size();
  if (nlevel < 2)
    error->all(FLERR, "fix rsph/apr needs 'types T0 T1 ...': one atom type per level, at least 2");
  if ((int) boxes.size() != nlevel)
    error->all(FLERR, "fix rsph/apr: {} levels need boxes 1..{}, got {} box(es)", nlevel, nlevel - 1,
               (int) boxes.size() - 1);
  for (int l = 1; l < nlevel; l++)
    if (!given[l]) error->all(FLERR, "fix rsph/apr: {} levels need boxes 1..{}, box {} is missing", nlevel,
                              nlevel - 1, l);
  level.assign(atom->ntypes + 1, -1);
  for (int l = 0; l < nlevel; l++) {
    if (level[types[l]] >= 0)
      error->all(FLERR, "fix rsph/apr: atom type {} is given for two levels", types[l]);
    level[types[l]] = l;
  }
  census.assign(2 * nlevel, 0);

  vector_flag = 1;
  size_vector = 2 + 2 * nlevel;
  global_freq = 1;
  extvector = 0;
  force_reneighbor = 1;
  next_reneighbor = -1;
  comm_forward = 7;    // rho, v, vest of the passive particles
  comm_reverse = 5;    // their Shepard sums
  // pair rsph and the other styles read the levels and the per-atom flags in the scheme's description
  description = &RsphScheme::attach(lmp);
  RsphScheme::add(description->refinements, this);
}

FixRsphApr::~FixRsphApr()
{
  if (description) {
    RsphScheme::remove(description->refinements, this);
    RsphScheme::detach(lmp);
  }
  if (modify->get_fix_by_id(id_prop)) modify->delete_fix(id_prop);
}

// the per-atom state: a fix property/atom, so it migrates, has ghosts and goes to restarts
void FixRsphApr::post_constructor()
{
  id_prop = std::string(id) + "_RSPH_APR";
  modify->add_fix(id_prop + " all property/atom i_rsph_apr ghost yes");
}

int FixRsphApr::setmask()
{
  return FixConst::PRE_EXCHANGE;
}

void FixRsphApr::init()
{
  int fl, cols;
  iflag = atom->find_custom("rsph_apr", fl, cols);
  if (iflag < 0 || fl != 0 || cols != 0)
    error->all(FLERR, "fix rsph/apr: its per-atom property i_rsph_apr is missing");
  // Neighbor::init sets its build count back to 0 at every run: a count kept from the last
  // run could match again (run 0, then run N) and keep its pair list of the old atom order
  mix_built = -1;
  // the spacings and the kernel support of pair rsph, in the scheme's description since its init
  if (!force->pair_match("rsph", 1, 0) || !description->spacing)
    error->all(FLERR, "fix rsph/apr requires pair_style rsph");
  const double *const *pdx = description->spacing;
  const double support = description->support;
  fluid = &description->fluid("fix rsph/apr");
  dxl.assign(nlevel, 0.0);
  for (int l = 0; l < nlevel; l++) {
    const int t = types[l];
    if (fluid->is_wall(t)) error->all(FLERR, "fix rsph/apr: type {} is a wall type", t);
    if (!fluid->has_eos(t))
      error->all(FLERR, "fix rsph/apr: level {} (type {}) has no EOS: add 'eos {} rho0 c0 gamma p0' to "
                 "fix rsph/integrate", l, t, t);
    dxl[l] = pdx[t][t];
    if (dxl[l] <= 0.0) error->all(FLERR, "fix rsph/apr: type {} has no pair_coeff spacing", t);
    if (l > 0 && fabs(dxl[l - 1] - 2.0 * dxl[l]) > 1e-9 * dxl[l - 1])
      error->all(FLERR, "fix rsph/apr: the spacing of level {} (type {}: {}) must be half that of level "
                 "{} (type {}: {})", l, t, dxl[l], l - 1, types[l - 1], dxl[l - 1]);
  }
  for (int l = 1; l < nlevel; l++) {
    Box &b = boxes[l];
    b.buffer = buffer_factor * support * dxl[l - 1] + support * dxl[l];
    b.body = nullptr;
    if (!b.bodyid.empty()) {
      b.body = dynamic_cast<RsphBody *>(modify->get_fix_by_id(b.bodyid));
      if (!b.body)
        error->all(FLERR, "fix rsph/apr: box {} rides on '{}', which is not a fix rsph/body", l,
                   b.bodyid);
    }
  }
  // nesting: box l plus buffer plus a coarse kernel radius inside box l-1 (boxes that move alike)
  for (int l = 2; l < nlevel; l++) {
    const Box &b = boxes[l], &c = boxes[l - 1];
    if (b.bodyid != c.bodyid) continue;
    bool same = true;
    for (int a = 0; a < 3; a++) same = same && b.vel[a] == c.vel[a];
    if (!same) continue;
    const double m = b.buffer + support * dxl[l - 1];
    if (b.angle == c.angle) {
      for (int a = 0; a < dim; a++)
        if (b.lo[a] - m < c.lo[a] || b.hi[a] + m > c.hi[a])
          error->all(FLERR, "fix rsph/apr: box {} with its buffer and a level-{} kernel radius ({:.6g}) "
                     "must lie inside box {} (axis {})", l, l - 1, m, l - 1, a);
      continue;
    }
    // turned against each other: every corner of box l grown by m inside box l-1 (both convex)
    const double zero[3] = {0.0, 0.0, 0.0};
    for (int k = 0; k < (1 << dim); k++) {
      double cr[3] = {0.0, 0.0, 0.0}, xw[3], xc[3];
      for (int a = 0; a < dim; a++) cr[a] = (k >> a) & 1 ? b.hi[a] + m : b.lo[a] - m;
      xw[0] = b.ca * cr[0] - b.sa * cr[1];    // box l's axes -> world
      xw[1] = b.sa * cr[0] + b.ca * cr[1];
      xw[2] = cr[2];
      to_box_axes(l - 1, xw, zero, xc);
      for (int a = 0; a < dim; a++)
        if (xc[a] < c.lo[a] || xc[a] > c.hi[a])
          error->all(FLERR, "fix rsph/apr: a corner of box {} (angle {:.6g}), with its buffer and a "
                     "level-{} kernel radius ({:.6g}), lies outside box {} (angle {:.6g})",
                     l, b.angle * 180.0 / MY_PI, l - 1, m, l - 1, c.angle * 180.0 / MY_PI);
    }
  }
}

FixRsphApr::Placed FixRsphApr::placed(int l) const
{
  const Box &b = boxes[l];
  Placed p;
  for (int a = 0; a < 3; a++) p.d[a] = 0.0;
  if (b.body) b.body->displacement(p.d);
  else {
    const double t = update->atime + (update->ntimestep - update->atimestep) * update->dt;
    for (int a = 0; a < 3; a++) p.d[a] = b.vel[a] * t;
  }
  for (int a = 0; a < 3; a++) p.lo[a] = b.lo[a] + p.d[a], p.hi[a] = b.hi[a] + p.d[a];
  return p;
}

// x, less the box's displacement d, in the box's own axes (turned by its angle about z)
void FixRsphApr::to_box_axes(int l, const double *x, const double *d, double *xr) const
{
  const Box &b = boxes[l];
  const double p0 = x[0] - d[0], p1 = x[1] - d[1];
  xr[0] = b.ca * p0 + b.sa * p1;
  xr[1] = -b.sa * p0 + b.ca * p1;
  xr[2] = x[2] - d[2];
}

bool FixRsphApr::inside(const double *x, const double *lo, const double *hi, double grow) const
{
  for (int a = 0; a < dim; a++)
    if (x[a] < lo[a] - grow || x[a] >= hi[a] + grow) return false;
  return true;
}

// is x inside box l (placed at p) grown by 'grow'?
bool FixRsphApr::inside_box(int l, const double *x, const Placed &p, double grow) const
{
  const Box &b = boxes[l];
  if (b.angle == 0.0) return inside(x, p.lo, p.hi, grow);
  double xr[3];
  to_box_axes(l, x, p.d, xr);
  return inside(xr, b.lo, b.hi, grow);
}

void FixRsphApr::setup_pre_exchange()
{
  refine();
  next_reneighbor = update->ntimestep + every;
}

void FixRsphApr::pre_exchange()
{
  if (next_reneighbor != update->ntimestep) return;
  refine();
  next_reneighbor = update->ntimestep + every;
}

/* one pass over the owned particles; daughters are appended and visited
   in the same pass, so that one call refines through all the levels */
void FixRsphApr::refine()
{
  std::vector<Placed> at(nlevel);
  for (int l = 1; l < nlevel; l++) at[l] = placed(l);
  std::vector<char> del;
  int nnew = 0, ndel = 0;
  const int ndaughter = dim == 2 ? 4 : 8;

  for (int i = 0; i < atom->nlocal; i++) {
    const int l = level_of_type(atom->type[i]);
    if ((int) del.size() < atom->nlocal) del.resize(atom->nlocal + 64, 0);
    if (l < 0) continue;
    int *flag = atom->ivector[iflag];
    const double *x = atom->x[i];
    if (l > 0 && !inside_box(l, x, at[l], boxes[l].buffer)) {
      del[i] = 1;
      ndel++;
      continue;
    }
    const bool in_own = l == 0 || inside_box(l, x, at[l], 0.0);
    const bool finer = l + 1 < nlevel;
    const bool in_finer = finer && inside_box(l + 1, x, at[l + 1], 0.0);
    // mothers split a fine spacing inside the outer edge of the buffer, so that all their
    // daughters (at +-dx_fine/2) start inside it
    const bool in_finer_buf =
        finer && inside_box(l + 1, x, at[l + 1], boxes[l + 1].buffer - dxl[l + 1]);
    if (!in_own || in_finer) flag[i] |= PASSIVE;
    else flag[i] &= ~PASSIVE;
    if (!in_finer_buf) flag[i] &= ~SPLIT;
    if (!in_finer_buf || (flag[i] & SPLIT)) continue;

    // split: 2^d daughters on the finer lattice around the mother
    flag[i] |= SPLIT;
    const double q = 0.5 * dxl[l + 1];
    const double xm[3] = {x[0], x[1], x[2]};
    for (int k = 0; k < ndaughter; k++) {
      double xd[3] = {xm[0] + ((k & 1) ? q : -q), xm[1] + ((k & 2) ? q : -q), xm[2]};
      if (dim == 3) xd[2] += (k & 4) ? q : -q;
      atom->avec->create_atom(types[l + 1], xd);
      const int n = atom->nlocal - 1;
      // create_atom may grow the arrays: index afresh
      atom->mask[n] = atom->mask[i];
      atom->image[n] = atom->image[i];
      for (int a = 0; a < 3; a++) {
        atom->v[n][a] = atom->v[i][a];
        atom->vest[n][a] = atom->v[i][a];
      }
      atom->rho[n] = atom->rho[i];
      atom->vfrac[n] = atom->vfrac[i] / ndaughter;
      atom->rmass[n] = atom->rho[n] * atom->vfrac[n];
      modify->create_attribute(n);
      atom->ivector[iflag][n] = 0;
      nnew++;
    }
  }

  // delete the marked atoms (copy the last one into the hole)
  if (ndel) {
    int nlocal = atom->nlocal;
    int i = 0;
    while (i < nlocal) {
      if (del[i]) {
        atom->avec->copy(nlocal - 1, i, 1);
        del[i] = del[nlocal - 1];
        nlocal--;
      } else
        i++;
    }
    atom->nlocal = nlocal;
  }

  int counts[2] = {nnew, ndel}, all[2];
  MPI_Allreduce(counts, all, 2, MPI_INT, MPI_SUM, world);
  count_split += all[0];
  count_delete += all[1];
  bigint nl = atom->nlocal;
  MPI_Allreduce(&nl, &atom->natoms, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all[0] && atom->tag_enable) atom->tag_extend();
  if (atom->map_style != Atom::MAP_NONE) {
    atom->nghost = 0;
    atom->map_init();
    atom->map_set();
  }

  // census per level
  std::vector<bigint> loc(2 * nlevel, 0);
  const int *flag = atom->ivector[iflag];
  for (int i = 0; i < atom->nlocal; i++) {
    const int l = level_of_type(atom->type[i]);
    if (l < 0) continue;
    if (flag[i] & PASSIVE) loc[2 * l + 1]++;
    else loc[2 * l]++;
  }
  MPI_Allreduce(loc.data(), census.data(), 2 * nlevel, MPI_LMP_BIGINT, MPI_SUM, world);
}

// 1: daughters created so far, 2: particles deleted so far,
// then for each level: active particles, passive particles
double FixRsphApr::compute_vector(int n)
{
  if (n == 0) return (double) count_split;
  if (n == 1) return (double) count_delete;
  return (double) census[n - 2];
}

/* passive particles of the refinement (fix rsph/apr) take rho and v from a
   Shepard interpolation of the active fluid particles of any level around
   them (the active particles of all levels tile the fluid once); W uses the
   kernel of the type pair, i.e. the mean spacing of the two levels. A
   passive particle with no active neighbour keeps its values. */
void FixRsphApr::interpolate_passive(const RsphKernel &k)
{
  if (dim == 2) shepard<2>(k);
  else shepard<3>(k);
}

template <int DIM> void FixRsphApr::shepard(const RsphKernel &k)
{
  const double *const *x = atom->x;
  const double *const *v = atom->v;
  const double *rho = atom->rho, *vol = atom->vfrac;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int newton = force->newton_pair;
  const int nn = newton ? nall : nlocal;
  const int *pflag = atom->ivector[iflag];
  const int *wall = fluid->wall.data();
  if ((int) shep.size() < 5 * nall) shep.resize(5 * (size_t) nall);
  for (int i = 0; i < nn; i++)
    for (int c = 0; c < 5; c++) shep[5 * i + c] = 0.0;
  if (mix_built != neighbor->ncalls) {
    mix_built = neighbor->ncalls;
    mixrow.clear();
    mixstart.assign(1, 0);
    mixj.clear();
    seen.assign(atom->nmax, 0);
    const int inum = k.list->inum;
    const int *ilist = k.list->ilist, *numneigh = k.list->numneigh;
    int **firstneigh = k.list->firstneigh;
    for (int ii = 0; ii < inum; ii++) {
      const int i = ilist[ii];
      if (wall[type[i]]) continue;
      const int pi = pflag[i] & 1;
      const int *jlist = firstneigh[i];
      const int jnum = numneigh[i];
      const size_t n0 = mixj.size();
      for (int jj = 0; jj < jnum; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        if (wall[type[j]] || (pflag[j] & 1) == pi) continue;    // only active -> passive
        mixj.push_back(j);
        if (level[type[i]] == level[type[j]]) seen[pi ? i : j] = 1;
      }
      if (mixj.size() > n0) {
        mixrow.push_back(i);
        mixstart.push_back((int) mixj.size());
      }
    }
    // the passive particles seen from another rank's side of a pair, then every copy
    commmode = COMM_SEEN;
    if (newton) comm->reverse_comm(this);
    for (int i = 0; i < nlocal; i++)
      if (!wall[type[i]] && !(pflag[i] & 1)) seen[i] = 1;
    comm->forward_comm(this);
    commmode = COMM_SHEPARD;
  }
  const int nrow = (int) mixrow.size();
  for (int r = 0; r < nrow; r++) {
    const int i = mixrow[r];
    const int itype = type[i];
    const double *cutsqi = k.cutsq[itype], *cuti = k.cut[itype];
    const double *normi = k.knorm[itype];
    const double xi[3] = {x[i][0], x[i][1], x[i][2]};
    // W(|x_j - x_i|) of the type pair; 0 outside its support
    auto kernel_at = [&](int j) {
      const int jtype = type[j];
      double rsq = 0.0;
      for (int a = 0; a < DIM; a++) {
        const double d = x[j][a] - xi[a];
        rsq += d * d;
      }
      return rsq < cutsqi[jtype] ? wendland_w_normed(sqrt(rsq), cuti[jtype], normi[jtype]) : 0.0;
    };
    if (pflag[i] & 1) {
      // passive i: its sums stay in registers through the row (each add in the order of
      // the list, as a scatter to shep would make them)
      double s[5];
      for (int c = 0; c < 5; c++) s[c] = shep[5 * i + c];
      for (int q = mixstart[r]; q < mixstart[r + 1]; q++) {
        const int j = mixj[q];
        const double wk = kernel_at(j);
        if (wk == 0.0) continue;
        const double w = wk * vol[j];
        s[0] += w;
        s[1] += w * rho[j];
        for (int a = 0; a < DIM; a++) s[2 + a] += w * v[j][a];
      }
      for (int c = 0; c < 5; c++) shep[5 * i + c] = s[c];
    } else {
      const double Vi = vol[i], rhoi = rho[i];
      const double vi[3] = {v[i][0], v[i][1], v[i][2]};
      for (int q = mixstart[r]; q < mixstart[r + 1]; q++) {
        const int j = mixj[q];
        if (!newton && j >= nlocal) continue;
        const double wk = kernel_at(j);
        if (wk == 0.0) continue;
        const double w = wk * Vi;
        double *sj = &shep[5 * (size_t) j];
        sj[0] += w;
        sj[1] += w * rhoi;
        for (int a = 0; a < DIM; a++) sj[2 + a] += w * vi[a];
      }
    }
  }
  if (newton) comm->reverse_comm(this);
  double **vv = atom->v, **vest = atom->vest;
  double *rr = atom->rho, *m = atom->rmass;
  for (int i = 0; i < nlocal; i++) {
    if (!(pflag[i] & 1) || wall[type[i]]) continue;
    const double *s = &shep[5 * (size_t) i];
    if (s[0] <= 0.0) continue;
    rr[i] = s[1] / s[0];
    m[i] = rr[i] * vol[i];
    for (int a = 0; a < DIM; a++) vv[i][a] = vest[i][a] = s[2 + a] / s[0];
  }
  comm->forward_comm(this);
}

// the interpolation's pair list and sums, the seen flags (the refinement flag is a per-atom
// property that fix property/atom counts)
double FixRsphApr::memory_usage()
{
  return (double) (mixrow.capacity() + mixstart.capacity() + mixj.capacity() + seen.capacity()) * sizeof(int) +
      (double) shep.capacity() * sizeof(double);
}

// forward: the interpolated rho, v and transport velocity of the passive particles, or the seen
// marks
int FixRsphApr::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  int m = 0;
  if (commmode == COMM_SEEN) {
    for (int k = 0; k < n; k++) buf[m++] = seen[list[k]];
    return m;
  }
  double **v = atom->v, **vest = atom->vest;
  for (int k = 0; k < n; k++) {
    const int j = list[k];
    buf[m++] = atom->rho[j];
    for (int a = 0; a < 3; a++) buf[m++] = v[j][a];
    for (int a = 0; a < 3; a++) buf[m++] = vest[j][a];
  }
  return m;
}

void FixRsphApr::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  if (commmode == COMM_SEEN) {
    for (int i = first; i < first + n; i++) seen[i] = static_cast<int>(buf[m++]);
    return;
  }
  double **v = atom->v, **vest = atom->vest;
  for (int i = first; i < first + n; i++) {
    atom->rho[i] = buf[m++];
    for (int a = 0; a < 3; a++) v[i][a] = buf[m++];
    for (int a = 0; a < 3; a++) vest[i][a] = buf[m++];
  }
}

// reverse: the 5 Shepard sums (weight, rho, v) that ghosts collected, or the seen marks
int FixRsphApr::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  if (commmode == COMM_SEEN) {
    for (int i = first; i < first + n; i++) buf[m++] = seen[i];
    return m;
  }
  for (int i = first; i < first + n; i++)
    for (int c = 0; c < 5; c++) buf[m++] = shep[5 * (size_t) i + c];
  return m;
}

void FixRsphApr::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  if (commmode == COMM_SEEN) {
    for (int k = 0; k < n; k++) seen[list[k]] |= static_cast<int>(buf[m++]);
    return;
  }
  for (int k = 0; k < n; k++)
    for (int c = 0; c < 5; c++) shep[5 * (size_t) list[k] + c] += buf[m++];
}
