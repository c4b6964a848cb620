// Path format v1 reader (docs/path-format.md). Reading is two passes: a SAX pass builds the document
// and rejects syntax errors and duplicate keys (detail/json_document), then a validation pass fills
// PathSpec (detail/path_reader). The writer is path_writer.cpp.
#include "pathfile/path_file.h"

#include "pathfile/detail/json_document.h"
#include "pathfile/detail/path_reader.h"

#include "base/input_file.h"

#include <unistd.h>

#include <cerrno>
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
  // Opened once, the kind checked on the descriptor (base/input_file.h): a FIFO swapped in after a
  // check cannot make the read wait, and the messages stay the path reader's own.
  Result<InputFile> in = open_input_file(name);
  if (!in) {
    const std::string& what = in.error().what;
    if (what == "is a directory") return error("is a directory, expected a JSON path file");
    if (what.rfind("is ", 0) == 0) return error("not a regular file");
    if (what == "cannot open: No such file or directory") return error("cannot open: no such file");
    return error(what);
  }
  if (in->size() > max_bytes) {
    return error("too large (" + std::to_string(in->size()) + " bytes; the limit is " + std::to_string(max_bytes) +
                 ")");
  }
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(in->fd(), buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return error("cannot read: " + std::generic_category().message(errno));
    if (n == 0) break;
    text.append(buffer, std::size_t(n));
    if (text.size() > max_bytes) return error("too large (more than " + std::to_string(max_bytes) + " bytes)");
  }
  return parse_path(text, name);
}

}  // namespace flythrough
