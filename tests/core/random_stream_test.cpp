// Random streams (issue 12): keyed by (seed, purpose, entity), the streams of
// neighbouring entities and of two purposes are unrelated; numbers are fixed.
#include "core/random_stream.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace inkflow {
namespace {

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
  ma /= a.size(), mb /= b.size();
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

TEST(RandomStream, NeighbouringEntitiesAndPurposesAreUnrelated) {
  // The timeline's old keys (5 + k, 6 + k) made stroke k+1's swap draw equal
  // stroke k's direction draw: with (purpose, entity) folded by a hash they differ.
  const int n = 10000;
  std::vector<double> swap_next(n), direction(n), same_next(n), same(n);
  int identical = 0;
  for (int k = 0; k < n; ++k) {
    swap_next[k] = key_uniform(stream_key(1, 5, k + 1, 3));
    direction[k] = key_uniform(stream_key(1, 6, k, 3));
    same[k] = key_uniform(stream_key(1, 5, k, 3));
    same_next[k] = key_uniform(stream_key(1, 5, k + 1, 3));
    identical += swap_next[k] == direction[k];
  }
  EXPECT_EQ(identical, 0);
  // |r| of unrelated uniform samples of 10000 is ~0.01; 0.04 is 4 sigma.
  EXPECT_LT(std::abs(correlation(swap_next, direction)), 0.04);
  EXPECT_LT(std::abs(correlation(same, same_next)), 0.04);
  // Another seed gives another stream.
  EXPECT_NE(stream_key(1, 5, 0), stream_key(2, 5, 0));
  EXPECT_NE(stream_key(1, 5, 0, 1), stream_key(1, 5, 1, 0));  // ids are ordered
}

TEST(RandomStream, UniformAndNormalHaveTheirMoments) {
  RandomStream r(stream_key(7, 1));
  double su = 0, sn = 0, snn = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform(2.0, 4.0);
    ASSERT_GE(u, 2.0);
    ASSERT_LT(u, 4.0);
    su += u;
    const double g = r.normal(1.0, 2.0);
    sn += g, snn += (g - 1.0) * (g - 1.0);
  }
  EXPECT_NEAR(su / n, 3.0, 0.01);
  EXPECT_NEAR(sn / n, 1.0, 0.02);
  EXPECT_NEAR(std::sqrt(snn / n), 2.0, 0.02);
  // The same key gives the same numbers (no library distribution involved).
  RandomStream a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.normal(), b.normal());
}

}  // namespace
}  // namespace inkflow
