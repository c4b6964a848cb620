#include "app/signals.h"

#include <csignal>

namespace flythrough {

namespace {

std::atomic<int> g_signal{0};  // signals are process-wide: the one piece of process state

extern "C" void on_signal(int signal) { g_signal.store(signal); }

}  // namespace

const std::atomic<int>& received_signal() { return g_signal; }

SignalCapture::SignalCapture() {
  g_signal.store(0);
  previous_int_ = std::signal(SIGINT, on_signal);
  previous_term_ = std::signal(SIGTERM, on_signal);
}

SignalCapture::~SignalCapture() {
  std::signal(SIGINT, previous_int_);
  std::signal(SIGTERM, previous_term_);
}

}  // namespace flythrough
