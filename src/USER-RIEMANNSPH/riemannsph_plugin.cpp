/* ----------------------------------------------------------------------
   riemannsph: plugin registration. LAMMPS 4Feb2025 has no plugin category
   for atom styles, so atom_style rsph is added to atom->avec_map directly
   (the object is linked with -z nodelete, see CMakeLists.txt).
------------------------------------------------------------------------- */

#include "lammpsplugin.h"

#include "atom.h"
#include "error.h"
#include "lammps.h"
#include "version.h"

#include "atom_vec_rsph.h"
#include "compute_rsph_atom.h"
#include "fix_rsph_body.h"
#include "fix_rsph_probe.h"
#include "fix_rsph_integrate.h"
#include "fix_rsph_shift.h"
#include "pair_rsph.h"

#include <cstring>

using namespace LAMMPS_NS;

#ifndef RSPH_BUILT_FOR_LAMMPS_VERSION
#define RSPH_BUILT_FOR_LAMMPS_VERSION LAMMPS_VERSION
#endif

static AtomVec *avec_rsph_creator(LAMMPS *lmp) { return new AtomVecRsph(lmp); }
static Compute *compute_atom_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeRsphAtom(lmp, argc, argv);
}
static Fix *fix_body_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixRsphBody(lmp, argc, argv);
}
static Fix *fix_probe_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixRsphProbe(lmp, argc, argv);
}
static Pair *pair_rsph_creator(LAMMPS *lmp) { return new PairRsph(lmp); }
static Fix *fix_integrate_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixRsphIntegrate(lmp, argc, argv);
}
static Fix *fix_shift_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixRsphShift(lmp, argc, argv);
}

extern "C" __attribute__((visibility("default"))) void lammpsplugin_init(void *lmpptr, void *handle,
                                                                          void *regfunc)
{
  auto lmp = static_cast<LAMMPS *>(lmpptr);
  // class layouts change between LAMMPS versions: refuse to register elsewhere
  if (strcmp(RSPH_BUILT_FOR_LAMMPS_VERSION, lmp->version) != 0)
    lmp->error->all(FLERR,
                    "riemannsph plugin was built for LAMMPS version '{}' but is loaded into "
                    "LAMMPS version '{}': rebuild the plugin against this LAMMPS "
                    "(LAMMPS_SOURCE_DIR / LAMMPS_BUILD_DIR)",
                    RSPH_BUILT_FOR_LAMMPS_VERSION, lmp->version);

  auto reg = (lammpsplugin_regfunc) regfunc;
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.author = "riemannsph developers";
  plugin.handle = handle;

  (*lmp->atom->avec_map)["rsph"] = &avec_rsph_creator;

  plugin.style = "pair";
  plugin.name = "rsph";
  plugin.info = "Riemann-ALE SPH pair style";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_rsph_creator;
  (*reg)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "rsph/integrate";
  plugin.info = "Riemann-ALE SPH time integration and EOS";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_integrate_creator;
  (*reg)(&plugin, lmp);

  plugin.name = "rsph/shift";
  plugin.info = "Riemann-ALE SPH particle shifting (ALE transport velocity)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_shift_creator;
  (*reg)(&plugin, lmp);

  plugin.name = "rsph/body";
  plugin.info = "Riemann-ALE SPH rigid body with prescribed motion";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_body_creator;
  (*reg)(&plugin, lmp);

  plugin.name = "rsph/probe";
  plugin.info = "Riemann-ALE SPH pressure probes on a body";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_probe_creator;
  (*reg)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "rsph/atom";
  plugin.info = "Riemann-ALE SPH per-atom pressure, free-surface indicator, sound speed";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_atom_creator;
  (*reg)(&plugin, lmp);
}
