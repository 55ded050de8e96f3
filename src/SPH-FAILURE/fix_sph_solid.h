/* -*- c++ -*- ----------------------------------------------------------
   SPH-FAILURE package for LAMMPS
   fix sph/solid: owner of the per-atom SPH state and its time integrator.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sph/solid,FixSPHSolid);
// clang-format on
#else

#ifndef LMP_FIX_SPH_SOLID_H
#define LMP_FIX_SPH_SOLID_H

#include "atom.h"
#include "fix.h"

#include "sph_solid_state.h"

#include <deque>
#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

class FixSPHSolid : public Fix, public SPHFailure::SolidState {
 public:
  FixSPHSolid(class LAMMPS *, int, char **);
  ~FixSPHSolid() override;
  int setmask() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void setup_pre_force(int) override;
  void setup(int) override;
  void initial_integrate(int) override;
  void pre_force(int) override;
  void post_force(int) override;
  void final_integrate() override;
  void end_of_step() override;
  void reset_dt() override;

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
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;
  void *extract(const char *, int &) override;

  // ---- SPHFailure::SolidState (sph_solid_state.h) ----
  void configure(const SPHFailure::PairPhysics &) override;
  void prepare() override;
  double h_cap(int itype) const override { return hcap[itype]; }
  double step_dt() const override { return dt_step; }
  double stress_damage(int i) const override
  {
    const int t = atom->type[i];
    return (t < static_cast<int>(unscaled_damage.size()) && unscaled_damage[t]) ? 0.0 : damage[i];
  }
  void clone_state(int from, int to) override { copy_arrays(from, to, 0); }

 protected:
  int nthreads = 1;    // OpenMP threads of the per-atom loops (package omp)

 private:
  // per type: 1 if its damage does not scale its stress (fix sph/damage mode
  // breed carries the failed fraction by separate damaged nodes)
  std::vector<char> unscaled_damage;
  SPHFailure::PairPhysics physics;
  bool configured;    // configure() and prepare() ran in this initialisation
  bool in_setup;      // pre_force called for the setup force evaluation
  class NeighList *list;    // summation density

  enum CommMode { COMM_STATE, COMM_RATES, COMM_DENSITY, COMM_H };
  int comm_mode;

  // Every per-atom array is described once here; growing, copying,
  // migration, restart and ghost communication loop over this table.
  enum FieldFlag : unsigned {
    EXCHANGE = 1u,    // migrates with the atom
    RESTART = 2u,     // written to restart files
    GHOST = 4u,       // forward-communicated to ghosts for the pair
    RATE = 8u         // accumulated on ghosts by the pair, reverse-communicated
  };
  // a field communicated only when the pair evaluates this physics
  enum FieldNeed : unsigned {
    ALWAYS = 0u,
    SOLID = 1u,
    CORRECTION = 2u,
    SEPARATE = 4u,
    LAST_GRADIENT = 8u
  };
  struct Field {
    const char *name;
    double **vec;     // a per-atom vector, or
    double ***arr;    // a per-atom array with ncomp columns
    int ncomp;
    unsigned flags;
    unsigned need;
  };
  std::vector<Field> fields;
  unsigned active;    // FieldNeed bits of the current run
  void add_field(const char *name, double **vec, unsigned flags, unsigned need = ALWAYS);
  void add_field(const char *name, double ***arr, int ncomp, unsigned flags,
                 unsigned need = ALWAYS);
  const Field *find_field(const char *name) const;
  bool communicated(const Field &f) const { return (f.need & active) == f.need; }
  int field_size(unsigned flag, bool comm) const;
  int pack_fields(int i, double *buf, unsigned flag, bool comm) const;
  int unpack_fields(int i, const double *buf, unsigned flag, bool comm);
  static double *base(double **vec, double ***arr) { return vec ? *vec : (*arr)[0]; }
  // a field is allocated only while this run needs it, or while it holds
  // values read from a restart or data file or migrated with an atom before
  // the pair has said what the run needs (configure)
  static bool allocated(const Field &f) { return f.vec ? *f.vec != nullptr : *f.arr != nullptr; }
  bool wanted(const Field &f) const { return (f.need & active) == f.need; }
  void allocate(Field &f);
  void release(Field &f);
  // doubles per atom held now, by part: state, derived, rates, integrator
  struct Footprint {
    int state = 0, derived = 0, rates = 0, integrator = 0;
    int total() const { return state + derived + rates + integrator; }
  };
  Footprint footprint() const;
  void report_memory();

  // Heun predictor-corrector: each evolved quantity with its rate, the
  // corrector's base q^n + dt/2 q'^n (formed at the start of the step, so
  // that neither q^n nor q'^n is kept), and the predicted value of the last
  // force evaluation (kept so that split runs continue exactly). A deque:
  // the field table keeps pointers to the members of its elements.
  struct Evolved {
    const char *name;
    double **value_vec, ***value_arr;
    double **rate_vec, ***rate_arr;
    int ncomp;
    unsigned need;
    double **corrector_base, **pred;    // [nmax][ncomp], owned here
  };
  std::deque<Evolved> evolved;
  const Evolved *evolved_h;    // h always evolves: its prediction marks atoms that took a step
  Evolved &add_evolved(const char *name, double **value, double **rate, unsigned need);
  Evolved &add_evolved(const char *name, double ***value, double ***rate, int ncomp, unsigned need);
  void add_evolved_fields(Evolved &q);
  bool integrates(const Evolved &q) const;

  double **vgrad_next;    // L of the last force evaluation (vgrad_last at the next step)
  double *dhsml;
  double **dstress;
  double *eps_p_old;
  double *damage_pred;    // damage of the last force evaluation (damage evolves after it)
  // plastic strain and its rate of the last force evaluation (the predictor's
  // radial return; the corrector's return follows the evaluation)
  double *eps_p_pred, *eps_p_rate_pred;
  double *yield_cache;    // yield stress of the last force evaluation
  int have_pred;    // 1 once a step has been taken (also read from restarts)
  bool swapped;
  void swap_predicted_state();
  void plastic_update(int i, double dt_step);
  void refresh_derived();     // material response of owned atoms
  void zero_rates();          // the pair's sums, local and ghost
  void comm_state();          // state the pair needs on ghosts
  void comm_rates();          // sum ghost accumulators back to their owners
  void finalize_rates();      // rates of rho, e, h, S from the pair's sums
  void sum_density();         // summation density (physics.summation)
  template <class Shape, int NEWTON> void sum_density(const Shape &shape);

  struct InitValue {
    std::string variable;    // atom-style variable name, or empty
    double value = 0.0;
    bool given = false;
  };
  InitValue init_rho, init_e, init_h, init_damage;
  double init_stress[6];      // initial deviatoric stress (keyword stress)
  bool init_stress_given;
  bool move_atoms;            // keyword motion: integrate x and v (or only the SPH state)
  void evaluate_init(const InitValue &, double *, const char *);

  // user settings
  double hmin_ratio, hmax_ratio;    // h clamp relative to the largest initial h
  double cfl, dtmax;                // adaptive time step (cfl = 0: fixed dt)
  double courant_limit();           // the step limit at Courant factor 1 (all ranks)
  void change_dt(double dt, bool at_setup);
  void check_setup_step();          // the first step of a run against the Courant limit
  void check_volumes(const std::vector<char> &fresh);    // masses against rho and h
  // per type: hmax_ratio (hmin_ratio) times the largest initial h of the type,
  // fixed at the first run and kept in restart files; types without atoms
  // then use the largest value of all types
  std::vector<double> hcap, hfloor;
  void clamp_h(int i);
  double dtv, dtf;
  double dt_step;
  int nmax_old;

  // restart files and data files
  bool hmin_given, hmax_given;
  // the fields of restart and data files, in order, with their file names
  std::vector<std::pair<std::string, const Field *>> file_fields() const;
  std::string restart_signature() const;
  // per type "name fingerprint" of the material of the restart file, checked
  // against the table at the next prepare()
  std::vector<std::string> restart_materials;
  void check_restart_materials();
  void warn_unused_restart_fixes();
  // smoothing-length limits read from a data file (per type, local maxima)
  std::vector<double> data_hcap, data_hfloor;
  // atoms whose state a data-file section gave: read_data resets the
  // attributes of the atoms it created (set_arrays) after reading all sections
  std::vector<char> from_data;
  bool keep_data_state(int i);
};

}    // namespace LAMMPS_NS

#endif
#endif
