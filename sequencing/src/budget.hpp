// The one run budget of every solver (docs/solvers.md "Limits and what they
// return"; docs/heuristics.md): each limit of crp::Limits is honoured by the
// same rule in dp, astar and the Section 5.2 heuristics. A solver calls
// spend() before each expansion (its own unit, documented in the solver)
// with the states and bytes it holds at that moment; a limit L on a quantity
// q is hit when q >= L. The clock is read at every check; the process's
// resident memory (against max_resident, so the cap holds for the oracle's
// caches too) on every `clock_every`-th.
// Once hit, the budget stays spent and reason() names the limit with the
// stop_reason strings of crp::Result. Not a public header.
#pragma once

#include <crp/solver.hpp>

#include <chrono>
#include <cstdint>
#include <string>

namespace crp::kit {

class Budget {
 public:
  // The resident memory is read on the first check and then on every
  // `clock_every`-th one (the exact solvers expand cheap states and pass
  // 256; the heuristics read it at every check); the wall clock at every
  // check. Counted limits are exact.
  explicit Budget(const Limits& lim, unsigned clock_every = 1);

  // Checks every limit against the expansions spent so far and the given
  // holdings; returns false (and sets reason()) when one is hit, otherwise
  // counts one expansion and returns true. Order: expansions, states, bytes,
  // resident memory, time.
  bool spend(std::uint64_t stored = 0, std::uint64_t bytes = 0);
  // The state and byte caps alone, for growth inside an expansion (no
  // expansion counted, no clock read).
  bool hold(std::uint64_t stored, std::uint64_t bytes);
  // The time limit alone, for work between expansions (no expansion
  // counted): false, with reason() "time-limit", once it has passed.
  bool in_time();
  // The completion allowance (docs/solvers.md "Limits and what they
  // return"): after the time limit a solver may still finish a plan it
  // holds with the greedy rollout, for at most kCompletionGrace seconds.
  // False once that has passed too (always true without a time limit).
  bool may_complete() const;
  static constexpr double kCompletionGrace = 0.25;
  // Keeps time for a completion: the time limit counts as reached that many
  // average expansions (of this budget so far) early, at most half the
  // limit, so finishing the solver's fallback plan with `steps` rollout
  // steps still fits (beam and lookahead, whose fallback is a prefix).
  void reserve_steps(std::uint64_t steps) { reserve_steps_ = steps; }
  // Whether `steps` more expansions, at this budget's average rate so far,
  // would end within the completion allowance: an optional improvement at a
  // stop (astar, dp) is tried only then.
  bool can_complete(std::uint64_t steps) const;

  std::uint64_t expanded() const { return expanded_; }
  bool stopped() const { return !reason_.empty(); }
  const std::string& reason() const { return reason_; }
  double elapsed() const;
  const Limits& limits() const { return lim_; }

 private:
  bool hit(std::uint64_t stored, std::uint64_t bytes);
  double seconds_per_expansion() const;  // this budget's average so far (0 before the first)
  double reserve() const;                // seconds kept for reserve_steps()
  bool over_caps(std::uint64_t stored, std::uint64_t bytes);

  Limits lim_;
  unsigned clock_every_ = 1;
  std::chrono::steady_clock::time_point t0_;     // what the limit counts from (Limits::started)
  std::chrono::steady_clock::time_point built_;  // this budget's own start, for the expansion rate
  std::uint64_t reserve_steps_ = 0;
  std::uint64_t expanded_ = 0;
  std::uint64_t checks_ = 0;
  std::string reason_;
};

}  // namespace crp::kit
