// The shard of a campaign from "K/M" or from a batch system's environment
// (shard.hpp): Slurm array tasks, Kubernetes Indexed Jobs, and the errors
// when neither is there or their values do not fit together. The
// environment is a fake one: a map.
#include <catch2/catch.hpp>

#include <map>
#include <string>

#include "gur/compare/shard.hpp"

namespace cmp = gur::compare;

namespace {

using Env = std::map<std::string, std::string>;

cmp::Environment fake(const Env& env) {
  return [&env](const char* name) -> const char* {
    const auto it = env.find(name);
    return it == env.end() ? nullptr : it->second.c_str();
  };
}

// The shard, or "error: …".
std::string resolve(const std::string& spec, const Env& env) {
  cmp::Shard s;
  if (const auto e = cmp::resolve_shard(spec, fake(env), s)) return "error: " + *e;
  return std::to_string(s.k) + "/" + std::to_string(s.m);
}

bool says(const std::string& got, const std::string& part) {
  return got.rfind("error: ", 0) == 0 && got.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("shard: K/M is taken as given, whatever the environment", "[shard]") {
  CHECK(resolve("0/1", {}) == "0/1");
  CHECK(resolve("3/4", {{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_COUNT", "2"}}) == "3/4");
  CHECK(resolve("1048575/1048576", {}) == "1048575/1048576");
  for (const char* bad : {"4/4", "1/0", "-1/2", "+1/2", " 1/2", "1/2 ", "1/", "/2", "1", "", "a/b",
                          "1/1048577", "1/2/3", "0x1/2", "automatic"}) {
    INFO(bad);
    CHECK(says(resolve(bad, {}), ""));
  }
  CHECK(says(resolve("x", {}), "expects K/M with 0 <= K < M"));
  cmp::Shard s;
  REQUIRE_FALSE(cmp::resolve_shard("2/5", fake({}), s).has_value());
  CHECK(s.source.empty());
}

TEST_CASE("shard: auto takes K/M from a Slurm array task", "[shard]") {
  // sbatch --array=0-3: ID, COUNT, MIN, MAX (and STEP) are all set.
  CHECK(resolve("auto", {{"SLURM_ARRAY_TASK_ID", "2"},
                         {"SLURM_ARRAY_TASK_COUNT", "4"},
                         {"SLURM_ARRAY_TASK_MIN", "0"},
                         {"SLURM_ARRAY_TASK_MAX", "3"},
                         {"SLURM_ARRAY_TASK_STEP", "1"}}) == "2/4");
  // --array=1-8: K counts from MIN.
  CHECK(resolve("auto", {{"SLURM_ARRAY_TASK_ID", "1"},
                         {"SLURM_ARRAY_TASK_MIN", "1"},
                         {"SLURM_ARRAY_TASK_MAX", "8"}}) == "0/8");
  CHECK(resolve("auto", {{"SLURM_ARRAY_TASK_ID", "8"},
                         {"SLURM_ARRAY_TASK_MIN", "1"},
                         {"SLURM_ARRAY_TASK_MAX", "8"}}) == "7/8");
  // --array=10-40:10: the step.
  CHECK(resolve("auto", {{"SLURM_ARRAY_TASK_ID", "30"},
                         {"SLURM_ARRAY_TASK_COUNT", "4"},
                         {"SLURM_ARRAY_TASK_MIN", "10"},
                         {"SLURM_ARRAY_TASK_MAX", "40"},
                         {"SLURM_ARRAY_TASK_STEP", "10"}}) == "2/4");
  // ID and COUNT alone: K = ID.
  CHECK(resolve("auto", {{"SLURM_ARRAY_TASK_ID", "5"}, {"SLURM_ARRAY_TASK_COUNT", "6"}}) == "5/6");
  // auto/M checks the array's size.
  CHECK(resolve("auto/6", {{"SLURM_ARRAY_TASK_ID", "5"}, {"SLURM_ARRAY_TASK_COUNT", "6"}}) ==
        "5/6");
  cmp::Shard s;
  REQUIRE_FALSE(cmp::resolve_shard("auto",
                                   fake({{"SLURM_ARRAY_TASK_ID", "3"},
                                         {"SLURM_ARRAY_TASK_MIN", "0"},
                                         {"SLURM_ARRAY_TASK_MAX", "3"}}),
                                   s)
                    .has_value());
  CHECK(s.source == "SLURM_ARRAY_TASK_ID=3 of 0-3");
}

TEST_CASE("shard: auto refuses Slurm values that do not fit together, naming them", "[shard]") {
  // --array=0,2,5: three tasks, but MIN-MAX spans six.
  CHECK(says(resolve("auto", {{"SLURM_ARRAY_TASK_ID", "2"},
                              {"SLURM_ARRAY_TASK_COUNT", "3"},
                              {"SLURM_ARRAY_TASK_MIN", "0"},
                              {"SLURM_ARRAY_TASK_MAX", "5"},
                              {"SLURM_ARRAY_TASK_STEP", "1"}}),
             "SLURM_ARRAY_TASK_COUNT=3, but SLURM_ARRAY_TASK_MIN=0 and SLURM_ARRAY_TASK_MAX=5"));
  CHECK(says(resolve("auto", {{"SLURM_ARRAY_TASK_ID", "9"},
                              {"SLURM_ARRAY_TASK_MIN", "0"},
                              {"SLURM_ARRAY_TASK_MAX", "3"}}),
             "SLURM_ARRAY_TASK_ID=9 is not a task of the array"));
  CHECK(says(resolve("auto", {{"SLURM_ARRAY_TASK_ID", "15"},
                              {"SLURM_ARRAY_TASK_MIN", "10"},
                              {"SLURM_ARRAY_TASK_MAX", "40"},
                              {"SLURM_ARRAY_TASK_STEP", "10"}}),
             "not a task of the array"));
  CHECK(says(resolve("auto", {{"SLURM_ARRAY_TASK_ID", "1"},
                              {"SLURM_ARRAY_TASK_MIN", "0"},
                              {"SLURM_ARRAY_TASK_MAX", "3"},
                              {"SLURM_ARRAY_TASK_STEP", "0"}}),
             "SLURM_ARRAY_TASK_STEP=0"));
  CHECK(says(resolve("auto", {{"SLURM_ARRAY_TASK_ID", "6"}, {"SLURM_ARRAY_TASK_COUNT", "6"}}),
             "SLURM_ARRAY_TASK_ID=6 is not below SLURM_ARRAY_TASK_COUNT=6"));
  CHECK(says(resolve("auto", {{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_COUNT", "0"}}),
             "number of shards is 0"));
  CHECK(says(resolve("auto", {{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_MIN", "0"}}),
             "only SLURM_ARRAY_TASK_MIN is set"));
  CHECK(says(resolve("auto", {{"SLURM_ARRAY_TASK_ID", "1"}}), "number of shards is unknown"));
  CHECK(says(resolve("auto", {{"SLURM_ARRAY_TASK_ID", "x1"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}),
             "SLURM_ARRAY_TASK_ID=\"x1\" is not a whole number"));
  CHECK(says(resolve("auto", {{"SLURM_ARRAY_TASK_ID", ""}, {"SLURM_ARRAY_TASK_COUNT", "4"}}),
             "is not a whole number"));
  CHECK(says(resolve("auto", {{"SLURM_ARRAY_TASK_ID", "0"},
                              {"SLURM_ARRAY_TASK_MIN", "0"},
                              {"SLURM_ARRAY_TASK_MAX", "2000000"}}),
             "number of shards is 2000001"));
  CHECK(says(resolve("auto/4", {{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_COUNT", "8"}}),
             "auto/4, but the Slurm array has 8 tasks"));
  // A Slurm job that is not an array job.
  CHECK(says(resolve("auto", {{"SLURM_JOB_ID", "123"}}), "not an array job"));
}

TEST_CASE("shard: auto/M takes K from a Kubernetes Indexed Job", "[shard]") {
  CHECK(resolve("auto/8", {{"JOB_COMPLETION_INDEX", "7"}}) == "7/8");
  CHECK(resolve("auto/1", {{"JOB_COMPLETION_INDEX", "0"}}) == "0/1");
  CHECK(says(resolve("auto", {{"JOB_COMPLETION_INDEX", "3"}}),
             "JOB_COMPLETION_INDEX=3 (a Kubernetes Indexed Job) gives the index but not the "
             "number of shards: use --shard auto/M"));
  CHECK(says(resolve("auto/8", {{"JOB_COMPLETION_INDEX", "8"}}), "not below the 8 shards"));
  CHECK(says(resolve("auto/8", {{"JOB_COMPLETION_INDEX", "-1"}}), "is not a whole number"));
  CHECK(says(resolve("auto/0", {{"JOB_COMPLETION_INDEX", "0"}}), "number of shards is 0"));
  CHECK(says(resolve("auto/x", {{"JOB_COMPLETION_INDEX", "0"}}), "expects K/M"));
  // Both environments: they must agree.
  CHECK(resolve("auto/4", {{"JOB_COMPLETION_INDEX", "1"},
                           {"SLURM_ARRAY_TASK_ID", "1"},
                           {"SLURM_ARRAY_TASK_COUNT", "4"}}) == "1/4");
  CHECK(says(resolve("auto/4", {{"JOB_COMPLETION_INDEX", "2"},
                                {"SLURM_ARRAY_TASK_ID", "1"},
                                {"SLURM_ARRAY_TASK_COUNT", "4"}}),
             "name different shards"));
}

TEST_CASE("shard: auto without a batch system says that neither is there", "[shard]") {
  const std::string e = resolve("auto", {{"HOME", "/root"}});
  CHECK(says(e,
             "neither a Slurm array job (SLURM_ARRAY_TASK_ID) nor a Kubernetes Indexed Job "
             "(JOB_COMPLETION_INDEX)"));
  CHECK(says(resolve("auto/3", {}), "neither a Slurm array job"));
}
