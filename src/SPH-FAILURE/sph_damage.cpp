/* ----------------------------------------------------------------------
   SPH-FAILURE package for LAMMPS: Grady-Kipp / Benz-Asphaug damage
------------------------------------------------------------------------- */

#include "sph_damage.h"

#include "sph_params.h"
#include "sph_tensor.h"

#include <algorithm>
#include <cmath>
#include <string>

using namespace SPHFailure;

void SPHFailure::sym3_eigenvalues(const double a[6], double eig[3])
{
  tensor::eigenvalues(a, eig);
}

double SPHFailure::sym3_max_eigenvalue(const double a[6])
{
  return tensor::max_eigenvalue(a);
}

double SPHFailure::max_principal_stress(const double s[6], double pressure)
{
  // eig(S - P I) = eig(S) - P; subtracting after the eigenvalues keeps the
  // accuracy of a small S on top of a large pressure
  return tensor::max_eigenvalue(s) - pressure;
}

/* ---------------------------------------------------------------------- */

double SPHFailure::youngs_modulus(double bulk, double shear)
{
  if (!(shear > 0.0) || !(bulk > 0.0)) return 0.0;
  return 9.0 * bulk * shear / (3.0 * bulk + shear);
}

double SPHFailure::longitudinal_sound_speed(double bulk, double shear, double rho)
{
  const double m = bulk + 4.0 * shear / 3.0;
  if (!(rho > 0.0) || !(m > 0.0)) return 0.0;
  return std::sqrt(m / rho);
}

/* ---------------------------------------------------------------------- */

void DamageParams::validate() const
{
  if (!(crack_speed_factor > 0.0) || crack_speed_factor > 1.0)
    throw SPHInputError("damage: crack_speed_factor (c_g / c_l) must be in (0, 1] (got " +
                        std::to_string(crack_speed_factor) + ")");
}

double SPHFailure::damage_strain(double sigma_t, double youngs, double damage, bool effective)
{
  if (!(youngs > 0.0)) return 0.0;
  if (effective && damage < 1.0) return sigma_t / ((1.0 - std::max(damage, 0.0)) * youngs);
  return sigma_t / youngs;
}

std::size_t SPHFailure::count_activated_flaws(const double *flaws, std::size_t nflaws, double eps)
{
  // a flaw is active once the strain has reached it: eps_f <= eps
  return static_cast<std::size_t>(std::upper_bound(flaws, flaws + nflaws, eps) - flaws);
}

double SPHFailure::crack_radius(CrackRadius radius, double support, double volume, int dim)
{
  if (radius == CrackRadius::SUPPORT) return support;
  if (!(volume > 0.0)) return 0.0;
  return dim == 3 ? std::cbrt(volume) : (dim == 2 ? std::sqrt(volume) : volume);
}

double SPHFailure::damage_growth_rate(double c_l, double support_radius, std::size_t n_act,
                                      std::size_t n_tot, double crack_speed_factor,
                                      DamageGrowth growth)
{
  if (n_tot == 0 || n_act == 0 || !(support_radius > 0.0) || !(c_l > 0.0)) return 0.0;
  const double rate = crack_speed_factor * c_l / support_radius;    // Owen (2005), eq. 3
  const double n = static_cast<double>(std::min(n_act, n_tot));
  switch (growth) {
    case DamageGrowth::COUNT:
      return n * rate;
    case DamageGrowth::UNWEIGHTED:
      return rate;
    default:
      return n / static_cast<double>(n_tot) * rate;
  }
}

double SPHFailure::damage_cap(std::size_t n_act, std::size_t n_tot, DamageGrowth growth)
{
  if (n_tot == 0) return 0.0;
  if (growth == DamageGrowth::UNWEIGHTED) return n_act > 0 ? 1.0 : 0.0;
  return static_cast<double>(std::min(n_act, n_tot)) / static_cast<double>(n_tot);
}

double SPHFailure::advance_damage(double damage, double rate, double dt, double cap)
{
  const double d0 = std::min(1.0, std::max(0.0, damage));
  const double dmax = std::min(1.0, std::max(0.0, cap));
  if (!(rate > 0.0) || !(dt > 0.0) || d0 >= dmax) return d0;
  // D^(1/3) is linear in time at a constant rate: exact over the step
  const double x = std::cbrt(d0) + rate * dt;
  // compare in D^(1/3) so that reaching the cap gives the cap itself
  if (x >= std::cbrt(dmax)) return dmax;
  return std::max(d0, std::min(dmax, x * x * x));
}

/* ---------------------------------------------------------------------- */

GradyKippDamage::GradyKippDamage(const DamageParams &params) : params_(params)
{
  params_.validate();
}

DamageStepInfo GradyKippDamage::step_strain(double strain, double c_l, double support_radius,
                                            const double *flaws, std::size_t nflaws, double dt,
                                            double &damage, double &strain_hist) const
{
  DamageStepInfo info;
  info.strain = strain;
  // a NaN strain (broken stress) must neither activate flaws (upper_bound
  // would count them all) nor enter the history
  const double eps_now = std::isnan(strain) ? 0.0 : strain;
  strain_hist = std::max(strain_hist, eps_now);
  const double eps_act = params_.activation_history ? strain_hist : eps_now;
  info.n_active = count_activated_flaws(flaws, nflaws, eps_act);
  info.rate = damage_growth_rate(c_l, support_radius, info.n_active, nflaws,
                                 params_.crack_speed_factor, params_.growth);
  damage = advance_damage(damage, info.rate, dt,
                          damage_cap(info.n_active, nflaws, params_.growth));
  return info;
}

DamageStepInfo GradyKippDamage::step(const DamageInput &in, double dt, double &damage,
                                     double &strain_hist) const
{
  const double youngs = youngs_modulus(in.bulk, in.shear);
  if (!(youngs > 0.0)) {
    // no tensile modulus (fluid or melted): no strain measure, no growth;
    // damage and history are kept
    DamageStepInfo info;
    info.n_active = count_activated_flaws(in.flaws, in.nflaws,
                                          params_.activation_history ? strain_hist : 0.0);
    damage = std::min(1.0, std::max(0.0, damage));
    return info;
  }
  const double sigma_t = max_principal_stress(in.stress, in.pressure);
  const double strain = damage_strain(sigma_t, youngs, damage, params_.effective_strain);
  const double c_l = longitudinal_sound_speed(in.bulk, in.shear, in.rho);
  return step_strain(strain, c_l, in.support_radius, in.flaws, in.nflaws, dt, damage, strain_hist);
}
