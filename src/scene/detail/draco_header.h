// The counts a Draco mesh stream declares, read from its header before libdraco decodes it
// (internal to src/scene). libdraco sizes its own working arrays from these counts, so a 1 KB
// stream that declares 2^28 points would make it allocate gigabytes before any check of ours:
// reading them first lets the loader charge them to the memory budget and refuse early.
// Layout from the Draco bitstream specification (header, optional metadata, connectivity header),
// for bitstream versions 1.x and 2.0-2.2 of mesh streams (sequential and edgebreaker).
//
//   Result<DracoCounts> counts = read_draco_counts(bytes);
//   if (!counts) return ctx.fail(where, counts.error().what);
//   if (Status s = ctx.charge(counts->faces * kBytesPerFace + ..., where, "Draco decoder"); !s) return s;
#pragma once

#include "base/error.h"

#include <cstdint>
#include <span>

namespace flythrough::detail {

struct DracoCounts {
  bool edgebreaker = false;
  std::uint64_t faces = 0;
  // Sequential: the mesh's points. Edgebreaker: the vertices its connectivity encodes plus its
  // split symbols (what the decoder's per-vertex arrays are sized by).
  std::uint64_t vertices = 0;
};

// The declared counts, or an error (only `what` set) when the stream is not a Draco mesh, is
// truncated, or declares counts that contradict each other.
Result<DracoCounts> read_draco_counts(std::span<const std::uint8_t> bytes);

}  // namespace flythrough::detail
