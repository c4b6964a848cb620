#include "image/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <system_error>
#include <vector>

namespace flythrough {
namespace {

// strerror text without strerror()'s shared buffer, so encoder threads can report concurrently.
std::string errno_text(int error) { return std::error_code(error, std::generic_category()).message(); }

tl::unexpected<Error> failure(const std::string& path, const std::string& step, int error) {
  return cannot_write(path, step + ": " + errno_text(error));
}

// write() until everything is out: a file-size limit or a full disk first shows as a short write,
// and only the next write() reports EFBIG/ENOSPC.
int write_all(int fd, const uint8_t* data, size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (n == 0) return EIO;  // no progress and no errno: don't spin
    data += n;
    size -= static_cast<size_t>(n);
  }
  return 0;
}

// What stands at the final name, when it is something a write must not replace: rename() would
// put our file in place of a device node, a FIFO, a folder's entry or a symbolic link (the link, not
// its target; refused too, so an output never changes what a planted link was set up to point at).
std::string not_replaceable(const std::string& path) {
  struct stat info {};
  if (::lstat(path.c_str(), &info) != 0 || S_ISREG(info.st_mode)) return "";
  if (S_ISLNK(info.st_mode)) return "a symbolic link is in the way (only a regular file is replaced)";
  if (S_ISDIR(info.st_mode)) return "a folder is in the way";
  if (S_ISCHR(info.st_mode) || S_ISBLK(info.st_mode)) return "a device is in the way (only a regular file is replaced)";
  if (S_ISFIFO(info.st_mode)) return "a FIFO is in the way (only a regular file is replaced)";
  if (S_ISSOCK(info.st_mode)) return "a socket is in the way (only a regular file is replaced)";
  return "something other than a regular file is in the way";
}

// Creates the temporary with O_EXCL, so a planted hard link or symlink under its name is never
// written through: a name already there (a planted link, or a file left by a killed process with
// the same pid and tid) is unlinked, which removes only that folder entry, and the create retried.
int create_temporary(const std::string& temp) {
  const int flags = O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW;
  // 0666 minus the umask: the same permissions a plain fopen() would give the file.
  int fd = ::open(temp.c_str(), flags, 0666);
  if (fd < 0 && errno == EEXIST && ::unlink(temp.c_str()) == 0) fd = ::open(temp.c_str(), flags, 0666);
  return fd;
}

std::string folder_of(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

std::span<const uint8_t> as_bytes(std::string_view text) {
  return {reinterpret_cast<const uint8_t*>(text.data()), text.size()};
}

// The checks on the final name alone, which every writer and check_output_file make first.
Status check_name(const std::string& path) {
  if (path.empty()) return fail("", "", "cannot write a file with an empty path");
  if (std::filesystem::path(path).filename().empty()) return cannot_write(path, "the path names a folder, not a file");
  if (const std::string blocked = not_replaceable(path); !blocked.empty()) return cannot_write(path, blocked);
  return {};
}

// `bytes` into the new temporary `temp` of `path`, closed (and synced); on failure it is removed.
Status write_temporary(const std::string& path, const std::string& temp, std::span<const uint8_t> bytes,
                       const FileWriteOptions& options) {
  const int fd = create_temporary(temp);
  if (fd < 0) return failure(path, "cannot create temporary file " + temp, errno);
  int error = write_all(fd, bytes.data(), bytes.size());
  std::string step = "writing " + temp;
  if (error == 0 && options.sync && ::fsync(fd) != 0) {
    error = errno;
    step = "fsync of " + temp;
  }
  // close() can be the first to report a failed delayed write (e.g. NFS quota), so it is checked.
  if (::close(fd) != 0 && error == 0) {
    error = errno;
    step = "closing " + temp;
  }
  if (error == 0) return {};
  ::unlink(temp.c_str());
  return failure(path, step, error);
}

// The rename is durable only once the folder entry is on disk.
Status sync_folder(const std::string& path) {
  const std::string folder = folder_of(path);
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir < 0) return failure(path, "opening folder " + folder + " to fsync it", errno);
  const int sync_error = ::fsync(dir) != 0 ? errno : 0;
  ::close(dir);
  if (sync_error != 0) return failure(path, "fsync of folder " + folder, sync_error);
  return {};
}

}  // namespace

std::string temporary_path_for(const std::string& path) {
  const std::filesystem::path p(path);
  // pid + tid: unique among live writers, since one thread writes one file at a time.
  // Built by append: GCC 12 gives a false -Wrestrict for `"." + std::string` here.
  std::string name = ".";
  name.append(p.filename().string())
      .append(".tmp-")
      .append(std::to_string(::getpid()))
      .append("-")
      .append(std::to_string(::gettid()));
  return (p.parent_path() / name).string();
}

Status write_file_atomically(const std::string& path, std::span<const uint8_t> bytes, const FileWriteOptions& options) {
  if (Status name = check_name(path); !name) return name;
  const std::string temp = temporary_path_for(path);
  if (Status written = write_temporary(path, temp, bytes, options); !written) return written;
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    return failure(path, "renaming " + temp + " to the final name", error);
  }
  return options.sync ? sync_folder(path) : Status{};
}

Status check_output_file(const std::string& path) {
  if (Status name = check_name(path); !name) return name;
  const std::string folder = folder_of(path);
  struct stat info {};
  // stat, not lstat: a folder reached through a link is the user's layout; only the file's own
  // name must not be a link.
  if (::stat(folder.c_str(), &info) != 0) {
    const int error = errno;  // read before the message is built
    if (error == ENOENT) return cannot_write(path, "its folder " + one_line(folder) + " does not exist");
    return failure(path, "its folder " + one_line(folder), error);
  }
  if (!S_ISDIR(info.st_mode)) return cannot_write(path, one_line(folder) + " is not a folder");
  if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    const int error = errno;
    return failure(path, "its folder " + one_line(folder) + " is not writable", error);
  }
  return {};
}

Status write_files_atomically(std::span<const FileContent> files, const FileWriteOptions& options) {
  std::vector<std::string> temps;
  const auto remove_temps = [&temps](size_t from) {
    for (size_t i = from; i < temps.size(); ++i) ::unlink(temps[i].c_str());
  };
  for (const FileContent& file : files) {
    Status written = check_name(file.path);
    temps.push_back(temporary_path_for(file.path));
    if (written) written = write_temporary(file.path, temps.back(), as_bytes(file.bytes), options);
    if (!written) {
      temps.pop_back();  // write_temporary removed its own
      remove_temps(0);
      return written;
    }
  }
  for (size_t i = 0; i < files.size(); ++i) {
    // Checked again at the rename: a link planted meanwhile is refused, never replaced.
    const std::string blocked = not_replaceable(files[i].path);
    const int error = !blocked.empty() ? 0 : ::rename(temps[i].c_str(), files[i].path.c_str()) != 0 ? errno : 0;
    if (blocked.empty() && error == 0) continue;
    remove_temps(i);
    for (size_t j = 0; j < i; ++j) ::unlink(files[j].path.c_str());  // ours, just renamed: none or all
    if (!blocked.empty()) return cannot_write(files[i].path, blocked);
    return failure(files[i].path, "renaming " + temps[i] + " to the final name", error);
  }
  for (const FileContent& file : files)
    if (Status synced = options.sync ? sync_folder(file.path) : Status{}; !synced) return synced;
  return {};
}

Result<StreamingFile> StreamingFile::create(const std::string& path) {
  if (Status name = check_name(path); !name) return fail(name.error());
  std::string temp = temporary_path_for(path);
  const int fd = create_temporary(temp);
  if (fd < 0) return failure(path, "cannot create temporary file " + temp, errno);
  return StreamingFile(path, std::move(temp), fd);
}

StreamingFile::StreamingFile(StreamingFile&& other) noexcept
    : path_(std::move(other.path_)), temporary_(std::move(other.temporary_)), fd_(other.fd_) {
  other.fd_ = -1;
  other.temporary_.clear();
}

StreamingFile::~StreamingFile() { discard(); }

Status StreamingFile::commit(const FileWriteOptions& options) {
  if (temporary_.empty()) return cannot_write(path_, "the file was already committed or discarded");
  int error = 0;
  std::string step;
  if (options.sync && ::fsync(fd_) != 0) {
    error = errno;
    step = "fsync of " + temporary_;
  }
  // close() can be the first to report a failed delayed write (e.g. NFS quota), so it is checked.
  if (::close(fd_) != 0 && error == 0) {
    error = errno;
    step = "closing " + temporary_;
  }
  fd_ = -1;
  // Checked again at the end: minutes of encoding may have passed since create().
  if (const std::string blocked = not_replaceable(path_); error == 0 && !blocked.empty()) {
    discard();
    return cannot_write(path_, blocked);
  }
  if (error == 0 && ::rename(temporary_.c_str(), path_.c_str()) != 0) {
    error = errno;
    step = "renaming " + temporary_ + " to the final name";
  }
  if (error != 0) {
    discard();
    return failure(path_, step, error);
  }
  temporary_.clear();
  return {};
}

void StreamingFile::discard() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
  temporary_.clear();
}

Status write_file_atomically(const std::string& path, std::string_view text, const FileWriteOptions& options) {
  return write_file_atomically(path, as_bytes(text), options);
}

}  // namespace flythrough
