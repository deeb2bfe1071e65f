#include "app.hpp"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "common.hpp"
#include "options.hpp"
#include "output.hpp"

namespace gur::cli {

Program make_program() {
  Program p;
  p.app = std::make_unique<CLI::App>(
      "gur: certified on-line geometric uncertainty reduction for planar robotic assembly.\n"
      "Run `gur <command> --help` for the options of a command.",
      "gur");
  CLI::App& app = *p.app;
  app.require_subcommand(1);
  app.set_version_flag("--version", "gur 0.1.0");
  p.commands = {
      add_validate(app), add_describe(app), add_eval(app),      add_estimate(app),
      add_demo(app),     add_slice(app),    add_partition(app), add_plan(app),
#ifdef GUR_HAVE_EXACT
      add_certify(app),
#endif
#ifdef GUR_HAVE_SIM
      add_execute(app),
#endif
  };
  harden_options(app);
  return p;
}

int parse_program(Program& p, int argc, const char* const* argv) {
  try {
    p.app->parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return p.app->exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return p.app->exit(e);
  } catch (const CLI::CallForVersion& e) {
    return p.app->exit(e);
  } catch (const CLI::ParseError& e) {
    p.app->exit(e);  // prints the message and a hint
    return kExitBadInput;
  }
  return -1;
}

int run_program(int argc, char** argv) {
  guard_standard_descriptors();
  Program p = make_program();
  int code = parse_program(p, argc, argv);
  if (code < 0) {
    code = kExitBadInput;
    try {
      for (const Command& c : p.commands) {
        if (c.app->parsed()) {
          code = c.run();
          break;
        }
      }
    } catch (const std::bad_alloc&) {
      std::cerr << "gur: out of memory\n";
      code = kExitFailed;
    } catch (const std::exception& e) {
      std::cerr << "gur: internal error: " << e.what() << '\n';
      code = kExitFailed;
    }
  }
  return finish_stdout(code);
}

}  // namespace gur::cli
