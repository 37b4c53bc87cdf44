/* ----------------------------------------------------------------------
   riemannsph: compute rsph/atom (see compute_rsph_atom.h)
------------------------------------------------------------------------- */

#include "compute_rsph_atom.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "pair_rsph.h"
#include "rsph_scheme.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeRsphAtom::ComputeRsphAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), nmax(0), values(nullptr), pair(nullptr), fluid(nullptr)
{
  if (narg != 3) error->all(FLERR, "compute rsph/atom takes no arguments: compute ID group rsph/atom");
  peratom_flag = 1;
  size_peratom_cols = 5;
}

ComputeRsphAtom::~ComputeRsphAtom()
{
  memory->destroy(values);
}

void ComputeRsphAtom::init()
{
  pair = PairRsph::require(lmp, "compute rsph/atom");
  fluid = &RsphScheme::of(lmp).fluid("compute rsph/atom");
  // columns 4-5 (p*_w of wall particles and its weight) cost the pair a reverse communication per step: asked
  // for only where the group holds wall particles
  int mine = 0, any = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && fluid->is_wall(atom->type[i])) mine = 1;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, world);
  if (any) pair->request_wall_pressure();
}

void ComputeRsphAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(values);
    memory->create(values, nmax, 5, "rsph/atom:values");
    array_atom = values;
  }
  const int *mask = atom->mask, *type = atom->type;
  const double *rho = atom->rho;
  for (int i = 0; i < atom->nlocal; i++) {
    for (int c = 0; c < 5; c++) values[i][c] = 0.0;
    if (!(mask[i] & groupbit)) continue;
    if (fluid->is_wall(type[i])) {
      values[i][3] = pair->wall_pressure(i);
      values[i][4] = pair->wall_wetness(i);
      continue;
    }
    const auto &e = fluid->eos_of(type[i]);
    values[i][0] = e.pressure(rho[i]);
    values[i][1] = pair->lambda ? pair->lambda[i] : 0.0;
    values[i][2] = e.sound_speed(rho[i]);
  }
}

double ComputeRsphAtom::memory_usage()
{
  return (double) nmax * 5 * sizeof(double);
}
