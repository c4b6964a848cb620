// decode_exr (hdr_readers.h): OpenEXR's general InputFile (scanline or tiled), float slices, strips
// of kStripRows rows at a time into a KeptMap, so a 16k file never lives whole in memory.
#include "image/hdr_readers.h"

#include "image/kept_map.h"

#include <Iex.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <exception>
#include <new>

namespace flythrough {

namespace {

// 16 rows: one ZIP block, 16 x 65536 x 12 bytes = 12 MB at the widest file allowed.
constexpr int kStripRows = 16;

// OpenEXR's input from a descriptor (pread at the stream's position) or from memory.
class SourceStream : public Imf::IStream {
 public:
  SourceStream(int fd, std::span<const std::uint8_t> bytes, const std::string& name)
      : Imf::IStream(name.c_str()), fd_(fd), bytes_(bytes) {
    size_ = fd >= 0 ? std::uint64_t(::lseek(fd, 0, SEEK_END)) : bytes.size();
  }
  bool read(char c[], int n) override {
    // OpenEXR seeks to offsets the file declares: pos_ may be anywhere, so no sum that can wrap.
    if (n < 0 || pos_ > size_ || std::uint64_t(n) > size_ - pos_) throw Iex::InputExc("unexpected end of file");
    if (fd_ < 0) {
      std::memcpy(c, bytes_.data() + pos_, std::size_t(n));
    } else {
      for (int done = 0; done < n;) {
        const ssize_t got = ::pread(fd_, c + done, std::size_t(n - done), off_t(pos_ + std::uint64_t(done)));
        if (got < 0 && errno == EINTR) continue;
        if (got <= 0) throw Iex::InputExc("unexpected end of file");
        done += int(got);
      }
    }
    pos_ += std::uint64_t(n);
    return pos_ < size_;
  }
  std::uint64_t tellg() override { return pos_; }
  std::uint64_t size() const { return size_; }
  void seekg(std::uint64_t pos) override { pos_ = pos; }

 private:
  int fd_;
  std::span<const std::uint8_t> bytes_;
  std::uint64_t size_ = 0, pos_ = 0;
};

// OpenEXR allocates an attribute's declared size before reading it (an unknown type is kept as
// opaque bytes): a 361-byte file declaring 1.6e9 bytes cost 240 MB and 0.7 s. Walk the headers
// (name\0 type\0 int32 size, value; an empty name ends a header, and an empty header a multi-part
// file's list) and refuse any size beyond the bytes left, before OpenEXR sees the file.
Status check_attribute_sizes(SourceStream& stream, std::uint64_t file_size, const std::string& name) {
  char version[8];
  stream.read(version, 8);
  if (std::memcmp(version, "\x76\x2f\x31\x01", 4) != 0) return {};  // not OpenEXR: its own message says so
  const bool multipart = (std::uint8_t(version[5]) & 0x10) != 0;
  // Names are at most 31 bytes, 255 with the long-names flag; the type name likewise.
  auto read_string = [&stream](std::string& out) {
    out.clear();
    for (char c = 0; out.size() <= 255;) {
      stream.read(&c, 1);
      if (c == 0) return true;
      out += c;
    }
    return false;  // OpenEXR refuses it with its own message
  };
  for (int header = 0;; ++header) {
    std::string attribute, type;
    for (;;) {
      if (!read_string(attribute)) return {};
      if (attribute.empty()) break;
      if (!read_string(type)) return {};
      unsigned char size_bytes[4];
      stream.read(reinterpret_cast<char*>(size_bytes), 4);
      const std::int32_t size = std::int32_t(std::uint32_t(size_bytes[0]) | std::uint32_t(size_bytes[1]) << 8 |
                                             std::uint32_t(size_bytes[2]) << 16 | std::uint32_t(size_bytes[3]) << 24);
      const std::uint64_t left = file_size - stream.tellg();
      if (size < 0 || std::uint64_t(size) > left)
        return fail(name, "header " + std::to_string(header),
                    "attribute " + quoted(attribute) + " of type " + quoted(type) + " declares " +
                        std::to_string(size) + " bytes, but the file has " + std::to_string(left) + " left");
      stream.seekg(stream.tellg() + std::uint64_t(size));
    }
    if (!multipart) break;
    // A multi-part file's header list ends with an empty header: peek at the next name's first byte.
    char next = 0;
    stream.read(&next, 1);
    if (next == 0) break;
    stream.seekg(stream.tellg() - 1);
  }
  return {};
}

// "R", "G", "B" if the file has all three, else "Y" three times (grey), else empty.
std::vector<std::string> color_channels(const Imf::ChannelList& channels) {
  if (channels.findChannel("R") && channels.findChannel("G") && channels.findChannel("B")) return {"R", "G", "B"};
  if (channels.findChannel("Y")) return {"Y", "Y", "Y"};
  return {};
}

std::string channel_names(const Imf::ChannelList& channels) {
  std::string names;
  int n = 0;
  for (auto it = channels.begin(); it != channels.end(); ++it, ++n) {
    if (n == 8) return names + ", ...";
    names += (names.empty() ? "" : ", ") + one_line(it.name());  // the file's bytes, control bytes escaped
  }
  return names.empty() ? "none" : names;
}

Result<HdrImage> read_strips(Imf::InputFile& file, const std::vector<std::string>& names, const std::string& name,
                             const HdrReadLimits& limits, std::vector<Warning>* warnings) {
  const Imath::Box2i window = file.header().dataWindow();
  const long w = long(window.max.x) - window.min.x + 1, h = long(window.max.y) - window.min.y + 1;
  if (Status s = check_declared_size(name, w, h, limits); !s) return fail(s.error());
  KeptMap map(name, int(w), int(h), limits.max_width);
  std::vector<float> strip(std::size_t(w) * kStripRows * 3);
  const std::size_t xs = 3 * sizeof(float), ys = xs * std::size_t(w);
  for (long y0 = 0; y0 < h; y0 += kStripRows) {
    const long rows = std::min<long>(kStripRows, h - y0);
    // The slice's origin is pixel (min.x, min.y + y0); OpenEXR indexes base + x * xs + y * ys.
    const std::intptr_t origin = std::intptr_t(strip.data()) - std::intptr_t(window.min.x) * std::intptr_t(xs) -
                                 std::intptr_t(window.min.y + y0) * std::intptr_t(ys);
    Imf::FrameBuffer buffer;
    if (names[0] == names[1]) {
      buffer.insert("Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(origin), xs, ys));
    } else {
      for (int c = 0; c < 3; ++c)
        buffer.insert(names[std::size_t(c)],
                      Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(origin + c * sizeof(float)), xs, ys));
    }
    file.setFrameBuffer(buffer);
    file.readPixels(int(window.min.y + y0), int(window.min.y + y0 + rows - 1));
    for (long r = 0; r < rows; ++r) {
      float* row = &strip[std::size_t(r) * std::size_t(w) * 3];
      if (names[0] == names[1])  // grey: the Y slice filled the first of each three floats
        for (long x = 0; x < w; ++x) row[x * 3 + 1] = row[x * 3 + 2] = row[x * 3];
      if (Status s = map.add_row(row); !s) return fail(s.error());
    }
  }
  return map.finish(warnings);
}

}  // namespace

Result<HdrImage> decode_exr(int fd, std::span<const std::uint8_t> bytes, const std::string& name,
                            const HdrReadLimits& limits, std::vector<Warning>* warnings) {
  try {
    // OpenEXR's header sanity check refuses larger windows before allocating its tables.
    Imf::Header::setMaxImageSize(int(limits.max_file_side), int(limits.max_file_side));
    Imf::Header::setMaxTileSize(int(limits.max_file_side), int(limits.max_file_side));
    SourceStream stream(fd, bytes, name);
    if (Status s = check_attribute_sizes(stream, stream.size(), name); !s) return fail(s.error());
    stream.seekg(0);
    Imf::InputFile file(stream, 1);  // one thread: the caller's threads do the heavy work
    const std::vector<std::string> names = color_channels(file.header().channels());
    if (names.empty())
      return fail(
          name, "",
          "an environment needs channels R, G and B (or Y); this file has " + channel_names(file.header().channels()));
    if (names[0] == "Y" && file.header().channels().findChannel("RY") && warnings)
      warnings->push_back(Warning{name, "", "a luminance/chroma file: read as grey from Y (RY, BY ignored)"});
    return read_strips(file, names, name, limits, warnings);
  } catch (const std::bad_alloc&) {
    return fail(name, "", "cannot read the OpenEXR image: out of memory");
  } catch (const std::exception& e) {
    return fail(name, "", "cannot read the OpenEXR image: " + one_line(e.what()));
  }
}

}  // namespace flythrough
