#include "image/exr_io.h"

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStdIO.h>

#include <exception>
#include <set>

namespace flythrough {

namespace {

// The pixels as OpenEXR's frame buffer slices read them: half floats converted once, or the floats as they are.
Imf::FrameBuffer frame_buffer(const FloatImage& image, const std::vector<std::string>& names, ExrPixel pixel,
                              std::vector<Imath::half>& halves) {
  Imf::FrameBuffer buffer;
  const std::size_t c = std::size_t(image.channels);
  if (pixel == ExrPixel::Half) {
    halves.assign(image.pixels.begin(), image.pixels.end());
    for (std::size_t k = 0; k < c; ++k)
      buffer.insert(names[k], Imf::Slice(Imf::HALF, reinterpret_cast<char*>(halves.data() + k), c * sizeof(Imath::half),
                                         c * sizeof(Imath::half) * std::size_t(image.width)));
    return buffer;
  }
  // OpenEXR's Slice takes a char* but only reads from it when writing.
  char* base = const_cast<char*>(reinterpret_cast<const char*>(image.pixels.data()));
  for (std::size_t k = 0; k < c; ++k)
    buffer.insert(names[k], Imf::Slice(Imf::FLOAT, base + k * sizeof(float), c * sizeof(float),
                                       c * sizeof(float) * std::size_t(image.width)));
  return buffer;
}

std::string names_problem(const FloatImage& image, const std::vector<std::string>& names) {
  if (names.size() != std::size_t(image.channels))
    return std::to_string(names.size()) + " channel names for an image of " + std::to_string(image.channels) +
           " channels";
  if (std::set<std::string>(names.begin(), names.end()).size() != names.size() ||
      std::set<std::string>(names.begin(), names.end()).count("") != 0)
    return "channel names must be distinct and not empty";
  return {};
}

}  // namespace

Result<std::vector<std::uint8_t>> encode_exr(const FloatImage& image, const std::vector<std::string>& names,
                                             ExrPixel pixel) {
  if (std::string problem = float_image_problem(image); !problem.empty()) return fail("", "", problem);
  if (std::string problem = names_problem(image, names); !problem.empty()) return fail("", "", problem);
  try {
    Imf::Header header(image.width, image.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    for (const std::string& name : names)
      header.channels().insert(name, Imf::Channel(pixel == ExrPixel::Half ? Imf::HALF : Imf::FLOAT));
    std::vector<Imath::half> halves;
    Imf::StdOSStream stream;
    {
      Imf::OutputFile file(stream, header, 1);  // one thread: the frame writer runs several files at once
      file.setFrameBuffer(frame_buffer(image, names, pixel, halves));
      file.writePixels(image.height);
    }  // the destructor writes the line offset table
    const std::string bytes = stream.str();
    return std::vector<std::uint8_t>(bytes.begin(), bytes.end());
  } catch (const std::exception& e) {  // OpenEXR reports every failure by exception
    return fail("", "", std::string("OpenEXR: ") + e.what());
  }
}

Status write_exr(const std::string& path, const FloatImage& image, const std::vector<std::string>& names,
                 ExrPixel pixel, const FileWriteOptions& file_options) {
  auto bytes = encode_exr(image, names, pixel);
  if (!bytes) return cannot_write(path, bytes.error().what);
  return write_file_atomically(path, *bytes, file_options);
}

Result<std::pair<int, int>> read_exr_size(const std::string& path) {
  try {
    Imf::InputFile file(path.c_str(), 1);
    if (!file.isComplete()) return fail(path, "", "EXR file is incomplete");
    const Imath::Box2i window = file.header().dataWindow();
    return std::pair<int, int>{window.max.x - window.min.x + 1, window.max.y - window.min.y + 1};
  } catch (const std::exception& e) {
    return fail(path, "", std::string("not a readable EXR file: ") + e.what());
  }
}

}  // namespace flythrough
