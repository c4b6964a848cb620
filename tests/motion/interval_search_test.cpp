#include "motion/interval_search.h"
#include "motion/path_spec.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace flythrough {
namespace {

const std::vector<double> kBreaks{0, 1, 2, 4};

TEST(IntervalIndex, InsideAnIntervalGivesItsStart) {
  EXPECT_EQ(interval_index(kBreaks, 0.5), 0u);
  EXPECT_EQ(interval_index(kBreaks, 1.5), 1u);
  EXPECT_EQ(interval_index(kBreaks, 3.999), 2u);
}

TEST(IntervalIndex, AtABreakpointTheIntervalStartingThere) {
  EXPECT_EQ(interval_index(kBreaks, 0.0), 0u);
  EXPECT_EQ(interval_index(kBreaks, 1.0), 1u);
  EXPECT_EQ(interval_index(kBreaks, 2.0), 2u);
}

TEST(IntervalIndex, AtAndBeyondTheEndsClampedToTheFirstAndLastInterval) {
  EXPECT_EQ(interval_index(kBreaks, -1.0), 0u);
  EXPECT_EQ(interval_index(kBreaks, -std::numeric_limits<double>::infinity()), 0u);
  EXPECT_EQ(interval_index(kBreaks, 4.0), 2u);
  EXPECT_EQ(interval_index(kBreaks, 100.0), 2u);
  EXPECT_EQ(interval_index(kBreaks, std::numeric_limits<double>::quiet_NaN()), 2u);
}

TEST(IntervalIndex, RepeatedBreakpointsGiveTheLastOfTheRun) {
  const std::vector<double> breaks{0, 1, 1, 1, 3};
  EXPECT_EQ(interval_index(breaks, 0.999), 0u);
  EXPECT_EQ(interval_index(breaks, 1.0), 3u);  // [1, 3], not a zero-width [1, 1]
  EXPECT_EQ(interval_index(breaks, 2.0), 3u);
  const std::vector<double> ends_repeated{0, 1, 1};
  EXPECT_EQ(interval_index(ends_repeated, 1.0), 1u);  // clamped: zero width, the caller guards
}

TEST(IntervalIndex, TwoBreakpointsAlwaysTheOneInterval) {
  const std::vector<double> breaks{2, 5};
  for (double x : {-1.0, 2.0, 3.0, 5.0, 9.0}) EXPECT_EQ(interval_index(breaks, x), 0u) << x;
}

TEST(IntervalIndex, KeyProjectsStructsToTheirBreakpoint) {
  const std::vector<ScalarKey> keys{{0, 10}, {0.5, 20}, {1, 30}};
  const auto time = [](const ScalarKey& k) { return k.t; };
  EXPECT_EQ(interval_index(keys, 0.25, time), 0u);
  EXPECT_EQ(interval_index(keys, 0.5, time), 1u);
  EXPECT_EQ(interval_index(keys, 1.0, time), 1u);
  EXPECT_EQ(last_break_at_or_before(keys, 1.0, time), 2u);
}

TEST(LastBreakAtOrBefore, LikeIntervalIndexButReachesTheLastBreakpoint) {
  EXPECT_EQ(last_break_at_or_before(kBreaks, -1.0), 0u);
  EXPECT_EQ(last_break_at_or_before(kBreaks, 0.0), 0u);
  EXPECT_EQ(last_break_at_or_before(kBreaks, 1.0), 1u);
  EXPECT_EQ(last_break_at_or_before(kBreaks, 3.0), 2u);
  EXPECT_EQ(last_break_at_or_before(kBreaks, 4.0), 3u);
  EXPECT_EQ(last_break_at_or_before(kBreaks, 100.0), 3u);
  EXPECT_EQ(last_break_at_or_before(std::vector<double>{7}, 3.0), 0u);
  EXPECT_EQ(last_break_at_or_before(std::vector<double>{7}, 7.0), 0u);
  EXPECT_EQ(last_break_at_or_before(std::vector<double>{0, 1, 1}, 1.0), 2u);
}

// Against the definition read literally: the last breakpoint <= x by a linear scan.
TEST(IntervalSearch, MatchesALinearScanOnRandomTables) {
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> value(0, 6);  // small range: many repeats
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> breaks(2 + trial % 7);
    for (double& b : breaks) b = value(rng);
    std::sort(breaks.begin(), breaks.end());
    const long n = long(breaks.size());
    for (double x = -1; x <= 7; x += 0.5) {
      long last = -1;
      for (long i = 0; i < n; ++i)
        if (breaks[size_t(i)] <= x) last = i;
      EXPECT_EQ(last_break_at_or_before(breaks, x), size_t(std::max(0L, last)));
      EXPECT_EQ(interval_index(breaks, x), size_t(std::clamp(last, 0L, n - 2)));
    }
  }
}

}  // namespace
}  // namespace flythrough
