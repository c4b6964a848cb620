// A subcommand of the flythrough CLI: each command file adds its options to a CLI11 subcommand and
// sets `run`, which the CLI calls after a successful parse.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace flythrough {

struct Command {
  std::function<int()> run;  // returns the exit code
};

void add_sample_command(CLI::App& app, Command& command);
void add_render_command(CLI::App& app, Command& command);
void add_path_command(CLI::App& app, Command& command);
void add_compare_command(CLI::App& app, Command& command);
void add_view_command(CLI::App& app, Command& command);
void add_verify_command(CLI::App& app, Command& command);
void add_frames_command(CLI::App& app, Command& command);

}  // namespace flythrough
