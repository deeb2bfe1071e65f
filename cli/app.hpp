// The gur program as a function: every command declared on one CLI11 app
// with its options hardened (options.hpp), the chosen command run, and
// standard output checked (output.hpp). main() calls run_program(); the CLI
// fuzzer (tests/fuzz/fuzz_cli.cpp) builds the same Program.
#pragma once

#include <memory>
#include <vector>

#include "commands.hpp"

namespace CLI {
class App;
}

namespace gur::cli {

struct Program {
  std::unique_ptr<CLI::App> app;
  std::vector<Command> commands;
};

/// The app with every command of this build.
Program make_program();

/// Parses `argv` into `p`. Returns -1 when a command is to run, else the
/// exit code (0 for --help and --version, kExitBadInput for a usage error,
/// with CLI11's message on standard error).
int parse_program(Program& p, int argc, const char* const* argv);

/// The whole program: parse, run the chosen command, check standard output.
int run_program(int argc, char** argv);

}  // namespace gur::cli
