// Writes camera samples as CSV (`frame,time,s,param,px,py,pz,fx,fy,fz,ux,uy,uz,fov`) or as a JSON
// array of objects with the same keys. Numbers in the shortest form that reads back to the same
// double (std::to_chars). Rows are computed and written a block at a time: the times are a rule,
// not a list, so --steps 2^30 streams 2^30 rows in the memory of a few blocks.
//
//   write_samples(path, grid_sample_times(path.duration(), path.fps(), path.closed()), SampleFormat::Csv, stdout);
#pragma once

#include "base/error.h"
#include "motion/camera_path.h"

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace flythrough {

enum class SampleFormat { Csv, Json };

inline constexpr const char* kSampleCsvHeader = "frame,time,s,param,px,py,pz,fx,fy,fz,ux,uy,uz,fov";

// Appends the shortest round-trip form of x.
void append_number(std::string& out, double x);

// The times of the rows: row k is at time(k), k = 0 .. count - 1.
struct SampleTimes {
  long long count = 0;
  std::function<double(long long k)> time;
};
// The render frame grid, as motion's frame_times gives it (k / fps, frame_count frames).
SampleTimes grid_sample_times(double duration, double fps, bool closed);
// N + 1 times, as motion's step_times gives them (duration * k / N, the last exactly duration).
SampleTimes step_sample_times(double duration, int steps);

// Fails with "sample: cannot write to standard output" when the stream reports a write error.
[[nodiscard]] Status write_samples(const CameraPath& path, const SampleTimes& times, SampleFormat format,
                                   std::FILE* out);

}  // namespace flythrough
