// Internal to the file readers of src/pathfile and src/interop: the first problem in a file ends
// reading. The check that finds it sits many calls deep in a walk over an nlohmann-json document
// (which throws its own exceptions there anyway), so it is thrown as a Failure and caught at the
// reader's entry point, which returns it as the Error {file, where, what}. A Failure never escapes a
// public function: every public reader returns Result<T>.
//
//   if (!v.is_number()) read_detail::fail_at("/fps", "expected a number");   // deep in a reader
//   catch (const read_detail::Failure& f) { return fail(file, f.where, f.what); }   // its entry point
#pragma once

#include <string>
#include <utility>

namespace flythrough::read_detail {

struct Failure {
  std::string where;  // as Error::where: a JSON pointer, "(root)", "line 3"
  std::string what;   // as Error::what
};

[[noreturn]] inline void fail_at(std::string where, std::string what) {
  throw Failure{std::move(where), std::move(what)};
}

}  // namespace flythrough::read_detail
