// `crp bench` on random abstract instances (docs/performance.md): each
// instance from crp::random_instance (default RandomSpec apart from size,
// exits and seed, all printed) is solved by every exact solver (dp, paper
// Eq. (1)/(2), and astar with the registry's defaults), which must agree, and
// by every other registered solver for its gap to the proven optimum (paper
// Section 6). One markdown row per (n, exits).
#include "runs.hpp"

#include <crp/bench.hpp>
#include <crp/error.hpp>
#include <crp/format.hpp>
#include <crp/model.hpp>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>
#include <thread>

namespace crp::bench {
namespace {

using fmt::general;

std::uint64_t seed_for(int n, int exits, int i) {
  return static_cast<std::uint64_t>(n) * 1000 + static_cast<std::uint64_t>(exits) * 100 +
         static_cast<std::uint64_t>(i) + 1;
}

Plan plan_from(const AbstractSpec& a) {
  if (a.seeds < 1) throw UsageError("bench: --seeds must be >= 1");
  if (!(a.time_limit > 0)) throw UsageError("bench: --time-limit must be > 0");
  Plan p;
  p.sizes = a.sizes;
  if (p.sizes.empty()) p.sizes = a.quick ? std::vector<int>{10, 20} : std::vector<int>{10, 20, 30, 40, 60};
  for (int n : p.sizes)
    if (n < 1 || n > 100000) throw UsageError("bench: sizes must be in [1, 100000]");
  p.seeds = a.quick ? std::min(a.seeds, 2) : a.seeds;
  p.limit = a.quick ? std::min(a.time_limit, 5.0) : a.time_limit;
  p.ro.limits.time_limit_s = p.limit;
  p.ro.limits.max_bytes = static_cast<std::uint64_t>(a.max_gib * (1ull << 30));
  p.ro.limits.max_states = UINT64_MAX;
  p.exact = exact_solvers(a.exact);
  for (const auto& s : solver_registry())
    if (!s.scenes_only && std::find(p.exact.begin(), p.exact.end(), &s) == p.exact.end()) p.others.push_back(&s);
  for (const auto* s : p.exact) p.width = std::max(p.width, s->name.size());
  return p;
}

std::string header(const Plan& p, double max_gib) {
  const RandomSpec def;
  std::ostringstream md;
  md << "Workload: `crp::random_instance` with the default RandomSpec (options " << def.min_options << "-"
     << def.max_options << ", req_prob " << general(def.req_prob) << ", max_requires " << def.max_requires
     << ", window " << def.window << ", same_exit_prob " << general(def.same_exit_prob) << ", cost ["
     << general(def.cost_lo) << ", " << general(def.cost_hi) << "], travel [" << general(def.travel_lo) << ", "
     << general(def.travel_hi) << "], no cycles); seed = 1000 n + 100 |E| + i, i = 1.." << p.seeds
     << ". Limits per run: " << general(p.limit) << " s, " << general(max_gib) << " GiB of solver tables. "
     << "Hardware threads: " << std::thread::hardware_concurrency() << ".\n\n";
  int cols = 2;
  md << "| n | exits |";
  for (std::size_t e = 0; e < p.exact.size(); ++e) {
    const std::string& s = p.exact[e]->name;
    md << " " << s << " solved | " << s << " time (median) | " << s << " expanded | " << s << " stored |";
    if (e == 0) md << " " << s << " bytes/state |";
    md << " " << s << " peak MiB |";
    cols += e == 0 ? 6 : 5;
  }
  if (p.exact.size() > 1) md << " expansions " << p.exact[0]->name << "/" << p.exact[1]->name << " |", ++cols;
  for (const auto* s : p.others) md << " " << s->name << " gap |";
  md << "\n|";
  for (std::size_t i = 0; i < cols + p.others.size(); ++i) md << "---|";
  md << "\n";
  return md.str();
}

// The per-(n, exits) measurements.
struct Cell {
  std::vector<std::vector<Run>> exact;  // per exact solver
  std::vector<double> ratios, bytes_per_state;
  std::vector<std::vector<double>> gaps;
  std::vector<int> gap_vs_lb;
};

// The gaps of the other solvers on one instance, against a proven optimum,
// else the best lower bound of the exact solvers.
void add_gaps(const Plan& p, const AbstractProblem& prob, const std::vector<Result>& ex, Cell& c) {
  double opt = NAN;
  bool proven = false;
  for (const Result& r : ex)
    if (!proven && r.status == Status::optimal) opt = r.cost, proven = true;
  if (!proven) {
    opt = ex[0].lower_bound;
    for (const Result& r : ex) opt = std::max(opt, r.lower_bound);
  }
  for (std::size_t k = 0; k < p.others.size(); ++k) {
    const Result h = solve(prob, parse_solver_spec(p.others[k]->name), p.ro);
    if (h.status != Status::optimal && h.status != Status::feasible) continue;
    if (!(opt > 0)) continue;
    const double gap = 100.0 * (h.cost - opt) / opt;
    c.gaps[k].push_back(std::fabs(gap) < 1e-9 ? 0.0 : gap);
    if (!proven) ++c.gap_vs_lb[k];
  }
}

void measure(Plan& p, int n, int exits, int i, Cell& c, std::ostream& log) {
  RandomSpec spec;
  spec.objects = n;
  spec.exits = exits;
  spec.seed = seed_for(n, exits, i);
  const Instance inst = random_instance(spec);
  const AbstractProblem prob(inst);
  p.ro.seed = spec.seed;
  std::vector<Result> ex;
  for (const auto* s : p.exact) ex.push_back(solve(prob, parse_solver_spec(s->name), p.ro));
  for (std::size_t e = 0; e < ex.size(); ++e)
    log << "  n=" << n << " exits=" << exits << " seed=" << spec.seed << " " << run_fields(p, *p.exact[e], ex[e])
        << " stored=" << ex[e].stored << " peak_bytes=" << ex[e].peak_bytes
        << (ex[e].stop_reason.empty() ? "" : " stop=" + ex[e].stop_reason) << "\n";
  for (std::size_t e = 1; e < ex.size(); ++e)
    if (ex[0].status == Status::optimal && ex[e].status == Status::optimal) {
      check_agree(ex[0], ex[e], "bench: " + p.exact[0]->name + " and " + p.exact[e]->name + " disagree on seed " +
                                    std::to_string(spec.seed));
      if (e == 1) c.ratios.push_back(static_cast<double>(ex[0].expanded) / std::max<double>(1.0, ex[1].expanded));
    }
  if (ex[0].stored > 0) c.bytes_per_state.push_back(static_cast<double>(ex[0].peak_bytes) / ex[0].stored);
  add_gaps(p, prob, ex, c);
  for (std::size_t e = 0; e < ex.size(); ++e) c.exact[e].push_back(Run{ex[e]});
}

std::string row(const Plan& p, int n, int exits, const Cell& c) {
  auto expanded = [](const Result& r) { return static_cast<double>(r.expanded); };
  auto stored = [](const Result& r) { return static_cast<double>(r.stored); };
  auto mib = [](const Result& r) { return static_cast<double>(r.peak_bytes) / (1 << 20); };
  std::ostringstream md;
  md << "| " << n << " | " << exits << " |";
  for (std::size_t e = 0; e < p.exact.size(); ++e) {
    const auto& v = c.exact[e];
    md << " " << solved_cell(v) << " | " << median_time_cell(v, p.limit) << " | "
       << fmt::count(median_of(v, expanded)) << " | " << fmt::count(median_of(v, stored)) << " |";
    if (e == 0) md << " " << fmt::fixed(median(c.bytes_per_state), 1) << " |";
    md << " " << fmt::fixed(median_of(v, mib), 1) << " |";
  }
  if (p.exact.size() > 1) md << " " << (c.ratios.empty() ? std::string("-") : fmt::fixed(median(c.ratios), 0) + "x") << " |";
  for (std::size_t k = 0; k < p.others.size(); ++k) {
    if (c.gaps[k].empty()) {
      md << " - |";
      continue;
    }
    const double mx = *std::max_element(c.gaps[k].begin(), c.gaps[k].end());
    double mean = 0;
    for (double g : c.gaps[k]) mean += g;
    mean /= static_cast<double>(c.gaps[k].size());
    md << " " << fmt::fixed(mean, 1) << "% / " << fmt::fixed(mx, 1) << "%" << (c.gap_vs_lb[k] ? "*" : "") << " |";
  }
  md << "\n";
  return md.str();
}

}  // namespace

std::string run_fields(const Plan& plan, const SolverInfo& s, const Result& r) {
  return padded(s.name, plan.width) + " status=" + std::string(status_name(r.status)) + " cost=" + general(r.cost) +
         " lb=" + general(r.lower_bound) + " time=" + fmt::fixed(r.time_s, 3) + "s expanded=" +
         std::to_string(r.expanded);
}

std::string run_abstract(const AbstractSpec& a, std::ostream& log) {
  Plan p = plan_from(a);
  std::string md = header(p, a.max_gib);
  log << "crp bench: sizes";
  for (int n : p.sizes) log << " " << n;
  log << ", exits 1 and 3, " << p.seeds << " seeds each, time limit " << general(p.limit) << " s\n";
  for (int n : p.sizes)
    for (int exits : {1, 3}) {
      Cell c;
      c.exact.resize(p.exact.size());
      c.gaps.resize(p.others.size());
      c.gap_vs_lb.assign(p.others.size(), 0);
      for (int i = 0; i < p.seeds; ++i) measure(p, n, exits, i, c, log);
      md += row(p, n, exits, c);
      log.flush();
    }
  if (a.gadgets) md += gadget_tables(p, log);
  md += "\nTimes are medians over the seeds, an unsolved run counting as slower than the limit. "
        "Expanded and stored are medians of (set, exit) states; bytes/state = " + p.exact[0]->name +
        " peak table bytes / stored states. "
        "The expansion ratio is the median over seeds where both solvers proved the optimum. "
        "Gaps are mean / max of (cost - optimum) / optimum; * marks rows where some optimum was unknown and "
        "the best proven lower bound was used instead (the gap is then an over-estimate).\n";
  md += "Process peak RSS: " + fmt::fixed(peak_rss_kib() / 1024.0, 0) + " MiB.\n";
  return md;
}

}  // namespace crp::bench
