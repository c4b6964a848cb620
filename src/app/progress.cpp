#include "app/progress.h"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace flythrough {

Progress::Progress(int total, bool quiet)
    : total_(total),
      quiet_(quiet),
      terminal_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

void Progress::frame_done() {
  ++done_;
  const auto now = std::chrono::steady_clock::now();
  const auto interval = terminal_ ? std::chrono::milliseconds(100) : std::chrono::milliseconds(1000);
  if (now - last_print_ >= interval || done_ == total_) {
    last_print_ = now;
    print(false);
  }
}

void Progress::finish() {
  if (quiet_) return;
  if (terminal_ && printed_) std::fputc('\n', stderr);
}

void Progress::print(bool) {
  if (quiet_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double fps = elapsed > 0 ? done_ / elapsed : 0;
  const double eta = fps > 0 ? (total_ - done_) / fps : 0;
  char numbers[160];
  std::snprintf(numbers, sizeof numbers, "%d/%d frames  %.1f fps  elapsed %.0f s  ETA %.0f s", done_, total_, fps,
                elapsed, eta);
  if (terminal_) {
    const int width = 30, filled = total_ > 0 ? width * done_ / total_ : width;
    std::string bar(1, '[');  // appends: GCC 12 warns falsely on "[" + string
    bar.append(size_t(filled), '#').append(size_t(width - filled), '.').push_back(']');
    std::fprintf(stderr, "\r%s %s", bar.c_str(), numbers);
  } else {
    std::fprintf(stderr, "flythrough: %s\n", numbers);
  }
  std::fflush(stderr);
  printed_ = true;
}

}  // namespace flythrough
