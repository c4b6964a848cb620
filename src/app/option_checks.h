// Checks for numeric command-line options, shared by every command so each says the same thing:
// "--fps: must be > 0, got 0", "--threads: must be an integer in 0..256, got 1000". NaN, infinities,
// trailing garbage and empty values are refused by all of them (CLI11's own range checks print the
// full 309-digit double limit and let NaN through).
//
//   sub->add_option("--fps", fps, "Frame rate")->check(fps_number());
//   sub->add_option("--threads", threads, "Encoder threads")->check(integer_in(0, 256));
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace flythrough {

CLI::Validator positive_number();      // finite, > 0
CLI::Validator fps_number();           // finite, > 0, and in kMinFps..kMaxFps (motion/path_spec.h): every --fps
CLI::Validator non_negative_number();  // finite, >= 0
CLI::Validator number_in(double min, double max);         // finite, min <= x <= max
CLI::Validator integer_in(long long min, long long max);  // a whole decimal number in min..max
// Any text but "": an empty value would otherwise read as the option left out.
CLI::Validator non_empty(std::string leave_out_means);  // e.g. "leave --frames out for every frame"

// The shortest decimal text of x ("0.25", "1e+30"), for messages.
std::string number_text(double x);

}  // namespace flythrough
