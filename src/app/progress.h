// Render progress on stderr: on a terminal a bar with frames done / total, frames per second,
// elapsed and ETA, redrawn at most 10 times a second; otherwise at most one plain line per second.
#pragma once

#include <chrono>

namespace flythrough {

class Progress {
 public:
  Progress(int total, bool quiet);
  void frame_done();
  void finish();  // ends the bar's line

 private:
  void print(bool final);

  int total_ = 0, done_ = 0;
  bool quiet_ = false, terminal_ = false, printed_ = false;
  std::chrono::steady_clock::time_point start_, last_print_;
};

}  // namespace flythrough
