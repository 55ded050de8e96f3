/* ----------------------------------------------------------------------
   SPH-FAILURE package for LAMMPS: breeding bookkeeping (sph_breeding.h)
------------------------------------------------------------------------- */

#include "sph_breeding.h"

namespace SPHFailure {

void emit_parcel(NodeBalance &parent, double dm, Parcel &out)
{
  const double *v = parent.v;
  out.mass += dm;
  for (int k = 0; k < 3; k++) out.momentum[k] += dm * v[k];
  out.kinetic += 0.5 * dm * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  out.internal += dm * parent.energy;
  out.volume += dm / parent.rho;
  out.energy_rate += dm * parent.energy_rate;
  out.volume_rate += dm * parent.rho_rate / (parent.rho * parent.rho);
  const double share = dm / parent.mass;
  for (int k = 0; k < 3; k++) {
    out.force[k] += share * parent.force[k];
    parent.force[k] -= share * parent.force[k];
  }
  parent.mass -= dm;
}

void absorb_parcel(NodeBalance &node, const Parcel &in)
{
  const double m = node.mass, mnew = m + in.mass;
  double vnew[3], ke_before = in.kinetic, ke_after = 0.0;
  for (int k = 0; k < 3; k++) {
    ke_before += 0.5 * m * node.v[k] * node.v[k];
    vnew[k] = (m * node.v[k] + in.momentum[k]) / mnew;
    ke_after += 0.5 * mnew * vnew[k] * vnew[k];
  }
  const double rho = node.rho;
  const double volume = m / rho + in.volume;
  const double volume_rate = -m * node.rho_rate / (rho * rho) - in.volume_rate;
  node.energy = (m * node.energy + in.internal + (ke_before - ke_after)) / mnew;
  node.energy_rate = (m * node.energy_rate + in.energy_rate) / mnew;
  node.rho = mnew / volume;
  node.rho_rate = -node.rho * node.rho * volume_rate / mnew;
  for (int k = 0; k < 3; k++) {
    node.v[k] = vnew[k];
    node.force[k] += in.force[k];
  }
  node.mass = mnew;
}

void parcel_to_array(const Parcel &p, double *a)
{
  a[0] = p.mass;
  for (int k = 0; k < 3; k++) a[1 + k] = p.momentum[k];
  a[4] = p.kinetic;
  a[5] = p.internal;
  a[6] = p.volume;
  for (int k = 0; k < 3; k++) a[7 + k] = p.force[k];
  a[10] = p.energy_rate;
  a[11] = p.volume_rate;
}

Parcel parcel_from_array(const double *a)
{
  Parcel p;
  p.mass = a[0];
  for (int k = 0; k < 3; k++) p.momentum[k] = a[1 + k];
  p.kinetic = a[4];
  p.internal = a[5];
  p.volume = a[6];
  for (int k = 0; k < 3; k++) p.force[k] = a[7 + k];
  p.energy_rate = a[10];
  p.volume_rate = a[11];
  return p;
}

}    // namespace SPHFailure
