// Resolving a glTF URI (buffers[].uri, images[].uri) to a file, under the policy that untrusted scene
// files may only read files inside their own folder. Percent-decoding happens before the checks, so
// "%2E%2E/" is caught like "../".
//
//   auto r = flythrough::resolve_file_uri("textures/wood%20oak.png", "/scenes/house", false);
//   if (!r) fail(r.error().what);  // else *r == "/scenes/house/textures/wood oak.png"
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

}  // namespace flythrough
