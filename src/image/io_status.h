// IoStatus: the outcome of a file operation, either ok or one line naming the file and what went
// wrong (e.g. "cannot write out/frame_00012.png: No space left on device"), ready to print.
//
//   flythrough::IoStatus status = flythrough::write_png("out/f.png", frame);
//   if (!status.ok()) { std::fprintf(stderr, "%s\n", status.error.c_str()); return 1; }
#pragma once

#include <string>

namespace flythrough {

struct [[nodiscard]] IoStatus {
  std::string error;  // empty when the operation succeeded

  bool ok() const { return error.empty(); }
};

}  // namespace flythrough
