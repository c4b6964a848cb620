// The one rule for files an untrusted document names (a glTF's buffers[].uri and images[].uri, read
// by src/scene's loader and by src/interop's glTF reader alike): a URI resolves to a path inside the
// document's folder, percent-decoding before the checks (so "%2E%2E/" is caught like "../"), then its
// real path (symbolic links followed) must stay inside the folder's real path, and only a regular
// file is opened (a FIFO would hang the reader). The one part of src/base that touches the file
// system (flythrough_base_files; docs/architecture.md).
//
//   auto r = flythrough::resolve_file_uri("textures/wood%20oak.png", "/scenes/house", false);
//   if (!r) fail(r.error().what);  // else *r == "/scenes/house/textures/wood oak.png"
//   if (Status in = check_inside_folder(*r, "/scenes/house"); !in) fail(in.error().what);
//   if (Status kind = check_regular_file(*r); !kind) fail(kind.error().what);  // "'...' is a FIFO"
#pragma once

#include "base/error.h"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace flythrough {

// RFC 3986 percent-decoding; nullopt when a '%' is not followed by two hex digits. '+' stays '+'.
std::optional<std::string> percent_decode(std::string_view text);

// True for "data:..." URIs (case-insensitive scheme), which never touch the file system.
bool is_data_uri(std::string_view uri);

// Resolves a non-data URI against `base_dir`. Refused (unless `allow_outside`): absolute paths, a
// leading '~', and relative paths whose '..' components leave base_dir. Always refused: URI schemes
// other than file: (file: only with allow_outside), NUL bytes, an empty URI, bad percent-encoding, and
// any external URI when base_dir is empty. Backslashes count as separators. The check is lexical:
// symbolic links inside base_dir are followed. The Error says why not in `what` (one line; file and
// where are left for the caller, which knows them).
Result<std::filesystem::path> resolve_file_uri(std::string_view uri, const std::filesystem::path& base_dir,
                                               bool allow_outside);

// What a path that is not a regular file is, for messages: "a directory", "a FIFO", "a socket", ...
std::string file_kind(std::filesystem::file_type type);

// Fails (only `what` set) when the real path of `file` (every symbolic link on the way followed) is
// not inside the real path of `folder`; `--allow-outside-links` is the callers' way out. A path that
// cannot be resolved passes: opening it reports why.
Status check_inside_folder(const std::filesystem::path& file, const std::filesystem::path& folder);

// Fails (only `what` set) unless `file` is a regular file (after links), without opening it:
// "cannot open '...': no such file", "'...' is a FIFO".
Status check_regular_file(const std::filesystem::path& file);

}  // namespace flythrough
