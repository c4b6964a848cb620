// The flythrough command line: parses arguments (CLI11) and runs one command. main() only calls
// run_cli; tests call it too.
//
//   int code = flythrough::run_cli({"flythrough", "sample", "path.json", "--steps", "10"});
#pragma once

#include "app/command.h"

#include <string>
#include <vector>

namespace flythrough {

int run_cli(int argc, char** argv, const CommandHooks& hooks = {});
int run_cli(const std::vector<std::string>& args, const CommandHooks& hooks = {});

}  // namespace flythrough
