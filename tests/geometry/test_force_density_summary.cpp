// The force-density summary (hodge_star.hpp: summarize) is computed in parallel chunks with a
// bucketed selection for the median: checked here against a plain serial computation with a
// full sort, and for the same bytes on one thread and on all of them.
#include <tbb/task_arena.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "geometry/equilibrium/hodge_star.hpp"

using namespace vaultgraph::geometry;

namespace {

// The definition, computed the obvious way: a copy of the included values and a full sort.
ForceDensitySummary reference_summary(const std::vector<double>& r, int bins,
                                      const std::vector<bool>& include) {
  std::vector<double> v;
  for (std::size_t e = 0; e < r.size(); ++e)
    if (include.empty() || include[e]) v.push_back(r[e]);
  ForceDensitySummary s;
  s.count = int(v.size());
  std::sort(v.begin(), v.end());
  s.min = v.front();
  s.max = v.back();
  // tension: below -1e-12 times the largest magnitude (docs/conventions.md)
  const double zero = 1e-12 * std::max(-s.min, s.max);
  double sum = 0;
  for (double x : v)
    sum += x, s.negative += x < -zero;
  s.mean = sum / v.size();
  const std::size_t n = v.size();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  s.bin_width = (s.max - s.min) / bins;
  s.histogram.assign(bins, 0);
  for (double x : v)
    s.histogram[s.bin_width > 0 ? std::clamp(int((x - s.min) / s.bin_width), 0, bins - 1) : 0]++;
  return s;
}

void require_same_bytes(const ForceDensitySummary& a, const ForceDensitySummary& b) {
  REQUIRE(a.count == b.count);
  REQUIRE(a.negative == b.negative);
  REQUIRE(a.min == b.min);
  REQUIRE(a.max == b.max);
  REQUIRE(a.mean == b.mean);
  REQUIRE(a.median == b.median);
  REQUIRE(a.bin_width == b.bin_width);
  REQUIRE(a.histogram == b.histogram);
}

void check(const std::vector<double>& r, int bins, const std::vector<bool>& include) {
  const ForceDensitySummary expected = reference_summary(r, bins, include);
  const ForceDensitySummary all_threads = summarize(r, bins, include);
  ForceDensitySummary one_thread;
  tbb::task_arena(1).execute([&] { one_thread = summarize(r, bins, include); });
  require_same_bytes(all_threads, one_thread);
  REQUIRE(all_threads.count == expected.count);
  REQUIRE(all_threads.negative == expected.negative);
  REQUIRE(all_threads.min == expected.min);
  REQUIRE(all_threads.max == expected.max);
  REQUIRE(all_threads.median == expected.median);  // a selection: exactly the sorted value
  const double scale = std::max(std::abs(expected.min), std::abs(expected.max));
  REQUIRE(all_threads.mean == Approx(expected.mean).margin(1e-12 * scale));  // summed in chunks
  REQUIRE(all_threads.bin_width == expected.bin_width);
  REQUIRE(all_threads.histogram == expected.histogram);
}

std::vector<bool> random_mask(std::size_t n, std::mt19937& rng) {
  std::bernoulli_distribution keep(0.7);
  std::vector<bool> m(n);
  for (std::size_t e = 0; e < n; ++e)
    m[e] = keep(rng);
  return m;
}

}  // namespace

TEST_CASE("force density summary: parallel and bucketed median match a full sort",
          "[geometry][summary]") {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0.3, 1.0);
  for (std::size_t n : {300000u, 300001u, 1u, 2u, 8193u}) {
    INFO("n " << n);
    std::vector<double> r(n);
    for (double& x : r)
      x = normal(rng);
    check(r, 20, {});
    std::vector<bool> mask = random_mask(n, rng);
    if (n > 2) check(r, 7, mask);  // (a mask may leave nothing of 1 or 2 values)
  }
}

TEST_CASE("force density summary: skewed, repeated and constant values", "[geometry][summary]") {
  std::mt19937 rng(11);
  SECTION("nearly all values in one bucket, far outliers") {
    std::vector<double> r(200000, 1.0);
    std::uniform_int_distribution<int> at(0, 199999);
    for (int k = 0; k < 50; ++k)
      r[at(rng)] = k % 2 ? 1e6 : -1e6;
    for (int k = 0; k < 1000; ++k)
      r[at(rng)] = 1.0 + 1e-12 * k;
    check(r, 20, {});
    check(r, 3, random_mask(r.size(), rng));
  }
  SECTION("few distinct values: the middle ranks fall on bucket edges") {
    std::uniform_int_distribution<int> small(-3, 4);
    std::vector<double> r(150000);
    for (double& x : r)
      x = small(rng) * 0.25;
    check(r, 8, {});
    check(r, 1000, random_mask(r.size(), rng));
  }
  SECTION("all equal: zero bin width") {
    const std::vector<double> r(100000, 2.5);
    check(r, 20, {});
    check(r, 5, random_mask(r.size(), rng));
  }
}

TEST_CASE("force density summary: round-off negatives are zero, real tension counts (issue 13)",
          "[geometry][summary][tension]") {
  // max |r| = 2: the zero band is |r| <= 2e-12
  const std::vector<double> r = {2.0, 1.0, -1.1e-14, -1.9e-12, -2.1e-12, -0.3, 0.0};
  const ForceDensitySummary s = summarize(r, 4);
  CHECK(s.negative == 2);  // -2.1e-12 and -0.3
  CHECK(s.min == -0.3);
  CHECK(summarize({1.0, -1.1e-14, 0.5}, 3).negative == 0);
  CHECK(summarize({1.0, -0.25, 0.5}, 3).negative == 1);
  CHECK(!is_tension(-1.1e-14, 1.0));
  CHECK(is_tension(-1e-9, 1.0));
}
