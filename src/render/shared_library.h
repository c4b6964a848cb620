// SharedLibrary: a library opened at run time (dlopen), so the offscreen backends need no link-time
// dependency on libOSMesa or libEGL and a missing one is an error message, not a loader failure.
// Internal to src/render.
//
//   auto lib = flythrough::SharedLibrary::open("libEGL.so.1");
//   if (!lib) return fail(lib.error());
//   auto get_proc = lib->symbol<PFNEGLGETPROCADDRESSPROC>("eglGetProcAddress");
#pragma once

#include "base/error.h"

#include <string>

namespace flythrough {

class SharedLibrary {
 public:
  // RTLD_LOCAL keeps the library's gl* exports out of the global namespace; RTLD_NODELETE keeps
  // GL drivers mapped after the last close, since Mesa and LLVM are not safe to unload.
  static Result<SharedLibrary> open(const std::string& file_name);

  SharedLibrary(SharedLibrary&& other) noexcept;
  SharedLibrary& operator=(SharedLibrary&& other) noexcept;
  SharedLibrary(const SharedLibrary&) = delete;
  SharedLibrary& operator=(const SharedLibrary&) = delete;
  ~SharedLibrary();

  // The exported symbol `name` as a function pointer of type F, or nullptr.
  template <class F>
  F symbol(const char* name) const {
    return reinterpret_cast<F>(raw_symbol(name));
  }
  const std::string& file_name() const { return file_name_; }

 private:
  SharedLibrary(void* handle, std::string file_name) : handle_(handle), file_name_(std::move(file_name)) {}
  void* raw_symbol(const char* name) const;

  void* handle_ = nullptr;
  std::string file_name_;
};

}  // namespace flythrough
