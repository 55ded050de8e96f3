/* -*- c++ -*- ----------------------------------------------------------
   SPH-FAILURE package for LAMMPS
   pair sph/solid: updated-Lagrangian SPH momentum, energy and continuity
   equations with Monaghan-Gingold artificial viscosity.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(sph/solid,PairSPHSolid);
// clang-format on
#else

#ifndef LMP_PAIR_SPH_SOLID_H
#define LMP_PAIR_SPH_SOLID_H

#include "pair.h"
#include "sph_crack.h"

#include "sph_material_table.h"
#include "sph_rk.h"

#include <string>
#include <vector>

// The pair loops are compiled twice, for x86-64-v3 (AVX2 and FMA) and for the
// baseline x86-64, and the dynamic loader picks the variant the CPU can run
// (GCC function multiversioning; bench/README.md has the gain). Off with
// -DSPHFAILURE_NO_CLONES, and not needed when the whole build already targets
// AVX2 (-march=native on such a CPU).
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 11 && defined(__x86_64__) && \
    !defined(__AVX2__) && !defined(SPHFAILURE_NO_CLONES)
#define SPHFAILURE_PAIR_LOOP __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define SPHFAILURE_PAIR_LOOP
#endif

// the vectorised CRKSPH force passes need GCC or Clang vector extensions
// with __builtin_shufflevector (GCC 12, Clang); otherwise, or with
// -DSPHFAILURE_VECTOR_CRK=0, the scalar eval_crk runs every form
#ifndef SPHFAILURE_VECTOR_CRK
#if defined(__has_builtin)
#if __has_builtin(__builtin_shufflevector)
#define SPHFAILURE_VECTOR_CRK 1
#endif
#endif
#endif
#ifndef SPHFAILURE_VECTOR_CRK
#define SPHFAILURE_VECTOR_CRK 0
#endif

namespace SPHFailure {
class SolidState;
}

namespace LAMMPS_NS {

// Record layouts of the CRKSPH node records of pair sph/solid, in blocks for
// the vectorised force passes.  2-D: x, v (3 each), h, rho, c, V, 1/m, sigma
// as its 2 columns [T_0b, T_1b], the correction as RKPairColumns2 (9), the
// last velocity gradient of the limiter as the 2 columns of its symmetric
// part Q = (L + L^T)/2, whose quadratic form x.L.x the limiter takes.  3-D:
// blocks of 4 doubles, [x, h], [v, rho], [c, V, 1/m, 0], sigma as 3 columns
// [T_0b, T_1b, T_2b, 0], the correction as the 4 columns of RKPairColumns3,
// and Q as 3 columns [Q_0b, Q_1b, Q_2b, 0]
template <int DIM> struct CRKNodeLayout {
  static constexpr int kX = 0, kV = 3, kH = 6, kRho = 7, kCs = 8, kVol = 9, kInvMass = 10,
                       kT = 11, kCorr = 15, kCorrSize = SPHFailure::RKPairColumns2::kSize,
                       kQ = kCorr + kCorrSize, kStride = kQ + 4;
};
template <> struct CRKNodeLayout<3> {
  static constexpr int kX = 0, kH = 3, kV = 4, kRho = 7, kCs = 8, kVol = 9, kInvMass = 10,
                       kT = 12, kCorr = 24, kCorrSize = SPHFailure::RKPairColumns3::kSize,
                       kQ = kCorr + kCorrSize, kStride = kQ + 12;
};

class PairSPHSolid : public Pair {
 public:
  PairSPHSolid(class LAMMPS *);
  ~PairSPHSolid() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  void init_list(int, class NeighList *) override;
  double init_one(int, int) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;
  void *extract(const char *, int &) override;

 protected:
  // settings
  std::string kernel_name;
  double alpha, beta;
  bool summation;
  double tensile_eps, tensile_n;    // artificial stress (0 = off)
  bool corrected;                   // kernel-gradient correction of L
  // fragments that stay apart: atoms of different fragments (IDs from a
  // per-atom compute, refreshed every separate_every steps) meet only
  // through compressive contact
  std::string separate_id;
  int separate_every;
  class Compute *separate_compute;
  bool solid_path;    // the full-stress loop (strength, tensile, correction, separate or cracks)
  // cracks: which pairs meet only in compressive contact besides those of two
  // fragments.  PAIR: pairs with a failed node (D >= the failure threshold);
  // VISIBILITY: also pairs whose line of sight passes through a failed node
  // AUTO (the default): VISIBILITY where a fix sph/damage can fail nodes, else NONE
  enum CrackMode { CRACKS_NONE, CRACKS_PAIR, CRACKS_VISIBILITY, CRACKS_AUTO };
  int cracks_setting;    // as given
  int cracks;            // as used in this run
  class NeighList *list_full;        // full list (VISIBILITY): the failed neighbours of each node
  std::vector<char> failed;          // local + ghost atoms: has failed
  // failed nodes within the kernel support of each local atom: x, y, z and
  // the squared blocking radius of each (sph_crack.h), entries crack_begin[i] .. crack_end[i] - 1
  std::vector<int> crack_begin, crack_end, crack_index;
  std::vector<double> crack_points;
  bigint crack_nfailed = -1;    // failed local + ghost atoms when the lists were built
  int crack_nall = -1;          // local + ghost atoms then
  int crack_visibility_flag = 0;    // for extract()
  bool crack_active;                 // some local or ghost atom has failed this step
  void find_cracks();

  // Whether the pair (i, j), i a local atom, meets only in contact: one of
  // them has failed, or (visibility) its line of sight crosses a failed node
  // (sph_crack.h).  xi, xj: positions.
  bool crack_cut(int i, int j, const double *xi, const double *xj) const
  {
    if (failed[i] | failed[j]) return true;
    if (cracks != CRACKS_VISIBILITY) return false;
    return SPHFailure::line_of_sight_blocked(
        xi, xj, crack_points.data() + 4 * static_cast<size_t>(crack_begin[i]),
        crack_end[i] - crack_begin[i]);
  }
  // the discretisation: the standard SPH forms, or the conservative
  // reproducing-kernel CRKSPH (Frontiere, Raskin & Owen 2017)
  enum Formulation { STANDARD, CRK };
  int formulation;
  bool limiter;    // CRKSPH viscosity: velocities reconstructed to the midpoint
  // CRKSPH momentum: the symmetric pair stress of Frontiere et al. (2017) with
  // the energy summed in pairs, or the work-consistent pairing whose work is
  // the stress power sigma : L (Bonet & Lok 1999)
  bool crk_consistent, crk_momentum_given, limiter_given;

  // pair_coeff: the materials of the run and the kernel (read by every style)
  SPHFailure::MaterialTable table;
  double eta_max;    // support / h of the kernel, for extract()

  SPHFailure::SolidState *state;    // fix sph/solid

  // Monaghan artificial stress R and particle spacing of local and ghost
  // atoms (from the ghosts' sigma and rho: no communication)
  int nmax_art;
  double **artstress;
  double *spacing;
  void artificial_stress_all();
  void refresh_fragments();

  // CRKSPH: kernel moments (summed, then reverse-communicated), and per node
  // (local and ghost) one contiguous record of what the pair passes read of
  // the node j of a pair: position, velocity, h, rho, c, volume m/rho, 1/m,
  // sigma, the linear correction and the last velocity gradient of the
  // limiter, laid out by CRKNodeLayout
  // (computed for the local nodes, forward-communicated to the ghosts).  One
  // record is a few cache lines instead of one line in each of a dozen arrays.
  // The pairs that interact (inside the kernel support, no NULL type) are
  // compacted out of the neighbour list by the moments pass for the force
  // pass of the same step: neighbour index j, W_ij and (dW/dr)/r, the pairs
  // of list entry ii at [rk_pair_first[ii], + rk_pair_count[ii]).  No
  // division, square root or kernel evaluation is done twice per pair, and
  // no kernel is evaluated for the pairs of the skin
  int nmax_rk;
  double **rk_moments;
  double *rk_node;
  int rk_msize, rk_csize, rk_nstride;    // values per atom for the run's dimension
  template <int DIM> using NodeLayout = CRKNodeLayout<DIM>;
  int rk_corr_offset() const;    // of the correction in a record of the run's dimension
  template <int DIM> static constexpr int node_stride() { return NodeLayout<DIM>::kStride; }
  double *rk_pair_kernel;
  int *rk_pair_j, *rk_pair_count;
  bigint *rk_pair_first;
  bigint nmax_rk_pairs;
  int nmax_rk_list;
  enum PairComm { COMM_FRAGMENT, COMM_RK_CORRECTION, COMM_RK_MOMENTS };
  int pair_comm;

  // What the pair loops add to, per local and ghost atom: the forces, the
  // rates of e and rho, the velocity gradient L, the correction matrix B
  // and the CRKSPH moments.  One set is the real arrays; with threads (pair
  // style sph/solid/omp), every thread but the first adds to its own set,
  // which is summed into the real one after the loop: no two threads write
  // the same memory, and the serial style runs the same loops.
  struct Accum {
    double **f = nullptr, *de = nullptr, *drho = nullptr, **L = nullptr, **B = nullptr,
           **moments = nullptr;
    bool tally = false;    // ev_tally the pair virial in this set
  };
  enum AccumPart : unsigned { ACC_F = 1u, ACC_DE = 2u, ACC_DRHO = 4u, ACC_L = 8u, ACC_B = 16u,
                              ACC_MOMENTS = 32u };
  int nthreads;    // 1; comm->nthreads for sph/solid/omp
  struct ThreadAccum {
    double **f = nullptr, *de = nullptr, *drho = nullptr, **L = nullptr, **B = nullptr,
           **moments = nullptr;
    int nmax = 0, msize = 0;
  };
  std::vector<ThreadAccum> thread_accum;
  Accum shared_accum() const;
  // run body(acc, iifrom, iito) over the list entries, on nthreads threads
  // with the parts of `parts` summed after the loop, or on one
  template <class Body> void run_loops(unsigned parts, Body body);
  void grow_thread_accum(unsigned parts);

  template <class Shape, int NEWTON, int DIM> void rk_corrections(const Shape &shape);
  template <class Shape, int NEWTON, int DIM>
  SPHFAILURE_PAIR_LOOP void rk_moments_loop(const Shape &shape, const Accum &acc, int iifrom,
                                            int iito);
  template <class Shape, int NEWTON, int TENSILE, int DIM>
  SPHFAILURE_PAIR_LOOP void eval_crk(const Shape &shape, const Accum &acc, int iifrom, int iito);
  // the conservative form without artificial stress with the 3-vectors of a
  // pair in 4-wide vectors (3-D) or its 2-vectors in 2-wide ones (2-D)
#if SPHFAILURE_VECTOR_CRK
  template <class Shape, int NEWTON, int DIM>
  SPHFAILURE_PAIR_LOOP void eval_crk_vector(const Shape &shape, const Accum &acc, int iifrom,
                                            int iito);
#endif
  template <class Shape, int NEWTON> void eval_crk_dispatch(const Shape &shape);

  void allocate();
  template <class Shape, int NEWTON>
  SPHFAILURE_PAIR_LOOP void eval_forces(const Shape &shape, const Accum &acc, int iifrom, int iito);
  template <class Shape, int NEWTON, int TENSILE, int CORRECTION, int DIM>
  SPHFAILURE_PAIR_LOOP void eval_solid(const Shape &shape, const Accum &acc, int iifrom, int iito);
  template <class Shape, int NEWTON> void eval_solid_dispatch(const Shape &shape);
  template <int NEWTON> void dispatch();
  std::string resolve_file(const std::string &) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
