/* ----------------------------------------------------------------------
   SPH-FAILURE package: tests of the Grady-Kipp / Benz-Asphaug damage law
   (sph_damage.h)
------------------------------------------------------------------------- */

#include "sph_damage.h"
#include "sph_flaws.h"
#include "sph_params.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace SPHFailure;

namespace {
// the tests of the growth law below work out the fraction law (Spheral's)
// by hand; the other laws are tested in RateAndCapOfEachGrowthLaw
GradyKippDamage fraction_law()
{
  DamageParams p;
  p.growth = DamageGrowth::FRACTION;
  return GradyKippDamage(p);
}

// R diag(l) R^T for a rotation R from a unit quaternion
void rotated_tensor(const double l[3], const double quat[4], double out[6])
{
  double w = quat[0], x = quat[1], y = quat[2], z = quat[3];
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  w /= n;
  x /= n;
  y /= n;
  z /= n;
  const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  auto c = [&](int i, int j) {
    double s = 0.0;
    for (int k = 0; k < 3; ++k) s += r[i][k] * l[k] * r[j][k];
    return s;
  };
  out[0] = c(0, 0);
  out[1] = c(1, 1);
  out[2] = c(2, 2);
  out[3] = c(0, 1);
  out[4] = c(0, 2);
  out[5] = c(1, 2);
}

// K = 8, G = 3 give E = 9*8*3/(24 + 3) = 8 exactly (stress/E exact for
// stresses that are multiples of powers of two); rho = 12 gives
// c_l = sqrt((8 + 4)/12) = 1
static constexpr double kBulk = 8.0, kShear = 3.0, kRho = 12.0;

}    // namespace

/* ---------------------------------------------------------------------- */
// eigenvalues and the strain measure

TEST(DamageStrain, EigenvaluesDiagonalAndKnown)
{
  const double d[6] = {1.0, -3.0, 2.0, 0.0, 0.0, 0.0};
  double e[3];
  sym3_eigenvalues(d, e);
  EXPECT_EQ(e[0], 2.0);
  EXPECT_EQ(e[1], 1.0);
  EXPECT_EQ(e[2], -3.0);

  // [[2,1,0],[1,2,0],[0,0,3]]: eigenvalues 3 (double) and 1
  const double a[6] = {2.0, 2.0, 3.0, 1.0, 0.0, 0.0};
  sym3_eigenvalues(a, e);
  EXPECT_NEAR(e[0], 3.0, 1e-7);
  EXPECT_NEAR(e[1], 3.0, 1e-7);
  EXPECT_NEAR(e[2], 1.0, 1e-14);

  // [[4,1,1],[1,4,1],[1,1,4]]: 6 and 3 (double)
  const double b[6] = {4.0, 4.0, 4.0, 1.0, 1.0, 1.0};
  sym3_eigenvalues(b, e);
  EXPECT_NEAR(e[0], 6.0, 1e-13);
  EXPECT_NEAR(e[1], 3.0, 1e-7);
  EXPECT_NEAR(e[2], 3.0, 1e-7);

  const double zero[6] = {0, 0, 0, 0, 0, 0};
  EXPECT_EQ(sym3_max_eigenvalue(zero), 0.0);
  const double bad[6] = {NAN, 0, 0, 0, 0, 0};
  EXPECT_TRUE(std::isnan(sym3_max_eigenvalue(bad)));
}

TEST(DamageStrain, EigenvaluesOfRotatedTensors)
{
  std::mt19937_64 gen(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst_simple = 0.0, worst_double = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    const double q[4] = {u(gen), u(gen), u(gen), u(gen)};
    // stress-like magnitudes in Pa; every third case has a double top root
    const double scale = std::pow(10.0, 12.0 * (u(gen) + 1.0) - 4.0);
    double l[3] = {u(gen) * scale, u(gen) * scale, u(gen) * scale};
    std::sort(l, l + 3, [](double a, double b) { return a > b; });
    const bool twin = trial % 3 == 0;
    if (twin) l[1] = l[0];
    double t[6], e[3];
    rotated_tensor(l, q, t);
    sym3_eigenvalues(t, e);
    const double norm = std::max({std::fabs(l[0]), std::fabs(l[1]), std::fabs(l[2])});
    double &worst = twin ? worst_double : worst_simple;
    for (int i = 0; i < 3; ++i) worst = std::max(worst, std::fabs(e[i] - l[i]) / norm);
    ASSERT_GE(e[0], e[1]);
    ASSERT_GE(e[1], e[2]);
  }
  std::printf("[          ] eigenvalue error / |sigma|: %.2g (distinct), %.2g (double root)\n",
              worst_simple, worst_double);
  EXPECT_LT(worst_simple, 1e-7);
  EXPECT_LT(worst_double, 1e-7);

  // extreme magnitudes do not overflow or underflow
  const double l[3] = {3.0e300, 1.0e300, -2.0e300}, q[4] = {0.3, 0.5, -0.2, 0.7};
  double t[6], e[3];
  rotated_tensor(l, q, t);
  sym3_eigenvalues(t, e);
  EXPECT_NEAR(e[0] / 3.0e300, 1.0, 1e-12);
  const double s[3] = {3.0e-300, 1.0e-300, -2.0e-300};
  rotated_tensor(s, q, t);
  sym3_eigenvalues(t, e);
  EXPECT_NEAR(e[0] / 3.0e-300, 1.0, 1e-12);
}

// plane (2-D) tensors take the closed-form path: rotations about z of
// diag(l1, l2, l3), l3 anywhere in the order
TEST(DamageStrain, EigenvaluesOfPlaneTensors)
{
  for (double l3 : {5.0, 0.5, -9.0}) {
    for (int k = 0; k < 36; k++) {
      const double th = (k + 0.21) * 3.14159265358979323846 / 18.0;
      const double c = std::cos(th), s = std::sin(th);
      const double l1 = 2.0e9, l2 = -3.0e8;
      const double t[6] = {c * c * l1 + s * s * l2, s * s * l1 + c * c * l2, l3 * 1e8,
                           c * s * (l1 - l2), 0.0, 0.0};
      double ref[3] = {l1, l2, l3 * 1e8}, e[3];
      std::sort(ref, ref + 3, [](double a, double b) { return a > b; });
      sym3_eigenvalues(t, e);
      for (int i = 0; i < 3; i++) EXPECT_NEAR(e[i], ref[i], 1e-6 * l1) << "theta " << th;
    }
  }
  // extreme magnitudes neither overflow nor underflow on the plane path
  for (double big : {1.0e300, 1.0e-300}) {
    const double c = std::cos(0.3), s = std::sin(0.3), l1 = 3.0 * big, l2 = -2.0 * big;
    const double t[6] = {c * c * l1 + s * s * l2, s * s * l1 + c * c * l2, big,
                         c * s * (l1 - l2), 0.0, 0.0};
    double e[3];
    sym3_eigenvalues(t, e);
    EXPECT_NEAR(e[0] / l1, 1.0, 1e-12);
    EXPECT_NEAR(e[1] / big, 1.0, 1e-12);
    EXPECT_NEAR(e[2] / l2, 1.0, 1e-12);
  }
}

TEST(DamageStrain, HandMadeStress)
{
  const double E = youngs_modulus(kBulk, kShear);
  EXPECT_EQ(E, 8.0);
  EXPECT_DOUBLE_EQ(youngs_modulus(2.0, 1.0), 18.0 / 7.0);
  EXPECT_EQ(youngs_modulus(5.0, 0.0), 0.0);    // fluid
  EXPECT_EQ(longitudinal_sound_speed(kBulk, kShear, kRho), 1.0);
  EXPECT_DOUBLE_EQ(longitudinal_sound_speed(3.0, 0.0, 3.0), 1.0);

  // uniaxial tension sigma_xx = s, written as S = diag(s,0,0), P = 0 ...
  const double s = 3.0e-3 * E;
  const double uni[6] = {s, 0, 0, 0, 0, 0};
  EXPECT_DOUBLE_EQ(damage_strain(max_principal_stress(uni, 0.0), E, 0.0, true), s / E);
  // ... and as its deviator with the pressure P = -s/3
  const double dev[6] = {2 * s / 3, -s / 3, -s / 3, 0, 0, 0};
  EXPECT_NEAR(damage_strain(max_principal_stress(dev, -s / 3), E, 0.0, true), s / E, 1e-15);
  // hydrostatic tension P < 0: eps = -P/E
  const double none[6] = {0, 0, 0, 0, 0, 0};
  EXPECT_EQ(damage_strain(max_principal_stress(none, -2.0), E, 0.0, true), 0.25);
  // compression gives a negative strain
  EXPECT_LT(damage_strain(max_principal_stress(none, 5.0), E, 0.0, true), 0.0);
  // the rotated uniaxial tensor gives the same largest eigenvalue
  const double l[3] = {s, 0.0, 0.0}, q[4] = {0.9, -0.3, 0.2, 0.4};
  double rot[6];
  rotated_tensor(l, q, rot);
  EXPECT_NE(rot[3], 0.0);
  EXPECT_NEAR(max_principal_stress(rot, 0.0), s, 1e-15 * s * 10);

  // effective strain: divided by (1 - D); plain for D = 1 or when disabled
  EXPECT_DOUBLE_EQ(damage_strain(s, E, 0.5, true), 2.0 * s / E);
  EXPECT_DOUBLE_EQ(damage_strain(s, E, 0.5, false), s / E);
  EXPECT_DOUBLE_EQ(damage_strain(s, E, 1.0, true), s / E);
  // no modulus: no strain
  EXPECT_EQ(damage_strain(s, 0.0, 0.0, true), 0.0);
}

/* ---------------------------------------------------------------------- */
// building blocks of the growth law

TEST(DamageGrowth, ActivationCountAndRate)
{
  const double f[4] = {1e-3, 2e-3, 2e-3, 5e-3};
  EXPECT_EQ(count_activated_flaws(f, 4, 0.0), 0U);
  EXPECT_EQ(count_activated_flaws(f, 4, std::nextafter(1e-3, 0.0)), 0U);
  EXPECT_EQ(count_activated_flaws(f, 4, 1e-3), 1U);    // eps_f <= eps activates
  EXPECT_EQ(count_activated_flaws(f, 4, 2e-3), 3U);
  EXPECT_EQ(count_activated_flaws(f, 4, 1.0), 4U);
  EXPECT_EQ(count_activated_flaws(nullptr, 0, 1.0), 0U);

  // (n_act/n_tot) 0.4 c_l / R_s
  EXPECT_DOUBLE_EQ(damage_growth_rate(5000.0, 2e-3, 1, 4, 0.4), 0.25 * 0.4 * 5000.0 / 2e-3);
  EXPECT_DOUBLE_EQ(damage_growth_rate(5000.0, 2e-3, 4, 4, 0.4), 0.4 * 5000.0 / 2e-3);
  EXPECT_EQ(damage_growth_rate(5000.0, 2e-3, 0, 4, 0.4), 0.0);
  EXPECT_EQ(damage_growth_rate(5000.0, 2e-3, 0, 0, 0.4), 0.0);
  EXPECT_EQ(damage_growth_rate(5000.0, 0.0, 2, 4, 0.4), 0.0);
  EXPECT_EQ(damage_cap(1, 4), 0.25);
  EXPECT_EQ(damage_cap(4, 4), 1.0);
  EXPECT_EQ(damage_cap(0, 0), 0.0);
}

// the three ways the activated flaws enter eq. 3 of Owen (2005)
TEST(DamageGrowth, RateAndCapOfEachGrowthLaw)
{
  const double base = 0.4 * 5000.0 / 2e-3;
  // Benz & Asphaug (1995): n_act times the rate of one crack, capped by the fraction
  EXPECT_DOUBLE_EQ(damage_growth_rate(5000.0, 2e-3, 3, 4, 0.4, DamageGrowth::COUNT), 3 * base);
  EXPECT_DOUBLE_EQ(damage_growth_rate(5000.0, 2e-3, 9, 4, 0.4, DamageGrowth::COUNT), 4 * base);
  EXPECT_EQ(damage_cap(3, 4, DamageGrowth::COUNT), 0.75);
  // eq. 3 as written: the full rate from the first active flaw on, up to D = 1
  EXPECT_DOUBLE_EQ(damage_growth_rate(5000.0, 2e-3, 1, 4, 0.4, DamageGrowth::UNWEIGHTED), base);
  EXPECT_DOUBLE_EQ(damage_growth_rate(5000.0, 2e-3, 4, 4, 0.4, DamageGrowth::UNWEIGHTED), base);
  EXPECT_EQ(damage_cap(1, 4, DamageGrowth::UNWEIGHTED), 1.0);
  EXPECT_EQ(damage_cap(0, 4, DamageGrowth::UNWEIGHTED), 0.0);
  for (auto g : {DamageGrowth::FRACTION, DamageGrowth::COUNT, DamageGrowth::UNWEIGHTED})
    EXPECT_EQ(damage_growth_rate(5000.0, 2e-3, 0, 4, 0.4, g), 0.0);

  // one active flaw of 4, unweighted: D^(1/3) = rate t, so D = 1 at t = R_s / c_g
  DamageParams p;
  p.growth = DamageGrowth::UNWEIGHTED;
  const GradyKippDamage law(p);
  const double flaws[4] = {1e-3, 2e-2, 3e-2, 4e-2};
  double damage = 0.0, hist = 0.0;
  const double t_fail = 2e-3 / (0.4 * 5000.0);
  const int n = 100;
  for (int k = 0; k < n / 2; k++)
    law.step_strain(1.5e-3, 5000.0, 2e-3, flaws, 4, t_fail / n, damage, hist);
  EXPECT_NEAR(damage, 0.125, 1e-12);    // (1/2)^3 at half the time
  for (int k = 0; k < n / 2; k++)
    law.step_strain(1.5e-3, 5000.0, 2e-3, flaws, 4, t_fail / n, damage, hist);
  EXPECT_NEAR(damage, 1.0, 1e-12);
}

// R_s of eq. 3: the kernel support of Owen (2005), or the node spacing
TEST(DamageGrowth, CrackRadius)
{
  EXPECT_EQ(crack_radius(CrackRadius::SUPPORT, 2.6e-3, 1e-6, 2), 2.6e-3);
  EXPECT_EQ(crack_radius(CrackRadius::SUPPORT, 2.6e-3, 0.0, 3), 2.6e-3);
  EXPECT_DOUBLE_EQ(crack_radius(CrackRadius::SPACING, 2.6e-3, 1e-6, 2), 1e-3);    // area dx^2
  EXPECT_DOUBLE_EQ(crack_radius(CrackRadius::SPACING, 2.6e-3, 8e-9, 3), 2e-3);    // volume dx^3
  EXPECT_DOUBLE_EQ(crack_radius(CrackRadius::SPACING, 2.6e-3, 3e-3, 1), 3e-3);    // length dx
  EXPECT_EQ(crack_radius(CrackRadius::SPACING, 2.6e-3, 0.0, 2), 0.0);
  EXPECT_EQ(crack_radius(CrackRadius::SPACING, 2.6e-3, -1.0, 3), 0.0);
  // no radius, no growth
  EXPECT_EQ(damage_growth_rate(5000.0, crack_radius(CrackRadius::SPACING, 1.0, 0.0, 2), 1, 1, 0.4),
            0.0);
  EXPECT_EQ(DamageParams().radius, CrackRadius::SPACING);
  EXPECT_EQ(DamageParams().growth, DamageGrowth::UNWEIGHTED);
}

TEST(DamageGrowth, AdvanceIsExactForConstantRate)
{
  // D^(1/3) grows linearly: from 0, D(dt) = (rate dt)^3
  EXPECT_NEAR(advance_damage(0.0, 2.0, 0.1, 1.0), 0.008, 1e-17);
  // many small steps = one big step (closed form, no truncation error)
  double d = 0.0;
  for (int i = 0; i < 1000; ++i) d = advance_damage(d, 2.0, 1e-4, 1.0);
  EXPECT_NEAR(d, 0.008, 1e-14);
  // from a given D
  EXPECT_NEAR(advance_damage(0.125, 1.0, 0.25, 1.0), 0.421875, 1e-15);    // (0.5+0.25)^3
  // the cap: reached within the step gives the cap exactly
  EXPECT_EQ(advance_damage(0.0, 10.0, 1.0, 0.25), 0.25);
  EXPECT_EQ(advance_damage(0.9, 10.0, 1.0, 1.0), 1.0);
  // irreversible: a cap below D (fewer active flaws) keeps D
  EXPECT_EQ(advance_damage(0.5, 10.0, 1.0, 0.25), 0.5);
  EXPECT_EQ(advance_damage(0.5, 0.0, 1.0, 1.0), 0.5);
  // D is kept in [0, 1]
  EXPECT_EQ(advance_damage(-0.1, 0.0, 1.0, 1.0), 0.0);
  EXPECT_EQ(advance_damage(1.5, 0.0, 1.0, 1.0), 1.0);
  EXPECT_EQ(advance_damage(0.0, 1.0, 1.0, 7.0), 1.0);
}

TEST(DamageGrowth, ParamsValidation)
{
  DamageParams p;
  EXPECT_EQ(p.crack_speed_factor, 0.4);
  EXPECT_TRUE(p.effective_strain);
  EXPECT_TRUE(p.activation_history);
  EXPECT_NO_THROW(GradyKippDamage{p});
  p.crack_speed_factor = 0.0;
  EXPECT_THROW(GradyKippDamage{p}, SPHInputError);
  p.crack_speed_factor = -0.4;
  EXPECT_THROW(p.validate(), SPHInputError);
  p.crack_speed_factor = 1.5;
  EXPECT_THROW(p.validate(), SPHInputError);
  p.crack_speed_factor = NAN;
  EXPECT_THROW(p.validate(), SPHInputError);
}

/* ---------------------------------------------------------------------- */
// one node under a constant imposed strain rate

namespace {

// drive one node with uniaxial tension at strain eps(t) = edot t; the stress
// it carries is the damaged one, (1 - D) E eps, as the strength and EOS
// scaling give it
struct Node {
  GradyKippDamage model = fraction_law();
  std::vector<double> flaws;
  double support_radius;
  double damage = 0.0, hist = 0.0;

  DamageStepInfo step(double eps, double dt)
  {
    const double E = youngs_modulus(kBulk, kShear);
    const double s[6] = {(1.0 - damage) * E * eps, 0, 0, 0, 0, 0};
    DamageInput in;
    in.stress = s;
    in.pressure = 0.0;
    in.bulk = kBulk;
    in.shear = kShear;
    in.rho = kRho;
    in.support_radius = support_radius;
    in.flaws = flaws.data();
    in.nflaws = flaws.size();
    return model.step(in, dt, damage, hist);
  }
};

}    // namespace

TEST(DamageODE, OnsetAtWeakestFlaw)
{
  // strain steps of 2^-12 and E = 8: the strain is exact; the weakest
  // flaw 37 * 2^-12 is reached exactly at step 37
  const double de = std::ldexp(1.0, -12);
  Node node{fraction_law(), {37 * de, 50 * de}, 0.1};
  for (int n = 0; n < 60; ++n) {
    const DamageStepInfo info = node.step(n * de, 1e-3);
    EXPECT_EQ(info.strain, n * de);
    if (n < 37) {
      ASSERT_EQ(node.damage, 0.0) << "step " << n;
      ASSERT_EQ(info.n_active, 0U);
    } else {
      ASSERT_GT(node.damage, 0.0) << "step " << n;
      ASSERT_EQ(info.n_active, n < 50 ? 1U : 2U);
    }
  }

  // with a seeded flaw table: onset at the first step whose strain reaches
  // the node's weakest flaw
  const auto ids = std::vector<int64_t>{1, 2, 3, 4, 5, 6, 7, 8};
  const FlawTable t = seed_flaws(ids, 8.8e10, 2.63, 1e-6, 99, ids);
  for (std::size_t i = 0; i < t.size(); ++i) {
    GradyKippDamage model = fraction_law();
    double d = 0.0, hist = 0.0;
    const double deps = t.weakest(i) / 100.37;
    int onset = -1;
    for (int n = 0; n < 200 && onset < 0; ++n) {
      model.step_strain(n * deps, 5000.0, 1e-3, t.begin(i), t.count(i), 1e-9, d, hist);
      if (d > 0.0) onset = n;
    }
    EXPECT_EQ(onset, 101) << "node " << i;
  }
}

TEST(DamageODE, MatchesClosedFormWithActivationSchedule)
{
  // Three flaws reached at t = 1, 2, 3 (eps = 1e-3 t; the flaws sit half a
  // step below, so the activation step does not hang on rounding).  With
  // g = 0.4 c_l / R_s and the activated fraction a/3, x = D^(1/3) obeys
  //   dx/dt = (a/3) g  while  x < (a/3)^(1/3),  then holds at the cap.
  // Case A, g = 0.3 (cap never binds before a = 3):
  //   x = 0.1 (t-1)           1 <= t <= 2    (x(2) = 0.1 < (1/3)^(1/3))
  //   x = 0.1 + 0.2 (t-2)     2 <= t <= 3    (x(3) = 0.3 < (2/3)^(1/3))
  //   x = 0.3 + 0.3 (t-3)     3 <= t <= 16/3 (x = 1)
  // Case B, g = 3 (the cap binds on every plateau), c_a = (a/3)^(1/3):
  //   x = t-1 up to c_1 at t = 1 + c_1 < 2, x = c_1 to t = 2,
  //   x = c_1 + 2 (t-2) up to c_2 at t = 2 + (c_2-c_1)/2 < 3, x = c_2 to t = 3,
  //   x = c_2 + 3 (t-3) up to 1 at t = 3 + (1-c_2)/3.
  //   On the plateaus D is the cap itself, 1/3 and 2/3.
  // The integrator is exact for piecewise constant rates whose changes fall
  // on step boundaries, as here: agreement to rounding.
  const double dt = std::ldexp(1.0, -10);
  for (double g : {0.3, 3.0}) {
    const double rs = 0.4 * 1.0 / g;    // c_l = 1
    const double rate = 0.4 * longitudinal_sound_speed(kBulk, kShear, kRho) / rs;
    auto closed = [&](double t) {
      const double c1 = std::cbrt(1.0 / 3.0), c2 = std::cbrt(2.0 / 3.0);
      double x = 0.0;
      if (t <= 1.0) return 0.0;
      x = std::min((rate / 3.0) * (std::min(t, 2.0) - 1.0), c1);
      if (t <= 2.0) return x == c1 ? 1.0 / 3.0 : x * x * x;
      x = std::min(x + (2.0 * rate / 3.0) * (std::min(t, 3.0) - 2.0), c2);
      if (t <= 3.0) return x == c2 ? 2.0 / 3.0 : x * x * x;
      x = std::min(x + rate * (t - 3.0), 1.0);
      return x * x * x;
    };
    Node node{fraction_law(), {1e-3 * (1 - dt / 2), 1e-3 * (2 - dt / 2), 1e-3 * (3 - dt / 2)},
              rs};
    double worst = 0.0;
    bool hit_cap1 = false;
    for (int n = 0; n < 6 * 1024; ++n) {
      const double t = n * dt;
      node.step(1e-3 * t, dt);
      const double expected = closed(t + dt);
      worst = std::max(worst, std::fabs(node.damage - expected));
      ASSERT_NEAR(node.damage, expected, 1e-12) << "g = " << g << " t = " << t + dt;
      // the cap by the activated fraction
      const double frac = (t >= 3.0) ? 1.0 : (t >= 2.0) ? 2.0 / 3.0 : (t >= 1.0) ? 1.0 / 3.0 : 0.0;
      ASSERT_LE(node.damage, frac);
      if (t + dt > 1.75 && t + dt < 2.0 && node.damage == 1.0 / 3.0) hit_cap1 = true;
    }
    EXPECT_EQ(node.damage, 1.0);
    EXPECT_EQ(hit_cap1, g > 1.0);
    std::printf("[          ] g = %.1f: largest |D - closed form| = %.2g\n", g, worst);
  }
}

TEST(DamageODE, ActivationFromHistoryOrCurrentStrain)
{
  const std::vector<double> flaws = {1e-3, 2e-3, 3e-3, 4e-3};
  for (bool history : {true, false}) {
    DamageParams p;
    p.activation_history = history;
    const GradyKippDamage model(p);
    double d = 0.0, hist = 0.0;
    // load to 2.5e-3 (two flaws active), then unload to 1.5e-3
    model.step_strain(2.5e-3, 1.0, 1.0, flaws.data(), flaws.size(), 1e-3, d, hist);
    const double d1 = d;
    EXPECT_GT(d1, 0.0);
    const DamageStepInfo info =
        model.step_strain(1.5e-3, 1.0, 1.0, flaws.data(), flaws.size(), 1e-3, d, hist);
    EXPECT_EQ(hist, 2.5e-3);
    EXPECT_EQ(info.n_active, history ? 2U : 1U);
    EXPECT_GE(d, d1);    // never heals
    // unloaded completely: history keeps growing, current strain stops
    const double d2 = d;
    model.step_strain(-1e-3, 1.0, 1.0, flaws.data(), flaws.size(), 1e-3, d, hist);
    if (history)
      EXPECT_GT(d, d2);
    else
      EXPECT_EQ(d, d2);
  }
}

TEST(DamageODE, NoGrowthWithoutModulusOrFlaws)
{
  const std::vector<double> flaws = {1e-3};
  const double s[6] = {1.0, 0, 0, 0, 0, 0};
  GradyKippDamage model = fraction_law();
  DamageInput in;
  in.stress = s;
  in.pressure = -1.0;
  in.bulk = 8.0;
  in.shear = 0.0;    // fluid: E = 0
  in.rho = 1.0;
  in.support_radius = 1.0;
  in.flaws = flaws.data();
  in.nflaws = flaws.size();
  double d = 0.0, hist = 0.0;
  const DamageStepInfo info = model.step(in, 1.0, d, hist);
  EXPECT_EQ(d, 0.0);
  EXPECT_EQ(info.rate, 0.0);
  EXPECT_EQ(hist, 0.0);

  // a node without flaws never damages
  in.shear = 3.0;
  in.nflaws = 0;
  model.step(in, 1.0, d, hist);
  EXPECT_EQ(d, 0.0);
  EXPECT_GT(hist, 0.0);

  // a NaN stress neither activates flaws nor enters the history
  const double bad[6] = {NAN, 0, 0, 0, 0, 0};
  in.stress = bad;
  in.nflaws = flaws.size();
  double d2 = 0.0, hist2 = 0.0;
  const DamageStepInfo nan_info = model.step(in, 1.0, d2, hist2);
  EXPECT_EQ(nan_info.n_active, 0U);
  EXPECT_EQ(d2, 0.0);
  EXPECT_EQ(hist2, 0.0);
}

TEST(DamageODE, SeededNodeFailsCompletely)
{
  // a node with its seeded flaws under a steady strain rate: D <= n_act/n_tot
  // at every step, and D = 1 once all flaws are active and time has passed
  const auto ids = std::vector<int64_t>{10, 20, 30};
  const FlawTable t = seed_flaws(ids, 8.8e10, 2.63, 1e-6, 7, ids);
  for (std::size_t i = 0; i < t.size(); ++i) {
    GradyKippDamage model = fraction_law();
    double d = 0.0, hist = 0.0;
    const double c_l = 5821.0, rs = 2.0e-3, dt = 1e-8;
    const double edot = 1e4;
    for (int n = 0; n < 20000; ++n) {
      const DamageStepInfo info =
          model.step_strain(edot * n * dt, c_l, rs, t.begin(i), t.count(i), dt, d, hist);
      ASSERT_LE(d, damage_cap(info.n_active, t.count(i)) + 1e-15);
    }
    EXPECT_LE(*(t.end(i) - 1), edot * 20000 * dt);
    EXPECT_EQ(d, 1.0) << "node " << i << " with " << t.count(i) << " flaws";
  }
}
