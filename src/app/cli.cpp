#include "app/cli.h"

#include "app/command.h"
#include "app/exit_codes.h"

#include <cstdio>
#include <exception>
#include <iostream>

#ifndef FLYTHROUGH_VERSION
#define FLYTHROUGH_VERSION "0.0.0"
#endif

namespace flythrough {

namespace {

// CLI11 messages may span lines; argument errors must be one line. Line breaks become spaces (not
// base's one_line escapes): CLI11 breaks its own lines for layout, and a space reads as it meant.
std::string join_lines(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace

int run_cli(int argc, char** argv) {
  CLI::App app{"flythrough: camera fly-throughs of glTF scenes along exact arc-length paths",
               "flythrough"};
  app.set_version_flag("--version", std::string("flythrough ") + FLYTHROUGH_VERSION);
  app.require_subcommand(1);
  app.footer("Exit codes: 0 success, 1 runtime failure, 2 bad input, 130/143 interrupted.");
  Command command;
  add_render_command(app, command);
  add_sample_command(app, command);
  add_path_command(app, command);
  add_compare_command(app, command);
  add_view_command(app, command);
  add_verify_command(app, command);
  add_frames_command(app, command);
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
    std::cerr << "flythrough: " << join_lines(e.what()) << " (see flythrough --help)\n";
    return kExitBadInput;
  }
  try {
    return command.run ? command.run() : kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "flythrough: internal error: " << join_lines(e.what()) << "\n";
    return kExitRuntime;
  }
}

int run_cli(const std::vector<std::string>& args) {
  std::vector<std::string> copy = args;
  std::vector<char*> argv;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  return run_cli(static_cast<int>(copy.size()), argv.data());
}

}  // namespace flythrough
