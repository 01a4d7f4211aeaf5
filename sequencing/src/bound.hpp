// The one admissible "sum of cheapest options" bound (docs/solvers.md
// "Bounds", docs/heuristics.md): every object still to be removed costs at
// least its cheapest option bound whatever is removed first (monotonicity of
// the oracle, crp/problem.hpp), so the sum over the remaining objects is a
// consistent lower bound on the cost to go. dp, astar (beneath its
// exit-visiting bound, exact_common.hpp) and every heuristic use it. Not a
// public header.
#pragma once

#include <crp/problem.hpp>

#include <vector>

namespace crp::kit {

struct CheapestBound {
  std::vector<double> min_cost;  // per object; kInf for an object without bounds
  double total = 0.0;            // sum over the objects with bounds (finite)
  bool all_removable = true;     // false: some object can never be removed
};
CheapestBound cheapest_bound(const Problem& p);

// Sum of min_cost over the objects not in `removed` (kInf if one of them can
// never be removed).
double remaining_bound(const CheapestBound& b, const ObjectSet& removed);

}  // namespace crp::kit
