// libFuzzer target for the task file parser (gur-task/1).
//
// Invariants checked on every input, beyond "does not crash" (ASan/UBSan in
// the fuzz preset turn memory and UB errors into crashes):
//  - every diagnostic has a code and a non-empty message, and its path and
//    message are valid UTF-8 (they end up in JSON output);
//  - parse_task succeeds exactly when there is no error;
//  - when it succeeds, parse(serialize(task)) gives the same task, bit for
//    bit, with the same warnings;
//  - the same text read as a contact or a configuration query (parse_json,
//    contact_from_json, config_from_json) returns a value exactly when it
//    reports no error.
// Any violation aborts with a message, which libFuzzer records as a crash.
#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "gur/io/json.hpp"
#include "gur/io/task_io.hpp"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail = "") {
  std::fprintf(stderr, "fuzz_task_parser: %s %s\n", what, detail.c_str());
  std::abort();
}

void check_diagnostics(const std::vector<gur::fast::Diagnostic>& ds) {
  for (const auto& d : ds) {
    if (d.code.empty()) fail("diagnostic without a code:", d.message);
    if (d.message.empty()) fail("diagnostic without a message:", d.code);
    if (gur::io::sanitize_utf8(d.message) != d.message) fail("message not UTF-8:", d.message);
    if (gur::io::sanitize_utf8(d.path) != d.path) fail("path not UTF-8:", d.path);
  }
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  }
  return true;
}

bool same_bits(const gur::fast::Polygon& a, const gur::fast::Polygon& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::bit_cast<std::uint64_t>(a.vertices[i].x) !=
            std::bit_cast<std::uint64_t>(b.vertices[i].x) ||
        std::bit_cast<std::uint64_t>(a.vertices[i].y) !=
            std::bit_cast<std::uint64_t>(b.vertices[i].y)) {
      return false;
    }
  }
  return same_bits(a.eps, b.eps) && same_bits(a.eps_t, b.eps_t);
}

bool same_bits(const gur::fast::Task& a, const gur::fast::Task& b) {
  if (a.name != b.name || a.units != b.units || a.statics.size() != b.statics.size()) return false;
  if (!same_bits(a.moving, b.moving)) return false;
  for (std::size_t k = 0; k < a.statics.size(); ++k) {
    if (!same_bits(a.statics[k], b.statics[k])) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);

  const gur::io::TaskParse r = gur::io::parse_task(text);
  check_diagnostics(r.diagnostics);
  if (r.ok() == gur::fast::has_errors(r.diagnostics)) fail("ok() disagrees with the errors");
  if (r.ok()) {
    if (gur::fast::has_errors(gur::fast::validate(*r.task))) fail("accepted an invalid task");
    const std::string out = gur::io::serialize_task(*r.task);
    const gur::io::TaskParse back = gur::io::parse_task(out);
    if (!back.ok()) fail("serialized task does not parse:", out);
    if (!(*back.task == *r.task) || !same_bits(*back.task, *r.task)) {
      fail("parse(serialize(task)) != task:", out);
    }
    if (back.diagnostics != r.diagnostics) fail("round trip changed the warnings:", out);
  }

  // The same text as a query holding a contact and a configuration.
  std::vector<gur::fast::Diagnostic> ds;
  const std::optional<gur::io::Json> doc = gur::io::parse_json(text, ds, "query");
  check_diagnostics(ds);
  if (doc && doc->is_object()) {
    static const gur::fast::Task kTask = gur::fast::default_task();
    if (const auto it = doc->find("contact"); it != doc->end()) {
      std::vector<gur::fast::Diagnostic> cd;
      const auto c = gur::io::contact_from_json(*it, kTask, cd, "query.contact");
      check_diagnostics(cd);
      if (c.has_value() == gur::fast::has_errors(cd)) fail("contact result disagrees");
      if (c && !gur::fast::in_range(kTask, *c)) fail("contact out of range accepted");
    }
    if (const auto it = doc->find("config"); it != doc->end()) {
      std::vector<gur::fast::Diagnostic> cd;
      const auto c = gur::io::config_from_json(*it, cd, "query.config");
      check_diagnostics(cd);
      if (c.has_value() == gur::fast::has_errors(cd)) fail("config result disagrees");
    }
  }
  return 0;
}
