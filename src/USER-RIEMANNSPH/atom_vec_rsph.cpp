/* ----------------------------------------------------------------------
   riemannsph: atom_style rsph (see atom_vec_rsph.h)
------------------------------------------------------------------------- */

#include "atom_vec_rsph.h"

#include "atom.h"

#include <cstring>

using namespace LAMMPS_NS;

AtomVecRsph::AtomVecRsph(LAMMPS *lmp) : AtomVec(lmp)
{
  molecular = Atom::ATOMIC;
  mass_type = PER_ATOM;
  forceclearflag = 1;

  atom->rho_flag = 1;
  atom->vfrac_flag = 1;
  atom->rmass_flag = 1;
  atom->vest_flag = 1;

  // ghosts need x, v, rho, V and v0 for the fluxes; the rates are reverse-communicated.
  // rmass lives only on owned atoms; it is the integrated quantity.
  fields_grow = {"rho", "drho", "vfrac", "desph", "rmass", "vest"};
  fields_copy = {"rho", "drho", "vfrac", "desph", "rmass", "vest"};
  fields_comm = {"v", "rho", "vfrac", "vest"};
  fields_comm_vel = {"rho", "vfrac", "vest"};
  fields_reverse = {"drho", "desph"};
  fields_border = {"v", "rho", "vfrac", "vest"};
  fields_border_vel = {"rho", "vfrac", "vest"};
  fields_exchange = {"rho", "vfrac", "rmass", "vest"};
  fields_restart = {"rho", "vfrac", "rmass", "vest"};
  fields_create = {"rho", "vfrac", "rmass", "vest", "drho", "desph"};
  fields_data_atom = {"id", "type", "rho", "vfrac", "x"};
  fields_data_vel = {"id", "v"};

  setup_fields();
}

void AtomVecRsph::grow_pointers()
{
  rho = atom->rho;
  drho = atom->drho;
  vfrac = atom->vfrac;
  desph = atom->desph;
  rmass = atom->rmass;
  vest = atom->vest;
}

void AtomVecRsph::force_clear(int n, size_t nbytes)
{
  memset(&drho[n], 0, nbytes);
  memset(&desph[n], 0, nbytes);
}

// create_atoms: rho and V come from 'set ... sph/rho' and 'set ... volume';
// m = 0 marks "not yet set", fix rsph/integrate then takes m = rho V at setup.
void AtomVecRsph::create_atom_post(int ilocal)
{
  rmass[ilocal] = 0.0;
}

// data file: id type rho V x y z; the mass follows as m = rho V.
void AtomVecRsph::data_atom_post(int ilocal)
{
  rmass[ilocal] = rho[ilocal] * vfrac[ilocal];
  vest[ilocal][0] = vest[ilocal][1] = vest[ilocal][2] = 0.0;
  drho[ilocal] = desph[ilocal] = 0.0;
}

int AtomVecRsph::property_atom(const std::string &name)
{
  if (name == "rho") return 0;
  if (name == "drho") return 1;
  if (name == "vfrac") return 2;
  if (name == "desph") return 3;
  return -1;
}

void AtomVecRsph::pack_property_atom(int index, double *buf, int nvalues, int groupbit)
{
  const double *src = index == 0 ? rho : index == 1 ? drho : index == 2 ? vfrac : desph;
  int *mask = atom->mask;
  int n = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    buf[n] = (mask[i] & groupbit) ? src[i] : 0.0;
    n += nvalues;
  }
}
