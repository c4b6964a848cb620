#include "render/shared_library.h"

#include <dlfcn.h>

#include <utility>

namespace flythrough {

Result<SharedLibrary> SharedLibrary::open(const std::string& file_name) {
  dlerror();  // clear a stale message
  void* handle = dlopen(file_name.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (handle == nullptr) {
    const char* why = dlerror();
    return fail("", "", "cannot load " + file_name + ": " + (why != nullptr ? why : "unknown dlopen error"));
  }
  return SharedLibrary(handle, file_name);
}

SharedLibrary::SharedLibrary(SharedLibrary&& other) noexcept
    : handle_(std::exchange(other.handle_, nullptr)), file_name_(std::move(other.file_name_)) {}

SharedLibrary& SharedLibrary::operator=(SharedLibrary&& other) noexcept {
  if (this != &other) {
    if (handle_ != nullptr) dlclose(handle_);
    handle_ = std::exchange(other.handle_, nullptr);
    file_name_ = std::move(other.file_name_);
  }
  return *this;
}

SharedLibrary::~SharedLibrary() {
  if (handle_ != nullptr) dlclose(handle_);
}

void* SharedLibrary::raw_symbol(const char* name) const { return handle_ != nullptr ? dlsym(handle_, name) : nullptr; }

}  // namespace flythrough
