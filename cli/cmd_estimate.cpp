// gur estimate --task FILE --contact JSON --observations FILE.csv [--json]:
// runs the on-line estimator of one basic contact over observed
// configurations (x,y,phi per line) and prints a table, or the `gur eval`
// answer with --json.
#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "common.hpp"
#include "gur/fast/estimator.hpp"
#include "gur/io/format.hpp"
#include "gur/io/json.hpp"
#include "gur/io/query.hpp"
#include "gur/io/text.hpp"
#include "options.hpp"

namespace gur::cli {

using io::strf;

namespace {

using gur::fast::Config;
using gur::fast::Diagnostic;

struct EstimateOptions {
  std::string task;
  std::string contact;
  std::string observations;
  std::string sensing;
  bool json = false;
};

// The observations file: one configuration "x,y,phi" per line
// (gur::io::read_observations_csv: JSON's number grammar, errors with line
// and column).
std::optional<std::vector<Config>> read_observations(const std::string& path,
                                                     std::vector<Diagnostic>& ds) {
  const auto text = path == "-" ? read_stdin(ds) : read_file(path, ds);
  if (!text) return std::nullopt;
  return gur::io::read_observations_csv(*text, path == "-" ? "<stdin>" : path,
                                        gur::io::kMaxObservations, ds);
}

std::string cell(const gur::io::OrderedJson& j, const char* fmt) {
  if (!j.is_number()) return "-";
  return strf(fmt, j.get<double>());
}

int run_estimate(const EstimateOptions& o) {
  if (o.task == "-" && o.observations == "-") {
    std::cerr << "gur estimate: --task and --observations cannot both read standard input (-)\n";
    return kExitBadInput;
  }
  const auto loaded = load_task(o.task, std::cerr);
  if (!loaded) return kExitBadInput;
  std::vector<Diagnostic> ds;
  // --contact: a JSON contact object, or a label such as B:A.v0-B0.e3.
  gur::io::Json contact_json;
  const auto parsed = gur::io::parse_json(o.contact, ds, "--contact");
  if (parsed && !gur::fast::has_errors(ds)) {
    contact_json = *parsed;
  } else {
    ds.clear();
    contact_json = o.contact;  // try it as a label
  }
  gur::io::Json body = {{"contact", contact_json}, {"observations", gur::io::Json::array()}};
  if (!o.sensing.empty()) {
    std::vector<double> dp;
    if (!parse_number_list(o.sensing, 2, dp)) {
      std::cerr
          << "gur estimate: --sensing expects DELTA_P,DELTA_PHI (a length and radians), got \""
          << o.sensing << "\"\n";
      return kExitBadInput;
    }
    body["sensing"] = {{"delta_p", dp[0]}, {"delta_phi", dp[1]}};
  }
  const auto q0 = gur::io::estimate_query_from_json(body, loaded->task, ds, "");
  for (Diagnostic& d : ds) {
    if (d.path == "contact") d.path = "--contact";
    if (d.path.rfind("sensing", 0) == 0) d.path = "--sensing (" + d.path.substr(8) + ")";
  }
  auto obs = read_observations(o.observations, ds);
  if (!q0 || !obs) {
    print_diagnostics(std::cerr, "gur estimate", ds);
    return kExitBadInput;
  }
  gur::io::EstimateQuery q = *q0;
  q.observations = std::move(*obs);
  const gur::io::OrderedJson a = gur::io::answer_estimate(loaded->task, q);
  if (a.contains("error")) {
    std::cerr << "gur estimate: " << a["error"]["path"].get<std::string>() << ": "
              << a["error"]["message"].get<std::string>() << '\n';
    return kExitBadInput;
  }
  if (o.json) {
    std::cout << a.dump(2) << '\n';
    return kExitOk;
  }
  const bool type_b = a["type"] == "B";
  std::cout << "contact " << a["contact"].get<std::string>() << " (type-" << (type_b ? "B" : "A")
            << ") of task \"" << loaded->task.name
            << "\"; beta_max = " << cell(a["beta_max"], "%.6g") << " rad ("
            << a["beta_max_case"].get<std::string>() << ")\n";
  const auto& sensing = a["sensing"];
  if (q.sensing.delta_p != 0.0 || q.sensing.delta_phi != 0.0) {
    std::cout << "sensing tolerance: delta_p = " << cell(sensing["delta_p"], "%.6g")
              << ", delta_phi = " << cell(sensing["delta_phi"], "%.6g")
              << " rad; grown disks: contact vertex " << cell(sensing["vertex_eps"], "%.6g")
              << ", edge endpoints " << cell(sensing["endpoint_eps"][0], "%.6g") << " and "
              << cell(sensing["endpoint_eps"][1], "%.6g") << "\n";
  }
  std::cout << strf("%5s %-20s %11s %11s %11s %11s %11s %11s %11s %9s %11s %11s\n", "step",
                    "status", "x", "y", "phi", "beta_m", "beta_M", "beta_e", "vertex_x", "vertex_y",
                    "radius", "d_f");
  std::size_t i = 0;
  for (const auto& s : a["steps"]) {
    const auto& ob = s["observation"];
    const auto& br = s["beta_range"];
    const auto& ve = s["vertex_estimate"];
    std::cout << strf(
        "%5zu %-20s %11.6g %11.6g %11.6g %11s %11s %11s %11s %9s %11s %11s\n", ++i,
        s["status"].get<std::string>().c_str(), ob[0].get<double>(), ob[1].get<double>(),
        ob[2].get<double>(), br.is_array() ? cell(br[0], "%.4e").c_str() : "-",
        br.is_array() ? cell(br[1], "%.4e").c_str() : "-", cell(s["beta_e"], "%.4e").c_str(),
        ve.is_array() ? cell(ve[0], "%.6g").c_str() : "-",
        ve.is_array() ? cell(ve[1], "%.6g").c_str() : "-", cell(s["vertex_radius"], "%.3e").c_str(),
        cell(s["d_f"], "%.6g").c_str());
  }
  const auto& steps = a["steps"];
  std::size_t accepted = steps.empty() ? 0 : steps.back()["accepted"].get<std::size_t>();
  std::cout << accepted << " of " << steps.size() << " observations accepted\n";
  if (sensing.contains("note")) std::cout << sensing["note"].get<std::string>() << '\n';
  return kExitOk;
}

}  // namespace

Command add_estimate(CLI::App& parent) {
  auto o = std::make_shared<EstimateOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "estimate",
      "Run the on-line estimator of one basic contact over observed configurations and print "
      "the estimates after each observation (a table, or the gur eval answer with --json).");
  cmd->add_option("--task", o->task, "Task file (gur-task/1), or - for standard input")->required();
  cmd->add_option("--contact", o->contact,
                  "The basic contact: JSON such as '{\"type\": \"B\", \"vertex\": 0, \"object\": "
                  "0, \"edge\": 5}', or its label B:A.v0-B0.e5")
      ->required();
  cmd->add_option("--observations", o->observations,
                  "CSV file of observed configurations, one x,y,phi per line (phi in radians; "
                  "'#' comments and an x,y,phi header allowed)")
      ->required();
  cmd->add_option("--sensing", o->sensing,
                  "The sensing tolerance DELTA_P,DELTA_PHI (docs/spec.md section 6): each reading "
                  "within DELTA_P (task units) and DELTA_PHI (radians, below pi/2) of the actual "
                  "configuration; default 0,0 (exact readings)");
  add_json_flag(*cmd, o->json);
  return {cmd, [o] { return run_estimate(*o); }};
}

}  // namespace gur::cli
