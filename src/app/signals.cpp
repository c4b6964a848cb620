#include "app/signals.h"

#include <unistd.h>

namespace flythrough {

namespace {

std::atomic<int> g_signal{0};             // signals are process-wide: the one piece of process state
std::atomic<bool> g_exit_at_once{false};  // an InputReading lives

extern "C" void on_signal(int signal) {
  g_signal.store(signal);
  if (g_exit_at_once.load()) ::_exit(128 + signal);  // async-signal-safe; nothing written yet to clean up
}

void install(int signal, struct sigaction* previous) {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  // SA_RESTART, as std::signal gave: writers and GL threads resume; a blocked input read is ended by
  // InputReading instead (libraries retry EINTR anyway, so no SA_RESTART would not unblock them).
  action.sa_flags = SA_RESTART;
  sigaction(signal, &action, previous);
}

}  // namespace

const std::atomic<int>& received_signal() { return g_signal; }

SignalCapture::SignalCapture() {
  g_signal.store(0);
  install(SIGINT, &previous_int_);
  install(SIGTERM, &previous_term_);
}

SignalCapture::~SignalCapture() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
}

InputReading::InputReading() { g_exit_at_once.store(true); }

InputReading::~InputReading() { g_exit_at_once.store(false); }

}  // namespace flythrough
