#include "viewer/view_script.h"

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <fstream>
#include <sstream>

namespace flythrough {

namespace {

// Argument kinds: k knot index, K knot index or "none", n number, c key chord, f file name (the rest
// of the line), F optional file name, w a word from `words` (separated by '|').
struct CommandSpec {
  std::string_view name;
  ScriptOp op;
  std::string_view arguments;
  std::string_view words = {};
};

constexpr std::array<CommandSpec, 35> kCommands{{
    {"key", ScriptOp::Key, "c"},
    {"wait-key", ScriptOp::WaitKey, "c"},
    {"wait", ScriptOp::Wait, "n"},
    {"frame", ScriptOp::Frame, "k"},
    {"time", ScriptOp::Time, "n"},
    {"play", ScriptOp::Play, ""},
    {"pause", ScriptOp::Pause, ""},
    {"camera", ScriptOp::Camera, "w", "path|free|orbit"},
    {"pose", ScriptOp::Pose, "nnnnnn"},
    {"overlay", ScriptOp::Overlay, "w", "on|off"},
    {"hud", ScriptOp::Hud, "w", "on|off"},
    {"help", ScriptOp::Help, "w", "on|off"},
    {"select", ScriptOp::Select, "K"},
    {"move", ScriptOp::Move, "knnn"},
    {"translate", ScriptOp::Translate, "knnn"},
    {"insert-param", ScriptOp::InsertParam, "n"},
    {"insert-at", ScriptOp::InsertAt, "nnn"},
    {"delete", ScriptOp::Delete, "k"},
    {"break", ScriptOp::Break, "k"},
    {"reset-tangents", ScriptOp::ResetTangents, "k"},
    {"tangent", ScriptOp::Tangent, "kwnnn", "in|out"},
    {"ease", ScriptOp::Ease, ""},
    {"orientation", ScriptOp::Orientation, ""},
    {"undo", ScriptOp::Undo, ""},
    {"redo", ScriptOp::Redo, ""},
    {"click", ScriptOp::Click, "nn"},
    {"drag", ScriptOp::Drag, "nnnn"},
    {"drag-knot", ScriptOp::DragKnot, "knn"},
    {"save", ScriptOp::Save, "F"},
    {"reload", ScriptOp::Reload, ""},
    {"wait-reload", ScriptOp::WaitReload, ""},
    {"wait-check", ScriptOp::WaitCheck, ""},
    {"screenshot", ScriptOp::Screenshot, "f"},
    {"print", ScriptOp::Print, ""},
    {"quit", ScriptOp::Quit, ""},
}};

std::vector<std::string> split_words(std::string_view line) {
  std::vector<std::string> words;
  std::istringstream in{std::string(line)};
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

bool parse_number(const std::string& text, double* value) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, *value);
  return ec == std::errc() && ptr == end && std::isfinite(*value);
}

bool parse_index(const std::string& text, int* value) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, *value);
  return ec == std::errc() && ptr == end && *value >= 0;
}

bool word_allowed(std::string_view words, const std::string& word) {
  size_t start = 0;
  while (start <= words.size()) {
    const size_t bar = words.find('|', start);
    const std::string_view w =
        words.substr(start, bar == std::string_view::npos ? std::string_view::npos : bar - start);
    if (w == word) return true;
    if (bar == std::string_view::npos) break;
    start = bar + 1;
  }
  return false;
}

std::string usage(const CommandSpec& spec) {
  std::string text(spec.name);
  for (char kind : spec.arguments) {
    switch (kind) {
      case 'k': text += " K"; break;
      case 'K': text += " K|none"; break;
      case 'n': text += " NUMBER"; break;
      case 'c': text += " KEY"; break;
      case 'f': text += " FILE"; break;
      case 'F': text += " [FILE]"; break;
      case 'w':
        text += ' ';
        text += spec.words;
        break;
    }
  }
  return text;
}

std::string command_list() {
  std::string list;
  for (const auto& c : kCommands) list += (list.empty() ? "" : ", ") + std::string(c.name);
  return list;
}

// One argument of kind `kind` (CommandSpec::arguments) into `command`; the problem, if any.
std::optional<std::string> read_argument(char kind, const CommandSpec& spec, const std::string& arg,
                                         ScriptCommand& command) {
  switch (kind) {
    case 'k':
      if (!parse_index(arg, &command.knot)) return "expected a knot index (0, 1, ...), got \"" + arg + "\"";
      break;
    case 'K':
      if (arg == "none") command.knot = -1;
      else if (!parse_index(arg, &command.knot)) return "expected a knot index or none, got \"" + arg + "\"";
      break;
    case 'n': {
      double value = 0;
      if (!parse_number(arg, &value)) return "expected a number, got \"" + arg + "\"";
      command.numbers.push_back(value);
      break;
    }
    case 'c': {
      const auto chord = parse_key_chord(arg);
      if (!chord) return "unknown key \"" + arg + "\" (e.g. space, right, ctrl+s, shift+tab, [, plus)";
      command.key = *chord;
      break;
    }
    case 'w':
      if (!word_allowed(spec.words, arg)) return "expected " + std::string(spec.words) + ", got \"" + arg + "\"";
      command.word = arg;
      break;
  }
  return std::nullopt;
}

}  // namespace

Result<ViewScript> parse_view_script(std::string_view text, const std::string& file_name) {
  ViewScript script;
  int line_number = 0;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    if (const size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    const std::vector<std::string> words = split_words(line);
    if (words.empty()) continue;
    auto bad_line = [&](const std::string& what) {
      return fail("", "", file_name + ":" + std::to_string(line_number) + ": " + what);
    };
    const CommandSpec* spec = nullptr;
    for (const auto& c : kCommands)
      if (c.name == words[0]) spec = &c;
    if (spec == nullptr)
      return bad_line("unknown command \"" + words[0] + "\" (expected one of: " + command_list() + ")");
    ScriptCommand command;
    command.op = spec->op;
    command.line = line_number;
    command.text = std::string(line);
    while (!command.text.empty() &&
           (command.text.back() == ' ' || command.text.back() == '\t' || command.text.back() == '\r'))
      command.text.pop_back();
    size_t next = 1;
    for (char kind : spec->arguments) {
      const bool optional = kind == 'F';
      if (next >= words.size()) {
        if (optional) break;
        return bad_line("\"" + words[0] + "\" needs more arguments (usage: " + usage(*spec) + ")");
      }
      if (kind == 'f' || kind == 'F') {
        // A file name is the rest of the line, so it may contain spaces.
        std::string rest = command.text.substr(command.text.find(words[0]) + words[0].size());
        const size_t first = rest.find_first_not_of(" \t");
        command.word = first == std::string::npos ? "" : rest.substr(first);
        next = words.size();
        continue;
      }
      if (const auto problem = read_argument(kind, *spec, words[next], command)) return bad_line(*problem);
      ++next;
    }
    if (next < words.size())
      return bad_line("too many arguments for \"" + words[0] + "\" (usage: " + usage(*spec) + ")");
    if (command.op == ScriptOp::Wait && !(command.numbers[0] >= 0)) return bad_line("wait needs SECONDS >= 0");
    script.push_back(std::move(command));
  }
  return script;
}

Result<ViewScript> load_view_script(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return fail("", "", file + ": cannot read: " + std::strerror(errno));
  std::stringstream text;
  text << in.rdbuf();
  return parse_view_script(text.str(), file);
}

}  // namespace flythrough
