#include "app/sample_output.h"

#include <array>
#include <charconv>

namespace flythrough {

void append_number(std::string& out, double x) {
  if (x == 0) x = 0;  // -0 reads back equal to 0 but looks like a bug in a CSV
  std::array<char, 32> buffer;
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x);
  out.append(buffer.data(), result.ptr);
}

namespace {

constexpr std::array<const char*, 14> kKeys = {"frame", "time", "s",  "param", "px", "py", "pz",
                                               "fx",    "fy",   "fz", "ux",    "uy", "uz", "fov"};

void append_row(std::string& out, int frame, const CameraSample& c, SampleFormat format) {
  const std::array<double, 13> values = {c.t, c.s, c.param, c.position.x, c.position.y, c.position.z,
                                         c.frame.forward.x, c.frame.forward.y, c.frame.forward.z,
                                         c.frame.up.x, c.frame.up.y, c.frame.up.z, c.fov_deg};
  std::array<char, 16> index;
  const auto end = std::to_chars(index.data(), index.data() + index.size(), frame).ptr;
  if (format == SampleFormat::Csv) {
    out.append(index.data(), end);
    for (double v : values) {
      out += ',';
      append_number(out, v);
    }
    out += '\n';
    return;
  }
  out += "  {\"frame\": ";
  out.append(index.data(), end);
  for (size_t i = 0; i < values.size(); ++i) {
    out += ", \"";
    out += kKeys[i + 1];
    out += "\": ";
    append_number(out, values[i]);
  }
  out += '}';
}

}  // namespace

bool write_samples(const CameraPath& path, const std::vector<double>& times, SampleFormat format,
                   std::FILE* out) {
  std::string buffer;
  buffer.reserve(1 << 16);
  buffer += format == SampleFormat::Csv ? std::string(kSampleCsvHeader) + "\n" : std::string("[\n");
  for (size_t k = 0; k < times.size(); ++k) {
    if (format == SampleFormat::Json && k > 0) buffer += ",\n";
    append_row(buffer, static_cast<int>(k), path.at(times[k]), format);
    if (buffer.size() > (1 << 16) - 512) {
      if (std::fwrite(buffer.data(), 1, buffer.size(), out) != buffer.size()) return false;
      buffer.clear();
    }
  }
  if (format == SampleFormat::Json) buffer += times.empty() ? "]\n" : "\n]\n";
  if (std::fwrite(buffer.data(), 1, buffer.size(), out) != buffer.size()) return false;
  return std::fflush(out) == 0;
}

}  // namespace flythrough
