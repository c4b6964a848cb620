// The one check every user-named input goes through before any library opens it: the file is
// opened O_NONBLOCK (a FIFO must not wait for a writer) and fstat'ed after opening (no race with a
// swap between a stat and the open); anything but a regular file is refused with one line, "is a
// FIFO", "is a directory", "is a character device", ... (file_uri.h's file_kind). The descriptor is
// then the library's input. Part of base's file-access module with file_uri.h.
//
//   flythrough::Result<flythrough::InputFile> in = flythrough::open_input_file("sky.hdr");
//   if (!in) return flythrough::fail(in.error());  // "sky.hdr: file: is a FIFO"
//   ::read(in->fd(), buffer, sizeof buffer);
#pragma once

#include "base/error.h"

#include <sys/types.h>

#include <cstdint>
#include <string>

namespace flythrough {

// What a non-regular file is, for messages: "is a FIFO", "is a directory", ... ("is " + file_kind);
// "" for a regular file.
std::string file_kind_problem(mode_t mode);

// An open regular file, closed by the destructor; move-only.
class InputFile {
 public:
  InputFile(int fd, std::uint64_t size) : fd_(fd), size_(size) {}
  InputFile(InputFile&& other) noexcept : fd_(other.fd_), size_(other.size_) { other.fd_ = -1; }
  InputFile& operator=(InputFile&&) = delete;
  InputFile(const InputFile&) = delete;
  ~InputFile();
  int fd() const { return fd_; }
  std::uint64_t size() const { return size_; }  // at the open
  void set_size(std::uint64_t size) { size_ = size; }

 private:
  int fd_;
  std::uint64_t size_;
};

// Errors have WHERE "file": "X: file: cannot open: No such file or directory", "X: file: is a FIFO".
Result<InputFile> open_input_file(const std::string& path);

// read(2) into `buffer` until `size` bytes, the end of the file or an error (EINTR retried): the
// count read, so a short count is a cut-short file or an error (errno says which).
std::size_t read_fully(int fd, void* buffer, std::size_t size);

}  // namespace flythrough
