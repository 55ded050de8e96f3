/* -*- c++ -*- ----------------------------------------------------------
   SPH-FAILURE package for LAMMPS: the visibility criterion of a crack

   A crack is a set of failed nodes.  The line of sight of two nodes i, j
   crosses it where a failed node f projects onto the segment x_i x_j
   inside it and lies closer to the segment than kCrackBlockRadius s_f,
   with s_f the spacing of f.  This is the visibility criterion of
   meshfree fracture methods (Belytschko et al. 1996) with the failed
   nodes as the crack surface; pair sph/solid cuts the interaction of such
   pairs to compressive contact, and compute sph/fragment/atom makes no
   link across.

   The radius 0.85 s_f: a crack on a lattice is a chain (a plane) of failed
   nodes that are one spacing apart only along a lattice axis.  Along a
   diagonal they are s sqrt(2) apart, and a segment between two undamaged
   nodes on either side passes s / sqrt(2) = 0.71 s from the nearest failed
   ones (in 3-D, through the centroid of a triangle of a (111) plane,
   s sqrt(2/3) = 0.82 s): a blocking radius of s/2 lets such a crack carry
   tension until it has failed a staircase of twice the nodes.  0.85 s
   blocks every diagonal crack of the square and cubic lattices and stays
   below 2/sqrt(5) s = 0.89 s, the next distance at which a segment of two
   lattice nodes within the kernel support passes a lattice node, so that
   no pair passes at the blocking distance of a failed node on a perfect
   lattice, and a single failed node is a hole that cuts only the pairs
   next to it.
------------------------------------------------------------------------- */

#ifndef SPH_FAILURE_CRACK_H
#define SPH_FAILURE_CRACK_H

namespace SPHFailure {

// the blocking radius of a failed node in units of its spacing (see above)
constexpr double kCrackBlockRadius = 0.85;

// points: n failed nodes as x, y, z, (kCrackBlockRadius s_f)^2, contiguous
inline bool line_of_sight_blocked(const double *xi, const double *xj, const double *points, int n)
{
  const double sx = xj[0] - xi[0], sy = xj[1] - xi[1], sz = xj[2] - xi[2];
  const double r2 = sx * sx + sy * sy + sz * sz;
  // every point tested, without branches (the compiler vectorises the loop;
  // most segments are not blocked, so an early exit would rarely pay)
  int blocked = 0;
#if defined(_OPENMP)
#pragma omp simd reduction(| : blocked)
#endif
  for (int k = 0; k < n; k++) {
    const double *p = points + 4 * k;
    const double ax = p[0] - xi[0], ay = p[1] - xi[1], az = p[2] - xi[2];
    const double t = ax * sx + ay * sy + az * sz;
    // inside the segment, and the squared distance from it, times r2 (no
    // division), below the blocking radius squared
    blocked |= (t > 0.0) & (t < r2) & ((ax * ax + ay * ay + az * az) * r2 - t * t < p[3] * r2);
  }
  return blocked != 0;
}

// the squared blocking radius (kCrackBlockRadius s_f)^2 of a failed node of
// volume m / rho in dimension dim
inline double crack_block_radius_sq(double volume, int dim)
{
  const double s2 = dim == 3 ? __builtin_cbrt(volume * volume) : (dim == 2 ? volume : volume * volume);
  return kCrackBlockRadius * kCrackBlockRadius * s2;
}

}    // namespace SPHFailure

#endif
