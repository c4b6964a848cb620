#include "base/input_file.h"

#include "base/file_uri.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

namespace flythrough {

std::string file_kind_problem(mode_t mode) {
  using std::filesystem::file_type;
  if (S_ISREG(mode)) return "";
  // The names file_uri.h gives the scene's and the importers' files, so every reader says the same.
  const file_type type = S_ISDIR(mode)    ? file_type::directory
                         : S_ISFIFO(mode) ? file_type::fifo
                         : S_ISCHR(mode)  ? file_type::character
                         : S_ISBLK(mode)  ? file_type::block
                         : S_ISSOCK(mode) ? file_type::socket
                                          : file_type::unknown;
  return "is " + file_kind(type);
}

InputFile::~InputFile() {
  if (fd_ >= 0) ::close(fd_);
}

Result<InputFile> open_input_file(const std::string& path) {
  // O_NONBLOCK: opening a FIFO returns at once instead of waiting for a writer; refused below.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return fail(path, "file", "cannot open: " + std::error_code(errno, std::generic_category()).message());
  InputFile file(fd, 0);
  struct stat info {};
  if (::fstat(fd, &info) != 0)
    return fail(path, "file", "cannot open: " + std::error_code(errno, std::generic_category()).message());
  if (std::string problem = file_kind_problem(info.st_mode); !problem.empty()) return fail(path, "file", problem);
  // Regular files ignore O_NONBLOCK for reads, but clear it so no library sees EAGAIN.
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  file.set_size(std::uint64_t(info.st_size));
  return file;
}

std::size_t read_fully(int fd, void* buffer, std::size_t size) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t got = ::read(fd, static_cast<char*>(buffer) + done, size - done);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;
    done += std::size_t(got);
  }
  return done;
}

}  // namespace flythrough
