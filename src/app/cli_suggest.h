// What the command line says when it is misused: the unknown command or option named, the closest
// known one suggested ("did you mean --size?"), and the help of the command that was being parsed.
//
//   if (auto unknown = unknown_command(app, argc, argv)) std::cerr << "flythrough: " << *unknown;
//   catch (const CLI::ParseError& e) { std::cerr << "flythrough: " << misuse_message(app, e); }
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace flythrough {

// The first word that should name a command but names none, with the closest command suggested:
// CLI11 itself would say "A subcommand is required" or take it for a positional argument.
std::optional<std::string> unknown_command(const CLI::App& app, int argc, char** argv);

// One line for a CLI11 parse error: its text, or for an unknown option "unknown option "--x" (did you
// mean "--y"?)", then "(see flythrough COMMAND --help)" for the innermost command parsed.
std::string misuse_message(const CLI::App& app, const CLI::ParseError& error);

// CLI11 messages may span lines; argument errors must be one line. Line breaks become spaces (not
// base's one_line escapes): CLI11 breaks its own lines for layout, and a space reads as it meant.
std::string join_lines(std::string text);

// Levenshtein distance between a and b.
size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace flythrough
