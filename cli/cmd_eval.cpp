// gur eval: one JSON query on standard input, one JSON answer on standard
// output (docs/eval.md). Bad queries get {"error": {"path", "message",
// "code"}, "errors": [...]} and exit code 2.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <string>

#include "budget_option.hpp"
#include "commands.hpp"
#include "common.hpp"
#include "eval_exact.hpp"
#include "gur/io/query.hpp"
#include "options.hpp"

namespace gur::cli {

namespace {

/// The widest indentation of an answer. (nlohmann/json 3.11.2 grows its
/// indentation buffer only once, to 1024 spaces, whatever the nesting asks
/// for: a wider indent times the depth read past it.)
constexpr int kMaxIndent = 16;

struct EvalOptions {
  std::string input = "-";
  int indent = 2;
  double max_seconds = kNoMaxSeconds;
};

int answer(std::ostream& out, const gur::io::OrderedJson& j, int indent, int code) {
  out << j.dump(indent < 0 ? -1 : indent) << '\n';
  return code;
}

int run_eval(const EvalOptions& o) {
  std::vector<gur::fast::Diagnostic> ds;
  std::optional<std::string> text;
  if (o.input == "-") {
    text = read_stdin(ds);
  } else {
    text = read_file(o.input, ds);
  }
  if (!text) return answer(std::cout, gur::io::error_answer(ds), o.indent, kExitBadInput);
  CommandBudget cb("gur eval", o.max_seconds);
  cb.set_what(o.input == "-" ? "the query" : o.input);
  return eval_query_text(*text, o.indent, std::cout, cb.budget());
}

}  // namespace

int eval_query_text(std::string_view text, int indent, std::ostream& out,
                    const gur::fast::Budget& budget) {
  std::vector<gur::fast::Diagnostic> ds;
  auto env = gur::io::parse_query(text, ds);
  if (!env) return answer(out, gur::io::error_answer(ds), indent, kExitBadInput);

  switch (env->kind) {
    case gur::io::QueryKind::estimate: {
      const auto q = gur::io::estimate_query_from_json(env->body, env->task, ds, env->body_path);
      if (!q) return answer(out, gur::io::error_answer(ds), indent, kExitBadInput);
      const gur::io::OrderedJson a = gur::io::answer_estimate(env->task, *q);
      return answer(out, a, indent, a.contains("error") ? kExitBadInput : kExitOk);
    }
    case gur::io::QueryKind::slice:
    case gur::io::QueryKind::partition: {
      int code = kExitOk;
      const gur::io::OrderedJson a = answer_exact_query(*env, code, budget);
      return answer(out, a, indent, code);
    }
  }
  return kExitBadInput;
}

Command add_eval(CLI::App& parent) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "eval",
      "Answer one JSON query read from standard input with one JSON answer on standard output "
      "(docs/eval.md): {\"task\": {...}, \"estimate\": {\"contact\": {...}, \"observations\": "
      "[[x, y, phi], ...]}}. A bad query gets {\"error\": {\"path\", \"message\"}} and exit 2.");
  cmd->add_option("--input", o->input, "Read the query from this file instead of standard input")
      ->capture_default_str();
  cmd->add_option("--indent", o->indent,
                  "Indentation of the answer, at most " + std::to_string(kMaxIndent) +
                      " spaces; -1 for one line")
      ->check(int_within(-1, kMaxIndent))
      ->capture_default_str();
  add_max_seconds_option(*cmd, o->max_seconds);
  return {cmd, [o] { return run_eval(*o); }};
}

}  // namespace gur::cli
