// Writes camera samples as CSV (`frame,time,s,param,px,py,pz,fx,fy,fz,ux,uy,uz,fov`) or as a JSON
// array of objects with the same keys. Numbers in the shortest form that reads back to the same
// double (std::to_chars).
#pragma once

#include "base/error.h"
#include "motion/camera_path.h"

#include <cstdio>
#include <string>
#include <vector>

namespace flythrough {

enum class SampleFormat { Csv, Json };

inline constexpr const char* kSampleCsvHeader = "frame,time,s,param,px,py,pz,fx,fy,fz,ux,uy,uz,fov";

// Appends the shortest round-trip form of x.
void append_number(std::string& out, double x);

// Fails with "sample: cannot write to standard output" when the stream reports a write error.
[[nodiscard]] Status write_samples(const CameraPath& path, const std::vector<double>& times, SampleFormat format,
                                   std::FILE* out);

}  // namespace flythrough
