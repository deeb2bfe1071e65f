// The task file format gur-task/1: one test per validation class (path,
// code and message), the fixtures in tests/data/tasks, the example file, and
// the properties parse∘serialize = identity and "every invalid mutation is
// rejected with a path".
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <rapidcheck/catch.h>

#include "gur/io/json.hpp"
#include "gur/io/task_io.hpp"
#include "task_gen.hpp"

using namespace gur::io;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using gur::fast::Polygon;
using gur::fast::Severity;
using gur::fast::Task;
using gur::fast::Vec2;

namespace {

const std::string kData = std::string(GUR_TEST_DATA_DIR) + "/tasks/";

// The example task as a JSON document, to be edited by each test.
Json example() { return task_to_json(gur::fast::default_task()); }

TaskParse parse(const Json& doc) { return parse_task(doc.dump()); }

std::string list(const std::vector<Diagnostic>& ds) {
  std::string s;
  for (const Diagnostic& d : ds) s += "  [" + d.code + "] " + gur::fast::to_string(d) + "\n";
  return s;
}

std::vector<Diagnostic> with_code(const std::vector<Diagnostic>& ds, const std::string& code) {
  std::vector<Diagnostic> out;
  std::copy_if(ds.begin(), ds.end(), std::back_inserter(out),
               [&](const Diagnostic& d) { return d.code == code; });
  return out;
}

// The one finding of `code` in a failed parse.
Diagnostic rejected(const TaskParse& r, const std::string& code) {
  INFO("diagnostics:\n" << list(r.diagnostics));
  CHECK_FALSE(r.ok());
  const auto found = with_code(r.diagnostics, code);
  REQUIRE(found.size() == 1);
  CHECK(found[0].severity == Severity::error);
  return found[0];
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

bool same_bits(const Polygon& a, const Polygon& b) {
  if (a.size() != b.size() || a.eps.size() != b.eps.size() || a.eps_t.size() != b.eps_t.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!same_bits(a.vertices[i].x, b.vertices[i].x) ||
        !same_bits(a.vertices[i].y, b.vertices[i].y)) {
      return false;
    }
  }
  for (std::size_t i = 0; i < a.eps.size(); ++i) {
    if (!same_bits(a.eps[i], b.eps[i])) return false;
  }
  for (std::size_t i = 0; i < a.eps_t.size(); ++i) {
    if (!same_bits(a.eps_t[i], b.eps_t[i])) return false;
  }
  return true;
}

bool same_bits(const Task& a, const Task& b) {
  if (a.name != b.name || a.units != b.units || a.statics.size() != b.statics.size()) return false;
  if (!same_bits(a.moving, b.moving)) return false;
  for (std::size_t k = 0; k < a.statics.size(); ++k) {
    if (!same_bits(a.statics[k], b.statics[k])) return false;
  }
  return true;
}

// A document whose moving polygon is `vertices` (radii one number each).
Json with_moving(const std::vector<std::vector<double>>& vertices, double eps = 0.01,
                 double eps_t = 0.0) {
  Json doc = example();
  doc["moving"]["vertices"] = vertices;
  doc["moving"]["eps"] = eps;
  doc["moving"]["eps_t"] = eps_t;
  return doc;
}

}  // namespace

// --- reading files ----------------------------------------------------------

TEST_CASE("task file: examples/peg-in-hole.json is the built-in default task", "[task_io]") {
  const TaskParse r = read_task_file(std::string(GUR_EXAMPLES_DIR) + "/peg-in-hole.json");
  INFO(list(r.diagnostics));
  REQUIRE(r.ok());
  CHECK(r.diagnostics.empty());
  CHECK(*r.task == gur::fast::default_task());
}

TEST_CASE("task file: name and units are optional, with defaults \"\" and \"mm\"", "[task_io]") {
  const TaskParse r = read_task_file(kData + "minimal.json");
  INFO(list(r.diagnostics));
  REQUIRE(r.ok());
  CHECK(r.task->name.empty());
  CHECK(r.task->units == "mm");
  CHECK(r.task->moving.eps == std::vector<double>(3, 0.01));
  CHECK(r.task->statics.at(0).eps_t == std::vector<double>(4, 0.005));
}

TEST_CASE("task file: eps and eps_t may be given per vertex", "[task_io]") {
  const TaskParse r = read_task_file(kData + "per-vertex-radii.json");
  INFO(list(r.diagnostics));
  REQUIRE(r.ok());
  CHECK(r.task->units == "m");
  CHECK(r.task->moving.eps == std::vector<double>{0.00005, 0.00005, 0.0001, 0.0001});
  CHECK(r.task->moving.eps_t == std::vector<double>(4, 0.00001));
  CHECK(r.task->statics[0].eps_t == std::vector<double>{0.00001, 0.00001, 0.00002, 0.00002});
}

TEST_CASE("task file: static objects may touch along their boundaries", "[task_io]") {
  const TaskParse r = read_task_file(kData + "touching-blocks.json");
  INFO(list(r.diagnostics));
  REQUIRE(r.ok());
  CHECK(r.diagnostics.empty());
  CHECK(r.task->statics.size() == 3);
}

TEST_CASE("task file: warnings do not make the parse fail", "[task_io]") {
  const TaskParse r = read_task_file(kData + "short-edge-warning.json");
  INFO(list(r.diagnostics));
  REQUIRE(r.ok());
  REQUIRE(r.diagnostics.size() == 2);
  CHECK(r.diagnostics[0].code == "orientation_unbounded");
  CHECK(r.diagnostics[0].path == "moving.vertices[2]");
  CHECK(r.diagnostics[0].severity == Severity::warning);
  CHECK_THAT(r.diagnostics[0].message, StartsWith("edge 2 (vertex 2 -> vertex 3) has length "));
  CHECK(r.diagnostics[1].code == "collinear_vertex");
  CHECK(r.diagnostics[1].path == "moving.vertices[4]");
  CHECK(r.diagnostics[1].severity == Severity::warning);
}

TEST_CASE("task file: the example error message, exactly", "[task_io]") {
  const TaskParse r = read_task_file(kData + "bad-coordinate.json");
  REQUIRE(r.diagnostics.size() == 1);
  CHECK(gur::fast::to_string(r.diagnostics[0]) ==
        "static[0].vertices[3][1]: expected a finite number, got \"abc\"");
  CHECK(r.diagnostics[0].code == "wrong_type");
}

TEST_CASE("task file: every finding is reported, in document order", "[task_io]") {
  const TaskParse r = read_task_file(kData + "many-errors.json");
  INFO(list(r.diagnostics));
  CHECK_FALSE(r.ok());
  std::vector<std::pair<std::string, std::string>> got;
  for (const Diagnostic& d : r.diagnostics) got.emplace_back(d.path, d.code);
  const std::vector<std::pair<std::string, std::string>> want{
      {"units", "wrong_type"},
      {"moving.vertices", "self_intersection"},
      {"moving.eps", "negative_eps"},
      {"moving.eps_t", "eps_t_exceeds_eps"},
      {"static[0].vertices", "clockwise"},
      {"static[0].eps_t", "eps_t_exceeds_eps"},
      {"static[1].vertices", "too_few_vertices"},
      {"static[1].eps", "wrong_length"},
      {"static[1].colour", "unknown_key"},
  };
  CHECK(got == want);
}

TEST_CASE("task file: I/O failures have an empty path", "[task_io]") {
  const TaskParse missing = read_task_file(kData + "no-such-file.json");
  REQUIRE(missing.diagnostics.size() == 1);
  CHECK(missing.diagnostics[0].code == "io_error");
  CHECK(missing.diagnostics[0].path.empty());
  CHECK_THAT(missing.diagnostics[0].message, Contains("no-such-file.json"));
  const TaskParse dir = read_task_file(kData);
  REQUIRE(dir.diagnostics.size() == 1);
  CHECK(dir.diagnostics[0].code == "io_error");
  CHECK_THAT(dir.diagnostics[0].message, Contains("directory"));
}

TEST_CASE("task file: a file over 64 MiB is refused before it is read", "[task_io]") {
  const auto path = std::filesystem::temp_directory_path() /
                    ("gur-test-too-large-" + std::to_string(std::random_device{}()) + ".json");
  {
    std::ofstream f(path, std::ios::binary);
    f << "{}";
  }
  // Sparse: no disk space, no read (the size is checked first).
  std::filesystem::resize_file(path, kMaxFileBytes + 1);
  const TaskParse r = read_task_file(path.string());
  std::filesystem::remove(path);
  REQUIRE(r.diagnostics.size() == 1);
  CHECK(r.diagnostics[0].code == "file_too_large");
  CHECK(r.diagnostics[0].path.empty());
  CHECK_THAT(r.diagnostics[0].message,
             Contains("is 67108865 bytes; the limit is 67108864 (64 MiB)"));
  // The same limit for text handed over directly.
  const std::string big(kMaxFileBytes + 1, ' ');
  const TaskParse t = parse_task(big);
  REQUIRE(t.diagnostics.size() == 1);
  CHECK(t.diagnostics[0].code == "file_too_large");
}

// --- one test per validation class ---------------------------------------------

TEST_CASE("validation: malformed JSON gives line and column", "[task_io]") {
  const TaskParse r = parse_task("{\n  \"format\": \"gur-task/1\",\n   x}");
  const Diagnostic d = rejected(r, "syntax");
  CHECK(d.path.empty());
  CHECK_THAT(gur::fast::to_string(d), StartsWith("line 3, column 4: syntax error"));
  CHECK_THAT(parse_task("").diagnostics.at(0).message,
             StartsWith("line 1, column 1: syntax error"));
  CHECK_THAT(parse_task("[1, 2").diagnostics.at(0).message,
             StartsWith("line 1, column 6: syntax error"));
  // Trailing garbage and comments are errors too.
  CHECK(parse_task(example().dump() + " x").diagnostics.at(0).code == "syntax");
  CHECK(parse_task("// c\n" + example().dump()).diagnostics.at(0).code == "syntax");
}

TEST_CASE("validation: unknown keys, naming the allowed ones", "[task_io]") {
  Json doc = example();
  doc["colour"] = "red";
  const Diagnostic d = rejected(parse(doc), "unknown_key");
  CHECK(d.path == "colour");
  CHECK(d.message ==
        "unknown key \"colour\"; the keys allowed here are \"format\", \"name\", \"units\", "
        "\"moving\", \"static\"");
  Json poly = example();
  poly["static"][0]["eps t"] = 0.01;
  const Diagnostic p = rejected(parse(poly), "unknown_key");
  CHECK(p.path == "static[0][\"eps t\"]");
  CHECK_THAT(p.message, Contains("\"vertices\", \"eps\", \"eps_t\""));
}

TEST_CASE("validation: missing keys", "[task_io]") {
  for (const char* key : {"format", "moving", "static"}) {
    Json doc = example();
    doc.erase(key);
    const Diagnostic d = rejected(parse(doc), "missing_key");
    CHECK(d.path == key);
    CHECK(d.message == std::string("missing required key \"") + key + "\"");
  }
  for (const char* key : {"vertices", "eps", "eps_t"}) {
    Json doc = example();
    doc["moving"].erase(key);
    const Diagnostic d = rejected(parse(doc), "missing_key");
    CHECK(d.path == std::string("moving.") + key);
  }
}

TEST_CASE("validation: duplicate keys are refused (nlohmann would keep the last)", "[task_io]") {
  std::string text = example().dump();
  const std::string from = "\"eps\":0.05,";
  text.replace(text.find(from), from.size(), from + "\"eps\":0.07,");
  const Diagnostic d = rejected(parse_task(text), "duplicate_key");
  CHECK(d.path == "moving.eps");
  CHECK(d.message == "duplicate key \"eps\": a key may appear only once in an object");
}

TEST_CASE("validation: wrong types", "[task_io]") {
  auto first = [](Json doc) { return rejected(parse(doc), "wrong_type"); };
  Json doc = example();
  doc["static"][0]["vertices"][3][1] = "abc";
  CHECK(gur::fast::to_string(first(doc)) ==
        "static[0].vertices[3][1]: expected a finite number, got \"abc\"");
  doc = example();
  doc["name"] = 3;
  CHECK(gur::fast::to_string(first(doc)) == "name: expected a string, got 3");
  doc = example();
  doc["moving"]["vertices"] = "square";
  CHECK(gur::fast::to_string(first(doc)) ==
        "moving.vertices: expected an array of [x, y] pairs, got \"square\"");
  doc = example();
  doc["moving"]["vertices"][1] = {{"x", 1}, {"y", 2}};
  CHECK(gur::fast::to_string(first(doc)) ==
        "moving.vertices[1]: expected a pair [x, y], got {...} (object with 2 keys)");
  doc = example();
  doc["moving"]["eps"] = true;
  CHECK(gur::fast::to_string(first(doc)) ==
        "moving.eps: expected a number or an array of numbers (one per vertex), got true");
  doc = example();
  doc["static"] = Json::object();
  CHECK(gur::fast::to_string(first(doc)) ==
        "static: expected an array of static objects, got {} (an empty object)");
  doc = example();
  doc["static"][0] = 7;
  CHECK(gur::fast::to_string(first(doc)) ==
        "static[0]: expected an object with \"vertices\", \"eps\" and \"eps_t\", got 7");
  doc = example();
  doc["format"] = 1;
  CHECK(gur::fast::to_string(first(doc)) == "format: expected the string \"gur-task/1\", got 1");
  const TaskParse root = parse_task("[1, 2]");
  REQUIRE(root.diagnostics.size() == 1);
  CHECK(gur::fast::to_string(root.diagnostics[0]) ==
        "expected an object (a gur-task/1 document), got [...] (array of 2)");
}

TEST_CASE("validation: bad_format names what was found", "[task_io]") {
  Json doc = example();
  doc["format"] = "gur-task/2";
  const Diagnostic d = rejected(parse(doc), "bad_format");
  CHECK(d.path == "format");
  CHECK_THAT(d.message, StartsWith("expected \"gur-task/1\", got \"gur-task/2\""));
}

TEST_CASE("validation: non-finite numbers (1e999 overflows a double)", "[task_io]") {
  std::string text = example().dump();
  // 1e999 as a coordinate, -1e999 as eps_t; both reported, and the rest of
  // the document is still checked (the unknown key below).
  text.replace(text.find("[5.0,0.0]"), 9, "[1e999,0]");
  text.replace(text.find("\"eps_t\":0.01"), 12, "\"eps_t\":-1e999");
  text.insert(text.size() - 1, ",\"extra\":1");
  const TaskParse r = parse_task(text);
  INFO(list(r.diagnostics));
  CHECK_FALSE(r.ok());
  REQUIRE(r.diagnostics.size() == 3);
  CHECK(gur::fast::to_string(r.diagnostics[0]) ==
        "moving.vertices[1][0]: expected a finite number, got 1e999, which overflows a double");
  CHECK(r.diagnostics[0].code == "non_finite");
  CHECK(r.diagnostics[1].path == "moving.eps_t");
  CHECK(r.diagnostics[1].code == "non_finite");
  CHECK_THAT(r.diagnostics[1].message, Contains("-1e999"));
  CHECK(r.diagnostics[2].code == "unknown_key");
  // A huge integer literal overflows too; an underflowing one reads as 0.
  std::string big = example().dump();
  big.replace(big.find("[5.0,0.0]"), 9, "[5.0," + std::string(400, '9') + "]");
  CHECK(rejected(parse_task(big), "non_finite").path == "moving.vertices[1][1]");
  std::string tiny = example().dump();
  tiny.replace(tiny.find("[5.0,0.0]"), 9, "[5.0,1e-999]");
  const TaskParse t = parse_task(tiny);
  REQUIRE(t.ok());
  CHECK(t.task->moving.vertices[1].y == 0.0);
}

TEST_CASE("validation: too_few_vertices", "[task_io]") {
  const Diagnostic d = rejected(parse(with_moving({{0, 0}, {1, 0}})), "too_few_vertices");
  CHECK(gur::fast::to_string(d) == "moving.vertices: a polygon needs at least 3 vertices, got 2");
}

TEST_CASE("validation: repeated consecutive vertices", "[task_io]") {
  const Diagnostic d =
      rejected(parse(with_moving({{0, 0}, {1, 0}, {1, 0}, {0, 1}})), "duplicate_vertex");
  CHECK(gur::fast::to_string(d) ==
        "moving.vertices[2]: vertex 2 repeats vertex 1 (1, 0); remove it");
  const Diagnostic closed =
      rejected(parse(with_moving({{0, 0}, {1, 0}, {0, 1}, {0, 0}})), "duplicate_vertex");
  CHECK(closed.path == "moving.vertices[3]");
}

TEST_CASE("validation: self-intersecting polygons say which edges, and where", "[task_io]") {
  const Diagnostic d =
      rejected(parse(with_moving({{0, 0}, {2, 2}, {2, 0}, {0, 2}})), "self_intersection");
  CHECK(gur::fast::to_string(d) ==
        "moving.vertices: the polygon is not simple: edge 0 (vertex 0 -> vertex 1) and edge 2 "
        "(vertex 2 -> vertex 3) cross at about (1, 1)");
}

TEST_CASE("validation: clockwise order says to reverse it", "[task_io]") {
  const Diagnostic d = rejected(parse(with_moving({{0, 0}, {0, 1}, {1, 1}, {1, 0}})), "clockwise");
  CHECK(d.path == "moving.vertices");
  CHECK_THAT(d.message, Contains("reverse the order of the vertices"));
}

TEST_CASE("validation: negative eps and eps_t", "[task_io]") {
  const Diagnostic d =
      rejected(parse(with_moving({{0, 0}, {1, 0}, {0, 1}}, -0.01, -0.02)), "negative_eps");
  CHECK(gur::fast::to_string(d) ==
        "moving.eps: eps = -0.01 is negative; an uncertainty radius must be >= 0");
  Json doc = example();
  doc["static"][0]["eps_t"] = {0.01, 0.01, -0.01, 0.01, 0.01, 0.01, 0.01, 0.01};
  const Diagnostic t = rejected(parse(doc), "negative_eps_t");
  CHECK(t.path == "static[0].eps_t[2]");
  CHECK(t.message == "eps_t[2] = -0.01 is negative; a manufacturing tolerance must be >= 0");
}

TEST_CASE("validation: eps_t greater than eps", "[task_io]") {
  Json doc = example();
  doc["moving"]["eps_t"] = 0.06;
  const Diagnostic d = rejected(parse(doc), "eps_t_exceeds_eps");
  CHECK(gur::fast::to_string(d) ==
        "moving.eps_t: eps_t = 0.06 exceeds eps = 0.05 (a manufacturing tolerance cannot exceed "
        "the uncertainty radius)");
  doc = example();
  doc["moving"]["eps"] = {0.05, 0.05, 0.005, 0.05};
  const Diagnostic v = rejected(parse(doc), "eps_t_exceeds_eps");
  CHECK(v.path == "moving.eps_t");
  CHECK_THAT(v.message, Contains("eps_t = 0.01 exceeds eps[2] = 0.005 (vertex 2)"));
}

TEST_CASE("validation: an edge not longer than 2 eps is flagged orientation_unbounded",
          "[task_io]") {
  const TaskParse r = parse(with_moving({{0, 0}, {0.1, 0}, {0, 1}}, 0.05));
  INFO(list(r.diagnostics));
  REQUIRE(r.ok());  // a warning: the on-line path handles such edges
  const auto w = with_code(r.diagnostics, "orientation_unbounded");
  REQUIRE(w.size() == 1);
  CHECK(w[0].severity == Severity::warning);
  CHECK(w[0].path == "moving.vertices[0]");
  CHECK_THAT(gur::fast::to_string(w[0]),
             StartsWith("warning: moving.vertices[0]: edge 0 (vertex 0 -> vertex 1) has length "
                        "0.1, not longer than 2·eps = 0.1"));
}

TEST_CASE("validation: a straight-angle vertex is a collinear_vertex warning", "[task_io]") {
  const TaskParse r = parse(with_moving({{0, 0}, {1, 0}, {2, 0}, {1, 1}}));
  REQUIRE(r.ok());
  const auto w = with_code(r.diagnostics, "collinear_vertex");
  REQUIRE(w.size() == 1);
  CHECK(w[0].path == "moving.vertices[1]");
}

TEST_CASE("validation: arrays of the wrong length", "[task_io]") {
  Json doc = example();
  doc["moving"]["vertices"][2] = {5, 40, 0};
  const Diagnostic d = rejected(parse(doc), "wrong_length");
  CHECK(gur::fast::to_string(d) == "moving.vertices[2]: expected a pair [x, y], got an array of 3");
  doc = example();
  doc["static"][0]["eps"] = {0.05, 0.05, 0.05};
  const Diagnostic e = rejected(parse(doc), "wrong_length");
  CHECK(gur::fast::to_string(e) == "static[0].eps: has 3 entries, expected 8 (one per vertex)");
}

TEST_CASE("validation: static must be a non-empty array", "[task_io]") {
  Json doc = example();
  doc["static"] = Json::array();
  const Diagnostic d = rejected(parse(doc), "no_static_objects");
  CHECK(d.path == "static");
}

TEST_CASE("validation: overlapping static objects", "[task_io]") {
  Json doc = example();
  doc["static"].push_back(doc["static"][0]);
  doc["static"][1]["vertices"] = {{-40, -10}, {-20, -10}, {-20, 10}, {-40, 10}};
  const Diagnostic d = rejected(parse(doc), "objects_overlap");
  CHECK(d.path == "static[1]");
  CHECK_THAT(d.message, StartsWith("overlaps static[0]: its edge"));
}

TEST_CASE("validation: an undecidable predicate is its own error", "[task_io]") {
  const Diagnostic d = rejected(parse(with_moving({{1e-200, 1e-200}, {1, 1}, {2, 2}, {0, 3}})),
                                "predicate_uncertain");
  CHECK_THAT(d.path, StartsWith("moving.vertices"));
}

TEST_CASE("validation: more than 100 000 vertices are refused while parsing", "[task_io]") {
  // 100 001 vertices in the moving polygon: refused at the 100 001st, before
  // the array is finished.
  std::string text = R"({"format":"gur-task/1","moving":{"vertices":[)";
  for (std::size_t i = 0; i <= gur::fast::kMaxTotalVertices; ++i) {
    if (i > 0) text += ',';
    text += "[0,0]";
  }
  text += R"(],"eps":0,"eps_t":0},"static":[]})";
  const TaskParse r = parse_task(text);
  REQUIRE(r.diagnostics.size() == 1);
  CHECK(r.diagnostics[0].code == "too_many_vertices");
  CHECK(r.diagnostics[0].path == "moving.vertices");
  CHECK_THAT(r.diagnostics[0].message, Contains("more than 100000 vertices"));
}

TEST_CASE("validation: absurd documents (depth, number of values)", "[task_io]") {
  const std::string deep =
      R"({"format":"gur-task/1","x":)" + std::string(100, '[') + std::string(100, ']') + "}";
  const TaskParse d = parse_task(deep);
  REQUIRE(d.diagnostics.size() == 1);
  CHECK(d.diagnostics[0].code == "too_deep");
  CHECK_THAT(d.diagnostics[0].path, StartsWith("x[0][0]"));
  std::string many = R"({"junk":[)";
  for (std::size_t i = 0; i <= kMaxJsonValues; ++i) many += i == 0 ? "0" : ",0";
  many += "]}";
  const TaskParse m = parse_task(many);
  REQUIRE(m.diagnostics.size() == 1);
  CHECK(m.diagnostics[0].code == "too_large");
}

// --- writing ----------------------------------------------------------------

TEST_CASE("serialize_task: eps as one number when uniform, numbers that read back", "[task_io]") {
  Task t = gur::fast::default_task();
  const std::string text = serialize_task(t);
  CHECK_THAT(text, Contains("\"eps\": 0.05"));
  CHECK_THAT(text, Contains("\"vertices\": [[-5.0, 0.0], [5.0, 0.0], [5.0, 40.0], [-5.0, 40.0]]"));
  CHECK(parse_task(text).task == t);
  t.moving.eps[1] = 0.1;
  t.moving.vertices[2].x = 0.1 + 0.2;  // 0.30000000000000004
  const std::string per_vertex = serialize_task(t, -1);
  CHECK_THAT(per_vertex, Contains("\"eps\":[0.05,0.1,0.05,0.05]"));
  CHECK_THAT(per_vertex, Contains("0.30000000000000004"));
  CHECK(per_vertex.find('\n') == std::string::npos);
  const TaskParse back = parse_task(per_vertex);
  REQUIRE(back.ok());
  CHECK(same_bits(*back.task, t));
}

// --- properties -------------------------------------------------------------

namespace {

struct Mutation {
  std::string what;
  Json doc;
  std::string code;
  std::string path;
  std::string message;  // exact message, when the mutation fixes it
};

std::vector<Vec2> vertices_of(const Json& poly) {
  std::vector<Vec2> v;
  for (const Json& p : poly["vertices"]) v.push_back({p[0].get<double>(), p[1].get<double>()});
  return v;
}

// One invalid change to a valid document, with the finding it must cause.
rc::Gen<Mutation> mutation(const Task& task) {
  return rc::gen::exec([task] {
    Mutation m;
    m.doc = task_to_json(task);
    const std::size_t k = *rc::gen::inRange<std::size_t>(0, task.statics.size() + 1);
    const std::string pp = k == 0 ? "moving" : "static[" + std::to_string(k - 1) + "]";
    Json& poly = k == 0 ? m.doc["moving"] : m.doc["static"][k - 1];
    const std::size_t n = poly["vertices"].size();
    const std::size_t i = *rc::gen::inRange<std::size_t>(0, n);
    const std::string vp = pp + ".vertices";
    auto reverse = [&] {
      m.what = "vertex order reversed";
      std::reverse(poly["vertices"].begin(), poly["vertices"].end());
      for (const char* r : {"eps", "eps_t"}) {
        if (poly[r].is_array()) std::reverse(poly[r].begin(), poly[r].end());
      }
      m.code = "clockwise";
      m.path = vp;
    };
    switch (*rc::gen::resize(100, rc::gen::inRange(0, 17))) {
      case 0: {
        const std::size_t c = *rc::gen::inRange<std::size_t>(0, 2);
        const std::string s = *rc::gen::element<std::string>("abc", "1.5", "", "0x10");
        m.what = "a coordinate replaced by a string";
        poly["vertices"][i][c] = s;
        m.code = "wrong_type";
        m.path = vp + "[" + std::to_string(i) + "][" + std::to_string(c) + "]";
        m.message = "expected a finite number, got " + Json(s).dump();
        break;
      }
      case 1: {
        const bool root = *rc::gen::arbitrary<bool>();
        const std::string key = root ? *rc::gen::element<std::string>("format", "moving", "static")
                                     : *rc::gen::element<std::string>("vertices", "eps", "eps_t");
        m.what = "required key " + key + " removed";
        (root ? m.doc : poly).erase(key);
        m.code = "missing_key";
        m.path = root ? key : pp + "." + key;
        break;
      }
      case 2: {
        const bool root = *rc::gen::arbitrary<bool>();
        m.what = "unknown key added";
        (root ? m.doc : poly)["extra"] = 1;
        m.code = "unknown_key";
        m.path = root ? "extra" : pp + ".extra";
        break;
      }
      case 3:
        reverse();
        break;
      case 4: {
        m.what = "a vertex duplicated";
        Json& vs = poly["vertices"];
        vs.insert(vs.begin() + static_cast<std::ptrdiff_t>(i), vs[i]);
        for (const char* r : {"eps", "eps_t"}) {
          if (poly[r].is_array()) {
            poly[r].insert(poly[r].begin() + static_cast<std::ptrdiff_t>(i), poly[r][i]);
          }
        }
        m.code = "duplicate_vertex";
        m.path = vp + "[" + std::to_string(i + 1) + "]";
        break;
      }
      case 5:
        m.what = "eps negative";
        m.code = "negative_eps";
        if (poly["eps"].is_array()) {
          poly["eps"][i] = -poly["eps"][i].get<double>() - 0.5;
          m.path = pp + ".eps[" + std::to_string(i) + "]";
        } else {
          poly["eps"] = -poly["eps"].get<double>() - 0.5;
          m.path = pp + ".eps";
        }
        break;
      case 6: {
        m.what = "eps_t > eps";
        m.code = "eps_t_exceeds_eps";
        double max_eps = 0.0;
        for (const Json& e : poly["eps"].is_array() ? poly["eps"] : Json::array({poly["eps"]})) {
          max_eps = std::max(max_eps, e.get<double>());
        }
        if (poly["eps_t"].is_array()) {
          poly["eps_t"][i] = 2.0 * max_eps + 1.0;
          m.path = pp + ".eps_t[" + std::to_string(i) + "]";
        } else {
          poly["eps_t"] = 2.0 * max_eps + 1.0;
          m.path = pp + ".eps_t";
        }
        break;
      }
      case 7:
        m.what = "vertex array cut to 2";
        poly["vertices"].erase(poly["vertices"].begin() + 2, poly["vertices"].end());
        m.code = "too_few_vertices";
        m.path = vp;
        break;
      case 8: {
        m.what = "eps array of the wrong length";
        const double e =
            poly["eps"].is_array() ? poly["eps"][0].get<double>() : poly["eps"].get<double>();
        const std::size_t len = *rc::gen::element(n - 1, n + 1, 2 * n);
        poly["eps"] = std::vector<double>(len, e);
        m.code = "wrong_length";
        m.path = pp + ".eps";
        break;
      }
      case 9: {
        // Two vertices swapped: a self-intersection where that makes one,
        // otherwise the reversal.
        const std::size_t j = *rc::gen::inRange<std::size_t>(0, n);
        std::vector<Vec2> v = vertices_of(poly);
        std::swap(v[i], v[j]);
        if (i != j && !gur::testing::simple_by_all_pairs(v)) {
          m.what = "vertices " + std::to_string(i) + " and " + std::to_string(j) + " swapped";
          std::swap(poly["vertices"][i], poly["vertices"][j]);
          m.code = "self_intersection";
          m.path = vp;
        } else {
          reverse();
        }
        break;
      }
      case 10:
        m.what = "a vertex with three coordinates";
        poly["vertices"][i].push_back(0.0);
        m.code = "wrong_length";
        m.path = vp + "[" + std::to_string(i) + "]";
        break;
      case 11:
        m.what = "vertices not an array";
        poly["vertices"] = *rc::gen::element<Json>(Json(3), Json("v"), Json::object(), Json());
        m.code = "wrong_type";
        m.path = vp;
        break;
      case 12:
        m.what = "another format";
        m.doc["format"] = *rc::gen::element<std::string>("gur-task/2", "", "GUR-TASK/1");
        m.code = "bad_format";
        m.path = "format";
        break;
      case 13:
        m.what = "no static objects";
        m.doc["static"] = Json::array();
        m.code = "no_static_objects";
        m.path = "static";
        break;
      case 14: {
        const std::size_t s = *rc::gen::inRange<std::size_t>(0, task.statics.size());
        m.what = "static[" + std::to_string(s) + "] repeated";
        m.doc["static"].push_back(m.doc["static"][s]);
        m.code = "objects_overlap";
        m.path = "static[" + std::to_string(task.statics.size()) + "]";
        break;
      }
      case 15: {
        m.what = "a coordinate replaced by a non-number";
        const std::size_t c = *rc::gen::inRange<std::size_t>(0, 2);
        poly["vertices"][i][c] =
            *rc::gen::element<Json>(Json(true), Json(), Json::array({1.0}), Json::object());
        m.code = "wrong_type";
        m.path = vp + "[" + std::to_string(i) + "][" + std::to_string(c) + "]";
        break;
      }
      default: {
        if (n < 4) {
          reverse();
          break;
        }
        // Vertex i+2 moved onto vertex i: two non-consecutive vertices meet.
        m.what =
            "vertex " + std::to_string((i + 2) % n) + " moved onto vertex " + std::to_string(i);
        poly["vertices"][(i + 2) % n] = poly["vertices"][i];
        m.code = "self_intersection";
        m.path = vp;
        break;
      }
    }
    return m;
  });
}

}  // namespace

TEST_CASE("task file: properties", "[task_io][property]") {
  rc::prop("parse(serialize(task)) == task for random valid tasks", [] {
    const Task t = *gur::testing::valid_task();
    const int indent = *rc::gen::element(-1, 0, 2, 4);
    const std::string text = serialize_task(t, indent);
    const TaskParse r = parse_task(text);
    RC_LOG() << text << "\n" << list(r.diagnostics);
    RC_ASSERT(r.ok());
    RC_ASSERT(*r.task == t);
    RC_ASSERT(same_bits(*r.task, t));
    RC_ASSERT(serialize_task(*r.task, indent) == text);
  });

  rc::prop("every invalid mutation of a valid task is rejected with a path", [] {
    const Task t = *gur::testing::valid_task();
    const Mutation m = *mutation(t);
    RC_TAG(m.code);
    const TaskParse r = parse(m.doc);
    RC_LOG() << m.what << ": expecting [" << m.code << "] at " << m.path << "\n"
             << m.doc.dump() << "\n"
             << list(r.diagnostics);
    RC_ASSERT(!r.ok());
    RC_ASSERT(!m.path.empty());
    const auto it =
        std::find_if(r.diagnostics.begin(), r.diagnostics.end(), [&](const Diagnostic& d) {
          return d.code == m.code && d.path == m.path && d.severity == Severity::error;
        });
    RC_ASSERT(it != r.diagnostics.end());
    if (!m.message.empty()) RC_ASSERT(it->message == m.message);
    for (const Diagnostic& d : r.diagnostics) {
      RC_ASSERT(!d.message.empty());
      RC_ASSERT(!d.code.empty());
      if (d.severity == Severity::error) RC_ASSERT(!d.path.empty());
    }
  });
}
