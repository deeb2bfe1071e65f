// The committed corpus of awkward slice inputs (tests/data/slice/*.slice,
// format in docs/cell-partition.md §4): for each case, the exact slice's
// hole count and channels, and every CGAL strategy's recorded outcome
// (agrees / disagrees / failed / n/a) against CGAL 5.5.1. When CGAL changes,
// an outcome that changes makes this test fail: update the expectation, and
// the note in the case, deliberately.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "gur/exact/slice.hpp"
#include "gur/exact/slice_minkowski.hpp"
#include "gur/fast/task.hpp"

using namespace gur;

namespace {

struct Case {
  std::string file;
  std::string name;
  exact::HalfAngle t;
  fast::Task task;
  std::size_t holes = 0;
  bool channels = false;
  std::map<std::string, std::string> expect;
};

fast::Polygon read_polygon(std::istringstream& in) {
  fast::Polygon p;
  double x, y;
  while (in >> x >> y) p.vertices.push_back({x, y});
  p.eps.assign(p.vertices.size(), 0.001);
  p.eps_t.assign(p.vertices.size(), 0.0);
  return p;
}

Case read_case(const std::filesystem::path& path) {
  Case c;
  c.file = path.filename().string();
  std::ifstream f(path);
  REQUIRE(f);
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    std::string key;
    in >> key;
    if (key == "name") {
      in >> c.name;
    } else if (key == "t") {
      std::string t;
      in >> t;
      c.t = exact::HalfAngle::parse(t);
    } else if (key == "moving") {
      c.task.moving = read_polygon(in);
    } else if (key == "static") {
      c.task.statics.push_back(read_polygon(in));
    } else if (key == "holes") {
      in >> c.holes;
    } else if (key == "channels") {
      std::string v;
      in >> v;
      c.channels = v == "yes";
    } else if (key == "expect") {
      std::string s, o;
      in >> s >> o;
      c.expect[s] = o;
    } else {
      FAIL(c.file << ": unknown key '" << key << "'");
    }
  }
  return c;
}

std::string outcome(const exact::StrategyResult& r) {
  if (!r.applicable) return "n/a";
  if (r.failed) return "failed";
  return r.agrees ? "agrees" : "disagrees";
}

}  // namespace

TEST_CASE("the slice corpus: every case's slice and CGAL strategy outcomes are as recorded",
          "[slice][corpus]") {
  const std::filesystem::path dir = std::filesystem::path(GUR_TEST_DATA_DIR) / "slice";
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".slice") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 5);
  for (const auto& path : files) {
    const Case c = read_case(path);
    INFO(c.file << " (" << c.name << ") at t = " << c.t.str());
    const exact::Slice s = exact::compute_slice(c.task, c.t);
    const exact::MinkowskiCheck m = exact::check_minkowski(c.task, s);
    INFO(m.summary());
    CHECK(m.slice_holes == c.holes);
    const bool has_channel = std::any_of(s.pieces.begin(), s.pieces.end(), [](const auto& p) {
      return p.kind == exact::PieceKind::channel;
    });
    CHECK(has_channel == c.channels);
    REQUIRE(c.expect.size() == m.strategies.size());
    for (const auto& r : m.strategies) {
      const auto it = c.expect.find(std::string(exact::to_string(r.strategy)));
      REQUIRE(it != c.expect.end());
      CHECK(outcome(r) == it->second);
    }
  }
}
