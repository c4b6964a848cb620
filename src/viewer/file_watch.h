// FileWatch: notices that a file changed by polling its modification time and size (the viewer polls
// the path file 4 times a second), with no inotify or threads. A file replaced by rename (atomic
// saves, most editors) counts as changed too; one that disappears is a change once, and again when
// it comes back.
//
//   FileWatch watch("tour.json");
//   if (watch.changed()) reload();        // call every 0.25 s
//   save(...); watch.acknowledge();        // our own write is not a change
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace flythrough {

class FileWatch {
 public:
  FileWatch() = default;
  explicit FileWatch(std::filesystem::path file);

  const std::filesystem::path& file() const { return file_; }
  bool active() const { return !file_.empty(); }
  // True once for each change seen since the last call (or acknowledge()).
  bool changed();
  // Takes the file's current state as seen, e.g. after writing it ourselves.
  void acknowledge();

 private:
  struct Stamp {
    std::filesystem::file_time_type mtime;
    std::uintmax_t size = 0;
    friend bool operator==(const Stamp&, const Stamp&) = default;
  };
  std::optional<Stamp> read() const;

  std::filesystem::path file_;
  std::optional<Stamp> last_;
};

}  // namespace flythrough
