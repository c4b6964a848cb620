#include "app/sample_output.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <functional>
#include <thread>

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
  const std::array<double, 13> values = {c.t,
                                         c.s,
                                         c.param,
                                         c.position.x,
                                         c.position.y,
                                         c.position.z,
                                         c.frame.forward.x,
                                         c.frame.forward.y,
                                         c.frame.forward.z,
                                         c.frame.up.x,
                                         c.frame.up.y,
                                         c.frame.up.z,
                                         c.fov_deg};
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

SampleTimes grid_sample_times(double duration, double fps, bool closed) {
  return {frame_count(duration, fps, closed), [fps](long long k) { return double(k) / fps; }};
}

SampleTimes step_sample_times(double duration, int steps) {
  steps = std::max(1, steps);
  return {steps + 1LL, [duration, steps](long long k) { return k == steps ? duration : duration * double(k) / steps; }};
}

Status write_samples(const CameraPath& path, const SampleTimes& times, SampleFormat format, std::FILE* out) {
  const auto failed = [] { return fail("", "sample", "cannot write to standard output"); };
  // Rows are independent (CameraPath::at is a pure const function), so blocks of rows are sampled
  // and formatted on all cores and written in order: a million rows take about half the time.
  constexpr size_t kBlock = 4096;
  const size_t threads = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
  auto format_block = [&](size_t begin, std::string& text) {
    text.clear();
    const size_t end = std::min(size_t(times.count), begin + kBlock);
    for (size_t k = begin; k < end; ++k) {
      if (format == SampleFormat::Json && k > 0) text += ",\n";
      append_row(text, static_cast<int>(k), path.at(times.time((long long)k)), format);
    }
  };
  std::string header = format == SampleFormat::Csv ? std::string(kSampleCsvHeader) + "\n" : std::string("[\n");
  if (std::fwrite(header.data(), 1, header.size(), out) != header.size()) return failed();
  std::vector<std::string> texts(threads);
  for (size_t base = 0; base < size_t(times.count); base += threads * kBlock) {
    std::vector<std::thread> workers;
    for (size_t i = 1; i < threads && base + i * kBlock < size_t(times.count); ++i)
      workers.emplace_back(format_block, base + i * kBlock, std::ref(texts[i]));
    format_block(base, texts[0]);
    for (auto& w : workers) w.join();
    for (size_t i = 0; i < threads && base + i * kBlock < size_t(times.count); ++i)
      if (std::fwrite(texts[i].data(), 1, texts[i].size(), out) != texts[i].size()) return failed();
  }
  const std::string tail = format == SampleFormat::Json ? (times.count == 0 ? "]\n" : "\n]\n") : "";
  if (std::fwrite(tail.data(), 1, tail.size(), out) != tail.size()) return failed();
  if (std::fflush(out) != 0) return failed();
  return {};
}

}  // namespace flythrough
