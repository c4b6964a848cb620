// The one "which table interval holds x" search of src/motion (pbrt's FindInterval). The arc-length
// tables, the velocity ease and the monotone cubic use interval_index; the frame table uses
// last_break_at_or_before (its last sample has no interval after it). breaks is sorted
// non-decreasing; both functions return the index of the LAST breakpoint <= x, so at a breakpoint
// x itself opens the interval that starts there. They differ only beyond the last breakpoint:
//
//   interval_index(breaks, x)            clamped to [0, n - 2]: always names a whole interval
//                                        [breaks[i], breaks[i + 1]] (needs n >= 2)
//   last_break_at_or_before(breaks, x)   floored at 0, NOT capped: n - 1 when x >= breaks.back()
//                                        (needs n >= 1)
//
// Exact contract (n = breaks.size(); one std::upper_bound, O(log n)):
//   x < breaks[0]                     both give 0
//   breaks[i] <= x < breaks[i + 1]    both give i
//   x == breaks[n - 1]                interval_index n - 2, last_break_at_or_before n - 1
//   x > breaks[n - 1]                 the same as x == breaks[n - 1]
//   repeated breakpoints              x equal to a run breaks[j] == ... == breaks[k] gives k, the
//                                     last of the run, so the interval [breaks[k], breaks[k + 1]]
//                                     has width > 0 unless the run ends the table (interval_index
//                                     then gives n - 2, a zero-width interval the caller guards)
//   x NaN                             x < b is false for every b: treated as beyond the end
// key projects an element to its breakpoint, for tables of structs:
//
//   std::vector<double> xs{0, 1, 1, 3};
//   interval_index(xs, 1.0);                 // 2: [1, 3], past the repeated 1
//   interval_index(xs, 3.0);                 // 2: the last interval, closed at its right end
//   last_break_at_or_before(xs, 3.0);        // 3
//   interval_index(keys, t, [](const ScalarKey& k) { return k.t; });
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <vector>

namespace flythrough {

namespace detail {
// u - 1 where u counts the breakpoints <= x (see above): -1 when x is before the first.
template <class T, class Key>
std::ptrdiff_t index_of_last_break_at_or_before(const std::vector<T>& breaks, double x, Key key) {
  const auto it =
      std::upper_bound(breaks.begin(), breaks.end(), x, [&key](double value, const T& b) { return value < key(b); });
  return (it - breaks.begin()) - 1;
}
}  // namespace detail

// The index i of the interval [breaks[i], breaks[i + 1]] holding x, clamped to [0, n - 2].
template <class T, class Key = std::identity>
std::size_t interval_index(const std::vector<T>& breaks, double x, Key key = {}) {
  const std::ptrdiff_t last = static_cast<std::ptrdiff_t>(breaks.size()) - 2;
  return static_cast<std::size_t>(
      std::clamp<std::ptrdiff_t>(detail::index_of_last_break_at_or_before(breaks, x, key), 0, last));
}

// The index of the last breakpoint <= x, 0 before the first, n - 1 at or past the last.
template <class T, class Key = std::identity>
std::size_t last_break_at_or_before(const std::vector<T>& breaks, double x, Key key = {}) {
  return static_cast<std::size_t>(
      std::max<std::ptrdiff_t>(0, detail::index_of_last_break_at_or_before(breaks, x, key)));
}

}  // namespace flythrough
