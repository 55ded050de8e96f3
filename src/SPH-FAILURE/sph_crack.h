/* -*- c++ -*- ----------------------------------------------------------
   SPH-FAILURE package for LAMMPS: the visibility criterion of a crack

   A crack is a set of failed nodes.  The line of sight of two nodes i, j
   crosses it where a failed node f projects onto the segment x_i x_j
   inside it and lies closer to the segment than half its spacing s_f: a
   line of failed nodes one spacing apart then blocks every segment that
   crosses it, and a single failed node is a hole that blocks only the
   segments through it.  This is the visibility criterion of meshfree
   fracture methods (Belytschko et al. 1996) with the failed nodes as the
   crack surface; pair sph/solid cuts the interaction of such pairs to
   compressive contact, and compute sph/fragment/atom makes no link across.
------------------------------------------------------------------------- */

#ifndef SPH_FAILURE_CRACK_H
#define SPH_FAILURE_CRACK_H

namespace SPHFailure {

// points: n failed nodes as x, y, z, (s_f / 2)^2, contiguous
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
    // division), below (s_f / 2)^2
    blocked |= (t > 0.0) & (t < r2) & ((ax * ax + ay * ay + az * az) * r2 - t * t < p[3] * r2);
  }
  return blocked != 0;
}

// (s_f / 2)^2 of a failed node of volume m / rho in dimension dim
inline double crack_half_spacing_sq(double volume, int dim)
{
  const double s2 = dim == 3 ? __builtin_cbrt(volume * volume) : (dim == 2 ? volume : volume * volume);
  return 0.25 * s2;
}

}    // namespace SPHFailure

#endif
