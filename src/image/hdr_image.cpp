#include "image/hdr_image.h"

#include "image/hdr_readers.h"
#include "base/input_file.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace flythrough {

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

Status check_declared_size(const std::string& name, long width, long height, const HdrReadLimits& limits) {
  if (width < 1 || height < 1 || width > limits.max_file_side || height > limits.max_file_side)
    return fail(name, "",
                "image is " + std::to_string(width) + "x" + std::to_string(height) + ", expected each side 1.." +
                    std::to_string(limits.max_file_side));
  return {};
}

Result<HdrImage> read_hdr_image(const std::string& path, std::vector<Warning>* warnings, const HdrReadLimits& limits) {
  const std::string ext = lower_extension(path);
  if (ext != ".hdr" && ext != ".exr") return fail(path, "", "expected a .hdr or .exr file");
  auto file = open_input_file(path);
  if (!file && file.error().what.rfind("cannot open", 0) == 0) return fail(path, "", "cannot read the file");
  if (!file) return fail(file.error());  // "is a FIFO", "is a directory", ...
  if (ext == ".exr") return decode_exr(file->fd(), {}, path, limits, warnings);
  ByteSource source(file->fd(), file->size());
  return decode_rgbe(source, path, limits, warnings);
}

Result<HdrImage> decode_hdr_image(std::span<const std::uint8_t> bytes, const std::string& name,
                                  std::vector<Warning>* warnings, const HdrReadLimits& limits) {
  const std::string ext = lower_extension(name);
  if (ext == ".exr") return decode_exr(-1, bytes, name, limits, warnings);
  if (ext != ".hdr") return fail(name, "", "expected a .hdr or .exr file");
  ByteSource source(bytes);
  return decode_rgbe(source, name, limits, warnings);
}

}  // namespace flythrough
