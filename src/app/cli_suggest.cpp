#include "app/cli_suggest.h"

#include "base/error.h"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace flythrough {

namespace {

// Two edits catch one typo or a swap; further off, a suggestion is more noise than help.
constexpr size_t kMaxSuggestionDistance = 2;

// Names other tools give our options (ffmpeg, Blender, nerfstudio, pyrender): typed without dashes.
const std::vector<std::pair<std::string, std::string>>& other_tools_names() {
  static const std::vector<std::pair<std::string, std::string>> names = {
      {"resolution", "size"},   {"res", "size"},
      {"width", "size"},        {"height", "size"},
      {"image-size", "size"},   {"framerate", "fps"},
      {"frame-rate", "fps"},    {"rate", "fps"},
      {"spp", "samples"},       {"msaa", "samples"},
      {"env", "environment"},   {"hdri", "environment"},
      {"hdr", "environment"},   {"envmap", "environment"},
      {"world", "environment"}, {"bg", "background"},
      {"frame", "frames"},      {"range", "frames"},
      {"out", "output"},        {"outdir", "output"},
      {"output-dir", "output"}, {"exposure-value", "exposure"}};
  return names;
}

// The innermost command CLI11 got to (render, path orbit, ...), as "render " or "" for the top level.
std::pair<const CLI::App*, std::string> innermost_command(const CLI::App& app) {
  const CLI::App* level = &app;
  std::string prefix;
  while (true) {
    const auto parsed = level->get_subcommands();
    if (parsed.empty()) return {level, prefix};
    level = parsed.front();
    prefix += level->get_name() + " ";
  }
}

// The command's option closest to what was typed (--resolution -> --size), or "".
std::string closest_option(const CLI::App& command, const std::string& typed) {
  std::string name = typed.substr(typed.find_first_not_of('-'));
  name = name.substr(0, name.find('='));  // --resolution=640x360
  const auto options = command.get_options();
  const auto find = [&](const std::string& wanted) -> std::string {
    for (const CLI::Option* option : options) {
      for (const std::string& l : option->get_lnames())
        if (l == wanted) return "--" + l;
      for (const std::string& s : option->get_snames())
        if (s == wanted) return "-" + s;
    }
    return "";
  };
  for (const auto& [other, ours] : other_tools_names())
    if (other == name)
      if (std::string found = find(ours); !found.empty()) return found;
  std::string best;
  size_t best_distance = SIZE_MAX;
  std::vector<std::string> prefixed;  // long names that start with what was typed
  for (const CLI::Option* option : options) {
    for (const std::string& l : option->get_lnames()) {
      const size_t d = edit_distance(name, l);
      if (d < best_distance) best_distance = d, best = "--" + l;
      if (name.size() >= 3 && l.starts_with(name)) prefixed.push_back(l);
    }
  }
  if (best_distance <= kMaxSuggestionDistance) return best;
  // A prefix of one name, or of a family whose shortest member starts every other (--environ:
  // --environment, not --environment-rotation).
  if (prefixed.empty()) return "";
  const std::string shortest = *std::min_element(prefixed.begin(), prefixed.end(),
                                                 [](const auto& a, const auto& b) { return a.size() < b.size(); });
  for (const std::string& l : prefixed)
    if (!l.starts_with(shortest)) return "";
  return "--" + shortest;
}

// The first unexpected argument that looks like an option (CLI11 lists every unexpected one).
std::string first_unknown_option(const CLI::App& command) {
  for (const std::string& extra : command.remaining())
    if (extra.size() > 1 && extra[0] == '-' && !(extra[1] >= '0' && extra[1] <= '9') && extra[1] != '.') return extra;
  return "";
}

}  // namespace

std::string join_lines(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::optional<std::string> unknown_command(const CLI::App& app, int argc, char** argv) {
  const CLI::App* level = &app;
  std::string prefix;
  for (int i = 1; i < argc && argv[i][0] != '-' && argv[i][0] != '\0'; ++i) {
    const auto commands = level->get_subcommands([](const CLI::App*) { return true; });
    if (commands.empty()) return std::nullopt;  // a positional argument of a command
    const std::string word = argv[i];
    std::string best, names;
    size_t best_distance = SIZE_MAX;
    const CLI::App* next = nullptr;
    for (const CLI::App* sub : commands) {
      if (sub->get_name() == word) next = sub;
      names += (names.empty() ? "" : ", ") + sub->get_name();
      const size_t d = edit_distance(word, sub->get_name());
      if (d < best_distance) best_distance = d, best = sub->get_name();
    }
    if (next != nullptr) {
      level = next;
      prefix += word + " ";
      continue;
    }
    std::string message = "unknown command " + quoted(prefix + word);
    if (best_distance <= kMaxSuggestionDistance) message += " (did you mean " + quoted(prefix + best) + "?)";
    return message + "; commands: " + names + " (see flythrough " + prefix + "--help)";
  }
  return std::nullopt;
}

std::string misuse_message(const CLI::App& app, const CLI::ParseError& error) {
  const auto [command, prefix] = innermost_command(app);
  const std::string help = " (see flythrough " + prefix + "--help)";
  // An unknown option first, whatever CLI11 stopped at: "--output is required" would hide that
  // --outdir was a misspelling of it.
  if (const std::string typed = first_unknown_option(*command); !typed.empty()) {
    std::string message = "unknown option " + quoted(typed);
    if (const std::string near = closest_option(*command, typed); !near.empty())
      message += " (did you mean " + quoted(near) + "?)";
    return message + help;
  }
  return join_lines(error.what()) + help;
}

}  // namespace flythrough
