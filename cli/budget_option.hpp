// --max-seconds and progress lines for the long commands (gur partition,
// gur slice): a gur::fast::Budget whose deadline is --max-seconds from the
// start of the command and whose progress hook writes one whole line to
// standard error after 2 s, then at most every 5 s — nothing for quick runs.
#pragma once

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "common.hpp"
#include "gur/fast/budget.hpp"
#include "options.hpp"

namespace gur::cli {

/// The value of --max-seconds when not given: no limit.
inline constexpr double kNoMaxSeconds = std::numeric_limits<double>::quiet_NaN();

/// A budget for the whole command, `command` naming it in the lines
/// ("gur partition"). `what` (shared, settable between stages) says which
/// computation runs ("exact partition").
class CommandBudget {
 public:
  CommandBudget(std::string command, double max_seconds)
      : command_(std::move(command)),
        max_seconds_(max_seconds),
        start_(gur::fast::Budget::Clock::now()),
        next_line_(start_ + std::chrono::seconds(2)),
        what_(std::make_shared<std::string>()) {
    if (!std::isnan(max_seconds)) {
      // Capped at a year: the sum below must not overflow the clock.
      const double s = std::min(max_seconds, 3.15e7);
      budget_.deadline = start_ + std::chrono::duration_cast<gur::fast::Budget::Clock::duration>(
                                      std::chrono::duration<double>(s));
    }
    budget_.progress = [this](const gur::fast::Progress& p) {
      const auto now = gur::fast::Budget::Clock::now();
      if (now < next_line_) return true;
      next_line_ = now + std::chrono::seconds(5);
      std::string line = command_ + ": " + *what_ + ": " + p.stage + " " + std::to_string(p.done);
      if (p.total > 0) line += "/" + std::to_string(p.total);
      char buf[64];
      std::snprintf(buf, sizeof buf, ", %.1f s", seconds());
      line += buf;
      std::cerr << line + "\n" << std::flush;
      return true;
    };
  }
  CommandBudget(const CommandBudget&) = delete;
  CommandBudget& operator=(const CommandBudget&) = delete;

  const gur::fast::Budget& budget() const { return budget_; }
  void set_what(std::string w) { *what_ = std::move(w); }
  double seconds() const {
    return std::chrono::duration<double>(gur::fast::Budget::Clock::now() - start_).count();
  }
  /// Throws BudgetExceeded when the deadline has passed (between stages).
  void check(const char* stage) const { gur::fast::BudgetGuard(budget_).check(stage, 0); }

  /// "gur partition: stopped after 3.0 s (--max-seconds 3): exact partition: deadline
  /// reached during triple events (candidate contacts), 120/400".
  std::string stopped(const gur::fast::BudgetExceeded& e) const {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "%s: stopped after %.1f s (--max-seconds %g): ", command_.c_str(), seconds(),
                  max_seconds_);
    std::string s = buf;
    s += *what_ + ": " + e.what();
    if (e.where().total > 0 || e.where().done > 0) {
      s += ", " + std::to_string(e.where().done);
      if (e.where().total > 0) s += "/" + std::to_string(e.where().total);
    }
    return s + "; the output is incomplete (raise --max-seconds)";
  }

 private:
  std::string command_;
  double max_seconds_;
  gur::fast::Budget::Clock::time_point start_;
  gur::fast::Budget::Clock::time_point next_line_;
  std::shared_ptr<std::string> what_;
  gur::fast::Budget budget_;
};

/// Adds --max-seconds to a long command (a positive number of seconds, up
/// to a year; unset: no limit).
inline void add_max_seconds_option(CLI::App& cmd, double& max_seconds) {
  cmd.add_option("--max-seconds", max_seconds,
                 "Stop after this many seconds (wall clock) with exit 1 and a message saying "
                 "where; default: no limit. Runs longer than 2 s write progress lines to "
                 "standard error")
      ->check(positive_at_most(3.15e7));
}

/// Runs `body(budget)` under a CommandBudget of `max_seconds`: a budget that
/// runs out ends the command with its message and kExitFailed.
template <typename Body>
int run_with_budget(const char* command, double max_seconds, Body&& body) {
  CommandBudget cb(command, max_seconds);
  try {
    return body(cb);
  } catch (const gur::fast::BudgetExceeded& e) {
    std::cout << std::flush;
    std::cerr << cb.stopped(e) << '\n';
    return kExitFailed;
  }
}

}  // namespace gur::cli
