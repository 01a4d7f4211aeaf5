// The sum-of-cheapest-options bound (see bound.hpp; docs/solvers.md "Bounds").
#include "bound.hpp"

#include <algorithm>

namespace crp::kit {

CheapestBound cheapest_bound(const Problem& p) {
  CheapestBound b;
  const int n = p.num_objects();
  b.min_cost.assign(n, kInf);
  for (int k = 0; k < n; ++k) {
    for (const auto& ob : p.bounds(k)) b.min_cost[k] = std::min(b.min_cost[k], ob.cost);
    if (b.min_cost[k] < kInf) b.total += b.min_cost[k];
    else b.all_removable = false;
  }
  return b;
}

double remaining_bound(const CheapestBound& b, const ObjectSet& removed) {
  double h = 0.0;
  const int n = static_cast<int>(b.min_cost.size());
  for (int k = 0; k < n; ++k)
    if (!removed.has(k)) h += b.min_cost[k];
  return h;
}

}  // namespace crp::kit
