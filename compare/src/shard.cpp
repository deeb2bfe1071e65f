// The shard of a campaign from "K/M" or the batch system's environment
// (shard.hpp).
#include "gur/compare/shard.hpp"

#include <cstdlib>

namespace gur::compare {

namespace {

// A whole number of decimal digits only (no sign, no space), at most
// 2^40 (far above any shard count, and far below overflow).
std::optional<std::uint64_t> whole(std::string_view s) {
  if (s.empty() || s.size() > 13) return std::nullopt;
  std::uint64_t v = 0;
  for (const char ch : s) {
    if (ch < '0' || ch > '9') return std::nullopt;
    v = 10 * v + static_cast<std::uint64_t>(ch - '0');
  }
  if (v > std::uint64_t{1} << 40) return std::nullopt;
  return v;
}

std::string count_error(std::uint64_t m) {
  return "the number of shards is " + std::to_string(m) + ", not in [1, " +
         std::to_string(kMaxShardCount) + "]";
}

// A variable of the environment: unset, a whole number, or an error.
struct Var {
  const char* name;
  const char* text;
  std::optional<std::uint64_t> value;
};

std::optional<std::string> read_var(const Environment& env, const char* name, Var& out) {
  out = {name, env(name), std::nullopt};
  if (out.text == nullptr) return std::nullopt;
  out.value = whole(out.text);
  if (!out.value) {
    return std::string(name) + "=\"" + out.text + "\" is not a whole number";
  }
  return std::nullopt;
}

std::string assign(const Var& v) { return std::string(v.name) + "=" + v.text; }

// K/M of a Slurm array task, or nullopt with `error` empty when
// SLURM_ARRAY_TASK_ID is not set.
std::optional<Shard> from_slurm(const Environment& env, std::string& error) {
  Var id{}, count{}, lo{}, hi{}, step{};
  for (auto [name, var] :
       {std::pair{"SLURM_ARRAY_TASK_ID", &id}, std::pair{"SLURM_ARRAY_TASK_COUNT", &count},
        std::pair{"SLURM_ARRAY_TASK_MIN", &lo}, std::pair{"SLURM_ARRAY_TASK_MAX", &hi},
        std::pair{"SLURM_ARRAY_TASK_STEP", &step}}) {
    if (auto e = read_var(env, name, *var)) {
      error = *e;
      return std::nullopt;
    }
  }
  if (id.text == nullptr) {
    if (const char* job = env("SLURM_JOB_ID")) {
      error = std::string("a Slurm job (SLURM_JOB_ID=") + job +
              ") but not an array job (no SLURM_ARRAY_TASK_ID): submit it with sbatch "
              "--array=0-(M-1), or give --shard K/M";
    }
    return std::nullopt;
  }
  Shard s;
  if (lo.value && hi.value) {
    const std::uint64_t st = step.value ? *step.value : 1;
    if (st == 0) {
      error = assign(step) + ": a step of 0";
      return std::nullopt;
    }
    if (*hi.value < *lo.value || *id.value < *lo.value || *id.value > *hi.value ||
        (*hi.value - *lo.value) % st != 0 || (*id.value - *lo.value) % st != 0) {
      error = assign(id) + " is not a task of the array " + assign(lo) + ", " + assign(hi) +
              (step.value ? ", " + assign(step) : std::string());
      return std::nullopt;
    }
    const std::uint64_t m = (*hi.value - *lo.value) / st + 1;
    if (count.value && *count.value != m) {
      error = assign(count) + ", but " + assign(lo) + " and " + assign(hi) +
              (step.value ? " (" + assign(step) + ")" : std::string()) + " span " +
              std::to_string(m) +
              " tasks: the array is not one range, and its shards would not cover the "
              "campaign (submit with --array=0-(M-1))";
      return std::nullopt;
    }
    if (m > kMaxShardCount) {
      error = count_error(m) + " (" + assign(lo) + ", " + assign(hi) + ")";
      return std::nullopt;
    }
    s.k = static_cast<std::uint32_t>((*id.value - *lo.value) / st);
    s.m = static_cast<std::uint32_t>(m);
    s.source = assign(id) + " of " + std::to_string(*lo.value) + "-" + std::to_string(*hi.value) +
               (st != 1 ? ":" + std::to_string(st) : std::string());
  } else if (lo.value || hi.value) {
    error = std::string("SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_MAX come together; only ") +
            (lo.value ? lo.name : hi.name) + " is set";
    return std::nullopt;
  } else if (count.value) {
    if (*count.value == 0 || *count.value > kMaxShardCount) {
      error = count_error(*count.value) + " (" + assign(count) + ")";
      return std::nullopt;
    }
    if (*id.value >= *count.value) {
      error = assign(id) + " is not below " + assign(count) +
              " (without SLURM_ARRAY_TASK_MIN the tasks must be 0 to COUNT-1)";
      return std::nullopt;
    }
    s.k = static_cast<std::uint32_t>(*id.value);
    s.m = static_cast<std::uint32_t>(*count.value);
    s.source = assign(id) + " of " + assign(count);
  } else {
    error = assign(id) +
            " without SLURM_ARRAY_TASK_COUNT or SLURM_ARRAY_TASK_MIN and _MAX: the number of "
            "shards is unknown";
    return std::nullopt;
  }
  return s;
}

// K/M of a Kubernetes Indexed Job, or nullopt with `error` empty when
// JOB_COMPLETION_INDEX is not set. `m`: the count of "auto/M", if given.
std::optional<Shard> from_kubernetes(const Environment& env, std::optional<std::uint64_t> m,
                                     std::string& error) {
  Var index{};
  if (auto e = read_var(env, "JOB_COMPLETION_INDEX", index)) {
    error = *e;
    return std::nullopt;
  }
  if (index.text == nullptr) return std::nullopt;
  if (!m) {
    error = assign(index) +
            " (a Kubernetes Indexed Job) gives the index but not the number of shards: use "
            "--shard auto/M with M the Job's completions";
    return std::nullopt;
  }
  if (*index.value >= *m) {
    error = assign(index) + " is not below the " + std::to_string(*m) + " shards of auto/" +
            std::to_string(*m);
    return std::nullopt;
  }
  Shard s;
  s.k = static_cast<std::uint32_t>(*index.value);
  s.m = static_cast<std::uint32_t>(*m);
  s.source = assign(index) + " of " + std::to_string(*m);
  return s;
}

}  // namespace

Environment process_environment() {
  return [](const char* name) -> const char* { return std::getenv(name); };
}

std::optional<std::string> resolve_shard(std::string_view spec, const Environment& env,
                                         Shard& shard) {
  const std::string usage =
      "expects K/M with 0 <= K < M (e.g. 0/2 and 1/2), auto or auto/M, got \"" + std::string(spec) +
      "\"";
  const std::size_t slash = spec.find('/');
  const std::string_view head = spec.substr(0, slash);
  std::optional<std::uint64_t> m;
  if (slash != std::string_view::npos) {
    m = whole(spec.substr(slash + 1));
    if (!m) return usage;
    if (*m == 0 || *m > kMaxShardCount) return count_error(*m);
  }
  if (head != "auto") {
    const auto k = whole(head);
    if (!k || !m) return usage;
    if (*k >= *m) return usage;
    shard = {static_cast<std::uint32_t>(*k), static_cast<std::uint32_t>(*m), {}};
    return std::nullopt;
  }
  std::string slurm_error, k8s_error;
  const auto slurm = from_slurm(env, slurm_error);
  if (!slurm_error.empty()) return "auto: " + slurm_error;
  const auto k8s = from_kubernetes(env, m, k8s_error);
  if (!k8s_error.empty()) return "auto: " + k8s_error;
  if (slurm && m && slurm->m != *m) {
    return "auto/" + std::to_string(*m) + ", but the Slurm array has " + std::to_string(slurm->m) +
           " tasks (" + slurm->source + ")";
  }
  if (slurm && k8s && (slurm->k != k8s->k || slurm->m != k8s->m)) {
    return "auto: the Slurm array task (" + slurm->source + ") and the Kubernetes Indexed Job (" +
           k8s->source + ") name different shards";
  }
  if (!slurm && !k8s) {
    return "auto: neither a Slurm array job (SLURM_ARRAY_TASK_ID) nor a Kubernetes Indexed Job "
           "(JOB_COMPLETION_INDEX) in the environment; give --shard K/M";
  }
  shard = slurm ? *slurm : *k8s;
  return std::nullopt;
}

}  // namespace gur::compare
