#include "image/jpeg_io.h"

#include "image/jpeg_error.h"

#include <cstdio>
// jpeglib.h needs FILE and size_t declared before it.
#include <jpeglib.h>

#include <csetjmp>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>

namespace flythrough {

namespace {

// libjpeg's errors longjmp back to the setjmp in the run_* functions (jpeg_error.h).
using jpeg_detail::JpegError;
using jpeg_detail::on_jpeg_error;

void ignore_message(j_common_ptr, int) {}  // warnings (e.g. extraneous bytes) do not change pixels

// No object with a destructor may live in this frame (longjmp); the caller frees `*out` with free().
bool run_jpeg_encoder(jpeg_compress_struct* cinfo, JpegError* error, const Image* image, int quality,
                      unsigned char** out, unsigned long* size) {
  if (setjmp(error->jump)) return false;
  jpeg_create_compress(cinfo);
  jpeg_mem_dest(cinfo, out, size);
  cinfo->image_width = static_cast<JDIMENSION>(image->width);
  cinfo->image_height = static_cast<JDIMENSION>(image->height);
  cinfo->input_components = 3;
  cinfo->in_color_space = JCS_RGB;
  jpeg_set_defaults(cinfo);
  jpeg_set_quality(cinfo, quality, TRUE);
  jpeg_start_compress(cinfo, TRUE);
  const std::size_t stride = std::size_t(image->width) * 3;
  while (cinfo->next_scanline < cinfo->image_height) {
    JSAMPROW row = const_cast<JSAMPROW>(image->pixels.data() + cinfo->next_scanline * stride);
    jpeg_write_scanlines(cinfo, &row, 1);
  }
  jpeg_finish_compress(cinfo);
  return true;
}

// Same longjmp rule; `pixels` is sized by the caller once the header says how big the image is.
bool run_jpeg_decoder(jpeg_decompress_struct* dinfo, JpegError* error, const unsigned char* bytes, unsigned long size,
                      Image* image) {
  if (setjmp(error->jump)) return false;
  jpeg_create_decompress(dinfo);
  jpeg_mem_src(dinfo, bytes, size);
  jpeg_read_header(dinfo, TRUE);
  dinfo->out_color_space = JCS_RGB;
  jpeg_start_decompress(dinfo);
  if (dinfo->output_width > (1u << 16) || dinfo->output_height > (1u << 16)) {
    std::snprintf(error->message, sizeof error->message, "%ux%u is larger than 65536 pixels a side",
                  dinfo->output_width, dinfo->output_height);
    return false;
  }
  image->width = int(dinfo->output_width);
  image->height = int(dinfo->output_height);
  image->channels = 3;
  image->pixels.resize(image_byte_size(image->width, image->height, 3));
  while (dinfo->output_scanline < dinfo->output_height) {
    JSAMPROW row = image->pixels.data() + std::size_t(dinfo->output_scanline) * std::size_t(image->width) * 3;
    jpeg_read_scanlines(dinfo, &row, 1);
  }
  jpeg_finish_decompress(dinfo);
  return true;
}

}  // namespace

Result<std::vector<std::uint8_t>> encode_jpeg(const Image& image, int quality) {
  if (std::string problem = image_problem(image); !problem.empty()) return fail("", "", problem);
  if (image.channels != 3) return fail("", "", "JPEG holds RGB only; the image has alpha");
  if (quality < 1 || quality > 100)
    return fail("", "", "JPEG quality " + std::to_string(quality) + " is outside 1..100");
  jpeg_compress_struct cinfo{};
  JpegError error{};
  cinfo.err = jpeg_std_error(&error.manager);
  error.manager.error_exit = on_jpeg_error;
  error.manager.emit_message = ignore_message;
  unsigned char* out = nullptr;
  unsigned long size = 0;
  const bool ok = run_jpeg_encoder(&cinfo, &error, &image, quality, &out, &size);
  jpeg_destroy_compress(&cinfo);
  std::vector<std::uint8_t> bytes;
  if (ok) bytes.assign(out, out + size);
  std::free(out);
  if (!ok) return fail("", "", std::string("libjpeg: ") + error.message);
  return bytes;
}

Status write_jpeg(const std::string& path, const Image& image, int quality, const FileWriteOptions& file_options) {
  auto bytes = encode_jpeg(image, quality);
  if (!bytes) return cannot_write(path, bytes.error().what);
  return write_file_atomically(path, *bytes, file_options);
}

Result<Image> decode_jpeg(std::span<const std::uint8_t> bytes, const std::string& name) {
  jpeg_decompress_struct dinfo{};
  JpegError error{};
  dinfo.err = jpeg_std_error(&error.manager);
  error.manager.error_exit = on_jpeg_error;
  error.manager.emit_message = ignore_message;
  Image image;
  const bool ok = run_jpeg_decoder(&dinfo, &error, bytes.data(), static_cast<unsigned long>(bytes.size()), &image);
  jpeg_destroy_decompress(&dinfo);
  if (!ok) return fail(name, "", std::string("corrupt JPEG: ") + error.message);
  return image;
}

Result<Image> read_jpeg(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(path, "file", "cannot read");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return decode_jpeg(bytes, path);
}

}  // namespace flythrough
