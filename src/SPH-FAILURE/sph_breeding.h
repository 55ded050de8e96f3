/* -*- c++ -*- ----------------------------------------------------------
   SPH-FAILURE package for LAMMPS
   Breeding of damaged nodes (Owen 2005, eqs. 4-5): the bookkeeping of the
   mass a damaging parent passes to its bred node.  No LAMMPS dependency.

   A parent of original mass m0 and damage D holds m_U = (1 - D) m0; what it
   owes, dm = m - (1 - D) m0, leaves it as a parcel with the parent's
   velocity v_U, specific internal energy e_U and density rho_U.  The parcel
   carries

     mass dm, momentum dm v_U, kinetic energy dm |v_U|^2 / 2,
     internal energy dm e_U, volume dm / rho_U,

   and its share dm / m of the parent's force and of its rates of the last
   evaluation (which the next step's integrator applies): force (dm/m) f_U,
   energy rate dm de_U/dt, volume rate dm (drho_U/dt) / rho_U^2 (a volume
   m/rho changes at -(m / rho^2) drho/dt).  The parent keeps its velocity,
   specific energy, density and acceleration.

   The bred node of mass m_D takes the parcel in (an inelastic merger):
     m'  = m_D + dm
     v'  = (m_D v_D + dm v_U) / m'                      (momentum)
     e'  = (m_D e_D + dm e_U + Delta K) / m'            (energy)
     Delta K = m_D |v_D|^2/2 + dm |v_U|^2/2 - m' |v'|^2/2 >= 0
     rho' = m' / (m_D / rho_D + dm / rho_U)             (volumes add)
     f'  = f_D + (dm/m) f_U,
     de'/dt   = (m_D de_D/dt + dm de_U/dt) / m'
     drho'/dt = -rho'^2 / m' (dV_D/dt + dV_parcel/dt)
   so mass, momentum and total energy (kinetic + internal) are conserved to
   round-off.  Several parcels (summed) may arrive in one step.
------------------------------------------------------------------------- */

#ifndef SPH_FAILURE_BREEDING_H
#define SPH_FAILURE_BREEDING_H

namespace SPHFailure {

// a parcel, or the sum of parcels, in flight to a bred node (its layout is
// what the LAMMPS layer communicates: kParcelSize doubles)
struct Parcel {
  double mass = 0.0;
  double momentum[3] = {0.0, 0.0, 0.0};
  double kinetic = 0.0;
  double internal = 0.0;       // dm e_U
  double volume = 0.0;         // dm / rho_U
  double force[3] = {0.0, 0.0, 0.0};
  double energy_rate = 0.0;    // dm de_U/dt
  double volume_rate = 0.0;    // dm (drho_U/dt) / rho_U^2
};
constexpr int kParcelSize = 12;

// the state of a node as the bookkeeping sees it
struct NodeBalance {
  double mass = 0.0;
  double v[3] = {0.0, 0.0, 0.0};
  double energy = 0.0;    // specific internal energy
  double rho = 0.0;
  double force[3] = {0.0, 0.0, 0.0};
  double energy_rate = 0.0;    // de/dt
  double rho_rate = 0.0;       // drho/dt
};

// the parcel dm (0 < dm < parent.mass) leaving 'parent', added to 'out';
// the parent loses the mass and its share of the force
void emit_parcel(NodeBalance &parent, double dm, Parcel &out);

// the bred node 'node' takes in the parcel(s) 'in' (in.mass > 0)
void absorb_parcel(NodeBalance &node, const Parcel &in);

// the flat layout of a Parcel (kParcelSize doubles), for communication
void parcel_to_array(const Parcel &p, double *a);
Parcel parcel_from_array(const double *a);

}    // namespace SPHFailure

#endif
