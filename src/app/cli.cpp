#include "app/cli.h"

#include "app/cli_suggest.h"
#include "app/command.h"
#include "app/exit_codes.h"

#include "base/error.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <exception>
#include <iostream>
#include <new>
#include <sstream>

#ifndef FLYTHROUGH_VERSION
#define FLYTHROUGH_VERSION "0.0.0"
#endif

namespace flythrough {

std::string HelpFormatter::make_option_opts(const CLI::Option* option) const {
  std::string out;
  if (option->get_type_size() == 0) return out;  // a flag
  // "INT", "FLOAT", "TEXT": the value's kind, without the validator's text after the colon, unless
  // that is a list of choices ("TEXT:{on,off}").
  const std::string type = option->get_type_name();
  const size_t colon = type.find(':');
  const bool choices = colon != std::string::npos && type.compare(colon + 1, 1, "{") == 0;
  if (!type.empty()) out += " " + (choices ? type.substr(colon + 1) : type.substr(0, colon));
  if (!option->get_default_str().empty()) out += "=" + option->get_default_str();
  if (option->get_expected_max() == CLI::detail::expected_max_vector_size) out += " ...";
  if (option->get_required()) out += " REQUIRED";
  return out;
}

// `text` broken into lines of at most kHelpWidth columns after CLI11's left column, which it pads
// to get_column_width() and indents again after each '\n'.
std::string HelpFormatter::wrapped(const std::string& text) const {
  const size_t width = kHelpWidth > get_column_width() + 20 ? kHelpWidth - get_column_width() : 20;
  std::string out, line;
  std::istringstream words(text);
  for (std::string word; words >> word;) {
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out += line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  return out + line;
}

std::string HelpFormatter::make_option_desc(const CLI::Option* option) const {
  return wrapped(option->get_description());
}

std::string HelpFormatter::make_subcommand(const CLI::App* sub) const {
  std::stringstream out;
  CLI::detail::format_help(out, sub->get_display_name(), wrapped(sub->get_description()), get_column_width());
  return out.str();
}

UsageLine::UsageLine(std::string usage) : usage_(std::move(usage)) {}

void add_examples(CLI::App* sub, std::vector<Example> examples) {
  // Commands up to this long share one column; a longer one, or one whose line would pass the help
  // width, puts its `what` on the next line.
  constexpr size_t kMaxAlignedCommand = 44;
  size_t column = 0;
  for (const Example& e : examples)
    if (e.command.size() <= kMaxAlignedCommand) column = std::max(column, e.command.size());
  sub->footer([examples = std::move(examples), column] {
    std::string text = "Examples:\n";
    for (const Example& e : examples) {
      text += "  " + e.command;
      const bool fits = e.command.size() <= column && 2 + column + 4 + e.what.size() <= HelpFormatter::kHelpWidth;
      if (fits) text += std::string(column - e.command.size() + 2, ' ') + "# " + e.what + "\n";
      else text += "\n" + std::string(column + 4, ' ') + "# " + e.what + "\n";
    }
    return text;
  });
}

std::string UsageLine::make_usage(const CLI::App*, std::string) const { return "Usage: " + usage_ + "\n"; }

int run_cli(int argc, char** argv, const CommandHooks& hooks) {
  CLI::App app{"flythrough: camera fly-throughs of glTF scenes along exact arc-length paths", "flythrough"};
  app.formatter(std::make_shared<HelpFormatter>());
  app.set_version_flag("--version", std::string("flythrough ") + FLYTHROUGH_VERSION);
  app.require_subcommand(1);
  app.footer("Exit codes: 0 success, 1 runtime failure, 2 bad input, 3 out of memory, 130/143 interrupted.");
  Command command;
  command.hooks = hooks;
  add_render_command(app, command);
  add_check_command(app, command);
  add_sample_command(app, command);
  add_path_command(app, command);
  add_compare_command(app, command);
  add_view_command(app, command);
  add_verify_command(app, command);
  add_frames_command(app, command);
  add_encode_command(app, command);
  add_export_command(app, command);
  if (const auto unknown = unknown_command(app, argc, argv)) {
    std::cerr << "flythrough: " << *unknown << "\n";
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return kExitOk;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return kExitOk;
  } catch (const CLI::CallForVersion& e) {
    std::cout << e.what() << "\n";
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    // Help requested on a subcommand arrives as CallForHelp above; everything else is misuse.
    std::cerr << "flythrough: " << misuse_message(app, e) << "\n";
    return kExitBadInput;
  }
  try {
    return command.run ? command.run() : kExitBadInput;
  } catch (const std::bad_alloc&) {
    // Every input-sized allocation is budgeted before it is made; one that still fails is not a crash.
    std::cerr << "flythrough: out of memory (a limit in docs/robustness.md was not enough here)\n";
    return kExitOutOfMemory;
  } catch (const std::exception& e) {
    std::cerr << "flythrough: internal error: " << join_lines(e.what()) << "\n";
    return kExitRuntime;
  }
}

int run_cli(const std::vector<std::string>& args, const CommandHooks& hooks) {
  std::vector<std::string> copy = args;
  std::vector<char*> argv;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  return run_cli(static_cast<int>(copy.size()), argv.data(), hooks);
}

}  // namespace flythrough
