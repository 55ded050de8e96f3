/* -*- c++ -*- ----------------------------------------------------------
   SPH-FAILURE package for LAMMPS
   Weibull flaw seeding (Benz & Asphaug 1995 prescription as used by
   Owen 2005, section 2).

   A material of total volume V whose flaws follow the Weibull density
   n(eps) = k eps^m (flaws per volume with activation strain <= eps, Owen
   2005, eq. 1) gets the flaws j = 1, 2, 3, ... with activation strains

     eps_j = (j / (k V))^(1/m)

   each on a node drawn uniformly at random (with replacement), until every
   node holds at least one flaw.  That takes J ~ N H_N ~ N ln N draws for N
   nodes (coupon collector).  The weakest flaw of the material is always
   eps_1 = (1/(kV))^(1/m), independent of the resolution; the strongest one
   seeded, eps_J, is the cutoff of the represented distribution (Owen
   2005, Fig. 4).  There is no cap on the number of flaws per node.

   Decomposition independence: the node of draw j is an index into the
   sorted list of the global atom IDs of the material, drawn from one fully
   specified random stream (xoshiro256** seeded through SplitMix64, indices
   by Lemire's unbiased multiply-shift method).  Every MPI rank replays the
   whole stream and keeps the flaws of its own atoms, so the flaws of an
   atom depend only on (seed, sorted ID list, k, m, V) and never on the
   number of ranks or the order of atoms in memory.  Integer arithmetic
   makes the node sequence identical on every platform; the strains are
   std::pow of the same arguments, bitwise equal within one build.

   Cost per rank: two replays of the J ~ N ln N draws, about 0.2 s for
   N = 1e6 on one core, plus ~50 ns per flaw kept (one std::pow); all 1e6
   nodes on one rank take about 1 s (test_flaws.cpp prints the time).
   Memory: 3 bits per global node of scratch, ~32 bytes per requested node
   and, transiently, 18 bytes per kept flaw (8 of which stay in the result).
------------------------------------------------------------------------- */

#ifndef SPH_FAILURE_FLAWS_H
#define SPH_FAILURE_FLAWS_H

#include <cstddef>
#include <cstdint>
#include <vector>

namespace SPHFailure {

// The Weibull moduli m the flaw model accepts (material files and fix
// sph/flaws).  The strains of the J ~ N ln N seeded flaws span a factor
// J^(1/m): below m = 0.5 that is more than 1e14 for 1e7 flaws, and as m
// falls further it overflows double precision (every strain 0 or
// infinite, one degenerate failure strain); above m = 100 even 1e10 flaws
// lie within 26 % of one strain (J^(1/m) < 1.26), i.e. no distribution,
// and a k that puts them at a strain eps ~ 1e-3 must be k ~ eps^-m > 1e300.
// Measured moduli (2.63 for the steels of steinberg1996.sphmat, about 5 to
// 40 for rocks and ceramics) lie well inside.
constexpr double kWeibullMinM = 0.5;
constexpr double kWeibullMaxM = 100.0;

/* ----------------------------------------------------------------------
   random numbers: own implementations of published generators so the
   stream does not depend on the C++ standard library
------------------------------------------------------------------------- */

// SplitMix64 (Steele, Lea & Flood 2014, "Fast splittable pseudorandom
// number generators", OOPSLA); used to expand a 64-bit seed into a state
class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : x_(seed) {}
  uint64_t next()
  {
    uint64_t z = (x_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

 private:
  uint64_t x_;
};

// xoshiro256** (Blackman & Vigna 2021, "Scrambled linear pseudorandom
// number generators", ACM TOMS 47, 36); period 2^256 - 1
class Xoshiro256ss {
 public:
  // state from four SplitMix64 outputs, as the authors recommend; they are
  // never all zero because SplitMix64 outputs distinct values
  explicit Xoshiro256ss(uint64_t seed)
  {
    SplitMix64 sm(seed);
    for (auto &w : s_) w = sm.next();
  }
  // explicit state (for known-answer tests); must not be all zero
  Xoshiro256ss(uint64_t s0, uint64_t s1, uint64_t s2, uint64_t s3) : s_{s0, s1, s2, s3} {}

  uint64_t next()
  {
    const uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

 private:
  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t s_[4];
};

// full 128-bit product a*b: returns the high word, stores the low word
uint64_t mul_u64_wide(uint64_t a, uint64_t b, uint64_t &lo);
// the same without compiler 128-bit integers (used where those are absent)
uint64_t mul_u64_wide_portable(uint64_t a, uint64_t b, uint64_t &lo);

// uniform integers in [0, n) without modulo bias: Lemire 2019, "Fast
// random integer generation in an interval", ACM TOMACS 29, 3 (Algorithm 5,
// with the rejection threshold 2^64 mod n computed once)
class UniformIndex {
 public:
  explicit UniformIndex(uint64_t n) : n_(n), threshold_((0 - n) % n) {}
  template <class RNG> uint64_t operator()(RNG &rng) const
  {
    uint64_t lo;
    uint64_t hi = mul_u64_wide(rng.next(), n_, lo);
    while (lo < threshold_) hi = mul_u64_wide(rng.next(), n_, lo);
    return hi;
  }

 private:
  uint64_t n_, threshold_;
};

// an independent seed for stream 'stream' (e.g. the material index) of a
// user seed, so that materials seeded with one user seed are uncorrelated
uint64_t derive_seed(uint64_t seed, uint64_t stream);

/* ----------------------------------------------------------------------
   flaw seeding
------------------------------------------------------------------------- */

// flaws of the requested nodes in CSR layout: node i (i-th requested ID)
// has the strains strains[offsets[i] .. offsets[i+1]), ascending
struct FlawTable {
  std::vector<int64_t> offsets;    // size() + 1 entries, offsets[0] = 0
  std::vector<double> strains;     // activation strains of all requested nodes
  int64_t nodes_total = 0;         // N: nodes of the whole material
  int64_t flaws_total = 0;         // J: flaws seeded over the whole material
  double strain_min = 0.0;         // eps_1, the weakest flaw of the material
  double strain_max = 0.0;         // eps_J, the cutoff: no stronger flaw exists

  std::size_t size() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  std::size_t count(std::size_t i) const
  {
    return static_cast<std::size_t>(offsets[i + 1] - offsets[i]);
  }
  const double *begin(std::size_t i) const { return strains.data() + offsets[i]; }
  const double *end(std::size_t i) const { return strains.data() + offsets[i + 1]; }
  // weakest flaw of node i (every node has at least one)
  double weakest(std::size_t i) const { return strains[offsets[i]]; }
};

// Seed the flaws of one material and return those of the nodes 'wanted_ids'.
//   sorted_ids : global IDs of ALL nodes of the material, strictly ascending
//                (the same list on every rank, e.g. after an allgather)
//   k, m       : Weibull parameters, n(eps) = k eps^m, k in 1/volume units
//   volume     : total volume V of the material (in 2-D: area x thickness)
//   seed       : random seed; same inputs + same seed -> same flaws
//   wanted_ids : IDs whose flaws are returned (any order, no duplicates,
//                each in sorted_ids); row i of the result is wanted_ids[i]
// Throws SPHInputError for k, m, V not finite and > 0, an empty, unsorted
// or duplicated ID list, or a wanted ID that is duplicated or not a node.
FlawTable seed_flaws(const std::vector<int64_t> &sorted_ids, double k, double m, double volume,
                     uint64_t seed, const std::vector<int64_t> &wanted_ids);

// The same by node index: the nodes are 0 .. n_nodes-1 (the positions in
// the sorted ID list); row i of the result is node wanted_index[i].  Use it
// when the positions are known without the full ID list (e.g. contiguous
// IDs 1..N: index = ID - 1).
FlawTable seed_flaws_by_index(int64_t n_nodes, double k, double m, double volume, uint64_t seed,
                              const std::vector<int64_t> &wanted_index);

// activation strain of flaw j >= 1: (j/(kV))^(1/m)
double weibull_flaw_strain(int64_t j, double k, double m, double volume);
// expected number of flaws with strain <= eps in volume V: k V eps^m (Owen 2005, eq. 1)
double weibull_cumulative(double k, double m, double volume, double eps);
// expected total number of flaws for N nodes (coupon collector): N H_N
double expected_total_flaws(int64_t n_nodes);

// number of flaws in the table with strain <= eps (summed over ranks this is
// the seeded n(eps) V of the whole material, Owen 2005, Fig. 4)
int64_t cumulative_flaw_count(const FlawTable &table, double eps);
// hist[c] = number of nodes in the table holding c flaws (Owen 2005, Fig. 3)
std::vector<int64_t> flaw_count_histogram(const FlawTable &table);

}    // namespace SPHFailure

#endif
