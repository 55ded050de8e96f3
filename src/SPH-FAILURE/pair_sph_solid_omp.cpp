/* ----------------------------------------------------------------------
   SPH-FAILURE package for LAMMPS
   pair sph/solid/omp: the loops of pair sph/solid on the OpenMP threads of
   package omp.  The list entries are split into contiguous chunks, one per
   thread; the first thread adds to the real per-atom sums, every other to
   its own copy, and the copies are added to them after each loop, so that
   no two threads write the same memory and the results differ from the
   serial style only by the order of the additions (round-off).
------------------------------------------------------------------------- */

#include "pair_sph_solid_omp.h"

#include "comm.h"
#include "error.h"
#include "modify.h"

using namespace LAMMPS_NS;

PairSPHSolidOMP::PairSPHSolidOMP(LAMMPS *lmp) : PairSPHSolid(lmp)
{
  respa_enable = 0;
}

void PairSPHSolidOMP::init_style()
{
#if !defined(_OPENMP)
  error->all(FLERR, "Pair style sph/solid/omp: this build of the SPH-FAILURE plugin has no "
             "OpenMP (rebuild it with an OpenMP compiler and -DSPHFAILURE_OPENMP=ON)");
#endif
  if (!modify->get_fix_by_id("package_omp"))
    error->all(FLERR, "Pair style sph/solid/omp needs the OPENMP package's 'package omp N' "
               "command (or the command-line switch -sf omp)");
  PairSPHSolid::init_style();
  nthreads = comm->nthreads;
}
