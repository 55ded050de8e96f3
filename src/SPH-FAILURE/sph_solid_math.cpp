/* ----------------------------------------------------------------------
   SPH-FAILURE package for LAMMPS: point-wise solid mechanics
------------------------------------------------------------------------- */

#include "sph_solid_math.h"

#include <Eigen/Dense>

#include <cmath>

using namespace SPHFailure;

namespace {
constexpr int XX = 0, YY = 1, ZZ = 2, XY = 3, XZ = 4, YZ = 5;

// full 3x3 of a symmetric tensor
inline void unpack(const double A[6], double M[3][3])
{
  M[0][0] = A[XX];
  M[1][1] = A[YY];
  M[2][2] = A[ZZ];
  M[0][1] = M[1][0] = A[XY];
  M[0][2] = M[2][0] = A[XZ];
  M[1][2] = M[2][1] = A[YZ];
}
}    // namespace

double SPHFailure::sym_contract(const double A[6], const double B[6])
{
  return A[XX] * B[XX] + A[YY] * B[YY] + A[ZZ] * B[ZZ] +
      2.0 * (A[XY] * B[XY] + A[XZ] * B[XZ] + A[YZ] * B[YZ]);
}

double SPHFailure::von_mises(const double S[6])
{
  return std::sqrt(1.5 * sym_contract(S, S));
}

void SPHFailure::jaumann_rate(const double L[9], const double S[6], double G, double dS[6])
{
  double D[3][3], W[3][3], M[3][3];
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) {
      D[a][b] = 0.5 * (L[3 * a + b] + L[3 * b + a]);
      W[a][b] = 0.5 * (L[3 * a + b] - L[3 * b + a]);
    }
  unpack(S, M);
  const double trD3 = (D[0][0] + D[1][1] + D[2][2]) / 3.0;
  // R = W S - S W (symmetric because W is antisymmetric and S symmetric)
  double R[3][3];
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) {
      double ws = 0.0, sw = 0.0;
      for (int k = 0; k < 3; k++) {
        ws += W[a][k] * M[k][b];
        sw += M[a][k] * W[k][b];
      }
      R[a][b] = ws - sw;
    }
  dS[XX] = 2.0 * G * (D[0][0] - trD3) + R[0][0];
  dS[YY] = 2.0 * G * (D[1][1] - trD3) + R[1][1];
  dS[ZZ] = 2.0 * G * (D[2][2] - trD3) + R[2][2];
  dS[XY] = 2.0 * G * D[0][1] + R[0][1];
  dS[XZ] = 2.0 * G * D[0][2] + R[0][2];
  dS[YZ] = 2.0 * G * D[1][2] + R[1][2];
}

double SPHFailure::radial_return(double S[6], double G, double Y)
{
  const double seq = von_mises(S);
  if (!(seq > Y)) return 0.0;
  const double scale = (seq > 0.0) ? Y / seq : 0.0;
  for (int k = 0; k < 6; k++) S[k] *= scale;
  return (G > 0.0) ? (seq - Y) / (3.0 * G) : 0.0;
}

double SPHFailure::stress_power(const double sigma[6], const double L[9])
{
  // sigma symmetric: sigma : L = sigma : D
  return sigma[XX] * L[0] + sigma[YY] * L[4] + sigma[ZZ] * L[8] +
      sigma[XY] * (L[1] + L[3]) + sigma[XZ] * (L[2] + L[6]) + sigma[YZ] * (L[5] + L[7]);
}

void SPHFailure::artificial_stress(const double sigma[6], double eps, double R[6])
{
  for (int k = 0; k < 6; k++) R[k] = 0.0;
  if (eps <= 0.0) return;
  if (sigma[XZ] == 0.0 && sigma[YZ] == 0.0) {
    // plane problem: closed-form principal axes of the xy block, zz apart
    const double a = sigma[XX], b = sigma[YY], c = sigma[XY];
    const double mean = 0.5 * (a + b);
    const double rad = std::sqrt(0.25 * (a - b) * (a - b) + c * c);
    const double l1 = mean + rad, l2 = mean - rad;
    const double r1 = (l1 > 0.0) ? -eps * l1 : 0.0, r2 = (l2 > 0.0) ? -eps * l2 : 0.0;
    if (rad > 0.0) {
      // unit eigenvector of l1: (cos t, sin t) with cos 2t = (a - b) / (2 rad),
      // sin 2t = c / rad; cos^2 t, sin^2 t and cos t sin t from the double
      // angle, without trigonometric calls
      const double C = 0.5 * (a - b) / rad, S = c / rad;
      R[XX] = 0.5 * (r1 * (1.0 + C) + r2 * (1.0 - C));
      R[YY] = 0.5 * (r1 * (1.0 - C) + r2 * (1.0 + C));
      R[XY] = 0.5 * (r1 - r2) * S;
    } else {
      R[XX] = R[YY] = r1;
    }
    R[ZZ] = (sigma[ZZ] > 0.0) ? -eps * sigma[ZZ] : 0.0;
    return;
  }
  Eigen::Matrix3d M;
  M << sigma[XX], sigma[XY], sigma[XZ], sigma[XY], sigma[YY], sigma[YZ], sigma[XZ], sigma[YZ],
      sigma[ZZ];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(M);
  const Eigen::Vector3d lam = solver.eigenvalues();
  const Eigen::Matrix3d Q = solver.eigenvectors();
  Eigen::Vector3d r;
  bool any = false;
  for (int k = 0; k < 3; k++) {
    r[k] = (lam[k] > 0.0) ? -eps * lam[k] : 0.0;
    any = any || lam[k] > 0.0;
  }
  if (!any) return;
  const Eigen::Matrix3d Rm = Q * r.asDiagonal() * Q.transpose();
  R[XX] = Rm(0, 0);
  R[YY] = Rm(1, 1);
  R[ZZ] = Rm(2, 2);
  R[XY] = Rm(0, 1);
  R[XZ] = Rm(0, 2);
  R[YZ] = Rm(1, 2);
}

bool SPHFailure::correct_gradient(double L[9], const double B[6], int dim)
{
  double inv[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  if (dim == 2) {
    const double det = B[XX] * B[YY] - B[XY] * B[XY];
    if (!(std::fabs(det) > 1.0e-12 * (B[XX] * B[XX] + B[YY] * B[YY]))) return false;
    inv[0][0] = B[YY] / det;
    inv[1][1] = B[XX] / det;
    inv[0][1] = inv[1][0] = -B[XY] / det;
    inv[2][2] = 1.0;
  } else {
    double M[3][3];
    unpack(B, M);
    const double c00 = M[1][1] * M[2][2] - M[1][2] * M[2][1];
    const double c01 = M[1][2] * M[2][0] - M[1][0] * M[2][2];
    const double c02 = M[1][0] * M[2][1] - M[1][1] * M[2][0];
    const double det = M[0][0] * c00 + M[0][1] * c01 + M[0][2] * c02;
    const double scale = M[0][0] * M[0][0] + M[1][1] * M[1][1] + M[2][2] * M[2][2];
    if (!(std::fabs(det) > 1.0e-12 * scale * std::sqrt(scale))) return false;
    inv[0][0] = c00 / det;
    inv[1][0] = c01 / det;
    inv[2][0] = c02 / det;
    inv[0][1] = (M[0][2] * M[2][1] - M[0][1] * M[2][2]) / det;
    inv[1][1] = (M[0][0] * M[2][2] - M[0][2] * M[2][0]) / det;
    inv[2][1] = (M[0][1] * M[2][0] - M[0][0] * M[2][1]) / det;
    inv[0][2] = (M[0][1] * M[1][2] - M[0][2] * M[1][1]) / det;
    inv[1][2] = (M[0][2] * M[1][0] - M[0][0] * M[1][2]) / det;
    inv[2][2] = (M[0][0] * M[1][1] - M[0][1] * M[1][0]) / det;
  }
  double out[9];
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) {
      double s = 0.0;
      for (int k = 0; k < 3; k++) s += L[3 * a + k] * inv[k][b];
      out[3 * a + b] = s;
    }
  for (int k = 0; k < 9; k++) L[k] = out[k];
  return true;
}
