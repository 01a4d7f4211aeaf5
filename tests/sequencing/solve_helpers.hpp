// Small helpers shared by the sequencing tests: run a registered solver by
// spec with counted limits, and compare costs with the tolerance the tests
// use everywhere (1e-9 relative, at least 1e-9 absolute).
#pragma once
#include <crp/solver.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace crp_test {

inline crp::Result run(const crp::Problem& p, const std::string& spec, crp::Limits lim = {}) {
  crp::RunOptions opt;
  opt.limits = lim;
  return crp::solve(p, crp::parse_solver_spec(spec), opt);
}

inline bool close(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(b)); }

}  // namespace crp_test
