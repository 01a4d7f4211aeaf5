// The test reference for the exact solvers: a permutation enumerator for the
// abstract CRP (paper Section 5.1's exhaustive search, n <= 8). It shares no
// code with the solvers: it reads only the Instance data, computes its own
// Floyd-Warshall closure, checks every requirement from the order itself,
// and picks the best option per object by a tiny DP over the robot's exit.
#pragma once

#include <crp/solver.hpp>

#include <limits>
#include <stdexcept>
#include <vector>

namespace crp::test {

struct BruteResult {
  bool feasible = false;
  double cost = std::numeric_limits<double>::infinity();
  long long permutations = 0;  // complete orders examined
};

namespace brute_detail {

struct Ctx {
  const Instance* inst = nullptr;
  int n = 0, E = 0;
  std::vector<std::vector<double>> T;  // own closure of exit_travel
  std::vector<char> used;
  BruteResult res;
};

inline bool all_removed(const Ctx& c, const Option& o) {
  for (int r : o.requires_)
    if (!c.used[r]) return false;
  return true;
}

// dp[e]: least cost of the current prefix ending with the robot at exit e.
inline void enumerate(Ctx& c, int depth, const std::vector<double>& dp) {
  const double inf = std::numeric_limits<double>::infinity();
  if (depth == c.n) {
    ++c.res.permutations;
    for (double v : dp)
      if (v < c.res.cost) c.res.cost = v;
    c.res.feasible = c.res.cost < inf;
    return;
  }
  for (int k = 0; k < c.n; ++k) {
    if (c.used[k]) continue;
    std::vector<double> next(c.E, inf);
    bool any = false;
    for (const Option& o : c.inst->objects[k].options) {
      if (!all_removed(c, o)) continue;  // requirement of the option not met by the prefix
      for (int e = 0; e < c.E; ++e) {
        if (dp[e] == inf) continue;
        const double v = dp[e] + c.T[e][o.enter] + o.cost;
        if (v < next[o.leave]) next[o.leave] = v;
        any = true;
      }
    }
    if (!any) continue;  // k cannot come next: no order with this prefix works
    c.used[k] = 1;
    enumerate(c, depth + 1, next);
    c.used[k] = 0;
  }
}

}  // namespace brute_detail

inline BruteResult brute_force(const Instance& inst) {
  brute_detail::Ctx c;
  c.inst = &inst;
  c.n = static_cast<int>(inst.objects.size());
  c.E = static_cast<int>(inst.exits.size());
  if (c.n > 8) throw std::invalid_argument("brute_force: n <= 8 only");
  c.T = inst.exit_travel;
  if (c.T.empty()) c.T.assign(c.E, std::vector<double>(c.E, 0.0));
  for (int i = 0; i < c.E; ++i) c.T[i][i] = 0.0;
  for (int m = 0; m < c.E; ++m)
    for (int i = 0; i < c.E; ++i)
      for (int j = 0; j < c.E; ++j)
        if (c.T[i][m] + c.T[m][j] < c.T[i][j]) c.T[i][j] = c.T[i][m] + c.T[m][j];
  c.used.assign(c.n, 0);
  std::vector<double> dp(c.E, std::numeric_limits<double>::infinity());
  dp[inst.start] = 0.0;
  brute_detail::enumerate(c, 0, dp);
  return c.res;
}

}  // namespace crp::test
