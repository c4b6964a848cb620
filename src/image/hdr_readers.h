// The two environment-image decoders behind read_hdr_image (hdr_image.h), over bytes from a file
// descriptor or from memory (the fuzz targets), each streaming rows into a KeptMap (kept_map.h).
//
//   flythrough::Result<flythrough::HdrImage> sky = flythrough::decode_rgbe(source, "sky.hdr", limits, &warnings);
#pragma once

#include "image/hdr_image.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace flythrough {

// Bytes read in 64 KiB chunks from a descriptor (not owned), or handed over from memory.
class ByteSource {
 public:
  ByteSource(int fd, std::uint64_t size) : fd_(fd), size_(size) {}
  explicit ByteSource(std::span<const std::uint8_t> bytes) : memory_(bytes), size_(bytes.size()) {}
  int get() {  // the next byte, or -1 at the end (or on a read error)
    if (at_ == end_ && !refill()) return -1;
    return buffer_[at_++];
  }
  std::uint64_t size() const { return size_; }
  std::uint64_t consumed() const { return consumed_ - (end_ - at_); }

 private:
  bool refill();
  int fd_ = -1;
  std::span<const std::uint8_t> memory_;
  std::uint64_t size_ = 0, consumed_ = 0;
  std::vector<std::uint8_t> buffer_;
  std::size_t at_ = 0, end_ = 0;
};

// Radiance RGBE (.hdr), decoded as stb_image does (same header rules, same ldexp conversion).
Result<HdrImage> decode_rgbe(ByteSource& source, const std::string& name, const HdrReadLimits& limits,
                             std::vector<Warning>* warnings);

// OpenEXR from a descriptor (fd >= 0) or from memory: R, G, B (or Y as grey) read as floats in strips.
Result<HdrImage> decode_exr(int fd, std::span<const std::uint8_t> bytes, const std::string& name,
                            const HdrReadLimits& limits, std::vector<Warning>* warnings);

}  // namespace flythrough
