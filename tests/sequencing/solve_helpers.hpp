// Small helpers shared by the sequencing tests: run a registered solver by
// spec with counted limits, and compare costs with the tolerance the tests
// use everywhere (1e-9 relative, at least 1e-9 absolute).
#pragma once
#include <crp/solver.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace crp_test {

inline crp::Result run(const crp::Problem& p, const std::string& spec, crp::Limits lim = {}) {
  crp::RunOptions opt;
  opt.limits = lim;
  return crp::solve(p, crp::parse_solver_spec(spec), opt);
}

// An oracle with exit regions, for the methods that need them (voronoi,
// paper Section 5.4) on abstract instances: each object belongs to the enter
// exit of its cheapest option bound (ties: lower exit). Everything else is
// forwarded unchanged.
class WithRegions final : public crp::Problem {
 public:
  explicit WithRegions(const crp::Problem& p) : p_(p) {}
  int num_objects() const override { return p_.num_objects(); }
  int num_exits() const override { return p_.num_exits(); }
  int start() const override { return p_.start(); }
  double travel(int from, int to) const override { return p_.travel(from, to); }
  void available(const crp::ObjectSet& removed, std::vector<crp::Move>& out) const override {
    p_.available(removed, out);
  }
  const std::vector<crp::OptionBound>& bounds(int k) const override { return p_.bounds(k); }
  std::vector<std::vector<int>> interactions() const override { return p_.interactions(); }
  std::string object_name(int k) const override { return p_.object_name(k); }
  std::string exit_name(int e) const override { return p_.exit_name(e); }
  std::vector<int> exit_regions() const override {
    std::vector<int> out(p_.num_objects(), 0);
    for (int k = 0; k < p_.num_objects(); ++k) {
      double best = crp::kInf;
      for (const auto& b : p_.bounds(k))
        if (b.cost < best || (b.cost == best && b.enter < out[k])) best = b.cost, out[k] = b.enter;
    }
    return out;
  }

 private:
  const crp::Problem& p_;
};

inline bool close(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(b)); }

}  // namespace crp_test
