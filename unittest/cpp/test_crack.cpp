/* ----------------------------------------------------------------------
   SPH-FAILURE package for LAMMPS: unit tests of the crack visibility
   criterion (sph_crack.h)

   Geometry of cracks one node thick on the unit square and cubic lattices
   (spacing s = 1): the pairs that cross a diagonal crack pass s / sqrt(2)
   from the nearest failed nodes (s sqrt(2/3) through the centroid of a
   triangle of a (111) plane), so the blocking radius must exceed these;
   a pair along the crack's side, or one that passes a failed node at
   2 s / sqrt(5), must not be cut by it.
------------------------------------------------------------------------- */

#include "sph_crack.h"

#include "gtest/gtest.h"

#include <cmath>
#include <vector>

using namespace SPHFailure;

namespace {

std::vector<double> points(const std::vector<std::vector<double>> &nodes, int dim)
{
  std::vector<double> p;
  for (const auto &n : nodes) {
    p.insert(p.end(), {n[0], n[1], n.size() > 2 ? n[2] : 0.0});
    p.push_back(crack_block_radius_sq(1.0, dim));    // volume s^d = 1
  }
  return p;
}

bool blocked(const double *xi, const double *xj, const std::vector<double> &p)
{
  return line_of_sight_blocked(xi, xj, p.data(), static_cast<int>(p.size() / 4));
}

}    // namespace

TEST(CrackVisibility, RadiusFromTheVolume)
{
  EXPECT_DOUBLE_EQ(crack_block_radius_sq(4.0, 2), kCrackBlockRadius * kCrackBlockRadius * 4.0);
  EXPECT_NEAR(crack_block_radius_sq(8.0, 3), kCrackBlockRadius * kCrackBlockRadius * 4.0, 1e-14);
  // between the diagonal gaps (1/sqrt(2), sqrt(2/3)) and the next lattice distance 2/sqrt(5)
  EXPECT_GT(kCrackBlockRadius, std::sqrt(2.0 / 3.0));
  EXPECT_LT(kCrackBlockRadius, 2.0 / std::sqrt(5.0));
}

TEST(CrackVisibility, AxisCrackCutsTheCrossingPairs)
{
  // failed nodes on x = 0; pairs from x = -1 to x = 1 and x = 2
  const auto p = points({{0, -1}, {0, 0}, {0, 1}}, 2);
  const double a[3] = {-1, 0, 0}, b[3] = {1, 0, 0}, c[3] = {1, 1, 0}, d[3] = {2, 1, 0};
  EXPECT_TRUE(blocked(a, b, p));
  EXPECT_TRUE(blocked(a, c, p));
  EXPECT_TRUE(blocked(a, d, p));
  // a pair on one side, parallel to the crack, is not cut
  const double e[3] = {-1, -1, 0}, f[3] = {-1, 1, 0};
  EXPECT_FALSE(blocked(e, f, p));
}

TEST(CrackVisibility, DiagonalCrackCutsThePairsBetweenItsNodes)
{
  // failed nodes on x = y; the pair (1, 0) - (0, 1) passes both (0, 0) and
  // (1, 1) at 1/sqrt(2)
  const auto p = points({{0, 0}, {1, 1}}, 2);
  const double a[3] = {1, 0, 0}, b[3] = {0, 1, 0};
  EXPECT_TRUE(blocked(a, b, p));
  // with half a spacing (the radius of earlier versions) the pair is not cut
  std::vector<double> half = p;
  for (std::size_t k = 3; k < half.size(); k += 4) half[k] = 0.25;
  EXPECT_FALSE(blocked(a, b, half));
}

TEST(CrackVisibility, OneElevenPlaneCutsThePairThroughItsCentroid)
{
  // failed nodes of the plane x + y + z = 1; the pair (0,0,0) - (1,1,1)
  // crosses it at the centroid, sqrt(2/3) from each
  const auto p = points({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, 3);
  const double a[3] = {0, 0, 0}, b[3] = {1, 1, 1};
  EXPECT_TRUE(blocked(a, b, p));
}

TEST(CrackVisibility, SingleFailedNodeIsAHole)
{
  const auto p = points({{0, 0}}, 2);
  // through it, and 1/sqrt(2) from it: cut
  const double a[3] = {-1, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0};
  EXPECT_TRUE(blocked(a, b, p));
  EXPECT_TRUE(blocked(a, c, p));
  // 2/sqrt(5) from it: the pair (0, -1) - (2, 0) passes it outside the radius
  const double d[3] = {0, -1, 0}, e[3] = {2, 0, 0};
  EXPECT_NEAR(std::fabs((e[0] - d[0]) * (0 - d[1]) - (e[1] - d[1]) * (0 - d[0])) /
                  std::hypot(e[0] - d[0], e[1] - d[1]),
              2.0 / std::sqrt(5.0), 1e-15);
  EXPECT_FALSE(blocked(d, e, p));
  // one spacing away, beside the pair: not cut
  const double f[3] = {-1, 1, 0}, g[3] = {1, 1, 0};
  EXPECT_FALSE(blocked(f, g, p));
  // the failed node beyond the end of the segment: not cut
  const double h[3] = {1, 0, 0}, k[3] = {3, 0, 0};
  EXPECT_FALSE(blocked(h, k, p));
}
