// gur: certified on-line geometric uncertainty reduction for planar
// robotic assembly. Entry point: dispatches to the subcommands.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <vector>

#include "commands.hpp"
#include "common.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "gur: certified on-line geometric uncertainty reduction for planar robotic assembly.\n"
      "Run `gur <command> --help` for the options of a command.",
      "gur"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "gur 0.1.0");

  std::vector<gur::cli::Command> commands = {
      gur::cli::add_validate(app),  gur::cli::add_describe(app), gur::cli::add_eval(app),
      gur::cli::add_estimate(app),  gur::cli::add_demo(app),     gur::cli::add_slice(app),
      gur::cli::add_partition(app),
#ifdef GUR_HAVE_EXACT
      gur::cli::add_certify(app),
#endif
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message and a hint
    return gur::cli::kExitBadInput;
  }

  try {
    for (const gur::cli::Command& c : commands) {
      if (c.app->parsed()) return c.run();
    }
  } catch (const std::exception& e) {
    std::cerr << "gur: internal error: " << e.what() << '\n';
    return gur::cli::kExitFailed;
  }
  return gur::cli::kExitBadInput;
}
