#include "viewer/file_watch.h"

namespace flythrough {

FileWatch::FileWatch(std::filesystem::path file) : file_(std::move(file)) { last_ = read(); }

std::optional<FileWatch::Stamp> FileWatch::read() const {
  std::error_code ec;
  const auto mtime = std::filesystem::last_write_time(file_, ec);
  if (ec) return std::nullopt;
  const auto size = std::filesystem::file_size(file_, ec);
  if (ec) return std::nullopt;
  return Stamp{mtime, size};
}

bool FileWatch::changed() {
  if (!active()) return false;
  const auto now = read();
  if (now == last_) return false;
  last_ = now;
  return true;
}

void FileWatch::acknowledge() {
  if (active()) last_ = read();
}

}  // namespace flythrough
