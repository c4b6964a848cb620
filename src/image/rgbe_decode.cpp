#include "image/hdr_readers.h"

#include "image/kept_map.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace flythrough {

bool ByteSource::refill() {
  constexpr std::size_t kChunk = 1 << 16;
  if (fd_ < 0) {
    const std::size_t n = std::min(kChunk, memory_.size() - std::size_t(consumed_));
    buffer_.assign(memory_.begin() + std::ptrdiff_t(consumed_), memory_.begin() + std::ptrdiff_t(consumed_ + n));
    at_ = 0;
    end_ = n;
    consumed_ += n;
    return n > 0;
  }
  buffer_.resize(kChunk);
  ssize_t n = 0;
  do n = ::read(fd_, buffer_.data(), kChunk);
  while (n < 0 && errno == EINTR);
  at_ = 0;
  end_ = n > 0 ? std::size_t(n) : 0;
  consumed_ += end_;
  return end_ > 0;
}

namespace {

// stb_image's header token: up to the newline (at most 1023 bytes kept); false at the end.
bool next_line(ByteSource& in, std::string& line) {
  line.clear();
  for (int c = in.get();; c = in.get()) {
    if (c < 0) return false;
    if (c == '\n') return true;
    if (line.size() < 1023) line.push_back(char(c));
  }
}

// "-Y H +X W", the only layout stb_image (and so flythrough) reads.
bool parse_size(const std::string& line, long& width, long& height) {
  if (line.compare(0, 3, "-Y ") != 0) return false;
  char* end = nullptr;
  height = std::strtol(line.c_str() + 3, &end, 10);
  while (*end == ' ') ++end;
  if (std::strncmp(end, "+X ", 3) != 0) return false;
  width = std::strtol(end + 3, nullptr, 10);
  return true;
}

void convert(const std::uint8_t* rgbe, float* out) {
  if (rgbe[3] == 0) {
    out[0] = out[1] = out[2] = 0.0f;
    return;
  }
  const float f = std::ldexp(1.0f, rgbe[3] - (128 + 8));  // as stb_image: no half-unit offset
  for (int c = 0; c < 3; ++c) out[c] = float(rgbe[c]) * f;
}

// The fewest bytes a row of `width` texels can take: flat (4 a texel), or run-length encoded
// (a 4-byte row header, then per channel one 2-byte run per 127 texels).
std::uint64_t min_row_bytes(long width) {
  const std::uint64_t flat = 4 * std::uint64_t(width);
  if (width < 8 || width >= 32768) return flat;
  return std::min<std::uint64_t>(flat, 4 + 8 * ((std::uint64_t(width) + 126) / 127));
}

struct Rows {
  ByteSource& in;
  const std::string& name;
  long width;
  std::vector<std::uint8_t> rgbe;  // one row, 4 bytes a texel
  bool flat = false;

  Status truncated(long y) const { return fail(name, "row " + std::to_string(y), "the file ends inside this row"); }

  Status read_flat(long y, long from) {
    for (std::size_t i = std::size_t(from) * 4; i < rgbe.size(); ++i) {
      const int c = in.get();
      if (c < 0) return truncated(y);
      rgbe[i] = std::uint8_t(c);
    }
    return {};
  }

  // One channel's runs (count > 128: a run of count - 128; else count literal bytes).
  Status read_channel(long y, int k) {
    for (long x = 0; x < width;) {
      int count = in.get();
      if (count < 0) return truncated(y);
      const bool run = count > 128;
      if (run) count -= 128;
      if (count == 0 || count > width - x)
        return fail(name, "row " + std::to_string(y), "bad run-length data (a run past the row's end)");
      for (int i = 0, value = run ? in.get() : 0; i < count; ++i, ++x) {
        const int c = run ? value : in.get();
        if (c < 0) return truncated(y);
        rgbe[std::size_t(x) * 4 + std::size_t(k)] = std::uint8_t(c);
      }
    }
    return {};
  }

  Status read(long y) {
    if (flat || width < 8 || width >= 32768) return read_flat(y, 0);
    int head[4];
    for (int& h : head)
      if ((h = in.get()) < 0) return truncated(y);
    if (head[0] != 2 || head[1] != 2 || (head[2] & 0x80)) {
      // Not run-length encoded: as stb_image, the whole image is then flat, these 4 bytes its first texel.
      if (y != 0) return fail(name, "row " + std::to_string(y), "a flat row after run-length encoded ones");
      flat = true;
      for (int k = 0; k < 4; ++k) rgbe[std::size_t(k)] = std::uint8_t(head[k]);
      return read_flat(y, 1);
    }
    if (((head[2] << 8) | head[3]) != width)
      return fail(name, "row " + std::to_string(y), "the row's length is not the image's width");
    for (int k = 0; k < 4; ++k)
      if (Status s = read_channel(y, k); !s) return s;
    return {};
  }
};

}  // namespace

Result<HdrImage> decode_rgbe(ByteSource& in, const std::string& name, const HdrReadLimits& limits,
                             std::vector<Warning>* warnings) {
  std::string line;
  if (!next_line(in, line) || (line != "#?RADIANCE" && line != "#?RGBE"))
    return fail(name, "", "not a Radiance HDR image (no #?RADIANCE or #?RGBE line)");
  bool format = false;
  while (next_line(in, line) && !line.empty()) format = format || line == "FORMAT=32-bit_rle_rgbe";
  if (!format) return fail(name, "", "cannot decode the Radiance HDR image: unsupported format");
  long width = 0, height = 0;
  if (!next_line(in, line) || !parse_size(line, width, height))
    return fail(name, "", "cannot decode the Radiance HDR image: unsupported data layout (expected \"-Y H +X W\")");
  if (Status s = check_declared_size(name, width, height, limits); !s) return fail(s.error());
  // Before allocating anything of that size: the file must hold at least the smallest encoding of every row.
  const std::uint64_t needed = in.consumed() + std::uint64_t(height) * min_row_bytes(width);
  if (in.size() < needed)
    return fail(name, "",
                "declares " + std::to_string(width) + "x" + std::to_string(height) + ", which needs at least " +
                    std::to_string(needed) + " bytes; the file has " + std::to_string(in.size()) + " (truncated)");
  KeptMap map(name, int(width), int(height), limits.max_width);
  Rows rows{in, name, width, std::vector<std::uint8_t>(std::size_t(width) * 4)};
  std::vector<float> rgb(std::size_t(width) * 3);
  for (long y = 0; y < height; ++y) {
    if (Status s = rows.read(y); !s) return fail(s.error());
    for (long x = 0; x < width; ++x) convert(&rows.rgbe[std::size_t(x) * 4], &rgb[std::size_t(x) * 3]);
    if (Status s = map.add_row(rgb.data()); !s) return fail(s.error());
  }
  return map.finish(warnings);
}

}  // namespace flythrough
