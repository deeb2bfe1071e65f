// A work budget for the long computations (the partitions, the slices): a
// deadline and a progress hook, checked at natural stage boundaries (per
// event polynomial, per candidate root, per slice). When the deadline has
// passed, or the hook asks to stop, the computation ends by throwing
// BudgetExceeded, which says where it stopped; nothing partial is returned.
// Shared by gur::fast and gur::exact. Standard library only.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

namespace gur::fast {

/// Where a computation is: a stage name ("event polynomials", "slices", …)
/// and how far it is through it (`total` 0 when not known in advance).
struct Progress {
  const char* stage = "";
  std::size_t done = 0;
  std::size_t total = 0;
  double seconds = 0.0;  ///< since the computation started
};

/// The computation stopped: the deadline passed or the progress hook
/// returned false. `where` is the last progress reached.
class BudgetExceeded : public std::runtime_error {
 public:
  BudgetExceeded(const std::string& what, Progress where)
      : std::runtime_error(what), where_(where) {}
  const Progress& where() const noexcept { return where_; }

 private:
  Progress where_;
};

/// A deadline and a progress hook. The default budget is unlimited and
/// silent (and costs one branch per check).
struct Budget {
  using Clock = std::chrono::steady_clock;
  /// Stop once Clock::now() is past this.
  std::optional<Clock::time_point> deadline;
  /// Called at every check with the progress so far; return false to stop.
  /// Called often (up to once per event polynomial): keep it cheap, and
  /// throttle any output in the hook itself.
  std::function<bool(const Progress&)> progress;

  bool unlimited() const noexcept { return !deadline && !progress; }
};

/// Checks a budget on behalf of one computation (remembers its start).
class BudgetGuard {
 public:
  explicit BudgetGuard(const Budget& b) : b_(b), start_(Budget::Clock::now()) {}

  double seconds() const {
    return std::chrono::duration<double>(Budget::Clock::now() - start_).count();
  }

  /// Throws BudgetExceeded when the deadline has passed or the hook says stop.
  void check(const char* stage, std::size_t done, std::size_t total = 0) const {
    if (b_.unlimited()) return;
    const auto now = Budget::Clock::now();
    const Progress p{stage, done, total, std::chrono::duration<double>(now - start_).count()};
    if (b_.deadline && now >= *b_.deadline) {
      throw BudgetExceeded(std::string("deadline reached during ") + stage, p);
    }
    if (b_.progress && !b_.progress(p)) {
      throw BudgetExceeded(std::string("stopped by the progress hook during ") + stage, p);
    }
  }

 private:
  const Budget& b_;
  Budget::Clock::time_point start_;
};

/// The stage a multi-stage computation is in and how far it is, checked
/// against its guard at each step: the float and the exact partitions both
/// report their stages through it (docs/cell-partition.md names the stages).
class StageProgress {
 public:
  StageProgress(const BudgetGuard& guard, const char* first_stage)
      : guard_(guard), stage_(first_stage) {}

  /// Starts a stage of n steps (0: not known) and checks the budget.
  void begin(const char* name, std::size_t n) {
    stage_ = name;
    done_ = 0;
    total_ = n;
    check();
  }
  /// One step of the current stage done; checks the budget.
  void step() { guard_.check(stage_, ++done_, total_); }
  /// Checks the budget without a step.
  void check() const { guard_.check(stage_, done_, total_); }

 private:
  const BudgetGuard& guard_;
  const char* stage_;
  std::size_t done_ = 0, total_ = 0;
};

}  // namespace gur::fast
