#include "common.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "gur/io/task_io.hpp"

namespace gur::cli {

using gur::fast::Diagnostic;
using gur::fast::Severity;

std::optional<std::string> read_stdin(std::vector<Diagnostic>& out) {
  std::string text;
  char buf[1 << 16];
  while (std::cin.read(buf, sizeof buf) || std::cin.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(std::cin.gcount()));
    if (text.size() > gur::io::kMaxFileBytes) {
      out.push_back({Severity::error, "", "file_too_large",
                     "standard input is larger than 64 MiB; refusing to read it"});
      return std::nullopt;
    }
  }
  return text;
}

std::optional<std::string> read_file(const std::string& path, std::vector<Diagnostic>& out) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) {
    out.push_back({Severity::error, "", "io_error", path + ": " + ec.message()});
    return std::nullopt;
  }
  if (size > gur::io::kMaxFileBytes) {
    out.push_back(
        {Severity::error, "", "file_too_large",
         path + ": " + std::to_string(size) + " bytes is larger than 64 MiB; refusing to read it"});
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    out.push_back({Severity::error, "", "io_error", path + ": " + std::strerror(errno)});
    return std::nullopt;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return std::move(ss).str();
}

void print_diagnostics(std::ostream& os, std::string_view source, std::span<const Diagnostic> ds) {
  for (const Diagnostic& d : ds) os << source << ": " << gur::fast::to_string(d) << '\n';
}

std::optional<LoadedTask> load_task(const std::string& path, std::ostream& err, bool strict) {
  gur::io::TaskParse parsed;
  std::string source;
  if (path.empty()) {
    source = "<built-in peg-in-hole>";
    parsed = gur::io::parse_task(kDefaultTaskJson);
  } else if (path == "-") {
    source = "<stdin>";
    std::vector<Diagnostic> ds;
    const auto text = read_stdin(ds);
    if (!text) {
      print_diagnostics(err, source, ds);
      return std::nullopt;
    }
    parsed = gur::io::parse_task(*text);
  } else {
    source = path;
    parsed = gur::io::read_task_file(path);
  }
  print_diagnostics(err, source, parsed.diagnostics);
  if (!parsed.ok()) return std::nullopt;
  if (strict && !parsed.diagnostics.empty()) return std::nullopt;
  return LoadedTask{std::move(*parsed.task), std::move(source)};
}

void add_json_flag(CLI::App& cmd, bool& json) {
  cmd.add_flag("--json", json, "Write the result as JSON on standard output");
}

}  // namespace gur::cli
