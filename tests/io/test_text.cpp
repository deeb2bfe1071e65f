// gur::io's plain-text readers: one number grammar for JSON, CSV and
// options (docs/limits.md, "Inputs").
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "gur/fast/task.hpp"
#include "gur/io/json.hpp"
#include "gur/io/query.hpp"
#include "gur/io/text.hpp"

using gur::io::NumberError;
using gur::io::parse_count;
using gur::io::parse_number;

namespace {

// The double nlohmann/json (the JSON reader of every gur file) reads.
std::optional<double> json_reads(const std::string& text) {
  std::vector<gur::fast::Diagnostic> ds;
  const auto j = gur::io::parse_json("[" + text + "]", ds);
  if (!j || gur::fast::has_errors(ds) || !(*j)[0].is_number()) return std::nullopt;
  return (*j)[0].get<double>();
}

std::uint64_t bits(double x) {
  std::uint64_t b = 0;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

}  // namespace

TEST_CASE("parse_number: JSON's grammar, nothing more", "[io][text]") {
  double v = 0;
  for (const char* ok : {"0", "-0", "1", "-1", "0.5", "1e3", "1E+3", "1e-3", "123.456e-7", "1e-400",
                         "1.7976931348623157e308"}) {
    INFO(ok);
    CHECK(parse_number(ok, v) == NumberError::none);
  }
  for (const char* bad : {"", "+1", ".5", "5.", "0x10", "0x1p3", "inf", "-inf", "nan", "1,5", " 1",
                          "1 ", "01", "1e", "1e+", "--1", "1.2.3", "١"}) {
    INFO(bad);
    CHECK(parse_number(bad, v) != NumberError::none);
  }
  CHECK(parse_number("1e999", v) == NumberError::overflow);
  CHECK(parse_number("-1e400", v) == NumberError::overflow);
  CHECK(parse_number("", v) == NumberError::empty);
  REQUIRE(parse_number("1e-400", v) == NumberError::none);
  CHECK(v == 0.0);
  REQUIRE(parse_number("-0", v) == NumberError::none);
  CHECK(std::signbit(v));
}

TEST_CASE("parse_number reads every text as the JSON reader does, bit for bit", "[io][text]") {
  for (const char* t : {"0.1", "-0", "1e-400", "4.9e-324", "2.4703282292062327e-324",
                        "2.4703282292062328e-324", "1.7976931348623157e308", "0.30000000000000004",
                        "9007199254740993", "1e23", "8.98846567431158e307"}) {
    INFO(t);
    double v = 0;
    REQUIRE(parse_number(t, v) == NumberError::none);
    const auto j = json_reads(t);
    REQUIRE(j.has_value());
    CHECK(bits(v) == bits(*j));
  }
}

TEST_CASE("property: parse_number round-trips the shortest form of every finite double",
          "[io][text]") {
  rc::prop("to_chars then parse_number gives the same bits, and the JSON reader agrees", [] {
    const auto b = *rc::gen::arbitrary<std::uint64_t>();
    double x = 0;
    std::memcpy(&x, &b, sizeof x);
    RC_PRE(std::isfinite(x));
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    std::string text(buf, r.ptr);
    // to_chars writes "1e+20"; JSON's grammar allows the sign: both fine.
    double v = 0;
    RC_ASSERT(parse_number(text, v) == NumberError::none);
    RC_ASSERT(bits(v) == bits(x));
    const auto j = json_reads(text);
    RC_ASSERT(j.has_value());
    RC_ASSERT(bits(*j) == bits(x));
  });
}

TEST_CASE("parse_count: decimal digits, no sign, no overflow", "[io][text]") {
  std::uint64_t v = 0;
  REQUIRE(parse_count("0", 10, v) == NumberError::none);
  CHECK(v == 0);
  REQUIRE(parse_count("18446744073709551615", std::numeric_limits<std::uint64_t>::max(), v) ==
          NumberError::none);
  CHECK(v == std::numeric_limits<std::uint64_t>::max());
  CHECK(parse_count("18446744073709551616", std::numeric_limits<std::uint64_t>::max(), v) ==
        NumberError::too_large);
  CHECK(parse_count("11", 10, v) == NumberError::too_large);
  CHECK(parse_count("10", 10, v) == NumberError::none);
  CHECK(parse_count("-1", 10, v) == NumberError::negative);
  CHECK(parse_count("1.5", 10, v) == NumberError::not_integer);
  CHECK(parse_count("1e3", 10000, v) == NumberError::not_integer);
  CHECK(parse_count("010", 100, v) == NumberError::syntax);
  CHECK(parse_count("0x10", 100, v) == NumberError::syntax);
  CHECK(parse_count("", 100, v) == NumberError::empty);
  CHECK(parse_count(" 1", 100, v) == NumberError::syntax);
}

TEST_CASE("read_observations_csv: rows, header and comments, errors with line and column",
          "[io][text]") {
  std::vector<gur::fast::Diagnostic> ds;
  const auto rows = gur::io::read_observations_csv(
      "x, y ,phi\n# a comment\n\n1,2,3\n -0.5 , 1e-3,0 \r\n", "obs.csv", 10, ds);
  REQUIRE(rows.has_value());
  REQUIRE(rows->size() == 2);
  CHECK((*rows)[1].x == -0.5);
  CHECK((*rows)[1].y == 1e-3);
  CHECK(ds.empty());

  ds.clear();
  CHECK_FALSE(gur::io::read_observations_csv("1,2,0x1p3\n1,2\n1,2,3,4\n", "o.csv", 10, ds));
  REQUIRE(ds.size() == 3);
  CHECK(ds[0].path == "o.csv:1:5");
  CHECK(ds[1].path == "o.csv:2");
  CHECK(ds[1].code == "wrong_length");
  CHECK(ds[2].path == "o.csv:3");

  ds.clear();
  CHECK_FALSE(gur::io::read_observations_csv(std::string("1,2,3\n1,2,\0003\n", 13), "o", 10, ds));
  REQUIRE_FALSE(ds.empty());
  CHECK(ds[0].code == "nul_byte");

  ds.clear();
  CHECK_FALSE(gur::io::read_observations_csv("1,2,3\n4,5,6\n", "o", 1, ds));
  CHECK(ds.back().code == "too_large");
}

TEST_CASE("parse_json refuses a NUL byte and whatever follows it", "[io][json]") {
  std::vector<gur::fast::Diagnostic> ds;
  const std::string text("{\"a\": 1}\0{\"b\": 2}", 17);
  const auto j = gur::io::parse_json(text, ds);
  CHECK_FALSE(j.has_value());
  REQUIRE(ds.size() == 1);
  CHECK(ds[0].code == "syntax");
  CHECK(ds[0].message.find("line 1, column 9") != std::string::npos);
  CHECK(ds[0].message.find("NUL") != std::string::npos);
}

TEST_CASE("a task's name and units refuse control characters but tab and line feed", "[io][task]") {
  const auto with_name = [](const std::string& name) {
    std::vector<gur::fast::Diagnostic> ds;
    gur::io::Json t = gur::io::Json::parse(R"({"format": "gur-task/1", "moving":
      {"vertices": [[0,0],[1,0],[0,1]], "eps": 0.01, "eps_t": 0.01}, "static": [{"vertices":
      [[5,5],[6,5],[5,6]], "eps": 0.01, "eps_t": 0.01}]})");
    t["name"] = name;
    const auto task = gur::io::task_from_json(t, ds);
    return std::pair{task.has_value(), ds.empty() ? std::string() : ds.front().code};
  };
  INFO(with_name("peg\tin\nhole \xC3\xA9").second);
  CHECK(with_name("peg\tin\nhole \xC3\xA9").first);
  for (const std::string& bad : {std::string("a\x1b[31m"), std::string("bell\x07"),
                                 std::string("cr\r"), std::string("del\x7f"),
                                 std::string("csi\xC2\x9B"
                                             "2J"),
                                 std::string("nul\0x", 5)}) {
    INFO(bad);
    const auto [ok, code] = with_name(bad);
    CHECK_FALSE(ok);
    CHECK(code == "control_character");
  }
  CHECK(with_name(std::string(gur::io::kMaxLabelBytes, 'a')).first);
  CHECK(with_name(std::string(gur::io::kMaxLabelBytes + 1, 'a')).second == "too_large");
}

TEST_CASE("an estimate query's sensing tolerance round-trips and is refused at its path",
          "[io][query]") {
  const gur::fast::Task task = gur::fast::default_task();
  gur::io::EstimateQuery q;
  q.contact = *gur::fast::parse_label("B:A.v0-B0.e5");
  q.observations = {{-0.23, -5, 0}};
  q.sensing = {0.002, 1e-5};
  const std::string text = gur::io::estimate_query_to_json(task, q).dump();
  std::vector<gur::fast::Diagnostic> ds;
  const auto env = gur::io::parse_query(text, ds);
  REQUIRE(env.has_value());
  const auto back = gur::io::estimate_query_from_json(env->body, env->task, ds, env->body_path);
  REQUIRE(back.has_value());
  CHECK(back->sensing == q.sensing);
  // δ = 0 writes no "sensing" (the queries of before are unchanged).
  q.sensing = {};
  CHECK(gur::io::estimate_query_to_json(task, q).dump().find("sensing") == std::string::npos);

  const auto refused = [&](const char* sensing) {
    std::vector<gur::fast::Diagnostic> d;
    const auto j = gur::io::Json::parse(std::string(R"({"contact": "B:A.v0-B0.e5",
      "observations": [], "sensing": )") +
                                        sensing + "}");
    CHECK_FALSE(gur::io::estimate_query_from_json(j, task, d, "estimate").has_value());
    return d.empty() ? std::string() : d.front().path + " " + d.front().code;
  };
  CHECK(refused(R"({"delta_p": -1, "delta_phi": 0})") ==
        "estimate.sensing.delta_p invalid_sensing");
  CHECK(refused(R"({"delta_p": 0, "delta_phi": 1.5708})") ==
        "estimate.sensing.delta_phi invalid_sensing");
  CHECK(refused(R"({"delta_p": 0})") == "estimate.sensing missing_key");
  CHECK(refused(R"({"delta_p": 0, "delta_phi": 0, "delta": 1})") ==
        "estimate.sensing.delta unknown_key");
  CHECK(refused(R"({"delta_p": "1", "delta_phi": 0})") == "estimate.sensing.delta_p wrong_type");
  CHECK(refused(R"([0, 0])") == "estimate.sensing wrong_type");
  CHECK(refused(R"({"delta_p": 1e-300, "delta_phi": 0})") ==
        "estimate.sensing.delta_p invalid_sensing");
}
