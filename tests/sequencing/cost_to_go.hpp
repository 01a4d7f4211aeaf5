// The exact cost to go of a small crp-abstract instance, by the tests' own
// memoised recursion over (removed set, exit) from the Instance data alone
// (no solver code), and the small random instances the bound tests sweep:
// shared by bound_test.cpp, balance_test.cpp and key_routes_test.cpp
// (docs/solvers.md "Bounds"); and a named object for hand-made instances.
#pragma once

#include <crp/model.hpp>
#include <crp/problem.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace crp_test {

constexpr double kInfD = std::numeric_limits<double>::infinity();

// Exact cost to go from (mask, exit), by the test's own recursion.
struct CostToGo {
  const crp::Instance& in;
  int n, E;
  std::vector<std::vector<double>> T;
  std::vector<double> memo;  // (mask * E + exit), NaN = unknown

  explicit CostToGo(const crp::Instance& inst)
      : in(inst), n(static_cast<int>(inst.objects.size())), E(static_cast<int>(inst.exits.size())),
        T(inst.exit_travel), memo(static_cast<std::size_t>(1u << n) * E, std::numeric_limits<double>::quiet_NaN()) {
    for (int i = 0; i < E; ++i) T[i][i] = 0.0;
    for (int m = 0; m < E; ++m)
      for (int i = 0; i < E; ++i)
        for (int j = 0; j < E; ++j) T[i][j] = std::min(T[i][j], T[i][m] + T[m][j]);
  }
  double operator()(unsigned mask, int e) {
    if (mask == (1u << n) - 1) return 0.0;
    double& slot = memo[static_cast<std::size_t>(mask) * E + e];
    if (slot == slot) return slot;
    double best = kInfD;
    for (int k = 0; k < n; ++k) {
      if ((mask >> k) & 1) continue;
      for (const auto& o : in.objects[k].options) {
        bool ok = true;
        for (int r : o.requires_) ok = ok && ((mask >> r) & 1);
        if (ok) best = std::min(best, T[e][o.enter] + o.cost + (*this)(mask | (1u << k), o.leave));
      }
    }
    return slot = best;
  }
};

inline crp::ObjectSet set_of(unsigned mask, int n) {
  crp::ObjectSet s(n);
  for (int k = 0; k < n; ++k)
    if ((mask >> k) & 1) s.add(k);
  return s;
}

inline crp::Instance instance(std::uint64_t seed) {
  crp::RandomSpec s;
  s.objects = 2 + static_cast<int>(seed % 6);
  s.exits = 1 + static_cast<int>(seed % 5);          // 1..5 exits
  s.same_exit_prob = (seed % 3 == 0) ? 0.6 : 0.0;    // mostly robot-moving options
  s.req_prob = 0.3;
  s.allow_cycles = seed % 2 == 0;  // cycles are where the landmarks pay
  s.seed = seed;
  return crp::random_instance(s);
}

inline crp::Object object(const std::string& name, std::vector<crp::Option> opts) {
  crp::Object o;
  o.name = name;
  o.options = std::move(opts);
  return o;
}

}  // namespace crp_test
