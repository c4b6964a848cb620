// COCO's run-length encoding of binary masks (what pycocotools' mask.encode / mask.decode speak):
// the mask is read column-major (x outer, y inner, as COCO defines it for an h x w image), the
// counts alternate runs of 0s and 1s starting with 0s (so a first count may be 0), and the
// compressed string is maskApi.c's rleToString: each count (from the third on, as the difference
// from the count two before) in 5-bit groups, 0x20 for "more", plus 48. No Debian C++ package
// writes it, so it is hand-written here (about 40 lines); tests check it against pycocotools.
//
//   std::vector<std::uint32_t> counts{3, 2, 5};            // 0 0 0 1 1 0 0 0 0 0
//   std::string text = coco_rle_string(counts);             // "32N0" ... as pycocotools writes
//   auto back = coco_rle_counts(text);                      // {3, 2, 5}
#pragma once

#include "base/error.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace flythrough {

// maskApi.c's rleToString of `counts` (every count < 2^31).
std::string coco_rle_string(std::span<const std::uint32_t> counts);

// maskApi.c's rleFrString, checked: fails (naming the character offset) on a character outside
// '0'..'o', a string cut inside a count, or a count that comes out negative or past 2^31 - 1.
Result<std::vector<std::uint32_t>> coco_rle_counts(std::string_view text);

}  // namespace flythrough
