// Internals shared by the abstract and the gadget benchmark: one solver run,
// the table cells made from runs, the exact solvers to compare.
#pragma once

#include <crp/solver.hpp>

#include <string>
#include <vector>

namespace crp::bench {

struct Run {
  Result r;
  bool solved() const { return r.status == Status::optimal || r.status == Status::infeasible; }
};

// The exact solvers to compare: `names`, or every exact solver of the
// registry in its order; UsageError for an unknown or a heuristic one, and
// for a name with parameters ("astar:balance=0": every run uses defaults).
std::vector<const SolverInfo*> exact_solvers(const std::vector<std::string>& names);

// "k/n" solved.
std::string solved_cell(const std::vector<Run>& runs);
// Median time where unsolved runs count as +inf (so "> limit" shows when most fail).
std::string median_time_cell(const std::vector<Run>& runs, double limit);
// The median of one counter of the runs.
double median_of(const std::vector<Run>& runs, double (*field)(const Result&));

// Throws std::logic_error when two proven optima differ; `what` names the seed.
void check_agree(const Result& a, const Result& b, const std::string& what);

// `name` padded with spaces to `width` (the progress lines' solver column).
std::string padded(const std::string& name, std::size_t width);

long peak_rss_kib();

}  // namespace crp::bench

namespace crp::bench {

// The resolved settings of one `crp bench` run.
struct Plan {
  std::vector<int> sizes;
  int seeds = 0;
  double limit = 0;                          // seconds per solver run
  RunOptions ro;                             // limits (the seed is set per instance)
  std::vector<const SolverInfo*> exact;      // compared side by side; exact[0] is the reference
  std::vector<const SolverInfo*> others;     // every other registered solver: its gap
  std::size_t width = 0;                     // longest exact solver name
};

// The gadget-instance table (gadget_bench.cpp), markdown.
std::string gadget_tables(Plan plan, std::ostream& log);

// One progress line's solver part: "NAME status=... cost=... lb=... time=...s expanded=...".
std::string run_fields(const Plan& plan, const SolverInfo& s, const Result& r);

}  // namespace crp::bench
