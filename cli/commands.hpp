// The gur subcommands. Each add_* function declares one subcommand on the
// parent app (options, help text) and returns it with the function that runs
// it after parsing; main() runs the one the user chose.
#pragma once

#include <functional>
#include <iosfwd>
#include <string_view>

#include "gur/fast/budget.hpp"

namespace CLI {
class App;
}

namespace gur::cli {

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command add_validate(CLI::App& parent);
Command add_describe(CLI::App& parent);
Command add_eval(CLI::App& parent);
Command add_estimate(CLI::App& parent);
Command add_demo(CLI::App& parent);
Command add_slice(CLI::App& parent);
Command add_partition(CLI::App& parent);
Command add_plan(CLI::App& parent);
Command add_certify(CLI::App& parent);  // exact builds only (GUR_HAVE_EXACT)
Command add_execute(CLI::App& parent);  // builds with gur::sim only (GUR_HAVE_SIM)

/// gur eval's answer to one query text, written to `out` with `indent`;
/// returns the exit code (0; 2 for a bad query; 1 when `budget` ran out).
int eval_query_text(std::string_view text, int indent, std::ostream& out,
                    const gur::fast::Budget& budget = {});

}  // namespace gur::cli
