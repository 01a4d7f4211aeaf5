// Benchmarks of the solvers (docs/performance.md): `crp bench` on random
// abstract instances and the reduction's gadget instances, `crp scene bench`
// on generated geometric scenes (paper Section 6.1 settings), and `crp bench
// lmcut`, which measures astar's root bound against LM-cut. Benchmarks, not
// tests: they measure wall-clock time. Each returns its markdown report and
// writes one progress line per solver run to `log`; the command line prints.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace crp {
struct Instance;  // crp/model.hpp
}

namespace crp::bench {

// `crp bench`: the exact solvers side by side on each random instance (the
// first one also reports its table bytes per state), every other registered
// solver for its gap to the proven optimum (paper Section 6's comparison of
// the greedy methods against the optimum).
struct AbstractSpec {
  bool quick = false;             // n = 10, 20, at most 2 seeds and 5 s per run
  int seeds = 5;
  double time_limit = 60.0;       // per solver run, seconds
  double max_gib = 8.0;           // memory cap of each solver's tables
  std::vector<int> sizes;         // empty: 10 20 30 40 60 (quick: 10 20)
  bool gadgets = false;           // also the reduction's gadget instances (paper Section 4)
  std::vector<std::string> exact; // empty: every exact solver of the registry, in its order
};
// Throws crp::UsageError for bad settings, std::logic_error when two exact
// solvers disagree on an optimum.
std::string run_abstract(const AbstractSpec& spec, std::ostream& log);

// `crp scene bench`: how far the exact solver goes on generated scenes, side
// by side with a heuristic, each on its own freshly built oracle.
struct SceneSpec {
  std::vector<std::string> settings{"SRN", "SRO", "SAN", "CRN"};
  std::vector<int> sizes{20, 40, 60, 80, 100};
  int seeds = 3;
  int exits = 1;
  int probes = 20;               // random removed sets for the per-query oracle time
  double time_limit = 60.0;
  bool keep_going = false;       // run larger n even after every seed hit the limit
  std::string exact = "astar", heuristic = "greedy";
};
std::string run_scene(const SceneSpec& spec, std::ostream& log);

// `crp bench lmcut` (bench/src/lmcut.cpp; docs/performance.md, "The root
// bound against LM-cut"): a measuring tool for astar's root bound. The
// LM-cut value (Helmert & Domshlak, ICAPS 2009) at the initial state of the
// delete relaxation of the whole STRIPS task that `crp export pddl` writes
// (moves at travel* cost, one action per object and option; unscaled
// costs). kInf when the relaxation has no plan. `hmax` is h^max(goal) before
// the first cut; `cuts` is the number of landmarks found.
struct LmcutValue {
  double h = 0.0;
  double hmax = 0.0;
  int cuts = 0;
};
LmcutValue lmcut_initial(const Instance& inst);

// One instance: LM-cut; astar's root bound (default parameters, nothing
// expanded: min(greedy plan, h(root)), what `crp solve --max-states 1`
// reports); astar's lower bound once the root is expanded (`crp solve
// --max-states 2`: the least f among the root's successors); and the optimum
// if astar proves it within `time_limit` seconds (`proved`; optimum kInf
// when infeasible).
struct LmcutRow {
  std::string name;
  int objects = 0;
  double lmcut = 0.0, root_bound = 0.0, after_root = 0.0, optimum = 0.0;
  bool proved = false;
};
LmcutRow lmcut_row(const Instance& inst, const std::string& name, double time_limit);
// root_bound >= lmcut up to a relative 1e-9 (both kInf counts as >=).
bool root_at_least_lmcut(const LmcutRow& r);
// The markdown table of the rows and a summary line (how many rows have
// h(root) >= LM-cut, the worst ratio h(root) / LM-cut, how many have the
// --max-states 2 bound >= LM-cut).
std::string lmcut_table(const std::vector<LmcutRow>& rows);
// Reads each crp-abstract file (named by its file name without .json),
// writes one progress line per file to `log`, returns lmcut_table. Throws
// UsageError for a non-positive time limit, InputError for a bad file.
std::string run_lmcut(const std::vector<std::string>& files, double time_limit, std::ostream& log);

// The median of `v` (NaN when empty); the mean of two middle values.
double median(std::vector<double> v);

}  // namespace crp::bench
