// Atomic file writes: a file appears under its final name complete or not at all, never partial,
// even if the disk fills up, a file-size limit is hit or the process is killed mid-write. The bytes
// go to a temporary file in the same folder (".<name>.tmp-<pid>-<tid>"), which is renamed over the
// final name only after every write and the close succeeded; on any error it is removed. The
// temporary is created with O_EXCL | O_NOFOLLOW (a link planted under its name is removed, never
// written through), and only a missing name or a regular file is replaced: a device, FIFO, folder or
// symbolic link at the final name is refused ("a device is in the way"), checked just before the write.
// check_output_file applies the same rule (and checks the folder) before a command does any work, so
// an output in the way is bad input (exit 2) found before the first frame, not after the render.
//
// Failures name the file, WHERE "file", and what failed (cannot_write below):
//
//   flythrough::Status s = flythrough::write_file_atomically("out/cameras.json", json_text);
//   if (!s) return fail(s.error());  // "out/cameras.json: file: cannot write: <step>: <strerror>"
#pragma once

#include "base/error.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>

namespace flythrough {

struct FileWriteOptions {
  // fsync the file before the rename and its folder after it, so the new file also survives a
  // power loss or kernel crash. Off by default: rename() alone already protects against crashes of
  // this process, and a lost frame after a power cut is re-rendered, while fsync costs a disk flush
  // per frame.
  bool sync = false;
};

[[nodiscard]] Status write_file_atomically(const std::string& path, std::span<const uint8_t> bytes,
                                           const FileWriteOptions& options = {});
[[nodiscard]] Status write_file_atomically(const std::string& path, std::string_view text,
                                           const FileWriteOptions& options = {});

// The image layer's failure for `path`, in the shape of every I/O message ("FILE: file: WHAT", as
// the path reader says it): "out/f.png: file: cannot write: WHY".
inline tl::unexpected<Error> cannot_write(const std::string& path, const std::string& why) {
  return fail(path, "file", "cannot write: " + why);
}

// The one output rule, with lstat and nothing written: `path` may be written as a file when nothing
// or a regular file stands at it (never a symbolic link, FIFO, device, socket or folder: a write never
// goes through a link) and its folder exists and is writable. Every command calls it for every file
// it will write before it starts, and treats a failure as bad input (exit 2). The error is
// cannot_write's, e.g. "out/clip.mp4: file: cannot write: a FIFO is in the way (...)" or
// "out/a/x.json: file: cannot write: its folder out/a does not exist".
[[nodiscard]] Status check_output_file(const std::string& path);

// Several files that appear together or not at all (a COLMAP model's three files): every one is
// written to its temporary first; only when all are written are they renamed over their names. On a
// failure every temporary is removed and nothing appears (a rename failing after the first, which
// takes a rename error on a checked, writable folder, removes the files already renamed).
struct FileContent {
  std::string path;
  std::string_view bytes;
};
[[nodiscard]] Status write_files_atomically(std::span<const FileContent> files, const FileWriteOptions& options = {});

// The temporary name write_file_atomically uses for `path` from the calling thread; a name that
// begins with "." + file name + ".tmp-" is one of ours (a killed process can leave one behind).
std::string temporary_path_for(const std::string& path);

// A file written in pieces over time (a video being encoded) that appears under its final name only
// when committed: the bytes go to temporary_path_for(path), created as write_file_atomically
// creates it (O_EXCL | O_NOFOLLOW), and commit() renames it over the final name with the same
// checks. Destroyed uncommitted, the temporary is removed: the final name never holds a partial file.
//
//   auto file = StreamingFile::create("out/clip.mp4");
//   if (!file) return fail(file.error());
//   ::write(file->fd(), data, size);          // or seek and rewrite, as a muxer does
//   Status done = file->commit();             // out/clip.mp4 now holds every byte written
class StreamingFile {
 public:
  [[nodiscard]] static Result<StreamingFile> create(const std::string& path);
  StreamingFile(StreamingFile&& other) noexcept;
  StreamingFile& operator=(StreamingFile&&) = delete;
  StreamingFile(const StreamingFile&) = delete;
  ~StreamingFile();  // discard() unless committed

  int fd() const { return fd_; }
  const std::string& path() const { return path_; }
  const std::string& temporary() const { return temporary_; }

  // Closes the file and renames it over the final name (a regular file or nothing may stand there).
  [[nodiscard]] Status commit(const FileWriteOptions& options = {});
  // Closes and removes the temporary; nothing appears under the final name.
  void discard();

 private:
  StreamingFile(std::string path, std::string temporary, int fd)
      : path_(std::move(path)), temporary_(std::move(temporary)), fd_(fd) {}
  std::string path_, temporary_;
  int fd_ = -1;
};

}  // namespace flythrough
