/* ----------------------------------------------------------------------
   SPH-FAILURE package for LAMMPS: unit tests of the linear reproducing-
   kernel corrections (sph_rk.h)

   References, independent of the implementation:
   - the reproducing conditions of the linear correction (Frontiere, Raskin &
     Owen 2017; Liu, Jun & Zhang 1995):
     on any irregular point cloud, also at a free surface, the corrected
     kernel interpolates constant and linear fields exactly and its
     gradient gives their exact gradient;
   - the gradients of A and B against central finite differences of the
     corrections recomputed at displaced evaluation points;
   - on a regular lattice far from a surface the correction is the
     identity up to the normalisation (B = 0).
------------------------------------------------------------------------- */

#include "sph_kernel.h"
#include "sph_rk.h"

#include "gtest/gtest.h"

#include <cmath>
#include <array>
#include <random>
#include <type_traits>
#include <vector>

using namespace SPHFailure;

namespace {

template <int D> struct Cloud {
  std::vector<std::array<double, 3>> x;
  std::vector<double> V;
  double h;
};

// jittered lattice points in [0, n)^D with spacing 1 (optionally cut by a
// plane through the middle: a free surface)
template <int D> Cloud<D> make_cloud(int n, double jitter, bool surface, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  Cloud<D> c;
  c.h = 1.3;
  const int nz = D == 3 ? n : 1;
  for (int k = 0; k < nz; k++)
    for (int j = 0; j < n; j++)
      for (int i = 0; i < n; i++) {
        std::array<double, 3> p = {i + u(rng), j + u(rng), D == 3 ? k + u(rng) : 0.0};
        if (surface && p[0] > 0.5 * n) continue;
        c.x.push_back(p);
        c.V.push_back(1.0 + 0.2 * u(rng));
      }
  return c;
}

// moments of node i of a cloud, evaluated at x_i + dx (the RK gradients are
// those of the interpolant with respect to the evaluation point: every node,
// i itself included, stays where it is)
template <int D>
void moments(const Cloud<D> &c, const Kernel &k, int i, const double *dx, double *m)
{
  for (int q = 0; q < RKMoments<D>::kSize; q++) m[q] = 0.0;
  for (size_t j = 0; j < c.x.size(); j++) {
    double x[D], r2 = 0.0;
    for (int a = 0; a < D; a++) {
      x[a] = c.x[i][a] + dx[a] - c.x[j][a];
      r2 += x[a] * x[a];
    }
    const double r = std::sqrt(r2);
    if (r >= k.support(c.h)) continue;
    const double W = k.value(r, c.h);
    RKMoments<D>::add(m, c.V[j], x, W, r > 0.0 ? k.gradient(r, c.h) / r : 0.0);
  }
}

template <int D> void check_reproduction(bool surface, unsigned seed)
{
  const Kernel k = Kernel::create("cubic", D);
  const Cloud<D> c = make_cloud<D>(D == 3 ? 7 : 12, 0.3, surface, seed);
  const double zero[3] = {0.0, 0.0, 0.0};
  // a linear field f = 3 + a.x
  const double a[3] = {0.7, -1.3, 2.1};
  auto f = [&](const std::array<double, 3> &p) {
    double v = 3.0;
    for (int d = 0; d < D; d++) v += a[d] * p[d];
    return v;
  };
  int checked = 0;
  for (size_t i = 0; i < c.x.size(); i++) {
    double m[RKMoments<D>::kSize], corr[RKCorrection<D>::kSize];
    moments<D>(c, k, static_cast<int>(i), zero, m);
    ASSERT_TRUE(RKCorrection<D>::from_moments(m, corr)) << i;
    double sum0 = 0.0, sumf = 0.0, sum1[3] = {0, 0, 0}, grad0[3] = {0, 0, 0}, gradf[3] = {0, 0, 0};
    for (size_t j = 0; j < c.x.size(); j++) {
      double x[D], r2 = 0.0;
      for (int d = 0; d < D; d++) {
        x[d] = c.x[i][d] - c.x[j][d];
        r2 += x[d] * x[d];
      }
      const double r = std::sqrt(r2);
      if (r >= k.support(c.h)) continue;
      double g[D], gR[D];
      for (int d = 0; d < D; d++) g[d] = r > 0.0 ? k.gradient(r, c.h) * x[d] / r : 0.0;
      const double WR = RKCorrection<D>::kernel(corr, x, k.value(r, c.h), g, gR);
      sum0 += c.V[j] * WR;
      sumf += c.V[j] * f(c.x[j]) * WR;
      for (int d = 0; d < D; d++) {
        sum1[d] += c.V[j] * x[d] * WR;
        grad0[d] += c.V[j] * gR[d];
        // the gradient of f at x_i: sum_j V_j f_j grad W^R_ij
        gradf[d] += c.V[j] * f(c.x[j]) * gR[d];
      }
    }
    EXPECT_NEAR(sum0, 1.0, 1e-12) << i;
    EXPECT_NEAR(sumf, f(c.x[i]), 1e-11 * std::fabs(f(c.x[i])) + 1e-11) << i;
    for (int d = 0; d < D; d++) {
      EXPECT_NEAR(sum1[d], 0.0, 1e-11) << i;
      EXPECT_NEAR(grad0[d], 0.0, 1e-11) << i;
      EXPECT_NEAR(gradf[d], a[d], 1e-10) << i;
    }
    checked++;
  }
  EXPECT_GT(checked, 20);
}

template <int D> void check_gradients(unsigned seed)
{
  // d A / d x_i and d B / d x_i against finite differences of the corrections
  const Kernel k = Kernel::create("wendland4", D);
  const Cloud<D> c = make_cloud<D>(D == 3 ? 6 : 9, 0.25, true, seed);
  for (int i : {0, static_cast<int>(c.x.size() / 2), static_cast<int>(c.x.size()) - 1}) {
    double m[RKMoments<D>::kSize], corr[RKCorrection<D>::kSize];
    const double zero[3] = {0.0, 0.0, 0.0};
    moments<D>(c, k, i, zero, m);
    RKCorrection<D>::from_moments(m, corr);
    const double eps = 1e-6;
    for (int g = 0; g < D; g++) {
      double dp[3] = {0, 0, 0}, dm[3] = {0, 0, 0};
      dp[g] = eps;
      dm[g] = -eps;
      double mp[RKMoments<D>::kSize], mm[RKMoments<D>::kSize];
      double cp[RKCorrection<D>::kSize], cm[RKCorrection<D>::kSize];
      moments<D>(c, k, i, dp, mp);
      moments<D>(c, k, i, dm, mm);
      RKCorrection<D>::from_moments(mp, cp);
      RKCorrection<D>::from_moments(mm, cm);
      const double fdA = (cp[0] - cm[0]) / (2 * eps);
      EXPECT_NEAR(corr[RKCorrection<D>::kGA + g], fdA, 1e-6 * (std::fabs(fdA) + corr[0])) << i;
      for (int a = 0; a < D; a++) {
        const double fdB = (cp[1 + a] - cm[1 + a]) / (2 * eps);
        EXPECT_NEAR(corr[RKCorrection<D>::kGB + a * D + g], fdB, 1e-6 * (std::fabs(fdB) + 1.0))
            << i << " B" << a << " d" << g;
      }
    }
  }
}

}    // namespace

TEST(RKCorrection, ReproducesLinearFields2D)
{
  check_reproduction<2>(false, 11);
  check_reproduction<2>(true, 12);    // at a free surface too
}

TEST(RKCorrection, ReproducesLinearFields3D)
{
  check_reproduction<3>(false, 21);
  check_reproduction<3>(true, 22);
}

TEST(RKCorrection, GradientsMatchFiniteDifferences)
{
  check_gradients<2>(31);
  check_gradients<3>(32);
}

TEST(RKCorrection, RegularLatticeNeedsNoLinearCorrection)
{
  // an interior node of a regular lattice with equal volumes: m1 = 0 by
  // symmetry, so B = 0 and A = 1/m0
  const Kernel k = Kernel::create("cubic", 2);
  Cloud<2> c = make_cloud<2>(11, 0.0, false, 1);
  for (double &v : c.V) v = 1.0;
  const int centre = 5 * 11 + 5;
  double m[RKMoments<2>::kSize], corr[RKCorrection<2>::kSize];
  const double zero[3] = {0.0, 0.0, 0.0};
  moments<2>(c, k, centre, zero, m);
  ASSERT_TRUE(RKCorrection<2>::from_moments(m, corr));
  EXPECT_NEAR(corr[0] * m[0], 1.0, 1e-14);
  EXPECT_NEAR(corr[1], 0.0, 1e-14);
  EXPECT_NEAR(corr[2], 0.0, 1e-14);
}

TEST(RKCorrection, SingularMomentsFallBack)
{
  // neighbours on a line: m2 is singular in 2-D; the plain normalised kernel
  double m[RKMoments<2>::kSize] = {};
  const double x1[2] = {1.0, 0.0}, x2[2] = {-1.0, 0.0}, o[2] = {0.0, 0.0};
  RKMoments<2>::add(m, 1.0, o, 0.5, 0.0);
  RKMoments<2>::add(m, 1.0, x1, 0.2, 0.0);
  RKMoments<2>::add(m, 1.0, x2, 0.2, 0.0);
  double corr[RKCorrection<2>::kSize];
  EXPECT_FALSE(RKCorrection<2>::from_moments(m, corr));
  EXPECT_NEAR(corr[0], 1.0 / 0.9, 1e-14);
  for (int q = 1; q < RKCorrection<2>::kSize; q++) EXPECT_EQ(corr[q], 0.0);
}

TEST(RKCorrection, NearlyCollinearNeighboursFallBackSmoothly)
{
  // a column of nodes (the node and its neighbours at y = +-1, +-2) and one
  // neighbour off the line at distance d: m2 has lambda_min/lambda_max ~ d^2
  // weight; far off the line the correction is linear, close to collinear it
  // is the zeroth-order one, and in between a blend of the two (no jump)
  auto corrections = [](double d, double wd, double *corr) {
    double m[RKMoments<2>::kSize] = {};
    const double o[2] = {0.0, 0.0};
    RKMoments<2>::add(m, 1.0, o, 0.5, 0.0);
    for (double y : {-2.0, -1.0, 1.0, 2.0}) {
      const double x[2] = {0.0, y};
      RKMoments<2>::add(m, 1.0, x, 0.1, 0.0);
    }
    const double x[2] = {d, 0.0};
    RKMoments<2>::add(m, 1.0, x, wd, 0.0);
    return RKCorrection<2>::from_moments(m, corr);
  };
  double lin[RKCorrection<2>::kSize], zero[RKCorrection<2>::kSize], mid[RKCorrection<2>::kSize];
  // iso = wd d^2 / 1.0: 0.5 (linear), 0.001 (zeroth), 0.05 (blend)
  EXPECT_TRUE(corrections(1.0, 0.5, lin));
  EXPECT_FALSE(corrections(1.0, 0.001, zero));
  EXPECT_FALSE(corrections(1.0, 0.05, mid));
  EXPECT_NE(lin[1], 0.0);
  EXPECT_EQ(zero[1], 0.0);
  EXPECT_NEAR(zero[0], 1.0 / (0.5 + 0.4 + 0.001), 1e-14);
  // the blend weight (0.05 - 0.01) / 0.09: B is that fraction of the linear B
  double full[RKCorrection<2>::kSize];
  {
    // the linear correction of the blended configuration itself, A and B
    const double m0 = 0.5 + 0.4 + 0.05, m1x = 0.05, m2xx = 0.05;
    const double B = -m1x / m2xx, A = 1.0 / (m0 + B * m1x);
    full[0] = A;
    full[1] = B;
  }
  const double w = (0.05 - 0.01) / 0.09;
  EXPECT_NEAR(mid[1], w * full[1], 1e-12);
  EXPECT_NEAR(mid[0], w * full[0] + (1 - w) / 0.95, 1e-12);
}

TEST(RKPairForm, GradientEqualsTheCorrectedKernelGradient)
{
  // the multiplied-out form of the pair loop against RKCorrection::kernel
  // for random corrections and separations
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto check = [&](auto dim) {
    constexpr int D = decltype(dim)::value;
    for (int trial = 0; trial < 50; trial++) {
      double c[RKCorrection<D>::kSize], p[RKPairForm<D>::kSize];
      for (double &v : c) v = u(rng);
      c[RKCorrection<D>::kA] = 1.0 + 0.5 * u(rng);
      RKPairForm<D>::from_correction(c, p);
      double x[D], g[D], ref[D], got[D];
      const double W = 0.5 + 0.5 * u(rng), gw = u(rng);
      for (int a = 0; a < D; a++) {
        x[a] = u(rng);
        g[a] = gw * x[a];
      }
      RKCorrection<D>::kernel(c, x, W, g, ref);
      RKPairForm<D>::gradient(p, x, W, gw, got);
      for (int a = 0; a < D; a++) EXPECT_NEAR(got[a], ref[a], 1e-14 * (1.0 + std::fabs(ref[a])));
    }
  };
  check(std::integral_constant<int, 2>());
  check(std::integral_constant<int, 3>());
}

TEST(RKPairColumns, GradientEqualsThePairForm)
{
  // the column layouts of the vectorised force passes hold the same numbers
  // as RKPairForm: same gradient for random corrections and separations, and
  // in 3-D the 4th place of col0 + sum_a col(a+1) x_a is A + (A B) . x
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; trial++) {
    double c2[RKCorrection<2>::kSize], p2[RKPairForm<2>::kSize], col2[RKPairColumns2::kSize];
    double c3[RKCorrection<3>::kSize], p3[RKPairForm<3>::kSize], col3[RKPairColumns3::kSize];
    for (double &v : c2) v = u(rng);
    for (double &v : c3) v = u(rng);
    RKPairForm<2>::from_correction(c2, p2);
    RKPairForm<3>::from_correction(c3, p3);
    RKPairColumns2::from_pair_form(p2, col2);
    RKPairColumns3::from_pair_form(p3, col3);
    const double W = 0.5 + 0.5 * u(rng), gw = u(rng);
    const double x[3] = {u(rng), u(rng), u(rng)};
    double ref[3], got[3];
    RKPairForm<2>::gradient(p2, x, W, gw, ref);
    RKPairColumns2::gradient(col2, x, W, gw, got);
    for (int a = 0; a < 2; a++) EXPECT_NEAR(got[a], ref[a], 1e-14 * (1.0 + std::fabs(ref[a])));
    RKPairForm<3>::gradient(p3, x, W, gw, ref);
    RKPairColumns3::gradient(col3, x, W, gw, got);
    for (int a = 0; a < 3; a++) EXPECT_NEAR(got[a], ref[a], 1e-14 * (1.0 + std::fabs(ref[a])));
    using P = RKPairForm<3>;
    double s = p3[P::kA], s_col = col3[3];
    for (int a = 0; a < 3; a++) {
      s += p3[P::kAB + a] * x[a];
      s_col += col3[4 + 4 * a + 3] * x[a];
    }
    EXPECT_NEAR(s_col, s, 1e-14 * (1.0 + std::fabs(s)));
  }
}
