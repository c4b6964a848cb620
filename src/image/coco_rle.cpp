#include "image/coco_rle.h"

namespace flythrough {

std::string coco_rle_string(std::span<const std::uint32_t> counts) {
  std::string out;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    long long x = counts[i];
    if (i > 2) x -= counts[i - 2];  // maskApi.c codes later counts as differences: smaller strings
    for (bool more = true; more;) {
      long long c = x & 0x1f;
      x >>= 5;  // arithmetic: a negative difference ends in all-ones groups
      more = (c & 0x10) ? x != -1 : x != 0;
      if (more) c |= 0x20;
      out += char(c + 48);
    }
  }
  return out;
}

Result<std::vector<std::uint32_t>> coco_rle_counts(std::string_view text) {
  std::vector<std::uint32_t> counts;
  std::size_t p = 0;
  while (p < text.size()) {
    const std::size_t start = p;
    long long x = 0;
    int k = 0;
    for (bool more = true; more; ++p, ++k) {
      if (p >= text.size()) return fail("", "character " + std::to_string(start), "cut inside a count");
      const int c = int(text[p]) - 48;
      if (c < 0 || c > 63 || k > 7) return fail("", "character " + std::to_string(p), "not a COCO RLE string");
      x |= static_cast<long long>(c & 0x1f) << (5 * k);
      more = (c & 0x20) != 0;
      if (!more && (c & 0x10)) x |= -1LL << (5 * (k + 1));  // sign-extend the last group
    }
    if (counts.size() > 2) x += counts[counts.size() - 2];
    if (x < 0 || x > 0x7fffffffLL)
      return fail("", "character " + std::to_string(start), "count " + std::to_string(x) + " out of range");
    counts.push_back(std::uint32_t(x));
  }
  return counts;
}

}  // namespace flythrough
