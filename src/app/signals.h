// SIGINT and SIGTERM for the long-running commands (render, view): signals are process-wide, so this
// is the one piece of process state in the program. While a SignalCapture lives, either signal is
// recorded instead of killing the process, and the command stops cleanly at its next check. While
// an InputReading lives (only inputs are read, nothing is written yet) a signal ends the process at
// once with 130 / 143: a read that blocks (the handlers restart system calls, and libraries retry
// EINTR) would otherwise never reach a check.
//
//   {
//     SignalCapture capture;                   // clears the last signal, installs the handlers
//     { InputReading reading; load_inputs(); } // a SIGTERM here exits 143 at once
//     while (more && received_signal() == 0) work();
//   }                                          // the previous handlers are back
//   if (received_signal() == SIGINT) return kExitInterrupted;
#pragma once

#include <atomic>
#include <csignal>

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
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

// Inside a SignalCapture: a signal caught while this lives ends the process at once (128 + signal).
class InputReading {
 public:
  InputReading();
  ~InputReading();
  InputReading(const InputReading&) = delete;
  InputReading& operator=(const InputReading&) = delete;
};

}  // namespace flythrough
