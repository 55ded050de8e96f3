/* ----------------------------------------------------------------------
   SPH-FAILURE package: tests of the Weibull flaw seeding (sph_flaws.h)
------------------------------------------------------------------------- */

#include "sph_flaws.h"
#include "sph_params.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <string>
#include <vector>

using namespace SPHFailure;

namespace {

// steel-like Weibull parameters (k = 8.8e10 m^-3, m = 2.63: steel_304 of
// potentials/steinberg1996.sphmat) in a 10 cm^3 volume: kV = 8.8e5, weakest
// flaw ~ 5.5e-3
static constexpr double kK = 8.8e10;
static constexpr double kM = 2.63;
static constexpr double kV = 1.0e-5;

std::vector<int64_t> iota_ids(int64_t n, int64_t first = 1)
{
  std::vector<int64_t> ids(n);
  std::iota(ids.begin(), ids.end(), first);
  return ids;
}

// strictly ascending IDs with random gaps, as a real group of atoms has
std::vector<int64_t> gapped_ids(int64_t n, uint64_t seed)
{
  std::mt19937_64 gen(seed);
  std::vector<int64_t> ids(n);
  int64_t id = 0;
  for (auto &x : ids) {
    id += 1 + static_cast<int64_t>(gen() % 5);
    x = id;
  }
  return ids;
}

std::vector<double> row(const FlawTable &t, std::size_t i)
{
  return std::vector<double>(t.begin(i), t.end(i));
}

// expect SPHInputError whose message contains 'what'
template <class F> void expect_input_error(F f, const std::string &what)
{
  try {
    f();
    ADD_FAILURE() << "no SPHInputError, expected one about '" << what << "'";
  } catch (SPHInputError &e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos)
        << "message '" << e.what() << "' does not mention '" << what << "'";
  }
}

}    // namespace

/* ---------------------------------------------------------------------- */
// the random stream: published known answers

TEST(FlawRandom, SplitMix64KnownAnswer)
{
  // reference outputs for seed 1234567 (splitmix64.c; Rosetta Code)
  SplitMix64 g(1234567);
  const uint64_t expected[5] = {6457827717110365317ULL, 3203168211198807973ULL,
                                9817491932198370423ULL, 4593380528125082431ULL,
                                16408922859458223821ULL};
  for (uint64_t e : expected) EXPECT_EQ(g.next(), e);
}

TEST(FlawRandom, Xoshiro256ssKnownAnswer)
{
  // reference outputs of xoshiro256** from the state {1, 2, 3, 4}
  Xoshiro256ss g(1, 2, 3, 4);
  const uint64_t expected[6] = {11520ULL,
                                0ULL,
                                1509978240ULL,
                                1215971899390074240ULL,
                                1216172134540287360ULL,
                                607988272756665600ULL};
  for (uint64_t e : expected) EXPECT_EQ(g.next(), e);
}

TEST(FlawRandom, WideMultiplyPortableAgrees)
{
  Xoshiro256ss g(99);
  for (int i = 0; i < 10000; ++i) {
    const uint64_t a = g.next(), b = (i % 3 == 0) ? ~0ULL : g.next();
    uint64_t lo1, lo2;
    const uint64_t hi1 = mul_u64_wide(a, b, lo1);
    const uint64_t hi2 = mul_u64_wide_portable(a, b, lo2);
    ASSERT_EQ(hi1, hi2);
    ASSERT_EQ(lo1, lo2);
    ASSERT_EQ(lo1, a * b);
  }
  uint64_t lo;
  EXPECT_EQ(mul_u64_wide_portable(~0ULL, ~0ULL, lo), ~0ULL - 1);
  EXPECT_EQ(lo, 1ULL);
}

TEST(FlawRandom, UniformIndexRangeAndBias)
{
  // powers of two need no rejection: the index is the top bits
  {
    Xoshiro256ss a(5), b(5);
    const UniformIndex draw(1024);
    for (int i = 0; i < 1000; ++i) EXPECT_EQ(draw(a), b.next() >> 54);
  }
  {
    Xoshiro256ss g(6);
    const UniformIndex one(1);
    for (int i = 0; i < 10; ++i) EXPECT_EQ(one(g), 0U);
  }
  // an n just above 2^63 rejects almost half the draws: still in range
  {
    Xoshiro256ss g(8);
    const uint64_t n = (1ULL << 63) + 12345;
    const UniformIndex draw(n);
    for (int i = 0; i < 1000; ++i) EXPECT_LT(draw(g), n);
  }
  // chi-square over 7 bins, 7e5 draws: 6 degrees of freedom, 99.99 % = 27.9
  Xoshiro256ss g(7);
  const UniformIndex draw(7);
  std::vector<double> bins(7, 0.0);
  const int ndraw = 700000;
  for (int i = 0; i < ndraw; ++i) bins[draw(g)] += 1.0;
  double chi2 = 0.0;
  for (double b : bins) chi2 += (b - ndraw / 7.0) * (b - ndraw / 7.0) / (ndraw / 7.0);
  EXPECT_LT(chi2, 27.9);
  // golden values (independent Python implementation of the same stream)
  Xoshiro256ss h(7);
  const UniformIndex big(1000000007);
  const uint64_t expected[5] = {700576487, 278751231, 839627467, 981097731, 990860285};
  for (uint64_t e : expected) EXPECT_EQ(big(h), e);
}

TEST(FlawRandom, DeriveSeed)
{
  EXPECT_EQ(derive_seed(1, 0), derive_seed(1, 0));
  EXPECT_NE(derive_seed(1, 0), derive_seed(1, 1));
  EXPECT_NE(derive_seed(1, 0), derive_seed(2, 0));
  EXPECT_NE(derive_seed(0, 1), derive_seed(1, 0));
}

/* ---------------------------------------------------------------------- */
// the prescription itself

TEST(FlawSeeding, GoldenStream)
{
  // With k = m = V = 1 the strain of flaw j is j itself, exposing the node
  // sequence.  The sequence below comes from an independent Python
  // implementation of xoshiro256** + Lemire for seed 2025, N = 7 (31 draws
  // until all 7 nodes are covered).  A change here changes every seeded
  // simulation: do it only deliberately.
  const int seq[31] = {5, 3, 2, 3, 6, 1, 3, 3, 6, 3, 0, 2, 5, 5, 5, 1,
                       0, 6, 6, 3, 0, 6, 0, 2, 5, 3, 5, 1, 6, 6, 4};
  std::vector<std::vector<double>> expected(7);
  for (int j = 1; j <= 31; ++j) expected[seq[j - 1]].push_back(j);

  const auto ids = iota_ids(7, 100);
  const FlawTable t = seed_flaws(ids, 1.0, 1.0, 1.0, 2025, ids);
  EXPECT_EQ(t.nodes_total, 7);
  EXPECT_EQ(t.flaws_total, 31);
  EXPECT_EQ(t.strain_min, 1.0);
  EXPECT_EQ(t.strain_max, 31.0);
  ASSERT_EQ(t.size(), 7U);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(row(t, i), expected[i]) << "node " << i;
}

TEST(FlawSeeding, SingleNode)
{
  const FlawTable t = seed_flaws({42}, kK, kM, kV, 1, {42});
  ASSERT_EQ(t.size(), 1U);
  EXPECT_EQ(t.flaws_total, 1);
  ASSERT_EQ(t.count(0), 1U);
  EXPECT_EQ(t.weakest(0), std::pow(1.0 / (kK * kV), 1.0 / kM));
  EXPECT_EQ(t.strain_max, t.strain_min);
}

TEST(FlawSeeding, NoWantedNodes)
{
  // a rank without atoms of the material still learns J and the cutoff
  const auto ids = iota_ids(1000);
  const FlawTable all = seed_flaws(ids, kK, kM, kV, 3, ids);
  const FlawTable none = seed_flaws(ids, kK, kM, kV, 3, {});
  EXPECT_EQ(none.size(), 0U);
  EXPECT_TRUE(none.strains.empty());
  EXPECT_EQ(none.flaws_total, all.flaws_total);
  EXPECT_EQ(none.strain_max, all.strain_max);
  EXPECT_EQ(cumulative_flaw_count(none, 1.0e9), 0);
}

class FlawStatistics : public ::testing::TestWithParam<int64_t> {};

TEST_P(FlawStatistics, FollowsWeibullUpToCutoff)
{
  const int64_t n = GetParam();
  const auto ids = gapped_ids(n, 11);
  const FlawTable t = seed_flaws(ids, kK, kM, kV, 20250101, ids);
  ASSERT_EQ(t.size(), static_cast<std::size_t>(n));
  const double kv = kK * kV;

  // the weakest flaw is the resolution-independent min = (1/(kV))^(1/m),
  // bitwise, and every node has at least one flaw
  const double eps1 = std::pow(1.0 / (kK * kV), 1.0 / kM);
  EXPECT_EQ(t.strain_min, eps1);
  double weakest = INFINITY, strongest = 0.0;
  int64_t total = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    ASSERT_GE(t.count(i), 1U) << "node " << i;
    ASSERT_TRUE(std::is_sorted(t.begin(i), t.end(i)));
    weakest = std::min(weakest, t.weakest(i));
    strongest = std::max(strongest, *(t.end(i) - 1));
    total += static_cast<int64_t>(t.count(i));
  }
  EXPECT_EQ(weakest, eps1);
  EXPECT_EQ(strongest, t.strain_max);
  EXPECT_EQ(total, t.flaws_total);
  EXPECT_EQ(t.strain_max, weibull_flaw_strain(t.flaws_total, kK, kM, kV));

  // about N ln N flaws (coupon collector: expectation N H_N)
  const double nlnn = n * std::log(static_cast<double>(n));
  const double ratio = t.flaws_total / nlnn;
  std::printf("[          ] N = %lld: %lld flaws = %.3f N ln N = %.3f N H_N, cutoff %.4g "
              "(weakest %.4g)\n",
              static_cast<long long>(n), static_cast<long long>(t.flaws_total), ratio,
              t.flaws_total / expected_total_flaws(n), t.strain_max, t.strain_min);
  EXPECT_GT(ratio, 0.8);
  EXPECT_LT(ratio, 1.6);

  // cumulative count n(eps) V against k V eps^m below the cutoff eps_J (the
  // strongest flaw seeded); from where k V eps^m >= 20 so the integer count
  // itself can be within 5 %
  const double x_lo = std::pow(20.0 / kv, 1.0 / kM);
  for (int s = 0; s <= 40; ++s) {
    const double x = x_lo * std::pow(t.strain_max / x_lo, s / 40.0) * (1.0 - 1e-12);
    const double expected = weibull_cumulative(kK, kM, kV, x);
    const double got = static_cast<double>(cumulative_flaw_count(t, x));
    EXPECT_NEAR(got / expected, 1.0, 0.05) << "x = " << x;
  }
  // nothing stronger than the cutoff exists
  EXPECT_EQ(cumulative_flaw_count(t, t.strain_max), t.flaws_total);
  EXPECT_EQ(cumulative_flaw_count(t, 1e300), t.flaws_total);
  EXPECT_EQ(cumulative_flaw_count(t, 0.0), 0);

  // the statistics that are not true by construction: flaws land on nodes
  // uniformly.  A half of the nodes (as one of two ranks holds) gets half
  // of the flaws below every x (binomial, sd 1/sqrt(count) <= 1 %)
  std::vector<int64_t> half(ids.begin(), ids.begin() + n / 2);
  const FlawTable th = seed_flaws(ids, kK, kM, kV, 20250101, half);
  const double frac = static_cast<double>(half.size()) / n;
  for (int s = 0; s <= 10; ++s) {
    const double x = std::pow(1.0e4 / kv, 1.0 / kM) *
                     std::pow(t.strain_max / std::pow(1.0e4 / kv, 1.0 / kM), s / 10.0);
    const double expected = frac * static_cast<double>(cumulative_flaw_count(t, x));
    EXPECT_NEAR(cumulative_flaw_count(th, x) / expected, 1.0, 0.05) << "x = " << x;
  }

  // each node's weakest flaw: P(weakest > x) = (1 - 1/N)^(flaws <= x),
  // i.e. the Weibull survival exp(-k (V/N) x^m) of a node's own volume
  for (double p_target : {0.9, 0.5, 0.1}) {
    // x with expected survival p_target
    const double nflaw = std::log(p_target) / std::log1p(-1.0 / n);
    const double x = weibull_flaw_strain(static_cast<int64_t>(nflaw), kK, kM, kV);
    const int64_t below = cumulative_flaw_count(t, x);
    const double p = std::pow(1.0 - 1.0 / n, static_cast<double>(below));
    int64_t survivors = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t.weakest(i) > x) ++survivors;
    const double sd = std::sqrt(n * p * (1.0 - p));
    EXPECT_NEAR(static_cast<double>(survivors), n * p, 5.0 * sd) << "survival " << p_target;
  }

  // the per-node count histogram (Owen 2005, Fig. 3) adds up
  const auto hist = flaw_count_histogram(t);
  ASSERT_GE(hist.size(), 2U);
  EXPECT_EQ(hist[0], 0);
  int64_t nodes = 0, flaws = 0;
  for (std::size_t c = 0; c < hist.size(); ++c) {
    nodes += hist[c];
    flaws += static_cast<int64_t>(c) * hist[c];
  }
  EXPECT_EQ(nodes, n);
  EXPECT_EQ(flaws, t.flaws_total);
}

INSTANTIATE_TEST_SUITE_P(Sizes, FlawStatistics, ::testing::Values(10000, 100000));

/* ---------------------------------------------------------------------- */
// decomposition independence

TEST(FlawSeeding, DecompositionIndependent)
{
  const int64_t n = 5000;
  const auto ids = gapped_ids(n, 3);
  const uint64_t seed = 77;
  const FlawTable all = seed_flaws(ids, kK, kM, kV, seed, ids);

  // two "ranks": even and odd positions
  std::vector<int64_t> even, odd;
  for (int64_t i = 0; i < n; ++i) (i % 2 ? odd : even).push_back(ids[i]);
  const FlawTable te = seed_flaws(ids, kK, kM, kV, seed, even);
  const FlawTable to = seed_flaws(ids, kK, kM, kV, seed, odd);
  EXPECT_EQ(te.strains.size() + to.strains.size(), all.strains.size());
  EXPECT_EQ(te.flaws_total, all.flaws_total);
  EXPECT_EQ(to.strain_max, all.strain_max);
  for (int64_t i = 0; i < n; ++i) {
    const FlawTable &part = (i % 2) ? to : te;
    ASSERT_EQ(row(part, i / 2), row(all, i)) << "ID " << ids[i];
  }

  // three "ranks" of random subsets, each in a shuffled memory order
  std::mt19937_64 gen(5);
  std::vector<std::vector<int64_t>> ranks(3);
  for (int64_t id : ids) ranks[gen() % 3].push_back(id);
  for (auto &r : ranks) {
    std::shuffle(r.begin(), r.end(), gen);
    const FlawTable tr = seed_flaws(ids, kK, kM, kV, seed, r);
    for (std::size_t i = 0; i < r.size(); ++i) {
      const auto pos = std::lower_bound(ids.begin(), ids.end(), r[i]) - ids.begin();
      ASSERT_EQ(row(tr, i), row(all, pos)) << "ID " << r[i];
    }
  }

  // the same by index
  std::vector<int64_t> index(n);
  std::iota(index.begin(), index.end(), 0);
  const FlawTable bi = seed_flaws_by_index(n, kK, kM, kV, seed, index);
  EXPECT_EQ(bi.offsets, all.offsets);
  EXPECT_EQ(bi.strains, all.strains);
}

TEST(FlawSeeding, IndependentOfIdListOrderBeforeSorting)
{
  // every rank may gather the IDs in a different order; after sorting the
  // flaws are the same
  const auto ids = gapped_ids(3000, 9);
  auto shuffled = ids;
  std::mt19937_64 gen(1);
  std::shuffle(shuffled.begin(), shuffled.end(), gen);
  auto resorted = shuffled;
  std::sort(resorted.begin(), resorted.end());
  const FlawTable a = seed_flaws(ids, kK, kM, kV, 4, ids);
  const FlawTable b = seed_flaws(resorted, kK, kM, kV, 4, shuffled);
  for (std::size_t i = 0; i < shuffled.size(); ++i) {
    const auto pos = std::lower_bound(ids.begin(), ids.end(), shuffled[i]) - ids.begin();
    ASSERT_EQ(row(b, i), row(a, pos));
  }
}

TEST(FlawSeeding, SeedDependence)
{
  const auto ids = iota_ids(2000);
  const FlawTable a = seed_flaws(ids, kK, kM, kV, 123, ids);
  const FlawTable b = seed_flaws(ids, kK, kM, kV, 123, ids);
  const FlawTable c = seed_flaws(ids, kK, kM, kV, 124, ids);
  EXPECT_EQ(a.offsets, b.offsets);
  EXPECT_EQ(a.strains, b.strains);
  EXPECT_EQ(a.flaws_total, b.flaws_total);
  int differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differ += row(a, i) != row(c, i);
  EXPECT_GT(differ, 1900);
  // the weakest flaw is at a different node (with probability 1 - 1/N)
  std::size_t wa = 0, wc = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.weakest(i) == a.strain_min) wa = i;
    if (c.weakest(i) == c.strain_min) wc = i;
  }
  EXPECT_NE(wa, wc);
}

/* ---------------------------------------------------------------------- */

TEST(FlawSeeding, BadInput)
{
  const auto ids = iota_ids(10);
  expect_input_error([&] { seed_flaws(ids, 0.0, kM, kV, 1, ids); }, "Weibull k");
  expect_input_error([&] { seed_flaws(ids, -1.0, kM, kV, 1, ids); }, "Weibull k");
  expect_input_error([&] { seed_flaws(ids, NAN, kM, kV, 1, ids); }, "Weibull k");
  expect_input_error([&] { seed_flaws(ids, kK, 0.0, kV, 1, ids); }, "Weibull m");
  expect_input_error([&] { seed_flaws(ids, kK, -2.0, kV, 1, ids); }, "Weibull m");
  expect_input_error([&] { seed_flaws(ids, kK, INFINITY, kV, 1, ids); }, "Weibull m");
  expect_input_error([&] { seed_flaws(ids, kK, kM, 0.0, 1, ids); }, "volume");
  expect_input_error([&] { seed_flaws(ids, kK, kM, -kV, 1, ids); }, "volume");
  expect_input_error([&] { seed_flaws({}, kK, kM, kV, 1, {}); }, "empty ID list");
  expect_input_error([&] { seed_flaws_by_index(0, kK, kM, kV, 1, {}); }, "empty ID list");
  expect_input_error([&] { seed_flaws({1, 3, 2}, kK, kM, kV, 1, {1}); }, "strictly ascending");
  expect_input_error([&] { seed_flaws({1, 2, 2}, kK, kM, kV, 1, {1}); }, "strictly ascending");
  expect_input_error([&] { seed_flaws(ids, kK, kM, kV, 1, {3, 11}); },
                     "atom ID 11 is not in the material");
  expect_input_error([&] { seed_flaws(ids, kK, kM, kV, 1, {3, 4, 3}); },
                     "atom ID 3 is requested twice");
  expect_input_error([&] { seed_flaws_by_index(10, kK, kM, kV, 1, {10}); }, "outside 0..9");
  expect_input_error([&] { seed_flaws_by_index(10, kK, kM, kV, 1, {2, 2}); },
                     "node index 2 is requested twice");
}

TEST(FlawSeeding, StrainsOutsideDoublePrecision)
{
  const auto ids = iota_ids(10);
  const std::string what = "are not all finite and > 0 in double precision";
  // m -> 0: (j / (k V))^(1/m) overflows for j > k V and underflows below
  expect_input_error([&] { seed_flaws(ids, kK, 1.0e-300, kV, 1, ids); }, what);
  expect_input_error([&] { seed_flaws(ids, 1.0e-300, 0.5, kV, 1, ids); }, what);
  expect_input_error([&] { seed_flaws(ids, 1.0e300, 0.5, 1.0e5, 1, ids); }, what);
  // the same k V at a modulus that keeps the strains in range seeds
  const FlawTable t = seed_flaws(ids, 1.0e300, 2.0, 1.0e5, 1, ids);
  EXPECT_GT(t.strain_min, 0.0);
  EXPECT_DOUBLE_EQ(t.strain_min, std::pow(1.0 / (1.0e300 * 1.0e5), 0.5));
}

/* ---------------------------------------------------------------------- */

TEST(FlawSeeding, TimingMillionNodes)
{
  const int64_t n = 1000000;
  const auto ids = iota_ids(n);
  auto t0 = std::chrono::steady_clock::now();
  const FlawTable t = seed_flaws(ids, kK, kM, kV, 2005, ids);
  const double all_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // one of 16 ranks: the draws are replayed in full, the strains only kept
  std::vector<int64_t> part;
  for (int64_t i = 0; i < n; i += 16) part.push_back(ids[i]);
  t0 = std::chrono::steady_clock::now();
  const FlawTable tp = seed_flaws(ids, kK, kM, kV, 2005, part);
  const double part_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::printf("[          ] seeding N = 1e6: %lld flaws (%.3f N ln N), all nodes %.3f s, "
              "1/16 of the nodes %.3f s\n",
              static_cast<long long>(t.flaws_total),
              t.flaws_total / (n * std::log(static_cast<double>(n))), all_s, part_s);
  EXPECT_EQ(tp.flaws_total, t.flaws_total);
  for (std::size_t i = 0; i < tp.size(); i += 997) ASSERT_EQ(row(tp, i), row(t, 16 * i));
  for (std::size_t i = 0; i < t.size(); ++i) ASSERT_GE(t.count(i), 1U);
  EXPECT_EQ(t.strain_min, std::pow(1.0 / (kK * kV), 1.0 / kM));
  // loose: a debug build or a busy machine must not fail here
  EXPECT_LT(all_s, 30.0);
}
