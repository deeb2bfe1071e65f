// gur validate FILE: check a task file; exit 0 when usable, 2 on errors.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "common.hpp"
#include "gur/fast/task.hpp"
#include "gur/io/task_io.hpp"
#include "task_report.hpp"

namespace gur::cli {

namespace {

struct ValidateOptions {
  std::string file;
  bool strict = false;
  bool json = false;
};

int run_validate(const ValidateOptions& o) {
  gur::io::TaskParse parsed;
  std::string source = o.file;
  if (o.file == "-") {
    source = "<stdin>";
    std::vector<gur::fast::Diagnostic> ds;
    if (const auto text = read_stdin(ds)) {
      parsed = gur::io::parse_task(*text);
    } else {
      parsed.diagnostics = std::move(ds);
    }
  } else {
    parsed = gur::io::read_task_file(o.file);
  }
  const bool valid = task_valid(parsed, o.strict);

  if (o.json) {
    std::cout << validate_json(parsed, source, o.strict).dump(2) << '\n';
  } else {
    print_diagnostics(valid ? std::cout : std::cerr, source, parsed.diagnostics);
    if (parsed.ok()) {
      const gur::fast::Task& t = *parsed.task;
      std::size_t vertices = t.moving.size();
      for (const auto& b : t.statics) vertices += b.size();
      (valid ? std::cout : std::cerr)
          << source << ": " << (valid ? "valid" : "invalid (--strict: warnings are errors)")
          << " (task \"" << t.name << "\": " << vertices << " vertices, " << t.statics.size()
          << " static object" << (t.statics.size() == 1 ? "" : "s") << ", "
          << gur::fast::enumerate_contacts(t).size() << " basic contacts)\n";
    } else {
      std::cerr << source << ": invalid\n";
    }
  }
  return valid ? kExitOk : kExitBadInput;
}

}  // namespace

Command add_validate(CLI::App& parent) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "validate",
      "Check a task file (gur-task/1). Exit 0 when it is usable, 2 with every error found.");
  cmd->add_option("FILE", o->file, "Task file to check, or - for standard input")->required();
  cmd->add_flag("--strict", o->strict, "Treat warnings (e.g. orientation_unbounded) as errors");
  add_json_flag(*cmd, o->json);
  return {cmd, [o] { return run_validate(*o); }};
}

}  // namespace gur::cli
