#include "image/png_check.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstring>

namespace flythrough {

namespace {

uint32_t big_endian(const unsigned char* p) {
  return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}

bool read_exactly(int fd, unsigned char* out, size_t size, off_t offset) {
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::pread(fd, out + done, size - done, offset + off_t(done));
    if (n <= 0) return false;
    done += size_t(n);
  }
  return true;
}

// Signature, IHDR length and type, width, height, bit depth, color type: the first 26 bytes.
bool header_matches(const unsigned char* head, const PngShape& shape) {
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  const int color_type = shape.channels == 4 ? 6 : 2;
  return std::memcmp(head, kSignature, 8) == 0 && big_endian(head + 8) == 13 &&
         std::memcmp(head + 12, "IHDR", 4) == 0 && big_endian(head + 16) == uint32_t(shape.width) &&
         big_endian(head + 20) == uint32_t(shape.height) && head[24] == 8 && head[25] == color_type;
}

}  // namespace

bool png_file_is_complete(const std::string& path, const PngShape& shape) {
  // O_NONBLOCK: a FIFO planted under a frame's name must not stall the resume; it fails S_ISREG.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return false;
  struct stat info {};
  std::array<unsigned char, 26> head{};
  std::array<unsigned char, 12> tail{};
  // The smallest PNG: signature + IHDR (25) + an IDAT (12 + data) + IEND (12).
  const bool ok = ::fstat(fd, &info) == 0 && S_ISREG(info.st_mode) && info.st_size >= 57 &&
                  read_exactly(fd, head.data(), head.size(), 0) &&
                  read_exactly(fd, tail.data(), tail.size(), info.st_size - 12);
  ::close(fd);
  static const unsigned char kIend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
  return ok && header_matches(head.data(), shape) && std::memcmp(tail.data(), kIend, 12) == 0;
}

}  // namespace flythrough
