// Point-wise solid mechanics (sph_solid_math): objectivity of the Jaumann
// rate under rigid rotation, radial return onto the von Mises surface, the
// Monaghan artificial stress and the kernel-gradient correction, each
// against closed-form results.

#include "sph_solid_math.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace SPHFailure;

namespace {
constexpr double kPi = 3.14159265358979323846;

// invariants of a symmetric tensor: trace, second and third principal invariants
void invariants(const double S[6], double inv[3])
{
  const double xx = S[0], yy = S[1], zz = S[2], xy = S[3], xz = S[4], yz = S[5];
  inv[0] = xx + yy + zz;
  inv[1] = xx * yy + yy * zz + zz * xx - xy * xy - xz * xz - yz * yz;
  inv[2] = xx * (yy * zz - yz * yz) - xy * (xy * zz - yz * xz) + xz * (xy * yz - yy * xz);
}
}    // namespace

// rigid rotation about z at rate w: L = [[0,-w,0],[w,0,0],[0,0,0]]; integrating
// dS/dt = Omega S - S Omega with RK4 over one quarter turn must rotate S by 90
// degrees (S_xx <-> S_yy, S_xy -> -S_xy) and keep all invariants
TEST(SolidMath, JaumannRateIsObjectiveUnderRigidRotation)
{
  const double w = 2.0e3;
  const double L[9] = {0, -w, 0, w, 0, 0, 0, 0, 0};
  double S[6] = {3.0e8, -1.0e8, -2.0e8, 1.5e8, 0.7e8, -0.4e8};
  const double S0[6] = {S[0], S[1], S[2], S[3], S[4], S[5]};
  double inv0[3];
  invariants(S, inv0);
  const double T = 0.5 * kPi / w;
  const int nsteps = 2000;
  const double dt = T / nsteps;
  for (int n = 0; n < nsteps; n++) {
    double k1[6], k2[6], k3[6], k4[6], tmp[6];
    jaumann_rate(L, S, 5.0e10, k1);    // G multiplies D = 0: irrelevant
    for (int k = 0; k < 6; k++) tmp[k] = S[k] + 0.5 * dt * k1[k];
    jaumann_rate(L, tmp, 5.0e10, k2);
    for (int k = 0; k < 6; k++) tmp[k] = S[k] + 0.5 * dt * k2[k];
    jaumann_rate(L, tmp, 5.0e10, k3);
    for (int k = 0; k < 6; k++) tmp[k] = S[k] + dt * k3[k];
    jaumann_rate(L, tmp, 5.0e10, k4);
    for (int k = 0; k < 6; k++) S[k] += dt / 6.0 * (k1[k] + 2 * k2[k] + 2 * k3[k] + k4[k]);
  }
  double inv[3];
  invariants(S, inv);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(inv[k], inv0[k], 1e-9 * std::fabs(inv0[k]) + 1e-3);
  // R(90 deg) S0 R^T: xx <- yy, yy <- xx, xy <- -xy, xz <- -yz, yz <- xz
  const double expected[6] = {S0[1], S0[0], S0[2], -S0[3], -S0[5], S0[4]};
  for (int k = 0; k < 6; k++) EXPECT_NEAR(S[k], expected[k], 1e-6 * 3.0e8) << k;
}

// pure uniaxial strain rate D = diag(d, 0, 0): dS = 2G (D - tr D / 3 I)
TEST(SolidMath, JaumannRateOfUniaxialStrain)
{
  const double d = -1.0e4, G = 8.0e10;
  const double L[9] = {d, 0, 0, 0, 0, 0, 0, 0, 0};
  const double S[6] = {0, 0, 0, 0, 0, 0};
  double dS[6];
  jaumann_rate(L, S, G, dS);
  EXPECT_DOUBLE_EQ(dS[0], 2 * G * (2.0 / 3.0) * d);
  EXPECT_DOUBLE_EQ(dS[1], -2 * G * d / 3.0);
  EXPECT_DOUBLE_EQ(dS[2], -2 * G * d / 3.0);
  EXPECT_DOUBLE_EQ(dS[3], 0.0);
}

TEST(SolidMath, RadialReturnScalesOntoYieldSurface)
{
  const double G = 8.0e10, Y = 1.0e9;
  // pure shear S_xy = tau: sigma_eq = sqrt(3) tau
  const double tau = 1.0e9;
  double S[6] = {0, 0, 0, tau, 0, 0};
  EXPECT_DOUBLE_EQ(von_mises(S), std::sqrt(3.0) * tau);
  const double deps = radial_return(S, G, Y);
  EXPECT_NEAR(von_mises(S), Y, 1e-6);
  EXPECT_NEAR(S[3], Y / std::sqrt(3.0), 1e-3);
  EXPECT_NEAR(deps, (std::sqrt(3.0) * tau - Y) / (3 * G), 1e-18);
  // inside the surface nothing changes
  double E[6] = {1e8, -0.5e8, -0.5e8, 0, 0, 0};
  EXPECT_EQ(radial_return(E, G, Y), 0.0);
  EXPECT_EQ(E[0], 1e8);
  // elastic (no yield) and fluid (Y = 0)
  double F[6] = {1e8, -0.5e8, -0.5e8, 2e7, 0, 0};
  radial_return(F, G, 0.0);
  for (double v : F) EXPECT_EQ(v, 0.0);
}

TEST(SolidMath, StressPowerIsSigmaColonD)
{
  const double sig[6] = {1, 2, 3, 4, 5, 6};
  const double L[9] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};
  // sum_ab sig_ab L_ab with sig symmetric
  const double full[3][3] = {{1, 4, 5}, {4, 2, 6}, {5, 6, 3}};
  double ref = 0.0;
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) ref += full[a][b] * L[3 * a + b];
  EXPECT_NEAR(stress_power(sig, L), ref, 1e-14);
}

// principal tension only: diag(+s1, -s2, +s3) rotated by 30 degrees about z
TEST(SolidMath, ArtificialStressActsOnTensilePrincipalStresses)
{
  const double s1 = 2.0e8, s2 = -5.0e8, s3 = 1.0e8, eps = 0.3;
  const double c = std::cos(kPi / 6), s = std::sin(kPi / 6);
  // sigma = Q diag Q^T with Q the rotation about z
  const double sig[6] = {c * c * s1 + s * s * s2, s * s * s1 + c * c * s2, s3,
                         c * s * (s1 - s2), 0.0, 0.0};
  double R[6];
  artificial_stress(sig, eps, R);
  // R = -eps Q diag(s1, 0, s3) Q^T
  EXPECT_NEAR(R[0], -eps * c * c * s1, 1e-6 * s1);
  EXPECT_NEAR(R[1], -eps * s * s * s1, 1e-6 * s1);
  EXPECT_NEAR(R[2], -eps * s3, 1e-6 * s1);
  EXPECT_NEAR(R[3], -eps * c * s * s1, 1e-6 * s1);
  // pure compression: no artificial stress
  const double comp[6] = {-1e8, -2e8, -3e8, 1e7, 0, 0};
  artificial_stress(comp, eps, R);
  for (double v : R) EXPECT_EQ(v, 0.0);
}

// plane tensors at angles around the circle, both in-plane principal
// stresses tensile or mixed: R = -eps Q diag(max(l, 0)) Q^T, built here from
// the rotation itself
TEST(SolidMath, ArtificialStressPlaneAllAngles)
{
  const double eps = 0.2;
  for (double l2 : {3.0e8, -4.0e8}) {
    const double l1 = 7.0e8, l3 = -1.0e8;
    for (int k = 0; k < 24; k++) {
      const double th = (k + 0.37) * kPi / 12.0;
      const double c = std::cos(th), s = std::sin(th);
      const double sig[6] = {c * c * l1 + s * s * l2, s * s * l1 + c * c * l2, l3,
                             c * s * (l1 - l2), 0.0, 0.0};
      double R[6];
      artificial_stress(sig, eps, R);
      const double r1 = -eps * l1, r2 = l2 > 0.0 ? -eps * l2 : 0.0;
      EXPECT_NEAR(R[0], c * c * r1 + s * s * r2, 1e-6 * l1) << "theta " << th;
      EXPECT_NEAR(R[1], s * s * r1 + c * c * r2, 1e-6 * l1) << "theta " << th;
      EXPECT_NEAR(R[3], c * s * (r1 - r2), 1e-6 * l1) << "theta " << th;
      EXPECT_EQ(R[2], 0.0);
      EXPECT_EQ(R[4], 0.0);
      EXPECT_EQ(R[5], 0.0);
    }
  }
}

TEST(SolidMath, GradientCorrectionInvertsB)
{
  // L_true = A; the SPH sum gives A B for a kernel-normalisation matrix B
  const double A[9] = {1, 2, 0, -1, 3, 0, 0, 0, 0};
  const double B[6] = {0.9, 1.1, 1.0, 0.05, 0.0, 0.0};
  double L[9];
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) {
      const double Bm[3][3] = {{B[0], B[3], B[4]}, {B[3], B[1], B[5]}, {B[4], B[5], B[2]}};
      double sum = 0;
      for (int k = 0; k < 3; k++) sum += A[3 * a + k] * Bm[k][b];
      L[3 * a + b] = sum;
    }
  double L2[9], L3[9];
  for (int k = 0; k < 9; k++) L2[k] = L3[k] = L[k];
  ASSERT_TRUE(correct_gradient(L2, B, 2));
  ASSERT_TRUE(correct_gradient(L3, B, 3));
  for (int k = 0; k < 9; k++) {
    EXPECT_NEAR(L2[k], A[k], 1e-12);
    EXPECT_NEAR(L3[k], A[k], 1e-12);
  }
  const double singular[6] = {0, 0, 0, 0, 0, 0};
  EXPECT_FALSE(correct_gradient(L2, singular, 3));
}
