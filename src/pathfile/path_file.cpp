// Path format v1 reader (docs/path-format.md). Reading is two passes: a SAX pass builds the document
// and rejects syntax errors and duplicate keys (detail/json_document), then a validation pass fills
// PathSpec (detail/path_reader). The writer is path_writer.cpp.
#include "pathfile/path_file.h"

#include "pathfile/detail/json_document.h"
#include "pathfile/detail/path_reader.h"

#include <cerrno>
#include <cstdio>
#include <memory>
#include <system_error>
#include <utility>

namespace flythrough {

Result<ParsedPath> parse_path(std::string_view json_text, const std::string& file_name) {
  const Result<pathfile::Json> doc = pathfile::parse_document(json_text, file_name);
  if (!doc) return fail(doc.error());
  try {
    ParsedPath parsed;
    parsed.spec = pathfile::read_path_spec(*doc, file_name, parsed.warnings);
    return parsed;
  } catch (const pathfile::Failure& failure) {
    return fail(file_name, failure.where, failure.what);
  }
}

Result<ParsedPath> load_path_file(const std::filesystem::path& file, std::uintmax_t max_bytes) {
  const std::string name = file.string();
  auto error = [&name](std::string what) { return fail(name, "file", std::move(what)); };
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (status.type() == std::filesystem::file_type::not_found) return error("cannot open: no such file");
  if (ec) return error("cannot open: " + ec.message());
  if (std::filesystem::is_directory(status)) return error("is a directory, expected a JSON path file");
  if (!std::filesystem::is_regular_file(status)) return error("not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) return error("cannot read: " + ec.message());
  if (size > max_bytes) {
    return error("too large (" + std::to_string(size) + " bytes; the limit is " + std::to_string(max_bytes) + ")");
  }

  errno = 0;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> handle(std::fopen(file.c_str(), "rb"), &std::fclose);
  if (!handle) return error("cannot open: " + std::generic_category().message(errno));
  std::string text;
  char buffer[1 << 16];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, handle.get())) {
    text.append(buffer, n);
    if (text.size() > max_bytes) return error("too large (more than " + std::to_string(max_bytes) + " bytes)");
  }
  if (std::ferror(handle.get())) return error("cannot read: " + std::generic_category().message(errno));
  return parse_path(text, name);
}

}  // namespace flythrough
