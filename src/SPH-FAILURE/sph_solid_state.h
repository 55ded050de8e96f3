/* -*- c++ -*- ----------------------------------------------------------
   SPH-FAILURE package for LAMMPS
   The per-atom SPH state as the styles see it: the interface that fix
   sph/solid (the owner of the state) offers to pair sph/solid, fix
   sph/flaws, fix sph/damage and the computes.  No LAMMPS dependency: the
   styles include this header, never each other's.

   Who does what
   -------------
   * pair_coeff fills the MaterialTable (sph_material_table.h), which pair
     sph/solid owns and every style reads (sphfailure_links.h finds it).
   * fix sph/solid owns the per-atom state, its migration, restart and ghost
     communication, and its integration (predictor-corrector, plastic
     return, adaptive time step).
   * pair sph/solid owns the pair physics: the pair loops, the artificial
     stress, the contact of separate fragments and the refresh of their IDs.
     It reads the state and accumulates the rates below.

   Initialisation order (LAMMPS initialises the pair style in force->init()
   before any fix in modify->init(); this is the one place that relies on it)
   ---------------------------------------------------------------------------
   1. pair_coeff: the material table is filled.
   2. PairSPHSolid::init_style: sets the kernel in the table, then calls
      configure() (what the pair evaluates: decides what is communicated)
      and prepare() (atoms without state get their initial rho, e, h, D, S;
      the smoothing-length caps are fixed at the first run). init_one then
      reads h_cap() for the cutoffs.
   3. FixSPHSolid::init: refuses to run unless step 2 happened in this
      initialisation; requests its neighbour list for summation density.
   4. FixSPHFlaws::init: seeds the flaws from the prepared state (rho).
   5. FixSPHDamage::init and the computes: look up the state and the table.

   One time step (Verlet)
   ----------------------
   initial_integrate (fix): v half step, x, predicted rho, e, h, S; return
   pre_force (fix):         [summation density] -> material response of every
                            owned atom -> state to ghosts -> rates zeroed
   pair compute:            [fragment IDs every N steps] -> artificial stress
                            -> forces and rate sums
   post_force (fix):        rate sums of ghosts to their owners -> rates
   final_integrate (fix):   v half step, corrected rho, e, h, S; return
   end_of_step:             fix sph/solid: next time step (cfl);
                            fix sph/damage: damage growth and conversion
------------------------------------------------------------------------- */

#ifndef SPH_FAILURE_SOLID_STATE_H
#define SPH_FAILURE_SOLID_STATE_H

namespace SPHFailure {

class MaterialTable;

// what the pair evaluates (step 2 above); decides which per-atom fields the
// state owner communicates and integrates
struct PairPhysics {
  const MaterialTable *materials = nullptr;
  // the full-stress (solid) loop: sigma on ghosts, the velocity gradient L
  // accumulated, the Jaumann rate and plastic return integrated
  bool solid = false;
  bool correction = false;    // kernel-gradient correction: B accumulated
  bool separate = false;      // fragment IDs migrate and go to ghosts
  bool summation = false;     // density by kernel summation, not integrated
  // the pair sums the whole energy rate (the conservative CRKSPH form);
  // otherwise the owner adds the stress power sigma : L / rho
  bool pair_work = false;
  // the velocity gradient of the last force evaluation on ghosts (the
  // limiter of the CRKSPH artificial viscosity)
  bool last_gradient = false;
  // artificial viscosity coefficients, which enter the time-step limit
  double alpha = 0.0, beta = 0.0;
};

class SolidState {
 public:
  // ---- per-atom arrays of local and ghost atoms. LAMMPS reallocates them
  // when it grows its per-atom storage: read the pointers at each use.
  // integrated state
  double *rho = nullptr;       // mass density
  double *energy = nullptr;    // specific internal energy
  double *hsml = nullptr;      // smoothing length h
  double **stress = nullptr;   // deviatoric stress S
  double *eps_p = nullptr;     // equivalent plastic strain
  double *eps_p_rate = nullptr;
  double *damage = nullptr;    // scalar damage D (evolved by fix sph/damage)
  double **vest = nullptr;     // velocity at the force evaluation
  // material response of the force-evaluation state (owned atoms and,
  // after pre_force, the ghosts for pressure, soundspeed and sigma)
  double *pressure = nullptr;    // P_eff
  double *soundspeed = nullptr;  // EOS sound speed
  double *shear = nullptr;       // shear modulus G (owned atoms only)
  double **sigma = nullptr;      // effective total stress (solid path)
  // sums of the pair, zeroed by the owner before the pair runs
  double *drho = nullptr, *denergy = nullptr;
  double **vgrad = nullptr;    // velocity gradient L (solid path)
  double **bmat = nullptr;     // correction matrix B (correction)
  // L of the last force evaluation (last_gradient): owned atoms and ghosts
  double **vgrad_last = nullptr;
  // fragment IDs (separate): written by the pair, migrated by the owner
  double *fragment = nullptr;

  virtual void configure(const PairPhysics &physics) = 0;
  virtual void prepare() = 0;
  // largest smoothing length of atoms of a type (sets the pair cutoff)
  virtual double h_cap(int type) const = 0;
  // time step of the step being taken (the cfl update may change update->dt)
  virtual double step_dt() const = 0;
  // the damage that scales the stress of atom i: its damage D, or 0 for a
  // type whose failed fraction is carried by separate damaged nodes (fix
  // sph/damage mode breed, Owen 2005 eqs. 4-5)
  virtual double stress_damage(int i) const = 0;
  // the whole integrated state of local atom 'from' copied to local atom
  // 'to' (a node bred by fix sph/damage starts as a copy of its parent)
  virtual void clone_state(int from, int to) = 0;

 protected:
  ~SolidState() = default;
};

}    // namespace SPHFailure

#endif
