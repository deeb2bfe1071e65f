// The `gur eval` query protocol (docs/eval.md): one JSON query in, one JSON
// answer out. This header holds the parts that need only gur::fast — the
// query envelope and the "estimate" query; the exact-only queries ("slice",
// "partition") are answered by gur::exact/gur::compare through the same
// envelope.
//
//   query:  {"task": {…gur-task/1…}, "estimate": {"contact": {…}, "observations": [[x, y, phi],
//   …]}} answer: {"contact": "B:A.v0-B0.e3", "type": "B", "beta_max": …, "beta_max_case": …,
//            "steps": [{"status": "ok", "beta_range": [bm, bM], "beta_e": …,
//                       "vertex_estimate": [x, y], "vertex_radius": r,
//                       "vertex_estimate_T": [x, y], "edge": {"psi": …, "d": …},
//                       "d_f": …, …}, …]}
//   error:  {"error": {"path": …, "message": …, "code": …}, "errors": [...]}
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gur/fast/geometry.hpp"
#include "gur/fast/sensing.hpp"
#include "gur/fast/task.hpp"
#include "gur/fast/validate.hpp"

namespace gur::io {

/// JSON answers keep their keys in the documented order.
using OrderedJson = nlohmann::ordered_json;

/// Most observations one estimate query may hold.
inline constexpr std::size_t kMaxObservations = 1'000'000;

/// The kinds of query the envelope knows. Exactly one of these keys sits
/// beside "task" in a query.
enum class QueryKind { estimate, slice, partition };

/// A parsed query envelope: the task, which kind, and that kind's body
/// (still JSON, with its path).
struct QueryEnvelope {
  gur::fast::Task task;
  QueryKind kind = QueryKind::estimate;
  nlohmann::json body;
  std::string body_path;
};

/// Parses the text of a query: JSON syntax, the envelope's keys, the task.
/// Diagnostics name the JSON path ("task.static[0].vertices[3][1]",
/// "estimate.observations[2][0]").
std::optional<QueryEnvelope> parse_query(std::string_view text,
                                         std::vector<gur::fast::Diagnostic>& out);

/// The body of an "estimate" query. `sensing`: the optional
/// "sensing": {"delta_p": …, "delta_phi": …} (SPEC §6; absent: both 0).
struct EstimateQuery {
  gur::fast::Contact contact;
  std::vector<gur::fast::Config> observations;
  gur::fast::SensingTolerance sensing;
};

/// Reads a sensing tolerance {"delta_p": number, "delta_phi": number} at
/// `base` (both keys required, no other), validated (gur::fast::validate:
/// not negative, δ_φ < π/2, within the observation range); errors name the
/// offending key.
std::optional<gur::fast::SensingTolerance> sensing_from_json(
    const nlohmann::json& j, std::vector<gur::fast::Diagnostic>& out, const std::string& base);

/// The refusal of a sensing tolerance, for messages ("" when ok), and the
/// key it concerns ("delta_p" or "delta_phi").
std::string sensing_refusal(const gur::fast::SensingTolerance& s, std::string& key);
std::optional<EstimateQuery> estimate_query_from_json(const nlohmann::json& body,
                                                      const gur::fast::Task& task,
                                                      std::vector<gur::fast::Diagnostic>& out,
                                                      const std::string& base = "estimate");

/// The whole query document for an estimate (what `gur certify` writes to
/// reproduce a case).
OrderedJson estimate_query_to_json(const gur::fast::Task& task, const EstimateQuery& q);

/// Runs a ContactEstimator over the observations and writes the answer.
/// Precondition: the contact is in range of the task (estimate_query_from_json
/// checks it); a task the estimator refuses gives an error answer.
OrderedJson answer_estimate(const gur::fast::Task& task, const EstimateQuery& q);

/// The error answer: {"error": first error, "errors": every error}.
OrderedJson error_answer(const std::vector<gur::fast::Diagnostic>& diagnostics);

}  // namespace gur::io
