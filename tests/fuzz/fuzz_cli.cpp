// libFuzzer target over gur's command line and its text readers together
// (docs/limits.md): the option parser of every command, the gur eval query
// reader and answer, and the CSV observations reader.
//
// An input is an argument list and a text: the bytes before the first NUL
// are the arguments, one per line (at most 16); the bytes after it are the
// text. The arguments go through the gur program's own parser
// (cli/app.cpp's make_program and parse_program, with every option check);
// when they select `gur eval`, the text is answered as its query; in every
// case the text is also read as an observations CSV. What must hold, and
// aborts (a crash to libFuzzer) when it does not:
//   - the parser ends with an exit code in {0, 2} or selects a command;
//   - a query's exit code is 0 or 2, and an answer is valid JSON with no
//     NaN or infinity (nlohmann writes those as null; a literal "nan" or
//     "inf" in a number position would be a broken answer);
//   - an error answer has an "error" with a non-empty "code";
//   - the CSV reader returns rows, or errors that each name a line.
// Other commands are parsed but not run (they compute: slices, partitions,
// campaigns), so that executions stay fast.
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "app.hpp"
#include "commands.hpp"
#include "gur/io/query.hpp"
#include "gur/io/text.hpp"

namespace {

void fail(const char* what, std::string_view detail) {
  std::fprintf(stderr, "fuzz_cli: %s: %.*s\n", what, static_cast<int>(detail.size()),
               detail.data());
  std::abort();
}

void check_answer(const std::string& out, int code) {
  if (code != 0 && code != 2) fail("gur eval exit code not 0 or 2", out);
  const auto j = nlohmann::json::parse(out, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) fail("gur eval answer is not JSON", out);
  if (code == 2) {
    if (!j.contains("error") || !j["error"].contains("code") || !j["error"]["code"].is_string() ||
        j["error"]["code"].get<std::string>().empty()) {
      fail("an error answer without an error code", out);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = all.find('\0');
  const std::string_view args_text = all.substr(0, nul);
  const std::string_view text =
      nul == std::string_view::npos ? std::string_view{} : all.substr(nul + 1);
  std::vector<std::string> args{"gur"};
  std::size_t pos = 0;
  while (pos <= args_text.size() && args.size() <= 16 && !args_text.empty()) {
    const std::size_t nl = args_text.find('\n', pos);
    args.emplace_back(args_text.substr(pos, nl == std::string_view::npos ? nl : nl - pos));
    if (nl == std::string_view::npos) break;
    pos = nl + 1;
  }
  std::vector<const char*> argv;
  argv.reserve(args.size());
  for (const std::string& a : args) argv.push_back(a.c_str());

  gur::cli::Program p = gur::cli::make_program();
  // Help and usage messages go to standard output and error: keep the
  // fuzzer's output readable by closing them (libFuzzer: -close_fd_mask=3).
  const int code = gur::cli::parse_program(p, static_cast<int>(argv.size()), argv.data());
  if (code >= 0 && code != 0 && code != 2) fail("parser exit code not 0 or 2", args_text);
  if (code < 0) {
    CLI::App* eval = p.app->get_subcommand("eval");
    // Slice and partition queries compute exact C-space (seconds): only
    // estimate queries, and queries the envelope refuses, are answered.
    std::vector<gur::fast::Diagnostic> env_ds;
    const auto env = gur::io::parse_query(text, env_ds);
    const bool cheap = !env || env->kind == gur::io::QueryKind::estimate;
    if (eval->parsed() && cheap && text.size() <= 1 << 14) {
      std::ostringstream out;
      const int indent = eval->get_option("--indent")->as<int>();
      const int c = gur::cli::eval_query_text(text, indent, out);
      check_answer(out.str(), c);
    }
  }

  std::vector<gur::fast::Diagnostic> ds;
  const auto rows = gur::io::read_observations_csv(text, "fuzz", 1000, ds);
  if (!rows) {
    if (ds.empty()) fail("the CSV reader refused without a diagnostic", text);
    for (const auto& d : ds) {
      if (d.path.rfind("fuzz:", 0) != 0) fail("a CSV diagnostic without its line", d.path);
    }
  }
  return 0;
}
