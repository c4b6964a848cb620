// The flythrough command line with its test-only hooks set (src/app/command.h's CommandHooks):
//   flythrough_hooked --signal-at-startup N render ...   raises signal N just before `render`
// writes cameras.json, the deterministic stand-in for a SIGTERM or SIGINT during a slow start-up.
// The product binary has no such switch; this one exists only in the build tree.
#include "app/cli.h"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 3 || std::strcmp(argv[1], "--signal-at-startup") != 0) {
    std::fprintf(stderr, "usage: flythrough_hooked --signal-at-startup N COMMAND [ARGS...]\n");
    return 2;
  }
  const int signal = std::atoi(argv[2]);
  flythrough::CommandHooks hooks;
  hooks.render_startup = [signal] { std::raise(signal); };
  std::vector<char*> args{argv[0]};
  for (int i = 3; i <= argc; ++i) args.push_back(argv[i]);  // argv[argc] is the terminating null
  return flythrough::run_cli(argc - 2, args.data(), hooks);
}
