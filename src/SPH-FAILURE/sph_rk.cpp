/* ----------------------------------------------------------------------
   SPH-FAILURE package for LAMMPS: linear reproducing-kernel corrections
   (Frontiere, Raskin & Owen 2017, eqs. 12-15; see sph_rk.h)
------------------------------------------------------------------------- */

#include "sph_rk.h"

#include "sph_tensor.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

using namespace SPHFailure;

namespace {
// isotropy of the neighbourhood, lambda_min / lambda_max of m2, below which
// the linear correction is blended into the zeroth-order one (A = 1/m0, B = 0):
// on lattices, faces, edges and corners give 0.35-0.64, but a node whose
// neighbours lie almost on a line (a column of gas escaping into vacuum, the
// tip of a crack) has m2 close to singular and B = -m2^-1 m1 blows up
constexpr double kIsotropyZeroth = 0.01, kIsotropyLinear = 0.1;
}    // namespace

template <int D> bool RKCorrection<D>::from_moments(const double *m, double *c)
{
  using M = RKMoments<D>;
  using Vec = Eigen::Matrix<double, D, 1>;
  for (int k = 0; k < kSize; k++) c[k] = 0.0;
  const double m0 = m[M::kM0];
  if (!(m0 > 0.0)) {
    c[kA] = 1.0;
    return false;
  }
  // the zeroth-order correction: A = 1/m0, grad A = -grad m0 / m0^2
  const double A0 = 1.0 / m0;
  // m2 in the toolkit's symmetric storage [xx yy zz xy xz yz]
  double m2[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  static constexpr int kSym6[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}};
  Vec m1;
  for (int a = 0; a < D; a++) {
    m1[a] = m[M::kM1 + a];
    for (int b = a; b < D; b++) m2[kSym6[a][b]] = m[M::kM2 + RKLayout<D>::sym(a, b)];
  }
  // lambda_min / lambda_max >= det / |m2|_F^D (lambda_max <= |m2|_F and the
  // other eigenvalues are at most lambda_max), so the eigenvalues are needed
  // only where that bound is below the threshold of the full correction
  // (isotropic neighbourhoods give 1/2 in 2-D and 0.19 in 3-D)
  const double frob2 = m2[0] * m2[0] + m2[1] * m2[1] + m2[2] * m2[2] +
      2.0 * (m2[3] * m2[3] + m2[4] * m2[4] + m2[5] * m2[5]);
  const double det = D == 2 ? m2[0] * m2[1] - m2[3] * m2[3]
                            : m2[0] * (m2[1] * m2[2] - m2[5] * m2[5]) -
          m2[3] * (m2[3] * m2[2] - m2[5] * m2[4]) + m2[4] * (m2[3] * m2[5] - m2[1] * m2[4]);
  const double frob_d = D == 2 ? frob2 : frob2 * std::sqrt(frob2);
  double iso = 1.0;
  if (!(det >= kIsotropyLinear * frob_d)) {
    double eig[3];
    tensor::eigenvalues(m2, eig);    // descending; in 2-D the third is the empty zz
    iso = (eig[0] > 0.0) ? eig[D - 1] / eig[0] : 0.0;
  }
  const double w = std::min(1.0, std::max(0.0, (iso - kIsotropyZeroth) /
                                                   (kIsotropyLinear - kIsotropyZeroth)));
  tensor::Mat3 inv3;
  if (!(w > 0.0) || !tensor::correction_inverse(m2, D, inv3)) {
    c[kA] = A0;
    for (int g = 0; g < D; g++) c[kGA + g] = -A0 * A0 * m[M::kG0 + g];
    return false;
  }
  const Eigen::Matrix<double, D, D> inv = inv3.template topLeftCorner<D, D>();
  const Vec B = -inv * m1;
  const double A = 1.0 / (m0 + B.dot(m1));
  c[kA] = w * A + (1.0 - w) * A0;
  for (int a = 0; a < D; a++) c[kB + a] = w * B[a];
  constexpr typename M::Tables t = M::tables();
  for (int g = 0; g < D; g++) {
    Eigen::Matrix<double, D, D> dM2;
    Vec dm1;
    double dm1s[D], dm2s[RKLayout<D>::kSym];
    M::gradients(m, g, dm1s, dm2s);
    for (int a = 0; a < D; a++) {
      dm1[a] = dm1s[a];
      for (int b = 0; b < D; b++) dM2(a, b) = dm2s[t.s2[a][b]];
    }
    const Vec dB = -inv * (dm1 + dM2 * B);
    for (int a = 0; a < D; a++) c[kGB + a * D + g] = w * dB[a];
    const double dA = -A * A * (m[M::kG0 + g] + dB.dot(m1) + B.dot(dm1));
    c[kGA + g] = w * dA - (1.0 - w) * A0 * A0 * m[M::kG0 + g];
  }
  return w >= 1.0;
}

template struct SPHFailure::RKCorrection<2>;
template struct SPHFailure::RKCorrection<3>;
