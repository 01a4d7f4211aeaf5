// `crp bench`: the benchmark of issue 2 (docs/performance.md). It generates
// random abstract instances with crp::random_instance (default RandomSpec
// apart from size, exits and seed, all printed), runs the exact solvers dp
// (paper Eq. (1)/(2)) and astar side by side on each, and every other
// registered solver for its gap to the proven optimum (paper Section 6's
// comparison of greedy methods against the optimum), then prints a markdown
// table. A benchmark, not a test: it measures wall-clock time.
#include "command.hpp"

#include <crp/error.hpp>
#include <crp/mpsat.hpp>
#include <crp/reduction.hpp>
#include <crp/solver.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

namespace crp::cli {
namespace {

struct BenchArgs {
  bool quick = false;
  int seeds = 5;
  double time_limit = 60.0;
  double max_gib = 8.0;
  std::string out;
  std::vector<int> sizes;
  bool gadgets = false;
};

std::uint64_t seed_for(int n, int exits, int i) {
  return static_cast<std::uint64_t>(n) * 1000 + static_cast<std::uint64_t>(exits) * 100 +
         static_cast<std::uint64_t>(i) + 1;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

std::string fmt(double x, int prec = 2) {
  if (std::isnan(x)) return "-";
  if (std::isinf(x)) return "inf";
  std::ostringstream os;
  os << std::fixed << std::setprecision(prec) << x;
  return os.str();
}

std::string fmt_count(double x) {
  if (std::isnan(x)) return "-";
  std::ostringstream os;
  if (x >= 1e6) os << std::fixed << std::setprecision(2) << x / 1e6 << "M";
  else if (x >= 1e4) os << std::fixed << std::setprecision(1) << x / 1e3 << "k";
  else os << std::fixed << std::setprecision(0) << x;
  return os.str();
}

long peak_rss_kib() {
  std::ifstream st("/proc/self/status");
  std::string line;
  while (std::getline(st, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

struct Run {
  Result r;
  bool solved() const { return r.status == Status::optimal || r.status == Status::infeasible; }
};

// Median time where unsolved runs count as +inf (so "> limit" shows when most fail).
std::string median_time(const std::vector<Run>& runs, double limit) {
  std::vector<double> t;
  for (const auto& x : runs) t.push_back(x.solved() ? x.r.time_s : kInf);
  const double m = median(t);
  if (std::isinf(m)) return "> " + fmt(limit, 0) + " s";
  return fmt(m, m < 0.01 ? 4 : 2) + " s";
}

int run_bench(const BenchArgs& a) {
  if (a.seeds < 1) throw UsageError("bench: --seeds must be >= 1");
  if (!(a.time_limit > 0)) throw UsageError("bench: --time-limit must be > 0");
  std::vector<int> sizes = a.sizes;
  if (sizes.empty()) sizes = a.quick ? std::vector<int>{10, 20} : std::vector<int>{10, 20, 30, 40, 60};
  for (int n : sizes)
    if (n < 1 || n > 100000) throw UsageError("bench: sizes must be in [1, 100000]");
  const int seeds = a.quick ? std::min(a.seeds, 2) : a.seeds;
  const double limit = a.quick ? std::min(a.time_limit, 5.0) : a.time_limit;

  RunOptions ro;
  ro.limits.time_limit_s = limit;
  ro.limits.max_bytes = static_cast<std::uint64_t>(a.max_gib * (1ull << 30));
  ro.limits.max_states = UINT64_MAX;

  std::vector<const SolverInfo*> others;
  for (const auto& s : solver_registry())
    if (s.name != "dp" && s.name != "astar") others.push_back(&s);

  const RandomSpec def;
  std::ostringstream md;
  md << "Workload: `crp::random_instance` with the default RandomSpec (options " << def.min_options << "-"
     << def.max_options << ", req_prob " << def.req_prob << ", max_requires " << def.max_requires << ", window "
     << def.window << ", same_exit_prob " << def.same_exit_prob << ", cost [" << def.cost_lo << ", " << def.cost_hi
     << "], travel [" << def.travel_lo << ", " << def.travel_hi << "], no cycles); seed = 1000 n + 100 |E| + i, i = 1.."
     << seeds << ". Limits per run: " << limit << " s, " << a.max_gib << " GiB of solver tables. "
     << "Hardware threads: " << std::thread::hardware_concurrency() << ".\n\n";
  md << "| n | exits | dp solved | dp time (median) | dp expanded | dp stored | dp bytes/state | dp peak MiB "
        "| astar solved | astar time (median) | astar expanded | astar stored | astar peak MiB "
        "| expansions dp/astar |";
  for (const auto* s : others) md << " " << s->name << " gap |";
  md << "\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|";
  for (std::size_t i = 0; i < others.size(); ++i) md << "---|";
  md << "\n";

  std::cout << "crp bench: sizes";
  for (int n : sizes) std::cout << " " << n;
  std::cout << ", exits 1 and 3, " << seeds << " seeds each, time limit " << limit << " s\n";
  for (int n : sizes) {
    for (int exits : {1, 3}) {
      std::vector<Run> dps, astars;
      std::vector<double> ratios, bytes_per_state;
      std::vector<std::vector<double>> gaps(others.size());
      std::vector<int> gap_vs_lb(others.size(), 0);
      for (int i = 0; i < seeds; ++i) {
        RandomSpec spec;
        spec.objects = n;
        spec.exits = exits;
        spec.seed = seed_for(n, exits, i);
        const Instance inst = random_instance(spec);
        const AbstractProblem prob(inst);
        ro.seed = spec.seed;
        Run d{solve(prob, parse_solver_spec("dp"), ro)};
        Run s{solve(prob, parse_solver_spec("astar"), ro)};
        for (const Run* x : {&d, &s})
          std::cout << "  n=" << n << " exits=" << exits << " seed=" << spec.seed << " "
                    << (x == &d ? "dp   " : "astar") << " status=" << status_name(x->r.status)
                    << " cost=" << x->r.cost << " lb=" << x->r.lower_bound << " time=" << fmt(x->r.time_s, 3)
                    << "s expanded=" << x->r.expanded << " stored=" << x->r.stored
                    << " peak_bytes=" << x->r.peak_bytes
                    << (x->r.stop_reason.empty() ? "" : " stop=" + x->r.stop_reason) << "\n";
        if (d.solved() && s.solved() && d.r.status == Status::optimal && s.r.status == Status::optimal) {
          if (std::fabs(d.r.cost - s.r.cost) > 1e-9 * std::max(1.0, d.r.cost))
            throw std::logic_error("bench: dp and astar disagree on seed " + std::to_string(spec.seed));
          ratios.push_back(static_cast<double>(d.r.expanded) / std::max<double>(1.0, s.r.expanded));
        }
        if (d.r.stored > 0) bytes_per_state.push_back(static_cast<double>(d.r.peak_bytes) / d.r.stored);
        // Reference for the gaps: a proven optimum, else the best lower bound.
        double opt = NAN;
        bool proven = false;
        if (d.r.status == Status::optimal) opt = d.r.cost, proven = true;
        else if (s.r.status == Status::optimal) opt = s.r.cost, proven = true;
        else opt = std::max(d.r.lower_bound, s.r.lower_bound);
        for (std::size_t k = 0; k < others.size(); ++k) {
          const Result h = solve(prob, parse_solver_spec(others[k]->name), ro);
          if (h.status != Status::optimal && h.status != Status::feasible) continue;
          if (!(opt > 0)) continue;
          const double gap = 100.0 * (h.cost - opt) / opt;
          gaps[k].push_back(std::fabs(gap) < 1e-9 ? 0.0 : gap);
          if (!proven) ++gap_vs_lb[k];
        }
        dps.push_back(std::move(d));
        astars.push_back(std::move(s));
      }
      auto solved = [&](const std::vector<Run>& v) {
        int c = 0;
        for (const auto& x : v) c += x.solved();
        return std::to_string(c) + "/" + std::to_string(v.size());
      };
      auto med = [&](const std::vector<Run>& v, auto field) {
        std::vector<double> x;
        for (const auto& r : v) x.push_back(static_cast<double>(field(r.r)));
        return median(x);
      };
      auto expanded = [](const Result& r) { return r.expanded; };
      auto stored = [](const Result& r) { return r.stored; };
      auto mib = [](const Result& r) { return static_cast<double>(r.peak_bytes) / (1 << 20); };
      md << "| " << n << " | " << exits << " | " << solved(dps) << " | " << median_time(dps, limit) << " | "
         << fmt_count(med(dps, expanded)) << " | " << fmt_count(med(dps, stored)) << " | "
         << fmt(median(bytes_per_state), 1) << " | " << fmt(med(dps, mib), 1) << " | " << solved(astars) << " | "
         << median_time(astars, limit) << " | " << fmt_count(med(astars, expanded)) << " | "
         << fmt_count(med(astars, stored)) << " | " << fmt(med(astars, mib), 1) << " | "
         << (ratios.empty() ? std::string("-") : fmt(median(ratios), 0) + "x") << " |";
      for (std::size_t k = 0; k < others.size(); ++k) {
        if (gaps[k].empty()) {
          md << " - |";
          continue;
        }
        double mx = *std::max_element(gaps[k].begin(), gaps[k].end());
        double mean = 0;
        for (double g : gaps[k]) mean += g;
        mean /= static_cast<double>(gaps[k].size());
        md << " " << fmt(mean, 1) << "% / " << fmt(mx, 1) << "%" << (gap_vs_lb[k] ? "*" : "") << " |";
      }
      md << "\n";
      std::cout.flush();
    }
  }
  if (a.gadgets) {
    // The reduction's gadget instances (paper Section 4, Theorem 1: three
    // exits M, L, R) built from random MPSAT formulas (mpsat::generate).
    md << "\nGadget instances of the reduction (`crp::reduction::reduce`, 3 exits, default Params) from "
          "`mpsat::generate` formulas (vars, clauses; seed = 100 vars + 10 i + 1, or the next ones while the "
          "instance has fewer than 10 objects):\n\n";
    md << "| vars | clauses | objects (median) | dp solved | dp time (median) | dp expanded | astar solved "
          "| astar time (median) | astar expanded | expansions dp/astar |\n|---|---|---|---|---|---|---|---|---|---|\n";
    const std::vector<std::pair<int, int>> shapes = {{4, 4}, {6, 8}, {10, 15}, {14, 24}};
    for (const auto& [vars, clauses] : shapes) {
      std::vector<Run> dps, astars;
      std::vector<double> objs, ratios;
      for (int i = 0; i < seeds; ++i) {
        // Formulas whose pure-literal normalisation leaves almost nothing
        // (fewer than 10 objects) are skipped: the next seed is taken.
        mpsat::GenSpec g;
        g.vars = vars;
        g.clauses = clauses;
        g.seed = static_cast<std::uint64_t>(100 * vars + 10 * i + 1);
        reduction::Reduced red = reduction::reduce(mpsat::generate(g));
        for (int tries = 0; red.instance.objects.size() < 10 && tries < 9; ++tries) {
          ++g.seed;
          red = reduction::reduce(mpsat::generate(g));
        }
        const AbstractProblem prob(red.instance);
        objs.push_back(prob.num_objects());
        ro.seed = g.seed;
        Run d{solve(prob, parse_solver_spec("dp"), ro)};
        Run s{solve(prob, parse_solver_spec("astar"), ro)};
        for (const Run* x : {&d, &s})
          std::cout << "  gadget vars=" << vars << " clauses=" << clauses << " seed=" << g.seed
                    << " objects=" << prob.num_objects() << " " << (x == &d ? "dp   " : "astar")
                    << " status=" << status_name(x->r.status) << " cost=" << x->r.cost << " lb=" << x->r.lower_bound
                    << " time=" << fmt(x->r.time_s, 3) << "s expanded=" << x->r.expanded
                    << (x->r.stop_reason.empty() ? "" : " stop=" + x->r.stop_reason) << "\n";
        if (d.r.status == Status::optimal && s.r.status == Status::optimal) {
          if (std::fabs(d.r.cost - s.r.cost) > 1e-9 * std::max(1.0, d.r.cost))
            throw std::logic_error("bench: dp and astar disagree on gadget seed " + std::to_string(g.seed));
          ratios.push_back(static_cast<double>(d.r.expanded) / std::max<double>(1.0, s.r.expanded));
        }
        dps.push_back(std::move(d));
        astars.push_back(std::move(s));
      }
      auto solved = [&](const std::vector<Run>& v) {
        int c = 0;
        for (const auto& x : v) c += x.solved();
        return std::to_string(c) + "/" + std::to_string(v.size());
      };
      auto med_exp = [&](const std::vector<Run>& v) {
        std::vector<double> x;
        for (const auto& r : v) x.push_back(static_cast<double>(r.r.expanded));
        return median(x);
      };
      md << "| " << vars << " | " << clauses << " | " << fmt(median(objs), 0) << " | " << solved(dps) << " | "
         << median_time(dps, limit) << " | " << fmt_count(med_exp(dps)) << " | " << solved(astars) << " | "
         << median_time(astars, limit) << " | " << fmt_count(med_exp(astars)) << " | "
         << (ratios.empty() ? std::string("-") : fmt(median(ratios), 0) + "x") << " |\n";
      std::cout.flush();
    }
  }
  md << "\nTimes are medians over the seeds, an unsolved run counting as slower than the limit. "
        "Expanded and stored are medians of (set, exit) states; bytes/state = dp peak table bytes / stored states. "
        "The expansion ratio is the median over seeds where both solvers proved the optimum. "
        "Gaps are mean / max of (cost - optimum) / optimum; * marks rows where some optimum was unknown and "
        "the best proven lower bound was used instead (the gap is then an over-estimate).\n";
  md << "Process peak RSS: " << fmt(peak_rss_kib() / 1024.0, 0) << " MiB.\n";
  std::cout << "\n" << md.str();
  if (!a.out.empty()) {
    const std::string tmp = a.out + ".tmp-crp-" + std::to_string(::getpid());
    {
      std::ofstream f(tmp, std::ios::trunc);
      f << md.str();
      if (!f) {
        std::remove(tmp.c_str());
        throw InputError(a.out + ": cannot write output file");
      }
    }
    if (std::rename(tmp.c_str(), a.out.c_str()) != 0) {
      std::remove(tmp.c_str());
      throw InputError(a.out + ": cannot write output file (rename failed)");
    }
  }
  return 0;
}

Registrar reg([](CLI::App& root, int* exit_code) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* sub = root.add_subcommand("bench", "benchmark dp against astar (and the heuristics' gaps) on random instances");
  sub->add_flag("--quick", a->quick, "n = 10, 20 only, at most 2 seeds and 5 s per run");
  sub->add_option("--seeds", a->seeds, "instances per (n, exits)")->capture_default_str();
  sub->add_option("--time-limit", a->time_limit, "wall-clock limit per solver run, seconds")->capture_default_str();
  sub->add_option("--max-gib", a->max_gib, "memory cap of each solver's tables, GiB")->capture_default_str();
  sub->add_option("--sizes", a->sizes, "object counts (default 10 20 30 40 60)");
  sub->add_option("-o,--output", a->out, "also write the markdown table here");
  sub->add_flag("--gadgets", a->gadgets, "also run both exact solvers on the reduction's gadget instances");
  sub->callback([a, exit_code] { *exit_code = run_bench(*a); });
});

}  // namespace
}  // namespace crp::cli
