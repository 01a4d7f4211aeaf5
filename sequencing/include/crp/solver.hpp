// Solvers and their registry (paper Section 5: exact DP, Eq. (1)/(2), and the
// heuristics of Section 5.2). One entry point, solve(); one registry table
// whose declared parameters drive `crp solvers`, `--solver name:k=v` parsing,
// range checks and the plan file's `params`. Solvers see only crp::Problem.
#pragma once

#include <crp/problem.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace crp {

enum class Status { optimal, feasible, infeasible, unknown };
std::string_view status_name(Status s);

struct Result {
  Status status = Status::unknown;
  double cost = kInf;          // sum of step costs (kInf when no plan)
  double lower_bound = 0.0;    // proven lower bound on the optimum
  std::vector<Step> steps;
  std::uint64_t expanded = 0;  // states expanded (solver-specific unit, documented)
  std::uint64_t stored = 0;    // states stored at the peak
  std::uint64_t peak_bytes = 0;  // solver's own data structures at the peak
  double time_s = 0.0;
  std::string stop_reason;     // "", "time-limit", "state-limit", "memory-limit", ...
  int deferred = -1;           // voronoi: objects left to the final all-exit pass; -1 for other solvers
};

struct ParamSpec {
  std::string name;
  bool integer = false;
  double def = 0.0;
  double lo = 0.0;
  double hi = 0.0;
  std::string help;
  // Non-empty: a named choice. `--solver name:key=NAME` takes one of these
  // names, the value is its index (integer, lo 0, hi size-1), and plans
  // record the name.
  std::vector<std::string> choices = {};
};

using ParamValues = std::map<std::string, double>;  // every declared param, defaults filled in

// The default memory cap: half of this machine's physical memory, at least
// 256 MiB (8 GiB where the size cannot be read). docs/solvers.md "Limits".
std::uint64_t default_max_memory();

struct Limits {
  double time_limit_s = kInf;                 // wall clock, for users; tests use counts
  std::uint64_t max_states = 50'000'000;      // stored-state cap
  std::uint64_t max_bytes = default_max_memory();     // cap on the solver's own tables (counted)
  std::uint64_t max_resident = default_max_memory();  // cap on the process's resident memory (measured)
  std::uint64_t max_expansions = UINT64_MAX;  // counted budget (deterministic)
  // The instant time_limit_s and Result::time_s count from; unset (the
  // epoch), solve() sets it to its own start. The CLI sets it to the
  // command's start, so reading the input and building a scene's oracle
  // count too; runs inside a solver inherit it.
  std::chrono::steady_clock::time_point started{};
};

struct RunOptions {
  std::uint64_t seed = 1;
  Limits limits;
};

struct SolverInfo {
  std::string name;
  bool exact = false;
  std::string summary;
  std::vector<ParamSpec> params;
  // True for methods that need positions (Problem::exit_regions(): scenes);
  // on an abstract instance they refuse with a UsageError.
  bool scenes_only = false;
  std::function<Result(const Problem&, const ParamValues&, const RunOptions&)> run;
};

// Every registered solver, in a fixed order.
const std::vector<SolverInfo>& solver_registry();
const SolverInfo* find_solver(std::string_view name);

struct SolverChoice {
  const SolverInfo* info = nullptr;
  ParamValues params;
};
// Parses "name" or "name:k=v,k2=v2" against the registry; unknown names,
// unknown keys, non-numbers and out-of-range values throw UsageError.
SolverChoice parse_solver_spec(std::string_view spec);

// Runs a solver and fills time_s. Checks nothing about the plan.
Result solve(const Problem& p, const SolverChoice& choice, const RunOptions& opt);

// crp-plan v1 for an abstract instance (names resolved through `p`).
nlohmann::json plan_to_json(const Problem& p, std::string_view instance_name,
                            const SolverChoice& choice, const RunOptions& opt,
                            const Result& r);

}  // namespace crp
