#include "image/image_header.h"

#include "base/input_file.h"
#include "image/jpeg_error.h"

#include <ImfInputFile.h>
#include <jpeglib.h>
#include <openexr.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <climits>
#include <csetjmp>
#include <cstring>
#include <vector>

namespace flythrough {

namespace {

std::uint32_t big_endian(const std::uint8_t* p) {
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | std::uint32_t(p[3]);
}

Status check_size(long long width, long long height) {
  if (width >= 1 && height >= 1 && width <= INT_MAX && height <= INT_MAX) return {};
  return fail("", "", "declares " + std::to_string(width) + "x" + std::to_string(height) + " pixels");
}

// Signature, then IHDR (length 13): width, height, bit depth, color type.
Result<ImageHeader> png_header(std::span<const std::uint8_t> b) {
  if (b.size() < 26 || big_endian(&b[8]) != 13 || std::memcmp(&b[12], "IHDR", 4) != 0)
    return fail("", "", "PNG header: no IHDR chunk first");
  static constexpr int kChannels[7] = {1, 0, 3, 3, 2, 0, 4};  // by PNG color type
  const int color = b[25];
  if (color > 6 || kChannels[color] == 0) return fail("", "", "PNG header: color type " + std::to_string(color));
  // The PNG specification's table of allowed bit depths per color type (found by frame_header_fuzzer:
  // a depth of 0 read as a header without channels).
  const int depth = b[24];
  const bool depth_allowed = color == 0   ? (depth == 1 || depth == 2 || depth == 4 || depth == 8 || depth == 16)
                             : color == 3 ? (depth == 1 || depth == 2 || depth == 4 || depth == 8)
                                          : (depth == 8 || depth == 16);
  if (!depth_allowed)
    return fail("", "", "PNG header: bit depth " + std::to_string(depth) + " with color type " + std::to_string(color));
  if (Status size = check_size(big_endian(&b[16]), big_endian(&b[20])); !size) return fail(size.error());
  return ImageHeader{ImageKind::Png, int(big_endian(&b[16])), int(big_endian(&b[20])), kChannels[color], b[24]};
}

using jpeg_detail::JpegError;
using jpeg_detail::on_jpeg_error;

void ignore_message(j_common_ptr, int) {}

// jpeg_read_header only: markers up to the first scan, no image buffers. No object with a
// destructor lives in this frame (longjmp).
bool run_jpeg_header(jpeg_decompress_struct* dinfo, JpegError* error, std::span<const std::uint8_t> bytes,
                     ImageHeader* out) {
  if (setjmp(error->jump)) return false;
  jpeg_create_decompress(dinfo);
  jpeg_mem_src(dinfo, bytes.data(), static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(dinfo, TRUE);
  *out = ImageHeader{ImageKind::Jpeg, int(dinfo->image_width), int(dinfo->image_height), 3, dinfo->data_precision};
  return true;
}

Result<ImageHeader> jpeg_header(std::span<const std::uint8_t> bytes) {
  jpeg_decompress_struct dinfo{};
  JpegError error{};
  dinfo.err = jpeg_std_error(&error.manager);
  error.manager.error_exit = on_jpeg_error;
  error.manager.emit_message = ignore_message;
  ImageHeader header;
  const bool ok = run_jpeg_header(&dinfo, &error, bytes, &header);
  jpeg_destroy_decompress(&dinfo);
  if (!ok) return fail("", "", std::string("JPEG header: ") + error.message);
  if (Status size = check_size(header.width, header.height); !size) return fail(size.error());
  return header;
}

// OpenEXR's C API reads from our bytes through these; it prints nothing (the handler is silent).
int64_t exr_read(exr_const_context_t, void* user, void* buffer, uint64_t size, uint64_t offset,
                 exr_stream_error_func_ptr_t) {
  const auto* bytes = static_cast<const std::span<const std::uint8_t>*>(user);
  if (offset >= bytes->size()) return 0;
  const uint64_t n = std::min<uint64_t>(size, bytes->size() - offset);
  std::memcpy(buffer, bytes->data() + offset, n);
  return int64_t(n);
}
int64_t exr_size(exr_const_context_t, void* user) {
  return int64_t(static_cast<const std::span<const std::uint8_t>*>(user)->size());
}
void exr_quiet(exr_const_context_t, exr_result_t, const char*) {}

Result<ImageHeader> exr_header(std::span<const std::uint8_t> bytes) {
  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  init.user_data = &bytes;
  init.read_fn = exr_read;
  init.size_fn = exr_size;
  init.error_handler_fn = exr_quiet;
  exr_context_t context = nullptr;
  exr_result_t result = exr_start_read(&context, "frame.exr", &init);
  exr_attr_box2i_t window{};
  const exr_attr_chlist_t* channels = nullptr;
  if (result == EXR_ERR_SUCCESS) result = exr_get_data_window(context, 0, &window);
  if (result == EXR_ERR_SUCCESS) result = exr_get_channels(context, 0, &channels);
  const std::string why = result == EXR_ERR_SUCCESS ? "" : exr_get_default_error_message(result);
  ImageHeader header{ImageKind::Exr, 0, 0, channels ? channels->num_channels : 0, 0};
  if (channels != nullptr && channels->num_channels > 0)
    header.bit_depth = channels->entries[0].pixel_type == EXR_PIXEL_HALF ? 16 : 32;
  exr_finish(&context);
  if (!why.empty()) return fail("", "", "EXR header: " + why);
  const long long width = (long long)window.max.x - window.min.x + 1,
                  height = (long long)window.max.y - window.min.y + 1;
  if (Status size = check_size(width, height); !size) return fail(size.error());
  header.width = int(width);
  header.height = int(height);
  return header;
}

// A regular file opened without blocking (a FIFO planted at a frame's name fails S_ISREG), or -1.
bool read_at(int fd, std::uint8_t* out, size_t size, off_t offset) {
  for (size_t done = 0; done < size;) {
    const ssize_t n = ::pread(fd, out + done, size - done, offset + off_t(done));
    if (n <= 0) return false;
    done += size_t(n);
  }
  return true;
}

}  // namespace

Result<ImageHeader> parse_image_header(std::span<const std::uint8_t> bytes) {
  static const std::uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  static const std::uint8_t kExr[4] = {0x76, 0x2f, 0x31, 0x01};
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), kPng, 8) == 0) return png_header(bytes);
  if (bytes.size() >= 3 && bytes[0] == 0xff && bytes[1] == 0xd8 && bytes[2] == 0xff) return jpeg_header(bytes);
  if (bytes.size() >= 4 && std::memcmp(bytes.data(), kExr, 4) == 0) return exr_header(bytes);
  return fail("", "", "not a PNG, JPEG or EXR file");
}

Result<ImageHeader> read_image_header(const std::string& path) {
  // The one rule for user-named inputs (base/input_file.h): a FIFO or device is refused unopened.
  auto in = open_input_file(path);
  if (!in) return fail(in.error());
  std::vector<std::uint8_t> head(static_cast<size_t>(std::min<std::uint64_t>(in->size(), kMaxImageHeaderBytes)));
  if (!read_at(in->fd(), head.data(), head.size(), 0)) return fail(path, "file", "cannot read");
  auto header = parse_image_header(head);
  if (!header) return fail(path, "", header.error().what);
  return header;
}

bool image_file_is_complete(const std::string& path, ImageKind kind) {
  auto in = open_input_file(path);
  if (!in) return false;
  if (kind == ImageKind::Exr) {
    try {
      return Imf::InputFile(path.c_str(), 1).isComplete();
    } catch (const std::exception&) {
      return false;
    }
  }
  static const std::uint8_t kIend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
  static const std::uint8_t kEoi[2] = {0xff, 0xd9};
  const auto tail = kind == ImageKind::Png ? std::span<const std::uint8_t>(kIend) : std::span<const std::uint8_t>(kEoi);
  const off_t size = off_t(in->size());
  std::uint8_t end[12] = {};
  const bool read = size >= off_t(tail.size()) && read_at(in->fd(), end, tail.size(), size - off_t(tail.size()));
  return read && std::memcmp(end, tail.data(), tail.size()) == 0;
}

}  // namespace flythrough
