/* ----------------------------------------------------------------------
   SPH-FAILURE package for LAMMPS: Weibull flaw seeding
------------------------------------------------------------------------- */

#include "sph_flaws.h"

#include "sph_params.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

using namespace SPHFailure;

namespace {

// a 64-bit word popcount; C++17 has no std::popcount
inline int popcount64(uint64_t x)
{
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_popcountll(x);
#else
  x = x - ((x >> 1) & 0x5555555555555555ULL);
  x = (x & 0x3333333333333333ULL) + ((x >> 2) & 0x3333333333333333ULL);
  x = (x + (x >> 4)) & 0x0f0f0f0f0f0f0f0fULL;
  return static_cast<int>((x * 0x0101010101010101ULL) >> 56);
#endif
}

std::string num(double x)
{
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

void check_weibull(double k, double m, double volume)
{
  // !(x > 0) also rejects NaN
  if (!(k > 0.0) || !std::isfinite(k))
    throw SPHInputError("flaw seeding: Weibull k must be finite and > 0 (got " + num(k) + ")");
  if (!(m > 0.0) || !std::isfinite(m))
    throw SPHInputError("flaw seeding: Weibull m must be finite and > 0 (got " + num(m) + ")");
  if (!(volume > 0.0) || !std::isfinite(volume))
    throw SPHInputError("flaw seeding: material volume must be finite and > 0 (got " +
                        num(volume) + ")");
}

// Membership of the requested nodes as a bit set with a rank directory:
// slot(i) = number of requested nodes with index < i, in O(1) with 2 bits per
// global node (bits + directory), much smaller than an int per global node.
class NodeSubset {
 public:
  explicit NodeSubset(uint64_t n) : bits_((n + 63) / 64, 0) {}
  // false if i was already set
  bool insert(uint64_t i)
  {
    uint64_t &w = bits_[i >> 6];
    const uint64_t b = 1ULL << (i & 63);
    if (w & b) return false;
    w |= b;
    return true;
  }
  // build the rank directory; slot() is valid after this
  void finalize()
  {
    before_.assign(bits_.size(), 0);
    uint64_t sum = 0;
    for (std::size_t w = 0; w < bits_.size(); ++w) {
      before_[w] = sum;
      sum += popcount64(bits_[w]);
    }
  }
  bool contains(uint64_t i) const { return (bits_[i >> 6] >> (i & 63)) & 1ULL; }
  uint64_t slot(uint64_t i) const
  {
    const uint64_t below = (1ULL << (i & 63)) - 1;
    return before_[i >> 6] + popcount64(bits_[i >> 6] & below);
  }

 private:
  std::vector<uint64_t> bits_, before_;
};

}    // namespace

/* ---------------------------------------------------------------------- */

uint64_t SPHFailure::mul_u64_wide_portable(uint64_t a, uint64_t b, uint64_t &lo)
{
  // schoolbook product of 32-bit halves
  const uint64_t mask = 0xffffffffULL;
  const uint64_t al = a & mask, ah = a >> 32, bl = b & mask, bh = b >> 32;
  const uint64_t p0 = al * bl, p1 = al * bh, p2 = ah * bl, p3 = ah * bh;
  const uint64_t mid = (p0 >> 32) + (p1 & mask) + (p2 & mask);
  lo = (mid << 32) | (p0 & mask);
  return p3 + (p1 >> 32) + (p2 >> 32) + (mid >> 32);
}

uint64_t SPHFailure::mul_u64_wide(uint64_t a, uint64_t b, uint64_t &lo)
{
#if defined(__SIZEOF_INT128__)
  __extension__ typedef unsigned __int128 u128;
  const u128 p = static_cast<u128>(a) * b;
  lo = static_cast<uint64_t>(p);
  return static_cast<uint64_t>(p >> 64);
#else
  return mul_u64_wide_portable(a, b, lo);
#endif
}

uint64_t SPHFailure::derive_seed(uint64_t seed, uint64_t stream)
{
  // two SplitMix64 rounds: the stream number is hashed before it meets the
  // seed so that nearby (seed, stream) pairs give unrelated states
  SplitMix64 s(stream);
  SplitMix64 t(seed ^ s.next());
  return t.next();
}

/* ---------------------------------------------------------------------- */

double SPHFailure::weibull_flaw_strain(int64_t j, double k, double m, double volume)
{
  // inverse of n(eps) V = j (Owen 2005, eq. 1); one expression shared by the
  // seeding loop so the tables and this helper agree bitwise
  return std::pow(static_cast<double>(j) / (k * volume), 1.0 / m);
}

double SPHFailure::weibull_cumulative(double k, double m, double volume, double eps)
{
  if (!(eps > 0.0)) return 0.0;
  return k * volume * std::pow(eps, m);
}

double SPHFailure::expected_total_flaws(int64_t n_nodes)
{
  // N H_N, H_N summed from the small terms up for accuracy
  double h = 0.0;
  for (int64_t i = n_nodes; i >= 1; --i) h += 1.0 / static_cast<double>(i);
  return static_cast<double>(n_nodes) * h;
}

/* ---------------------------------------------------------------------- */

namespace {

// the seeding itself; 'ids' (the sorted ID list, or null) only names the
// nodes in error messages
FlawTable seed_impl(int64_t n_nodes, double k, double m, double volume, uint64_t seed,
                    const std::vector<int64_t> &wanted_index, const std::vector<int64_t> *ids)
{
  check_weibull(k, m, volume);
  if (n_nodes <= 0)
    throw SPHInputError("flaw seeding: the material has no nodes (empty ID list)");
  const uint64_t n = static_cast<uint64_t>(n_nodes);

  NodeSubset wanted(n);
  for (int64_t w : wanted_index) {
    if (w < 0 || w >= n_nodes)
      throw SPHInputError("flaw seeding: requested node index " + std::to_string(w) +
                          " is outside 0.." + std::to_string(n_nodes - 1));
    if (!wanted.insert(static_cast<uint64_t>(w)))
      throw SPHInputError(ids ? "flaw seeding: atom ID " + std::to_string((*ids)[w]) +
                                    " is requested twice"
                              : "flaw seeding: node index " + std::to_string(w) +
                                    " is requested twice");
  }
  wanted.finalize();
  const std::size_t nwanted = wanted_index.size();

  // row of each slot (slots are in index order, rows in request order)
  std::vector<std::size_t> row_of_slot(nwanted);
  for (std::size_t r = 0; r < nwanted; ++r)
    row_of_slot[wanted.slot(static_cast<uint64_t>(wanted_index[r]))] = r;

  // Storing each flaw straight into its node's row is a random write into
  // an array of ~N ln N doubles: a cache and TLB miss per flaw, measured at
  // 2 of the 3 s of N = 1e6.  Instead the requested nodes are
  // cut into bands of kBand consecutive slots whose rows fit in L2; pass 2
  // appends each flaw to its band's buffer (few sequential streams), and
  // each band is then sorted into rows inside the cache.
  static constexpr int kBandShift = 11;
  static constexpr uint64_t kBand = 1ULL << kBandShift;
  const std::size_t nbands = (nwanted + kBand - 1) / kBand;

  // pass 1: run the stream until every node is covered, counting the flaws
  // of each band so pass 2 writes into buffers allocated once
  const UniformIndex draw(n);
  std::vector<int64_t> band_start(nbands + 1, 0);
  int64_t nflaws = 0;
  {
    Xoshiro256ss rng(seed);
    NodeSubset covered(n);
    uint64_t uncovered = n;
    while (uncovered > 0) {
      const uint64_t i = draw(rng);
      ++nflaws;
      if (covered.insert(i)) --uncovered;
      if (wanted.contains(i)) ++band_start[(wanted.slot(i) >> kBandShift) + 1];
    }
  }
  for (std::size_t b = 0; b < nbands; ++b) band_start[b + 1] += band_start[b];
  const std::size_t nkept = static_cast<std::size_t>(band_start[nbands]);

  // eps_j rises with j: the range is [eps_1, eps_J].  A k V or m far from
  // any material can put it outside the normal doubles (all strains 0, or
  // infinite), which would make every node fail at once, or never
  const double eps_lo = weibull_flaw_strain(1, k, m, volume);
  const double eps_hi = weibull_flaw_strain(nflaws, k, m, volume);
  if (!(eps_lo >= std::numeric_limits<double>::min()) || !std::isfinite(eps_hi))
    throw SPHInputError("flaw seeding: the activation strains of its " + std::to_string(nflaws) +
                        " flaws, (j / (k V))^(1/m) = " + num(eps_lo) + " to " + num(eps_hi) +
                        ", are not all finite and > 0 in double precision (k = " + num(k) +
                        ", m = " + num(m) + ", V = " + num(volume) + ")");

  // pass 2: replay the same J draws; buffer (slot within band, strain).  j
  // ascends, so each node's flaws arrive sorted and stay so (stable below)
  std::vector<uint16_t> buf_slot(nkept);
  std::vector<double> buf_strain(nkept);
  if (nkept > 0) {
    std::vector<int64_t> fill(band_start.begin(), band_start.end() - 1);
    Xoshiro256ss rng(seed);
    const double kv = k * volume, inv_m = 1.0 / m;
    for (int64_t j = 1; j <= nflaws; ++j) {
      const uint64_t i = draw(rng);
      if (!wanted.contains(i)) continue;
      const uint64_t s = wanted.slot(i);
      const int64_t at = fill[s >> kBandShift]++;
      buf_slot[at] = static_cast<uint16_t>(s & (kBand - 1));
      // same expression as weibull_flaw_strain()
      buf_strain[at] = std::pow(static_cast<double>(j) / kv, inv_m);
    }
  }

  FlawTable table;
  table.nodes_total = n_nodes;
  table.flaws_total = nflaws;
  table.strain_min = eps_lo;
  table.strain_max = eps_hi;

  // flaws per slot, band by band (local counters), then the row offsets in
  // request order
  std::vector<int64_t> count(nwanted, 0);
  for (std::size_t b = 0; b < nbands; ++b) {
    int64_t *c = count.data() + b * kBand;
    for (int64_t f = band_start[b]; f < band_start[b + 1]; ++f) ++c[buf_slot[f]];
  }
  table.offsets.assign(nwanted + 1, 0);
  for (std::size_t s = 0; s < nwanted; ++s) table.offsets[row_of_slot[s] + 1] = count[s];
  for (std::size_t r = 0; r < nwanted; ++r) table.offsets[r + 1] += table.offsets[r];
  table.strains.resize(nkept);

  // each band: counting sort into a cache-resident scratch, then copy the
  // rows (contiguous runs) to their places in request order
  std::vector<double> scratch;
  std::vector<int64_t> local(kBand + 1);
  for (std::size_t b = 0; b < nbands; ++b) {
    const std::size_t s0 = b * kBand;
    const std::size_t ns = std::min<std::size_t>(kBand, nwanted - s0);
    local[0] = 0;
    for (std::size_t q = 0; q < ns; ++q) local[q + 1] = local[q] + count[s0 + q];
    scratch.resize(static_cast<std::size_t>(local[ns]));
    std::vector<int64_t> cur(local.begin(), local.begin() + ns);
    for (int64_t f = band_start[b]; f < band_start[b + 1]; ++f)
      scratch[cur[buf_slot[f]]++] = buf_strain[f];
    for (std::size_t q = 0; q < ns; ++q)
      std::copy(scratch.begin() + local[q], scratch.begin() + local[q + 1],
                table.strains.begin() + table.offsets[row_of_slot[s0 + q]]);
  }
  return table;
}

}    // namespace

FlawTable SPHFailure::seed_flaws_by_index(int64_t n_nodes, double k, double m, double volume,
                                          uint64_t seed, const std::vector<int64_t> &wanted_index)
{
  return seed_impl(n_nodes, k, m, volume, seed, wanted_index, nullptr);
}

/* ---------------------------------------------------------------------- */

FlawTable SPHFailure::seed_flaws(const std::vector<int64_t> &sorted_ids, double k, double m,
                                 double volume, uint64_t seed,
                                 const std::vector<int64_t> &wanted_ids)
{
  check_weibull(k, m, volume);
  if (sorted_ids.empty())
    throw SPHInputError("flaw seeding: the material has no nodes (empty ID list)");
  for (std::size_t i = 1; i < sorted_ids.size(); ++i)
    if (!(sorted_ids[i - 1] < sorted_ids[i]))
      throw SPHInputError("flaw seeding: the global ID list must be strictly ascending (ID " +
                          std::to_string(sorted_ids[i]) + " follows " +
                          std::to_string(sorted_ids[i - 1]) + ")");

  std::vector<int64_t> index(wanted_ids.size());
  for (std::size_t r = 0; r < wanted_ids.size(); ++r) {
    const auto it = std::lower_bound(sorted_ids.begin(), sorted_ids.end(), wanted_ids[r]);
    if (it == sorted_ids.end() || *it != wanted_ids[r])
      throw SPHInputError("flaw seeding: requested atom ID " + std::to_string(wanted_ids[r]) +
                          " is not in the material's ID list");
    index[r] = it - sorted_ids.begin();
  }
  return seed_impl(static_cast<int64_t>(sorted_ids.size()), k, m, volume, seed, index,
                   &sorted_ids);
}

/* ---------------------------------------------------------------------- */

int64_t SPHFailure::cumulative_flaw_count(const FlawTable &table, double eps)
{
  int64_t total = 0;
  for (std::size_t i = 0; i < table.size(); ++i)
    total += std::upper_bound(table.begin(i), table.end(i), eps) - table.begin(i);
  return total;
}

std::vector<int64_t> SPHFailure::flaw_count_histogram(const FlawTable &table)
{
  std::vector<int64_t> hist;
  for (std::size_t i = 0; i < table.size(); ++i) {
    const std::size_t c = table.count(i);
    if (c >= hist.size()) hist.resize(c + 1, 0);
    ++hist[c];
  }
  return hist;
}
