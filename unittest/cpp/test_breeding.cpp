// Breeding bookkeeping (Owen 2005, eqs. 4-5; sph_breeding.h): a parcel that
// leaves a parent and merges into its bred node conserves mass, momentum and
// total energy to round-off; the merger loses kinetic energy to heat; the
// volumes add; the parent keeps its velocity, specific state and
// acceleration; the forces and rates are passed on in proportion.

#include "sph_breeding.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace SPHFailure;

namespace {

NodeBalance random_node(std::mt19937 &rng, double mass)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  NodeBalance n;
  n.mass = mass;
  for (int k = 0; k < 3; k++) {
    n.v[k] = 300.0 * u(rng);
    n.force[k] = 1.0e3 * u(rng);
  }
  n.energy = 1.0e5 * (1.5 + u(rng));
  n.rho = 7900.0 * (1.0 + 0.1 * u(rng));
  n.energy_rate = 1.0e9 * u(rng);
  n.rho_rate = 1.0e6 * u(rng);
  return n;
}

struct Totals {
  double mass, momentum[3], energy, volume, force[3];
};

Totals totals(const NodeBalance &a, const NodeBalance &b)
{
  Totals t;
  t.mass = a.mass + b.mass;
  t.energy = 0.0;
  for (const NodeBalance *n : {&a, &b}) {
    const double v2 = n->v[0] * n->v[0] + n->v[1] * n->v[1] + n->v[2] * n->v[2];
    t.energy += n->mass * (n->energy + 0.5 * v2);
  }
  for (int k = 0; k < 3; k++) {
    t.momentum[k] = a.mass * a.v[k] + b.mass * b.v[k];
    t.force[k] = a.force[k] + b.force[k];
  }
  t.volume = a.mass / a.rho + b.mass / b.rho;
  return t;
}

}    // namespace

TEST(Breeding, ParcelConservesMassMomentumEnergyVolumeAndForce)
{
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> frac(0.01, 0.99);
  for (int trial = 0; trial < 200; trial++) {
    NodeBalance parent = random_node(rng, 3.16e-2);
    NodeBalance bred = random_node(rng, 3.16e-2 * frac(rng) * 0.5);
    const NodeBalance parent0 = parent;
    const Totals before = totals(parent, bred);
    const double dm = frac(rng) * parent.mass;
    Parcel p;
    emit_parcel(parent, dm, p);
    double flat[kParcelSize];
    parcel_to_array(p, flat);    // as communicated
    absorb_parcel(bred, parcel_from_array(flat));
    const Totals after = totals(parent, bred);
    EXPECT_NEAR(after.mass, before.mass, 1e-15 * before.mass);
    const double pscale = before.mass * 300.0;
    for (int k = 0; k < 3; k++) {
      EXPECT_NEAR(after.momentum[k], before.momentum[k], 1e-14 * pscale);
      EXPECT_NEAR(after.force[k], before.force[k], 1e-12 * 1.0e3);
    }
    EXPECT_NEAR(after.energy, before.energy, 1e-14 * before.energy);
    EXPECT_NEAR(after.volume, before.volume, 1e-14 * before.volume);
    // the parent keeps its velocity, specific state and acceleration
    for (int k = 0; k < 3; k++) {
      EXPECT_EQ(parent.v[k], parent0.v[k]);
      EXPECT_NEAR(parent.force[k] / parent.mass, parent0.force[k] / parent0.mass,
                  1e-12 * std::fabs(parent0.force[k] / parent0.mass) + 1e-300);
    }
    EXPECT_EQ(parent.energy, parent0.energy);
    EXPECT_EQ(parent.rho, parent0.rho);
  }
}

TEST(Breeding, MergerTurnsTheLostKineticEnergyIntoHeat)
{
  // a bred node at rest takes in a parcel moving at v: the merged node
  // moves at dm v / (m + dm) and gains the kinetic energy lost, the reduced
  // mass times v^2 / 2, as internal energy
  NodeBalance bred;
  bred.mass = 2.0;
  bred.energy = 10.0;
  bred.rho = 1000.0;
  NodeBalance parent = bred;
  parent.mass = 5.0;
  parent.v[0] = 4.0;
  Parcel p;
  emit_parcel(parent, 1.0, p);
  absorb_parcel(bred, p);
  EXPECT_DOUBLE_EQ(bred.mass, 3.0);
  EXPECT_DOUBLE_EQ(bred.v[0], 4.0 / 3.0);
  const double lost = 0.5 * (2.0 * 1.0 / 3.0) * 16.0;    // mu v^2 / 2
  EXPECT_DOUBLE_EQ(bred.energy, (2.0 * 10.0 + 1.0 * 10.0 + lost) / 3.0);
}

TEST(Breeding, VolumesAndTheirRatesAdd)
{
  NodeBalance bred;
  bred.mass = 1.0;
  bred.rho = 1000.0;
  bred.rho_rate = 50.0;
  NodeBalance parent;
  parent.mass = 4.0;
  parent.rho = 2000.0;
  parent.rho_rate = -300.0;
  parent.energy_rate = 7.0;
  bred.energy_rate = 1.0;
  Parcel p;
  emit_parcel(parent, 2.0, p);
  absorb_parcel(bred, p);
  // V = 1/1000 + 2/2000 = 2e-3 for 3 kg
  EXPECT_DOUBLE_EQ(bred.rho, 1500.0);
  // dV/dt = -(1/1000^2) 50 - (2/2000^2) (-300) = -5e-5 + 1.5e-4 = 1e-4
  EXPECT_NEAR(bred.rho_rate, -1500.0 * 1500.0 / 3.0 * 1.0e-4, 1e-9);
  // energy rates weighted by mass: (1 x 1 + 2 x 7) / 3
  EXPECT_DOUBLE_EQ(bred.energy_rate, 5.0);
  EXPECT_DOUBLE_EQ(parent.mass, 2.0);
}
