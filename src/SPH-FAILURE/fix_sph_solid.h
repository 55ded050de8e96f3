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

#include "fix.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairSPHSolid;

class FixSPHSolid : public Fix {
 public:
  FixSPHSolid(class LAMMPS *, int, char **);
  ~FixSPHSolid() override;
  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;
  void setup(int) override;
  void initial_integrate(int) override;
  void pre_force(int) override;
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
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;
  void *extract(const char *, int &) override;

  // ---- called by pair sph/solid ----
  // which physics the pair evaluates (decides what is communicated)
  void configure(bool strength, bool tensile, bool correction, bool separate);
  void initialize_state();    // give atoms without state their initial rho, e, h, D
  // largest smoothing length allowed for atoms of a type (sets the pair cutoff)
  double h_cap(int itype) const { return hcap[itype]; }
  void refresh_derived();    // pressure, sound speed, stress of local atoms
  void comm_state();         // state the pair needs on ghost atoms
  void comm_rates();         // sum ghost accumulators back to their owners
  void comm_density();       // sum ghost density (summation mode)
  void update_fragments();   // fragment IDs from the pair's separate compute
  void finalize_rates();     // rates of rho, e, h, S from the pair's sums

  // effective pressure (negative pressure scaled by 1 - D) and sound speed
  // of local atom i from its current state; also used for output
  void eos_state(int i, double &p_eff, double &cs) const;
  void moduli_of(int i, double p_raw, double &G, double &Y) const;
  double shear_modulus_of(int i, double p_raw) const;
  double yield_stress_of(int i, double p_raw) const;
  double temperature_of(int i) const;
  // time step of the step being taken (update->dt may change at its end)
  double step_dt() const { return dt_step; }

  // ---- integrated state ----
  double *rho;       // mass density
  double *energy;    // specific internal energy
  double *hsml;      // smoothing length h
  double **stress;   // deviatoric stress S [xx yy zz xy xz yz]
  double *eps_p;     // equivalent plastic strain
  double *eps_p_rate;
  double *damage;    // scalar damage D in [0, 1] (evolved by fix sph/damage)
  double **vest;     // velocity at t + dt estimated for the rate evaluation

  // ---- rates: accumulated by the pair, completed by finalize_rates() ----
  double *drho, *denergy, *dhsml;
  double **dstress;
  double **vgrad;    // velocity gradient L (row-major 3x3)
  double **bmat;     // kernel-gradient correction matrix (symmetric)

  // ---- derived state, refreshed each step, sent to ghosts ----
  double *pressure, *soundspeed;
  double *shear;        // shear modulus G (local atoms)
  double **sigma;       // effective total stress (1 - D) S - P_eff I
  double **artstress;   // Monaghan artificial stress
  double *spacing;      // particle spacing (m / rho)^(1/d)
  double *fragment;     // fragment ID (pair keyword separate), 0 = none

  // user settings
  double hmin_ratio, hmax_ratio;    // h clamp relative to the largest initial h
  double cfl, dtmax;                // adaptive time step (cfl = 0: fixed dt)

 private:
  enum CommMode { COMM_STATE, COMM_RATES, COMM_DENSITY };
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
    STRENGTH = 1u,
    TENSILE = 2u,
    CORRECTION = 4u,
    SEPARATE = 8u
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
  bool communicated(const Field &f) const { return (f.need & active) == f.need; }
  int field_size(unsigned flag, bool comm) const;
  int pack_fields(int i, double *buf, unsigned flag, bool comm) const;
  int unpack_fields(int i, const double *buf, unsigned flag, bool comm);
  static double *base(double **vec, double ***arr) { return vec ? *vec : (*arr)[0]; }

  // Heun predictor-corrector: each evolved quantity with its rate, its value
  // and rate at the start of the step, and the predicted value of the last
  // force evaluation (kept so that split runs continue exactly)
  struct Evolved {
    const char *name;
    double **value_vec, ***value_arr;
    double **rate_vec, ***rate_arr;
    int ncomp;
    unsigned need;
    double **old, **old_rate, **pred;    // [nmax][ncomp], owned here
  };
  std::vector<Evolved> evolved;
  void add_evolved(const char *name, double **value, double **rate, unsigned need);
  void add_evolved(const char *name, double ***value, double ***rate, int ncomp, unsigned need);
  bool integrates(const Evolved &q) const;

  double *eps_p_old;
  double *damage_pred;    // damage of the last force evaluation (damage evolves after it)
  double *yield_cache;    // yield stress of the last force evaluation (refresh_derived)
  int have_pred;    // 1 once a step has been taken (also read from restarts)
  bool swapped;
  void swap_predicted_state();
  void plastic_update(int i, double dt_step);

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

  PairSPHSolid *pair;
  // per type: hmax_ratio (hmin_ratio) times the largest initial h of the type,
  // fixed at the first run and kept in restart files; types without atoms
  // then use the largest value of all types
  std::vector<double> hcap, hfloor;
  void clamp_h(int i);
  double dtv, dtf;
  double dt_step;
  int nmax_old;
};

}    // namespace LAMMPS_NS

#endif
#endif
