// Exit codes of the flythrough command (documented in README.md). A render farm retries 1, never 2.
#pragma once

namespace flythrough {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntime = 1;        // no GL context, disk full, ...: retrying may help
inline constexpr int kExitBadInput = 2;       // bad scene, path, arguments or output folder
inline constexpr int kExitOutOfMemory = 3;    // std::bad_alloc reached main: one line; more memory may succeed
inline constexpr int kExitInterrupted = 130;  // SIGINT
inline constexpr int kExitTerminated = 143;   // SIGTERM

}  // namespace flythrough
