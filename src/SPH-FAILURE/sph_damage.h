/* -*- c++ -*- ----------------------------------------------------------
   SPH-FAILURE package for LAMMPS
   Grady-Kipp / Benz-Asphaug scalar damage growth of one SPH node
   (Owen 2005 section 2, eqs. 2-3; Benz & Asphaug 1995).

   Conventions (tension positive, symmetric tensors in the LAMMPS order
   xx yy zz xy xz yz):

   strain     eps = sigma_t / ((1 - D) E)                     (Owen 2005, eq. 2)
              sigma_t = largest principal value of sigma = S - P I,
              E = 9KG/(3K + G).  The division by (1 - D) (effective
              strain; default on, as in Spheral and miluphcuda) undoes the
              (1 - D) scaling of the tensile stress that the damaged node
              carries, so a node keeps measuring the strain it is actually
              under.  For D >= 1 the plain sigma_t / E is returned (the node
              cannot be damaged further).  E <= 0 (fluid, G = 0, or K <= 0):
              eps = 0 and no damage growth.
   activation n_act = number of the node's flaws with eps_f <= eps_hist,
              eps_hist = the largest strain the node has reached so far
              (default; a flaw once active stays active).  Optionally the
              current strain instead.
   growth     d(D^(1/3))/dt = (n_act / n_tot) c_g / R_s       (Owen 2005, eq. 3)
              c_g = crack_speed_factor * c_l (default 0.4),
              c_l = sqrt((K + 4G/3) / rho), n_tot = the node's number of
              flaws, and R_s the distance a crack crosses to fail the node:
              SUPPORT: R_s = eta_max h, the kernel support radius (Owen
              2005); SPACING: R_s = (m / rho)^(1/dim), the node spacing, so
              that a crack passing from node to node advances at c_g.
   cap        D <= n_act / n_tot, and D in [0, 1].
   This is the FRACTION law (Spheral); COUNT and UNWEIGHTED (the
   default) are below, at DamageGrowth.
   Eq. 3 of Owen (2005) itself has no weight: it is the limit n_act = n_tot.
   Damage never decreases.

   Time stepping: within a step the rate is held at its value from the state
   at the start of the step, and D^(1/3) is advanced exactly (it is linear
   in time at a constant rate), then capped:
     D_new = min( (D_old^(1/3) + rate dt)^3 , cap ),  D_new >= D_old.
   This is exact whenever the rate and cap are constant over the step; the
   only time error is the onset of a flaw, which counts from the first step
   whose start-of-step strain reaches it.
------------------------------------------------------------------------- */

#ifndef SPH_FAILURE_DAMAGE_H
#define SPH_FAILURE_DAMAGE_H

#include <cstddef>

namespace SPHFailure {

/* ---------------------------------------------------------------------- */
// symmetric 3x3 tensors: a[6] = {xx, yy, zz, xy, xz, yz}

// eigenvalues in descending order (tensor::eigenvalues of sph_tensor.h:
// plane tensors in closed form, otherwise Eigen's computeDirect, the
// trigonometric solution of the characteristic cubic, Smith 1961, Commun.
// ACM 4, 168).  Scaled, so no over/underflow for any stress magnitude; NaN
// for a non-finite entry.  Error: a few ulp of the largest |entry| when the
// eigenvalue is simple; for a (nearly) double eigenvalue in 3-D the cubic
// is ill-conditioned and the error grows to about 1e-8 of it (1e-8 in a
// damage strain is far below anything physical).
void sym3_eigenvalues(const double a[6], double eig[3]);
double sym3_max_eigenvalue(const double a[6]);

// largest principal value of the total stress S - P I (S deviatoric or not)
double max_principal_stress(const double s[6], double pressure);

/* ---------------------------------------------------------------------- */
// elastic moduli and wave speed

// Young's modulus E = 9KG/(3K + G); 0 for G <= 0 or K <= 0
double youngs_modulus(double bulk, double shear);
// longitudinal sound speed c_l = sqrt((K + 4G/3)/rho); 0 if not real
double longitudinal_sound_speed(double bulk, double shear, double rho);

/* ---------------------------------------------------------------------- */

// how the activated flaws set the growth rate and the cap of eq. 3:
//   FRACTION:   rate x n_act/n_tot, D <= n_act/n_tot (Spheral)
//   COUNT:      rate x n_act,       D <= n_act/n_tot (Benz & Asphaug 1995; miluphcuda)
//   UNWEIGHTED: rate once n_act >= 1, D <= 1        (Owen 2005, eq. 3 as written)
enum class DamageGrowth { FRACTION, COUNT, UNWEIGHTED };

// R_s of eq. 3 (see the head of this file)
enum class CrackRadius { SUPPORT, SPACING };

struct DamageParams {
  double crack_speed_factor = 0.4;    // c_g / c_l (Owen 2005, eq. 3)
  // UNWEIGHTED with SPACING: chosen from the tensile-rod rate scan
  // (examples/tensile_rod/results/growth_models.md)
  DamageGrowth growth = DamageGrowth::UNWEIGHTED;
  bool effective_strain = true;       // eps = sigma_t / ((1 - D) E)
  bool activation_history = true;     // n_act from the largest strain so far
  CrackRadius radius = CrackRadius::SPACING;
  // throws SPHInputError unless 0 < crack_speed_factor <= 1 (a crack
  // cannot outrun the longitudinal wave)
  void validate() const;
};

// the building blocks (each a pure function)

// strain measure (Owen 2005, eq. 2) from sigma_t, E and the current damage D
double damage_strain(double sigma_t, double youngs, double damage, bool effective);
// number of flaws with strain <= eps; 'flaws' ascending (FlawTable rows are)
std::size_t count_activated_flaws(const double *flaws, std::size_t nflaws, double eps);
// d(D^(1/3))/dt = (n_act/n_tot) factor c_l / R_s; 0 if n_tot = 0 or R_s <= 0
double damage_growth_rate(double c_l, double support_radius, std::size_t n_act,
                          std::size_t n_tot, double crack_speed_factor,
                          DamageGrowth growth = DamageGrowth::FRACTION);
// R_s of eq. 3 for a node of kernel support radius 'support' and volume
// m / rho ('volume'; an area in 2-D) in dimension dim (1, 2 or 3); 0 if the
// volume is not positive with SPACING
double crack_radius(CrackRadius radius, double support, double volume, int dim);
// the largest damage n_act flaws allow: n_act / n_tot (0 if n_tot = 0)
double damage_cap(std::size_t n_act, std::size_t n_tot,
                  DamageGrowth growth = DamageGrowth::FRACTION);
// exact advance of d(D^(1/3))/dt = rate over dt, then the cap; D in [0, 1],
// never below 'damage' (damage is irreversible)
double advance_damage(double damage, double rate, double dt, double cap);

/* ---------------------------------------------------------------------- */
// one node, one time step

struct DamageInput {
  const double *stress = nullptr;    // S[6] (deviatoric stress), tension positive
  double pressure = 0.0;             // P: total stress S - P I
  double bulk = 0.0;                 // K
  double shear = 0.0;                // G
  double rho = 0.0;                  // mass density
  double support_radius = 0.0;       // R_s (crack_radius)
  const double *flaws = nullptr;     // the node's activation strains, ascending
  std::size_t nflaws = 0;
};

// what a step saw, for diagnostics and per-atom output
struct DamageStepInfo {
  double strain = 0.0;          // eps of eq. 2 at the start of the step
  std::size_t n_active = 0;     // activated flaws used for the step
  double rate = 0.0;            // d(D^(1/3))/dt used for the step
};

class GradyKippDamage {
 public:
  explicit GradyKippDamage(const DamageParams &params = DamageParams());
  const DamageParams &params() const { return params_; }

  // Advance the node's damage D over dt from the stress state at the start
  // of the step.  'strain_hist' is the node's largest strain so far (start
  // it at 0); it is updated even when activation uses the current strain.
  DamageStepInfo step(const DamageInput &in, double dt, double &damage,
                      double &strain_hist) const;

  // the same from a given strain and c_l (for callers with their own
  // strain measure and for tests); a node with E <= 0 should not call it
  DamageStepInfo step_strain(double strain, double c_l, double support_radius,
                             const double *flaws, std::size_t nflaws, double dt, double &damage,
                             double &strain_hist) const;

 private:
  DamageParams params_;
};

}    // namespace SPHFailure

#endif
