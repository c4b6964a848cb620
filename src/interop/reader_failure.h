// Internal to src/interop's readers: the first problem in a file ends reading, thrown as a Failure
// inside the reader and caught at its entry point, which turns it into the Error {file, where, what}.
//
//   if (!v.is_number()) fail_at("/fps", "expected a number");   // caught, returned as Result
#pragma once

#include <string>
#include <utility>

namespace flythrough::interop_detail {

struct Failure {
  std::string where, what;
};

[[noreturn]] inline void fail_at(std::string where, std::string what) { throw Failure{std::move(where), std::move(what)}; }

}  // namespace flythrough::interop_detail
