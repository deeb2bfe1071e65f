// The plan file format gur-plan/1: the reader's findings with their JSON
// paths, the writer, the round trip and the example plan.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>

#include "gur/io/plan_io.hpp"

using namespace gur::io;
using gur::fast::Config;
using gur::fast::Diagnostic;
using gur::motion::Plan;
using gur::motion::Segment;
using gur::motion::SegmentKind;

namespace {

const std::string kExample = std::string(GUR_EXAMPLES_DIR) + "/peg-in-hole.plan.json";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A small valid plan: a free approach and one C-arc.
Json doc() {
  return Json::parse(R"({
    "format": "gur-plan/1", "task": "peg-in-hole", "length": 40,
    "start": [-15, 10, 0], "goal": [-10.2, 0, 0],
    "segments": [
      {"kind": "free", "n_i": [-15, 10, 0], "n_g": [-15, 0, 0]},
      {"kind": "carc", "contacts": ["B:A.v0-B0.e6", "B:A.v1-B0.e6"],
       "edge_from": ["A:A.e0-B0.v7"], "edge_to": ["A:A.e0-B0.v6"],
       "n_i": [-15, 0, 0], "n_g": [-10.2, 0, 0]}]})");
}

std::string list(const std::vector<Diagnostic>& ds) {
  std::string s;
  for (const auto& d : ds) s += "  [" + d.code + "] " + gur::fast::to_string(d) + "\n";
  return s;
}

// The single finding of a rejected document.
Diagnostic rejected(const Json& j) {
  const PlanParse r = parse_plan(j.dump());
  INFO(list(r.diagnostics));
  CHECK_FALSE(r.ok());
  REQUIRE(r.diagnostics.size() == 1);
  return r.diagnostics[0];
}

}  // namespace

TEST_CASE("plan_io: a valid plan reads", "[plan_io]") {
  const PlanParse r = parse_plan(doc().dump());
  INFO(list(r.diagnostics));
  REQUIRE(r.ok());
  CHECK(r.diagnostics.empty());
  const Plan& p = *r.plan;
  CHECK(p.task == "peg-in-hole");
  CHECK(p.length == 40.0);
  REQUIRE(p.segments.size() == 2);
  CHECK(p.segments[0].kind == SegmentKind::free);
  CHECK(p.segments[0].contacts.empty());
  CHECK(p.segments[1].kind == SegmentKind::carc);
  REQUIRE(p.segments[1].contacts.size() == 2);
  CHECK(gur::fast::label(p.segments[1].contacts[1]) == "B:A.v1-B0.e6");
  CHECK(gur::fast::label(p.segments[1].edge_to[0]) == "A:A.e0-B0.v6");
  CHECK(p.segments[1].n_g == Config{-10.2, 0, 0});
}

TEST_CASE("plan_io: each finding names its JSON path", "[plan_io]") {
  SECTION("unknown key") {
    Json j = doc();
    j["segments"][1]["speed"] = 3;
    const Diagnostic d = rejected(j);
    CHECK(d.path == "segments[1].speed");
    CHECK(d.code == "unknown_key");
  }
  SECTION("unknown top-level key") {
    Json j = doc();
    j["author"] = "me";
    CHECK(rejected(j).path == "author");
  }
  SECTION("missing key") {
    Json j = doc();
    j.erase("length");
    const Diagnostic d = rejected(j);
    CHECK(d.path == "length");
    CHECK(d.code == "missing_key");
  }
  SECTION("wrong format") {
    Json j = doc();
    j["format"] = "gur-task/1";
    CHECK(rejected(j).code == "bad_format");
  }
  SECTION("wrong type") {
    Json j = doc();
    j["segments"][0]["n_g"][1] = "zero";
    const Diagnostic d = rejected(j);
    CHECK(d.path == "segments[0].n_g[1]");
    CHECK(d.code == "wrong_type");
  }
  SECTION("non-finite number") {
    std::string text = doc().dump();
    const std::string from = "\"length\":40";
    REQUIRE(text.find(from) != std::string::npos);
    text.replace(text.find(from), from.size(), "\"length\":1e999");
    const PlanParse r = parse_plan(text);
    CHECK_FALSE(r.ok());
    REQUIRE_FALSE(r.diagnostics.empty());
    CHECK(r.diagnostics[0].path == "length");
    CHECK(r.diagnostics[0].code == "non_finite");
  }
  SECTION("a bad label") {
    Json j = doc();
    j["segments"][1]["contacts"][0] = "B:A.v0-B0";
    const Diagnostic d = rejected(j);
    CHECK(d.path == "segments[1].contacts[0]");
    CHECK(d.code == "bad_label");
    CHECK_THAT(d.message, Catch::Matchers::Contains("B:A.v<i>-B<k>.e<j>"));
  }
  SECTION("a label that is not a string") {
    Json j = doc();
    j["segments"][1]["edge_from"][0] = 7;
    CHECK(rejected(j).path == "segments[1].edge_from[0]");
  }
  SECTION("a bad kind") {
    Json j = doc();
    j["segments"][0]["kind"] = "jump";
    const Diagnostic d = rejected(j);
    CHECK(d.path == "segments[0].kind");
    CHECK(d.code == "bad_kind");
  }
  SECTION("a carc without contacts") {
    Json j = doc();
    j["segments"][1]["contacts"] = Json::array();
    const Diagnostic d = rejected(j);
    CHECK(d.path == "segments[1].contacts");
    CHECK(d.code == "no_contacts");
  }
  SECTION("a free segment with contacts") {
    Json j = doc();
    j["segments"][0]["contacts"] = Json::array({"B:A.v0-B0.e6"});
    CHECK(rejected(j).code == "contacts_on_free");
  }
  SECTION("no segments") {
    Json j = doc();
    j["segments"] = Json::array();
    const Diagnostic d = rejected(j);
    CHECK(d.path == "segments");
    CHECK(d.code == "no_segments");
  }
  SECTION("segments that do not meet") {
    Json j = doc();
    j["segments"][1]["n_i"] = Json::array({-15, 0.5, 0});
    const Diagnostic d = rejected(j);
    CHECK(d.path == "segments[1].n_i");
    CHECK(d.code == "discontinuous");
  }
  SECTION("start is not the first n_i") {
    Json j = doc();
    j["start"] = Json::array({-16, 10, 0});
    const Diagnostic d = rejected(j);
    CHECK(d.path == "start");
    CHECK(d.code == "start_mismatch");
  }
  SECTION("goal is not the last n_g") {
    Json j = doc();
    j["goal"] = Json::array({0, -15, 0});
    const Diagnostic d = rejected(j);
    CHECK(d.path == "goal");
    CHECK(d.code == "goal_mismatch");
  }
  SECTION("a non-positive length") {
    Json j = doc();
    j["length"] = 0;
    CHECK(rejected(j).code == "out_of_range");
  }
  SECTION("a configuration of two numbers") {
    Json j = doc();
    j["segments"][0]["n_i"] = Json::array({-15, 10});
    CHECK(rejected(j).path == "segments[0].n_i");
  }
}

TEST_CASE("plan_io: malformed JSON is one finding with a line and column", "[plan_io]") {
  const PlanParse r = parse_plan("{\"format\": \"gur-plan/1\",");
  CHECK_FALSE(r.ok());
  REQUIRE(r.diagnostics.size() == 1);
  CHECK_THAT(r.diagnostics[0].message, Catch::Matchers::Contains("line 1"));
}

TEST_CASE("plan_io: serialize then parse gives the plan back", "[plan_io]") {
  const PlanParse r = parse_plan(doc().dump());
  REQUIRE(r.ok());
  Plan p = *r.plan;
  p.segments[1].n_g = {-10.200000000000001, 1e-300, -0.0};
  p.segments[1].edge_to.clear();
  for (const int indent : {2, -1}) {
    const std::string text = serialize_plan(p, indent);
    const PlanParse back = parse_plan(text);
    INFO(text << list(back.diagnostics));
    REQUIRE(back.ok());
    CHECK(*back.plan == p);
    CHECK(serialize_plan(*back.plan, indent) == text);
  }
  CHECK(serialize_plan(p, -1).find('\n') == std::string::npos);
}

TEST_CASE("plan_io: the example plan reads and writes back byte for byte", "[plan_io]") {
  const PlanParse r = read_plan_file(kExample);
  INFO(list(r.diagnostics));
  REQUIRE(r.ok());
  CHECK(r.plan->task == "peg-in-hole");
  CHECK(serialize_plan(*r.plan) == slurp(kExample));
}

TEST_CASE("plan_io: a missing file is an io_error", "[plan_io]") {
  const PlanParse r = read_plan_file(kExample + ".missing");
  CHECK_FALSE(r.ok());
  REQUIRE(r.diagnostics.size() == 1);
  CHECK(r.diagnostics[0].code == "io_error");
}
