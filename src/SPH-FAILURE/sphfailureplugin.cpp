/* ----------------------------------------------------------------------
   SPH-FAILURE package for LAMMPS: plugin registration

   The LAMMPS wheel ships no lammpsplugin.h, so the plain-C registration
   record is declared here with the layout of the PLUGIN package.

   Before registering anything, the plugin checks that it was compiled with
   the MPI of the LAMMPS that loads it (sph_mpi_check.h).
------------------------------------------------------------------------- */

#include "compute_sph_fragment_atom.h"
#include "compute_sph_fragments.h"
#include "compute_sph_property_atom.h"
#include "fix_sph_damage.h"
#include "fix_sph_flaws.h"
#include "fix_sph_solid.h"
#include "pair_sph_solid.h"
#include "pair_sph_solid_omp.h"
#include "sph_mpi_check.h"

#include "error.h"
#include "lammps.h"
#include "platform.h"

#include <mpi.h>

#include <string>
#include <vector>

using namespace LAMMPS_NS;

extern "C" {
typedef void *(lammpsplugin_factory1)(void *);
typedef void *(lammpsplugin_factory2)(void *, int, char **);
typedef struct {
  const char *version;
  const char *style;
  const char *name;
  const char *info;
  const char *author;
  union {
    lammpsplugin_factory1 *v1;
    lammpsplugin_factory2 *v2;
  } creator;
  void *handle;
} lammpsplugin_t;
typedef void (*lammpsplugin_regfunc)(lammpsplugin_t *, void *);
void lammpsplugin_init(void *lmp, void *handle, void *regfunc);
}

namespace {
Pair *pair_sph_solid_creator(LAMMPS *lmp)
{
  return new PairSPHSolid(lmp);
}

Pair *pair_sph_solid_omp_creator(LAMMPS *lmp)
{
  return new PairSPHSolidOMP(lmp);
}
template <class T> Fix *fix_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}
template <class T> Compute *compute_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}

constexpr const char *kAuthor = "SPH-FAILURE developers";

#define SPH_STR2(x) #x
#define SPH_STR(x) SPH_STR2(x)

// the MPI of the mpi.h this file is compiled with, in the order of LAMMPS's
// platform::mpi_vendor() (which gives the host's)
std::string plugin_mpi_build()
{
#if defined(MPI_STUBS)
  return "MPI STUBS";
#elif defined(OPEN_MPI)
  return "Open MPI " SPH_STR(OMPI_MAJOR_VERSION) "." SPH_STR(OMPI_MINOR_VERSION) "." SPH_STR(
      OMPI_RELEASE_VERSION);
#elif defined(MPICH_NAME) && defined(MPICH_VERSION)
  return std::string("MPICH ") + MPICH_VERSION;
#elif defined(MPICH_NAME)
  return "MPICH";
#elif defined(I_MPI_VERSION)
  return std::string("Intel MPI ") + I_MPI_VERSION;
#else
  return "unknown MPI";
#endif
}

// MPI_Get_library_version() of the library the plugin's MPI calls bind to.
// It takes no MPI handle, so it is safe even when that library is not the one
// the plugin was compiled for; the buffer is larger than any implementation's
// MPI_MAX_LIBRARY_VERSION_STRING (256 in Open MPI, 8192 in MPICH), since the
// constant compiled in here may be the smaller one of another MPI.
std::string plugin_mpi_runtime()
{
  std::vector<char> buf(1 << 16, '\0');
  int len = 0;
  if (MPI_Get_library_version(buf.data(), &len) != MPI_SUCCESS) return "";
  buf.back() = '\0';
  return buf.data();
}
}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto register_plugin = (lammpsplugin_regfunc) regfunc;

  // Nothing here may touch a communicator before this check: with another
  // MPI the plugin's MPI_Comm is a different type (int in MPICH, a pointer in
  // Open MPI).  Error::all() is compiled into LAMMPS and uses LAMMPS's own
  // MPI, and LAMMPS::error lies before LAMMPS::world, whose size depends on
  // MPI_Comm.
  auto *host = (LAMMPS *) lmp;
  int major = 0, minor = 0;
  const std::string mismatch =
      SPHFailure::mpi_mismatch(plugin_mpi_build(), plugin_mpi_runtime(), platform::mpi_vendor(),
                               platform::mpi_info(major, minor));
  if (!mismatch.empty()) host->error->all(FLERR, mismatch);

  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.author = kAuthor;
  plugin.handle = handle;

  plugin.style = "pair";
  plugin.name = "sph/solid";
  plugin.info = "SPH solid mechanics pair style (SPH-FAILURE)";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_sph_solid_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "sph/solid";
  plugin.info = "SPH solid time integration and per-atom state (SPH-FAILURE)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_creator<FixSPHSolid>;
  (*register_plugin)(&plugin, lmp);

  // the OpenMP variant of the pair, selected by -sf omp / suffix omp (package
  // omp N); fix sph/solid threads its loops itself under package omp, with no
  // /omp variant, so that threaded and serial runs read each other's restart
  // files (LAMMPS matches per-atom restart state by the exact fix style)
  plugin.style = "pair";
  plugin.name = "sph/solid/omp";
  plugin.info = "SPH solid mechanics pair style, OpenMP threads (SPH-FAILURE)";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_sph_solid_omp_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "sph/flaws";
  plugin.info = "Weibull flaw seeding (SPH-FAILURE)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_creator<FixSPHFlaws>;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "sph/damage";
  plugin.info = "Grady-Kipp damage and conversion to a damaged type (SPH-FAILURE)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_creator<FixSPHDamage>;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "sph/property/atom";
  plugin.info = "per-atom SPH-FAILURE state for output (SPH-FAILURE)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_creator<ComputeSPHPropertyAtom>;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "sph/fragment/atom";
  plugin.info = "per-atom fragment ID: connected undamaged nodes (SPH-FAILURE)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_creator<ComputeSPHFragmentAtom>;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "sph/fragments";
  plugin.info = "fragment count, fragment table and cumulative mass distribution (SPH-FAILURE)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_creator<ComputeSPHFragments>;
  (*register_plugin)(&plugin, lmp);
}
