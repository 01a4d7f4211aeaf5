// The table cells and checks shared by the benchmarks (bench/src/runs.hpp).
#include "runs.hpp"

#include <crp/bench.hpp>
#include <crp/error.hpp>
#include <crp/format.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace crp::bench {

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

std::vector<const SolverInfo*> exact_solvers(const std::vector<std::string>& names) {
  std::vector<const SolverInfo*> out;
  if (names.empty()) {
    for (const auto& s : solver_registry())
      if (s.exact) out.push_back(&s);
  }
  for (const auto& n : names) {
    const SolverChoice c = parse_solver_spec(n);
    if (!c.info->exact) throw UsageError("bench: '" + n + "' is not an exact solver");
    // The table and the runs know solvers by name: a parameter would be
    // dropped without a word, so it is refused.
    if (n != c.info->name)
      throw UsageError("bench: --exact takes solver names only, not parameters: '" + n + "'");
    out.push_back(c.info);
  }
  if (out.empty()) throw UsageError("bench: no exact solver to compare");
  return out;
}

std::string solved_cell(const std::vector<Run>& runs) {
  int c = 0;
  for (const auto& x : runs) c += x.solved();
  return std::to_string(c) + "/" + std::to_string(runs.size());
}

std::string median_time_cell(const std::vector<Run>& runs, double limit) {
  std::vector<double> t;
  for (const auto& x : runs) t.push_back(x.solved() ? x.r.time_s : kInf);
  const double m = median(t);
  if (std::isinf(m)) return "> " + fmt::fixed(limit, 0) + " s";
  return fmt::fixed(m, m < 0.01 ? 4 : 2) + " s";
}

double median_of(const std::vector<Run>& runs, double (*field)(const Result&)) {
  std::vector<double> x;
  for (const auto& r : runs) x.push_back(field(r.r));
  return median(x);
}

void check_agree(const Result& a, const Result& b, const std::string& what) {
  if (std::fabs(a.cost - b.cost) > 1e-9 * std::max(1.0, a.cost)) throw std::logic_error(what);
}

std::string padded(const std::string& name, std::size_t width) {
  return name.size() >= width ? name : name + std::string(width - name.size(), ' ');
}

long peak_rss_kib() {
  std::ifstream st("/proc/self/status");
  std::string line;
  while (std::getline(st, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

}  // namespace crp::bench
