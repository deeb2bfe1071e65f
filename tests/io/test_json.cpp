// JSON-level pieces of the format: contacts, configurations, parse_json
// with a base path, value descriptions and UTF-8 sanitizing.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "gur/io/json.hpp"

using namespace gur::io;
using Catch::Matchers::Contains;
using gur::fast::Config;
using gur::fast::Contact;
using gur::fast::ContactType;
using gur::fast::Diagnostic;

namespace {

const gur::fast::Task kTask = gur::fast::default_task();  // A: 4 vertices, B0: 8

std::vector<Diagnostic> contact_errors(const Json& j) {
  std::vector<Diagnostic> out;
  CHECK_FALSE(contact_from_json(j, kTask, out, "contacts[1]").has_value());
  return out;
}

}  // namespace

TEST_CASE("contacts: both types read and write, and round-trip", "[json]") {
  std::vector<Diagnostic> out;
  const auto b = contact_from_json(Json::parse(R"({"type": "B", "vertex": 3, "object": 0,
                                                   "edge": 7})"),
                                   kTask, out, "c");
  REQUIRE(b.has_value());
  CHECK(*b == Contact{ContactType::B, 3, 7, 0});
  const auto a = contact_from_json(Json::parse(R"({"type": "A", "edge": 2, "object": 0,
                                                   "vertex": 5})"),
                                   kTask, out, "c");
  REQUIRE(a.has_value());
  CHECK(*a == Contact{ContactType::A, 5, 2, 0});
  CHECK(out.empty());
  for (const Contact& c : gur::fast::enumerate_contacts(kTask)) {
    const auto back = contact_from_json(contact_to_json(c), kTask, out, "c");
    REQUIRE(back.has_value());
    CHECK(*back == c);
  }
  CHECK(contact_to_json(Contact{ContactType::B, 3, 7, 0}) ==
        Json::parse(R"({"type": "B", "vertex": 3, "object": 0, "edge": 7})"));
}

TEST_CASE("contacts: indices are non-negative integers", "[json]") {
  for (const char* bad : {"1.5", "-1", "\"2\"", "true", "null", "2.0"}) {
    Json j = Json::parse(R"({"type": "B", "vertex": 0, "object": 0, "edge": 1})");
    j["vertex"] = Json::parse(bad);
    const auto ds = contact_errors(j);
    REQUIRE(ds.size() == 1);
    CHECK(ds[0].code == "wrong_type");
    CHECK(ds[0].path == "contacts[1].vertex");
    CHECK(ds[0].message == std::string("expected a non-negative integer, got ") + bad);
  }
}

TEST_CASE("contacts: indices out of range name the valid range", "[json]") {
  auto one = [](const char* text) {
    const auto ds = contact_errors(Json::parse(text));
    REQUIRE(ds.size() == 1);
    CHECK(ds[0].code == "index_out_of_range");
    return ds[0];
  };
  const Diagnostic v = one(R"({"type": "B", "vertex": 4, "object": 0, "edge": 0})");
  CHECK(gur::fast::to_string(v) ==
        "contacts[1].vertex: vertex 4 of A does not exist: A has 4 vertices (valid range 0..3)");
  const Diagnostic e = one(R"({"type": "B", "vertex": 0, "object": 0, "edge": 8})");
  CHECK(gur::fast::to_string(e) ==
        "contacts[1].edge: edge 8 of static[0] does not exist: it has 8 edges (valid range "
        "0..7)");
  const Diagnostic o = one(R"({"type": "A", "edge": 0, "object": 1, "vertex": 0})");
  CHECK(gur::fast::to_string(o) ==
        "contacts[1].object: static object 1 does not exist: the task has 1 (valid range 0..0)");
  const Diagnostic ae = one(R"({"type": "A", "edge": 4, "object": 0, "vertex": 0})");
  CHECK(ae.path == "contacts[1].edge");
  CHECK_THAT(ae.message, Contains("A has 4 edges (valid range 0..3)"));
  const Diagnostic huge = one(R"({"type": "A", "edge": 0, "object": 0, "vertex": 99999999999})");
  CHECK(huge.path == "contacts[1].vertex");
}

TEST_CASE("contacts: type, unknown and missing keys", "[json]") {
  auto ds = contact_errors(Json::parse(R"({"type": "C", "vertex": 0, "object": 0, "edge": 0})"));
  REQUIRE(ds.size() == 1);
  CHECK(ds[0].code == "bad_contact_type");
  CHECK(ds[0].path == "contacts[1].type");
  CHECK_THAT(ds[0].message, Contains("got \"C\""));
  ds = contact_errors(Json::parse(R"({"type": "B", "vertex": 0, "object": 0, "side": 0})"));
  REQUIRE(ds.size() == 2);
  CHECK(ds[0].code == "unknown_key");
  CHECK(ds[0].path == "contacts[1].side");
  CHECK(ds[1].code == "missing_key");
  CHECK(ds[1].path == "contacts[1].edge");
  ds = contact_errors(Json::array({1, 2}));
  REQUIRE(ds.size() == 1);
  CHECK(ds[0].code == "wrong_type");
  CHECK(ds[0].path == "contacts[1]");
}

TEST_CASE("configurations: [x, y, phi] of finite numbers", "[json]") {
  std::vector<Diagnostic> out;
  const auto c = config_from_json(Json::parse("[1, -2.5, 0.25]"), out, "q.config");
  REQUIRE(c.has_value());
  CHECK(*c == Config{1, -2.5, 0.25});
  CHECK(config_from_json(config_to_json(*c), out, "q").value() == *c);
  CHECK(out.empty());
  CHECK_FALSE(config_from_json(Json::parse("[1, 2]"), out, "q.config"));
  REQUIRE(out.size() == 1);
  CHECK(gur::fast::to_string(out[0]) ==
        "q.config: expected a configuration [x, y, phi] (3 numbers), got an array of 2");
  CHECK(out[0].code == "wrong_length");
  out.clear();
  CHECK_FALSE(config_from_json(Json::parse(R"([1, "a", null])"), out, "q.config"));
  REQUIRE(out.size() == 2);
  CHECK(gur::fast::to_string(out[0]) == "q.config[1]: expected a finite number, got \"a\"");
  CHECK(out[1].path == "q.config[2]");
  out.clear();
  CHECK_FALSE(config_from_json(Json::parse(R"({"x": 1})"), out, "q.config"));
  REQUIRE(out.size() == 1);
  CHECK(out[0].code == "wrong_type");
}

TEST_CASE("parse_json: paths below a base, duplicates, overflow", "[json]") {
  std::vector<Diagnostic> out;
  const auto j = parse_json(R"({"a": [1, {"b": 2, "b": 3}], "c": [1e400]})", out, "queries[3]");
  REQUIRE(j.has_value());  // parsed to the end; the findings are errors
  REQUIRE(out.size() == 2);
  CHECK(out[0].code == "duplicate_key");
  CHECK(out[0].path == "queries[3].a[1].b");
  CHECK(out[1].code == "non_finite");
  CHECK(out[1].path == "queries[3].c[0]");
  CHECK((*j)["c"][0].is_null());
  out.clear();
  CHECK_FALSE(parse_json("{\"a\": tru}", out, "q").has_value());
  REQUIRE(out.size() == 1);
  CHECK(out[0].path == "q");
  CHECK_THAT(out[0].message, Contains("line 1, column"));
  // Numbers inside strings are not numbers; escaped quotes do not end strings.
  out.clear();
  CHECK(parse_json(R"(["1e999", "\"1e999", null, 1e999])", out).has_value());
  REQUIRE(out.size() == 1);
  CHECK(out[0].path == "[3]");
}

TEST_CASE("describe_value and sanitize_utf8", "[json]") {
  CHECK(describe_value(Json("abc")) == "\"abc\"");
  CHECK(describe_value(Json(true)) == "true");
  CHECK(describe_value(Json()) == "null");
  CHECK(describe_value(Json(1.5)) == "1.5");
  CHECK(describe_value(Json(-3)) == "-3");
  CHECK(describe_value(Json::array({1, 2, 3})) == "[...] (array of 3)");
  CHECK(describe_value(Json::object()) == "{} (an empty object)");
  CHECK(describe_value(Json(std::string(100, 'x'))) == "\"" + std::string(40, 'x') + "...\"");
  CHECK(sanitize_utf8("ok \xC3\xA9") == "ok \xC3\xA9");
  CHECK(sanitize_utf8("bad \xFF\xC3") == "bad \\xFF\\xC3");
  CHECK(sanitize_utf8("\xED\xA0\x80") == "\\xED\\xA0\\x80");  // a surrogate
  CHECK(path_key("", "moving") == "moving");
  CHECK(path_key("moving", "eps_t") == "moving.eps_t");
  CHECK(path_key("moving", "a b") == "moving[\"a b\"]");
  CHECK(path_index("static", 2) == "static[2]");
}
