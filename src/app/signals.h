// SIGINT and SIGTERM for the long-running commands (render, view): signals are process-wide, so this
// is the one piece of process state in the program. While a SignalCapture lives, either signal is
// recorded instead of killing the process, and the command stops cleanly at its next check.
//
//   {
//     SignalCapture capture;                   // clears the last signal, installs the handlers
//     while (more && received_signal() == 0) work();
//   }                                          // the previous handlers are back
//   if (received_signal() == SIGINT) return kExitInterrupted;
#pragma once

#include <atomic>

namespace flythrough {

// The last signal caught (SIGINT or SIGTERM), 0 when none since the last SignalCapture began.
// Loops and the viewer poll it (ViewerOptions::stop points here).
const std::atomic<int>& received_signal();

class SignalCapture {
 public:
  SignalCapture();   // clears received_signal() and installs the handlers
  ~SignalCapture();  // restores the handlers that were there before
  SignalCapture(const SignalCapture&) = delete;
  SignalCapture& operator=(const SignalCapture&) = delete;

 private:
  void (*previous_int_)(int) = nullptr;
  void (*previous_term_)(int) = nullptr;
};

}  // namespace flythrough
