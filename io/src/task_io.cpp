// Reading and writing gur-task/1 documents (docs/task-format.md).
#include "gur/io/task_io.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <utility>

#include "file_text.hpp"
#include "gur/io/json.hpp"

namespace gur::io {

using gur::fast::Polygon;
using gur::fast::Severity;
using gur::fast::Task;

TaskParse parse_task(std::string_view json_text) {
  TaskParse result;
  std::vector<Diagnostic> parse;
  JsonLimits limits;
  limits.task_vertices = true;
  const std::optional<Json> doc = parse_json(json_text, parse, "", limits);
  if (!doc) {
    result.diagnostics = std::move(parse);
    gur::fast::sort_by_path(result.diagnostics);
    return result;
  }
  std::vector<Diagnostic> read;
  std::optional<Task> task = task_from_json(*doc, read, "");
  // Overflowing numbers were read as null: what the reader says about those
  // nulls repeats the parser's finding.
  std::vector<Diagnostic> all = std::move(parse);
  std::vector<Diagnostic> rest = drop_repeats(std::move(read), all);
  all.insert(all.end(), std::make_move_iterator(rest.begin()), std::make_move_iterator(rest.end()));
  gur::fast::sort_by_path(all);
  if (task && !gur::fast::has_errors(all)) result.task = std::move(task);
  result.diagnostics = std::move(all);
  return result;
}

namespace detail {

namespace {

void io_failure(std::vector<Diagnostic>& out, const std::string& message) {
  out.push_back({Severity::error, "", "io_error", sanitize_utf8(message)});
}

void too_large(std::vector<Diagnostic>& out, const std::string& path, std::uintmax_t bytes,
               bool at_least) {
  out.push_back({Severity::error, "", "file_too_large",
                 sanitize_utf8(path) + " is " + (at_least ? "more than " : "") +
                     std::to_string(bytes) + " bytes; the limit is " +
                     std::to_string(kMaxFileBytes) + " (64 MiB)"});
}

struct FileCloser {
  void operator()(std::FILE* f) const noexcept { std::fclose(f); }
};

}  // namespace

std::optional<std::string> read_file_text(const std::string& path, std::vector<Diagnostic>& out) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) {
    io_failure(out,
               "cannot read " + path + ": " + (ec ? ec.message() : std::string("no such file")));
    return std::nullopt;
  }
  if (fs::is_directory(st)) {
    io_failure(out, "cannot read " + path + ": it is a directory");
    return std::nullopt;
  }
  if (fs::is_regular_file(st)) {
    const std::uintmax_t size = fs::file_size(path, ec);
    if (!ec && size > kMaxFileBytes) {
      too_large(out, path, size, false);
      return std::nullopt;
    }
  }
  errno = 0;
  const std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f) {
    io_failure(
        out, "cannot read " + path + ": " + (errno != 0 ? std::strerror(errno) : "cannot open it"));
    return std::nullopt;
  }
  // Read at most one byte more than the limit, whatever the file claims
  // (pipes and special files have no size).
  std::string text;
  char buf[1 << 16];
  while (true) {
    const std::size_t got = std::fread(buf, 1, sizeof buf, f.get());
    text.append(buf, got);
    if (text.size() > kMaxFileBytes) {
      too_large(out, path, kMaxFileBytes, true);
      return std::nullopt;
    }
    if (got < sizeof buf) break;
  }
  if (std::ferror(f.get())) {
    io_failure(out, "cannot read " + path + ": read error");
    return std::nullopt;
  }
  return text;
}

}  // namespace detail

TaskParse read_task_file(const std::string& path) {
  TaskParse r;
  const std::optional<std::string> text = detail::read_file_text(path, r.diagnostics);
  if (!text) return r;
  return parse_task(*text);
}

namespace {

// Numbers as nlohmann/json writes them: the shortest decimal that reads back
// to the same double ("0.1", "5.0", "1e+20", "-0.0").
std::string number(double v) { return Json(v).dump(); }

std::string string(const std::string& s) {
  return Json(s).dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string radii(const std::vector<double>& r, bool scalar, std::string_view sep) {
  if (scalar) return number(r[0]);
  std::string s = "[";
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (i > 0) s += sep;
    s += number(r[i]);
  }
  return s + "]";
}

class Writer {
 public:
  explicit Writer(int indent) : indent_(indent) {}

  void newline(int level) {
    if (indent_ < 0) return;
    out_ += '\n';
    out_.append(static_cast<std::size_t>(level) * static_cast<std::size_t>(indent_), ' ');
  }
  void raw(std::string_view s) { out_ += s; }
  void member(int level, std::string_view key, const std::string& value, bool last) {
    newline(level);
    out_ += '"';
    out_ += key;
    out_ += indent_ < 0 ? "\":" : "\": ";
    out_ += value;
    if (!last) out_ += ',';
  }
  std::string sep() const { return indent_ < 0 ? "," : ", "; }

  // A polygon object at nesting `level`; vertices on one line.
  void polygon(int level, const Polygon& p) {
    const gur::fast::RadiiForm form = gur::fast::radii_form(p);
    std::string vs = "[";
    for (std::size_t i = 0; i < p.vertices.size(); ++i) {
      if (i > 0) vs += sep();
      // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on a chain of +.
      vs += '[';
      vs += number(p.vertices[i].x);
      vs += sep();
      vs += number(p.vertices[i].y);
      vs += ']';
    }
    vs += "]";
    raw("{");
    member(level + 1, "vertices", vs, false);
    member(level + 1, "eps", radii(p.eps, form.eps_scalar, sep()), false);
    member(level + 1, "eps_t", radii(p.eps_t, form.eps_t_scalar, sep()), true);
    newline(level);
    raw("}");
  }

  std::string take() { return std::move(out_); }

 private:
  int indent_;
  std::string out_;
};

}  // namespace

std::string serialize_task(const Task& task, int indent) {
  Writer w(indent);
  w.raw("{");
  w.member(1, "format", "\"gur-task/1\"", false);
  w.member(1, "name", string(task.name), false);
  w.member(1, "units", string(task.units), false);
  w.newline(1);
  w.raw(indent < 0 ? "\"moving\":" : "\"moving\": ");
  w.polygon(1, task.moving);
  w.raw(",");
  w.newline(1);
  w.raw(indent < 0 ? "\"static\":[" : "\"static\": [");
  for (std::size_t k = 0; k < task.statics.size(); ++k) {
    if (k > 0) w.raw(",");
    w.newline(2);
    w.polygon(2, task.statics[k]);
  }
  if (!task.statics.empty()) w.newline(1);
  w.raw("]");
  w.newline(0);
  w.raw("}");
  std::string s = w.take();
  if (indent >= 0) s += '\n';
  return s;
}

}  // namespace gur::io
