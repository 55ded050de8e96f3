/* -*- c++ -*- ----------------------------------------------------------
   SPH-FAILURE package for LAMMPS
   fix sph/damage: Grady-Kipp / Benz-Asphaug scalar damage growth from the
   flaws of fix sph/flaws, and conversion of failed atoms to a damaged type
   or breeding of damaged nodes (Owen 2005, eqs. 4-5).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sph/damage,FixSPHDamage);
// clang-format on
#else

#ifndef LMP_FIX_SPH_DAMAGE_H
#define LMP_FIX_SPH_DAMAGE_H

#include "fix.h"

#include "sph_breeding.h"
#include "sph_damage.h"

namespace SPHFailure {
class MaterialTable;
class SolidState;
}    // namespace SPHFailure

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixSPHDamage : public Fix {
 public:
  FixSPHDamage(class LAMMPS *, int, char **);
  ~FixSPHDamage() override;
  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;
  void end_of_step() override;
  void pre_exchange() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  void *extract(const char *, int &) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  void write_data_section_size(int, int &, int &) override;
  void write_data_section_pack(int, double **) override;
  void write_data_section_keyword(int, FILE *) override;
  void write_data_section(int, FILE *, int, double **, int) override;
  void read_data_section(char *, int, char *, tagint) override;
  bigint read_data_skip_lines(char *) override;
  double compute_vector(int) override;
  double memory_usage() override;

  // atom types that are a damaged species (fully failed material)
  bool is_damaged_type(int itype) const { return damaged_type[itype] != 0; }

 private:
  std::string flaws_id;
  class FixSPHFlaws *flawfix;
  SPHFailure::SolidState *core;
  const SPHFailure::MaterialTable *table;
  SPHFailure::DamageParams params;
  double threshold;
  bool pseudoplastic;    // strain measure: sigma_t / E (+ plastic strain)
  std::vector<int> convert_to;      // type -> damaged type (0 = none)
  // a conversion changes the neighbour lists (another cutoff of the damaged
  // type, or type exclusions): rebuild them at the next step
  bool convert_rebuilds;
  int nthreads = 1;    // OpenMP threads of the per-atom loop (package omp, convert mode)
  std::vector<int> damaged_type;    // 1 if the type is a damaged species
  double **state;    // per atom: strain, largest strain, activated flaws
                     // [breed: original mass, partner ID, nodes bred]
  int ncols;         // columns of state
  bigint nconverted;    // atoms converted so far
  int nmax_old;
  // mode breed (Owen 2005, eqs. 4-5)
  bool breed;
  std::vector<int> bred_types;    // per type: 1 if its nodes breed (extract "bred_types")
  double **inflow;                // per local and ghost atom: what its parent passed this step
  int nmax_inflow;
  tagint twin_offset;    // ID of a bred node = parent ID + generation * twin_offset
  bigint nbred;          // damaged nodes bred so far
  double mass_bred;      // mass passed to bred nodes so far
  void breed_twins();
  void receive_inflow();
  SPHFailure::NodeBalance balance_of(int i) const;
  bool data_warned;    // the data file's lost global state was named
  // atoms whose state a data-file section gave: read_data resets the
  // attributes of the atoms it created (set_arrays) after reading all sections
  std::vector<char> from_data;
  bool keep_data_state(int i);
};

}    // namespace LAMMPS_NS

#endif
#endif
