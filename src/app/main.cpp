#include "app/cli.h"

int main(int argc, char** argv) { return flythrough::run_cli(argc, argv); }
