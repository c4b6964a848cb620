// A subcommand of the flythrough CLI: each command file adds its options to a CLI11 subcommand and
// sets `run`, which the CLI calls after a successful parse.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace flythrough {

// Test-only seams: calls the product never makes (run_cli's caller passes none); the tests' own
// binary, tests/app/flythrough_hooked.cpp, sets them to make rare moments happen on cue.
struct CommandHooks {
  std::function<void()> render_startup;  // render: after planning, just before cameras.json is written
};

struct Command {
  std::function<int()> run;  // returns the exit code
  CommandHooks hooks;
};

// Every command's help: an option's kind of value, default and REQUIRED but not its validator's
// text ("FLOAT", not "FLOAT:NUMBER in -36000..36000"; the description says what a value may be), and descriptions
// wrapped so that no line passes kHelpWidth columns. Subcommands inherit it from the app.
class HelpFormatter : public CLI::Formatter {
 public:
  static constexpr size_t kHelpWidth = 100;
  std::string make_option_opts(const CLI::Option* option) const override;
  std::string make_option_desc(const CLI::Option* option) const override;
  std::string make_subcommand(const CLI::App* sub) const override;

 private:
  std::string wrapped(const std::string& text) const;
};

// The usage line of a subcommand's help, written out ("flythrough render [SCENE] [PATH] -o OUTDIR
// [OPTIONS]") instead of CLI11's "[inputs...]":  sub->formatter(std::make_shared<UsageLine>("..."));
class UsageLine : public HelpFormatter {
 public:
  explicit UsageLine(std::string usage);
  std::string make_usage(const CLI::App* app, std::string name) const override;

 private:
  std::string usage_;
};

// An "Examples:" section at the end of a command's --help, before the exit codes: each a command
// line as typed and what it does, aligned in two columns (or the second on its own line when long).
struct Example {
  std::string command;  // "flythrough render -o out"
  std::string what;     // "the embedded default fly-through as PNG frames"
};
void add_examples(CLI::App* sub, std::vector<Example> examples);

void add_sample_command(CLI::App& app, Command& command);
void add_render_command(CLI::App& app, Command& command);
void add_check_command(CLI::App& app, Command& command);
void add_path_command(CLI::App& app, Command& command);
void add_compare_command(CLI::App& app, Command& command);
void add_view_command(CLI::App& app, Command& command);
void add_verify_command(CLI::App& app, Command& command);
void add_frames_command(CLI::App& app, Command& command);
void add_encode_command(CLI::App& app, Command& command);
void add_export_command(CLI::App& app, Command& command);
// `path from-gltf`, `path from-nerfstudio`, `path from-transforms` under the `path` command.
void add_path_import_commands(CLI::App& path, Command& command);

}  // namespace flythrough
