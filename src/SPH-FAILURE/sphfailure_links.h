/* -*- c++ -*- ----------------------------------------------------------
   SPH-FAILURE package for LAMMPS
   How the SPH-FAILURE styles find the shared objects of a run (LAMMPS
   layer, header only): the material table of pair sph/solid and the state
   of fix sph/solid, through the generic Pair::extract / Fix::extract, so
   that no style includes another style's header.
------------------------------------------------------------------------- */

#ifndef LMP_SPHFAILURE_LINKS_H
#define LMP_SPHFAILURE_LINKS_H

#include "sph_material_table.h"
#include "sph_solid_state.h"

#include "error.h"
#include "fix.h"
#include "force.h"
#include "lammps.h"
#include "modify.h"
#include "pair.h"

#include <string>

namespace LAMMPS_NS {
namespace SPHFailureLinks {

  // names of the extract() entries
  constexpr const char *kMaterialTable = "sph/materials";
  constexpr const char *kSolidState = "sph/state";

  // the material table filled by pair_coeff of pair sph/solid, or nullptr
  inline const SPHFailure::MaterialTable *find_material_table(LAMMPS *lmp)
  {
    Pair *pair = lmp->force->pair_match("^sph/solid", 0);
    int dim = 0;
    auto *table = pair ? static_cast<const SPHFailure::MaterialTable *>(
                             pair->extract(kMaterialTable, dim))
                       : nullptr;
    return (table && table->assigned()) ? table : nullptr;
  }

  // the same, or an ERROR naming the style that needs it
  inline const SPHFailure::MaterialTable &material_table(LAMMPS *lmp, const std::string &who)
  {
    const auto *table = find_material_table(lmp);
    if (!table)
      lmp->error->all(FLERR, "{} requires pair_style sph/solid with its pair_coeff", who);
    return *table;
  }

  // the state owned by fix sph/solid, or an ERROR naming the style that needs it
  inline SPHFailure::SolidState &solid_state(LAMMPS *lmp, const std::string &who)
  {
    const auto fixes = lmp->modify->get_fix_by_style("^sph/solid");
    int dim = 0;
    void *state = fixes.empty() ? nullptr : fixes.front()->extract(kSolidState, dim);
    if (!state) lmp->error->all(FLERR, "{} requires fix sph/solid", who);
    return *static_cast<SPHFailure::SolidState *>(state);
  }

}    // namespace SPHFailureLinks
}    // namespace LAMMPS_NS

#endif
