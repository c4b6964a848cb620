// `flythrough compare EXPECTED.png ACTUAL.png [--diff OUT.png] [limits]`: exits like cmp: 0 within
// the limits, 1 different, 2 cannot compare (unreadable, different sizes).
#include "app/command.h"
#include "app/exit_codes.h"
#include "app/option_checks.h"

#include "image/atomic_file.h"
#include "image/compare.h"
#include "image/png_io.h"

#include <iostream>

namespace flythrough {

namespace {

struct CompareOptions {
  std::string expected, actual, diff;
  CompareThresholds limits;
  bool quiet = false;
};

int run_compare(const CompareOptions& o) {
  const Result<Image> expected = read_png(o.expected);
  if (!expected) {
    std::cerr << "flythrough: " << expected.error().message() << "\n";
    return kExitBadInput;
  }
  const Result<Image> actual = read_png(o.actual);
  if (!actual) {
    std::cerr << "flythrough: " << actual.error().message() << "\n";
    return kExitBadInput;
  }
  const CompareReport report = compare_images(*expected, *actual, o.limits);
  if (!report.comparable) {
    std::cerr << "flythrough: " << one_line(o.actual) << ": cannot compare with " << one_line(o.expected) << ": "
              << report.problem << "\n";
    return kExitBadInput;
  }
  if (!o.diff.empty()) {
    if (Status output = check_output_file(o.diff); !output) {
      std::cerr << "flythrough: " << output.error().message() << "\n";
      return kExitBadInput;
    }
    const Status written = write_png(o.diff, difference_image(*expected, *actual, o.limits.pixel_threshold));
    if (!written) {
      std::cerr << "flythrough: " << written.error().message() << "\n";
      return kExitBadInput;
    }
  }
  if (!o.quiet) std::cout << one_line(o.actual) << ": " << describe(report) << "\n";
  return report.passed ? kExitOk : 1;
}

}  // namespace

void add_compare_command(CLI::App& app, Command& command) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* sub =
      app.add_subcommand("compare", "Compare two PNG images (exit 0 within limits, 1 different, 2 cannot compare)");
  sub->formatter(std::make_shared<UsageLine>("flythrough compare EXPECTED.png ACTUAL.png [OPTIONS]"));
  sub->add_option("expected", o->expected, "Expected (golden) image")->required();
  sub->add_option("actual", o->actual, "Actual image")->required();
  sub->add_option("--diff", o->diff, "Write a difference image here");
  sub->add_option("--pixel-threshold", o->limits.pixel_threshold,
                  "A pixel differs when a channel differs by more than this (0-255)")
      ->check(integer_in(0, 255))
      ->capture_default_str();
  sub->add_option("--max-difference", o->limits.max_difference, "Fail above this largest per-pixel difference (0-255)")
      ->check(integer_in(0, 255))
      ->capture_default_str();
  sub->add_option("--max-mean", o->limits.max_mean, "Fail above this mean per-channel difference (0-255 units)")
      ->check(number_in(0, 255))
      ->capture_default_str();
  sub->add_option("--max-percent", o->limits.max_percent_over, "Fail when more than this percentage of pixels differ")
      ->check(number_in(0, 100))
      ->capture_default_str();
  sub->add_option("--min-psnr", o->limits.min_psnr, "Fail below this PSNR in dB (0: no limit)")
      ->check(non_negative_number())
      ->capture_default_str();
  sub->add_flag("--quiet", o->quiet, "Print nothing; the exit code says it");
  add_examples(sub, {{"flythrough compare golden.png frame.png", "exit 0 when within the default limits"},
                     {"flythrough compare golden.png frame.png --diff diff.png --max-percent 0.05", "stricter"}});
  sub->callback([&command, o] { command.run = [o] { return run_compare(*o); }; });
}

}  // namespace flythrough
