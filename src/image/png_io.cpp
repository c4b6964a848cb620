#include "image/png_io.h"

#include <png.h>
#include <zlib.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <new>
#include <system_error>

namespace flythrough {
namespace {

// State shared with libpng's callbacks. Trivially destructible on purpose: it lives in the caller
// of the setjmp functions and is touched by code that longjmps.
struct PngContext {
  char message[512] = {};   // libpng's error text, copied before the longjmp
  char warnings[256] = {};  // warnings issued at warnings_pos, e.g. why IHDR is "Invalid IHDR data"
  size_t warnings_pos = 0;
  const uint8_t* input = nullptr;  // decoding: the whole file
  size_t input_size = 0;
  size_t input_pos = 0;                    // where the next read starts: the "near byte" of errors
  std::vector<uint8_t>* output = nullptr;  // encoding
};

[[noreturn]] void on_png_error(png_structp png, png_const_charp message) {
  auto* context = static_cast<PngContext*>(png_get_error_ptr(png));
  // libpng explains some errors only in warnings just before (each bad IHDR field, then "Invalid
  // IHDR data"); those issued at the same read position belong to this error.
  if (context->warnings[0] != '\0' && context->warnings_pos == context->input_pos)
    std::snprintf(context->message, sizeof context->message, "%s (%s)", message, context->warnings);
  else std::snprintf(context->message, sizeof context->message, "%s", message);
  png_longjmp(png, 1);
}

// Warnings alone (an unknown ancillary chunk, a bad CRC in one) don't change the pixels we return,
// so they are kept only to explain a following error.
void on_png_warning(png_structp png, png_const_charp message) {
  auto* context = static_cast<PngContext*>(png_get_error_ptr(png));
  const size_t used = std::strlen(context->warnings);
  if (used == 0 || context->warnings_pos != context->input_pos) {
    context->warnings_pos = context->input_pos;
    std::snprintf(context->warnings, sizeof context->warnings, "%s", message);
  } else {
    std::snprintf(context->warnings + used, sizeof context->warnings - used, "; %s", message);
  }
}

void append_png_bytes(png_structp png, png_bytep data, size_t size) {
  auto* context = static_cast<PngContext*>(png_get_io_ptr(png));
  bool out_of_memory = false;
  try {
    context->output->insert(context->output->end(), data, data + size);
  } catch (const std::bad_alloc&) {
    out_of_memory = true;
  }
  // png_error longjmps, so it is called outside the catch block, with no exception in flight.
  if (out_of_memory) png_error(png, "out of memory for the encoded PNG");
}

void flush_nothing(png_structp) {}  // without it libpng would fflush() the io pointer as a FILE*

void read_png_bytes(png_structp png, png_bytep out, size_t size) {
  auto* context = static_cast<PngContext*>(png_get_io_ptr(png));
  if (context->input_size - context->input_pos < size) {
    char message[96];
    std::snprintf(message, sizeof message, "file is truncated: it ends at byte %zu", context->input_size);
    png_error(png, message);
  }
  std::memcpy(out, context->input + context->input_pos, size);
  context->input_pos += size;
}

int libpng_filter_mask(PngFilter filter) {
  switch (filter) {
    case PngFilter::None: return PNG_FILTER_NONE;
    case PngFilter::Sub: return PNG_FILTER_SUB;
    case PngFilter::Up: return PNG_FILTER_UP;
    case PngFilter::Average: return PNG_FILTER_AVG;
    case PngFilter::Paeth: return PNG_FILTER_PAETH;
    case PngFilter::Adaptive: return PNG_ALL_FILTERS;
  }
  return -1;
}

// -1: leave it to libpng.
int zlib_strategy(PngStrategy strategy) {
  switch (strategy) {
    case PngStrategy::Default: return -1;
    case PngStrategy::Rle: return Z_RLE;
    case PngStrategy::HuffmanOnly: return Z_HUFFMAN_ONLY;
  }
  return -2;
}

// libpng reports errors by longjmp back to this setjmp, so no object with a destructor may live in
// this frame; the caller owns all of them and sees `false` with context->message set.
bool run_png_encoder(png_structp png, png_infop info, PngContext* context, const Image* image, png_bytepp rows,
                     int level, int filter_mask, int strategy) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, context, append_png_bytes, flush_nothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image->width), static_cast<png_uint_32>(image->height), 8,
               image->channels == 4 ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, level);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, filter_mask);
  if (strategy >= 0) png_set_compression_strategy(png, strategy);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

// The decoded layout after our transforms, known once the header is read.
struct PngLayout {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int channels = 0;
  size_t row_bytes = 0;
};

// Reads the header and sets the transforms to RGB8/RGBA8 (see read_png in the header). Same
// setjmp rule as run_png_encoder.
bool run_png_header_reader(png_structp png, png_infop info, PngLayout* layout) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  const int color = png_get_color_type(png, info);
  const int depth = png_get_bit_depth(png, info);
  const bool color_key = png_get_valid(png, info, PNG_INFO_tRNS) != 0;
  const bool stays_rgb8 = color == PNG_COLOR_TYPE_RGB && depth == 8 && !color_key;
  if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (color_key) png_set_tRNS_to_alpha(png);
  if (depth == 16) png_set_scale_16(png);  // rounds (v * 255 / 65535), unlike strip_16's truncation
  if ((color & PNG_COLOR_MASK_COLOR) == 0) png_set_gray_to_rgb(png);
  if (!stays_rgb8 && (color & PNG_COLOR_MASK_ALPHA) == 0 && !color_key) png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  layout->width = png_get_image_width(png, info);
  layout->height = png_get_image_height(png, info);
  layout->channels = png_get_channels(png, info);
  layout->row_bytes = png_get_rowbytes(png, info);
  return true;
}

// Decodes the pixels and reads on to IEND, so a truncated file or a bad CRC after the image data is
// an error too. Same setjmp rule as run_png_encoder.
bool run_png_pixel_reader(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

struct PngWriteStructs {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngWriteStructs() { png_destroy_write_struct(&png, &info); }
};

struct PngReadStructs {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngReadStructs() { png_destroy_read_struct(&png, &info, nullptr); }
};

tl::unexpected<Error> read_failure(const std::string& name, std::string what) {
  return fail(name, "", std::move(what));
}

tl::unexpected<Error> encode_failure(std::string what) { return fail("", "", std::move(what)); }

}  // namespace

std::string png_options_problem(const PngOptions& options) {
  if (options.compression_level < 0 || options.compression_level > 9)
    return "PNG compression level " + std::to_string(options.compression_level) + " is outside 0..9";
  if (libpng_filter_mask(options.filter) < 0)
    return "unknown PNG filter " + std::to_string(static_cast<int>(options.filter));
  if (zlib_strategy(options.strategy) < -1)
    return "unknown PNG strategy " + std::to_string(static_cast<int>(options.strategy));
  return {};
}

Result<std::vector<uint8_t>> encode_png(const Image& image, const PngOptions& options) {
  if (std::string problem = image_problem(image); !problem.empty()) return encode_failure(problem);
  if (std::string problem = png_options_problem(options); !problem.empty()) return encode_failure(problem);
  const int filter_mask = libpng_filter_mask(options.filter);
  const int strategy = zlib_strategy(options.strategy);

  try {
    PngContext context;
    std::vector<uint8_t> bytes;
    context.output = &bytes;
    bytes.reserve(image.pixels.size() / 4);  // a typical frame compresses 3-6x
    const size_t stride = static_cast<size_t>(image.width) * static_cast<size_t>(image.channels);
    std::vector<png_bytep> rows(static_cast<size_t>(image.height));
    // libpng's row type is non-const, but writing only reads through it.
    auto* first = const_cast<png_bytep>(image.pixels.data());
    for (size_t y = 0; y < rows.size(); ++y) rows[y] = first + y * stride;

    PngWriteStructs structs;
    structs.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &context, on_png_error, on_png_warning);
    if (structs.png) structs.info = png_create_info_struct(structs.png);
    if (!structs.png || !structs.info) return encode_failure("out of memory creating a PNG encoder");
    if (!run_png_encoder(structs.png, structs.info, &context, &image, rows.data(), options.compression_level,
                         filter_mask, strategy))
      return encode_failure(std::string("PNG encoder failed: ") + context.message);
    return bytes;
  } catch (const std::bad_alloc&) {
    return encode_failure("out of memory encoding a " + std::to_string(image.width) + "x" +
                          std::to_string(image.height) + " PNG");
  }
}

Status write_png(const std::string& path, const Image& image, const PngOptions& options,
                 const FileWriteOptions& file_options) {
  const Result<std::vector<uint8_t>> encoded = encode_png(image, options);
  if (!encoded) return cannot_write(path, encoded.error().what);
  return write_file_atomically(path, *encoded, file_options);
}

Result<Image> decode_png(std::span<const uint8_t> bytes, const std::string& name, const PngReadLimits& limits) {
  if (bytes.empty()) return read_failure(name, "empty file, expected a PNG");
  if (bytes.size() < 8 || png_sig_cmp(bytes.data(), 0, 8) != 0)
    return read_failure(name, "not a PNG file (it does not start with the PNG signature)");

  try {
    PngContext context;
    context.input = bytes.data();
    context.input_size = bytes.size();
    PngReadStructs structs;
    structs.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &context, on_png_error, on_png_warning);
    if (structs.png) structs.info = png_create_info_struct(structs.png);
    if (!structs.png || !structs.info) return read_failure(name, "out of memory creating a PNG decoder");
    png_set_read_fn(structs.png, &context, read_png_bytes);
    png_set_user_limits(structs.png, limits.max_width, limits.max_height);

    const auto corrupt = [&] {
      return read_failure(name, "corrupt PNG near byte " + std::to_string(context.input_pos) + ": " + context.message);
    };
    PngLayout layout;
    if (!run_png_header_reader(structs.png, structs.info, &layout)) return corrupt();
    const uint64_t pixels = uint64_t{layout.width} * layout.height;
    if (pixels > limits.max_pixels)
      return read_failure(name, "image is " + std::to_string(layout.width) + "x" + std::to_string(layout.height) +
                                    ", more than the limit of " + std::to_string(limits.max_pixels) + " pixels");
    // Our own invariant: the transforms above always yield 8-bit RGB or RGBA rows.
    if ((layout.channels != 3 && layout.channels != 4) ||
        layout.row_bytes != size_t{layout.width} * static_cast<size_t>(layout.channels))
      return read_failure(name, "unsupported PNG layout (" + std::to_string(layout.channels) + " channels, " +
                                    std::to_string(layout.row_bytes) + " bytes per row after conversion)");

    Image image;
    image.width = static_cast<int>(layout.width);
    image.height = static_cast<int>(layout.height);
    image.channels = layout.channels;
    image.pixels.resize(layout.row_bytes * layout.height);
    std::vector<png_bytep> rows(layout.height);
    for (size_t y = 0; y < rows.size(); ++y) rows[y] = image.pixels.data() + y * layout.row_bytes;
    if (!run_png_pixel_reader(structs.png, rows.data())) return corrupt();
    return image;
  } catch (const std::bad_alloc&) {
    return read_failure(name, "out of memory decoding the PNG");
  }
}

// What a non-regular file is, for the message (reading a FIFO would hang, a device never end).
static std::string not_a_png_file(mode_t mode) {
  if (S_ISDIR(mode)) return "is a folder, expected a PNG file";
  if (S_ISFIFO(mode)) return "is a FIFO, expected a regular PNG file";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device, expected a regular PNG file";
  return "is not a regular file, expected a PNG file";
}

Result<Image> read_png(const std::string& path, const PngReadLimits& limits) {
  // I/O failures are about the file as a whole: WHERE is "file", as the path reader says it.
  const auto io_failure = [&](const char* step, int error) {
    return read_failure(
        path, "file: " + std::string(step) + ": " + std::error_code(error, std::generic_category()).message());
  };
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused just below.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return io_failure("cannot open", errno);
  std::vector<uint8_t> bytes;
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(fd);
    return read_failure(path, "file: " + not_a_png_file(info.st_mode));
  }
  if (static_cast<uint64_t>(info.st_size) > limits.max_file_bytes) {
    ::close(fd);
    return read_failure(path, "file: too large (" + std::to_string(info.st_size) + " bytes; the limit is " +
                                  std::to_string(limits.max_file_bytes) + ")");
  }
  try {
    if (info.st_size > 0) bytes.reserve(static_cast<size_t>(info.st_size));
    uint8_t chunk[1 << 16];
    for (;;) {
      const ssize_t n = ::read(fd, chunk, sizeof chunk);
      if (n < 0) {
        if (errno == EINTR) continue;
        const int error = errno;
        ::close(fd);
        return io_failure("cannot read", error);
      }
      if (n == 0) break;
      bytes.insert(bytes.end(), chunk, chunk + n);
      if (bytes.size() > limits.max_file_bytes) {  // a file that grows while we read it
        ::close(fd);
        return read_failure(path, "file: too large (more than " + std::to_string(limits.max_file_bytes) + " bytes)");
      }
    }
  } catch (const std::bad_alloc&) {
    ::close(fd);
    return read_failure(path, "out of memory reading the file");
  }
  ::close(fd);
  return decode_png(bytes, path, limits);
}

}  // namespace flythrough
