// `crp scene bench`: the geometric benchmark (docs/performance.md,
// "Geometric scenes"). For each of the paper's settings (Section 6.1: SRN,
// SRO, SAN, CRN ...) and object count it generates seeded scenes, probes the
// cost oracle's per-query time on random removed sets, then runs the
// heuristic and the exact solver side by side, each on its own freshly built
// oracle so that neither profits from the other's cache. One markdown table.
#include <crp/bench.hpp>
#include <crp/error.hpp>
#include <crp/format.hpp>
#include <crp/geometry.hpp>
#include <crp/solver.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ostream>
#include <random>
#include <sstream>

namespace crp::bench {
namespace {

using Clock = std::chrono::steady_clock;

double secs_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Row {
  double build_s = 0, query_ms = 0, nodes = 0, edges = 0;
  Result exact, heur;
  double exact_wall = 0, heur_wall = 0;
  std::uint64_t exact_queries = 0;
};

// Mean time of one uncached oracle query over `probes` random removed sets
// (seeded; each set's size uniform in [0, n-1]).
double probe_query_ms(const geo::SceneProblem& p, int probes, std::uint64_t seed) {
  const int n = p.num_objects();
  std::mt19937_64 rng(seed);
  std::vector<Move> mv;
  double total = 0;
  int done = 0;
  for (int i = 0; i < probes; ++i) {
    std::vector<int> idx(n);
    for (int k = 0; k < n; ++k) idx[k] = k;
    std::shuffle(idx.begin(), idx.end(), rng);
    const int m = static_cast<int>(rng() % static_cast<std::uint64_t>(n));
    ObjectSet R(n);
    for (int k = 0; k < m; ++k) R.add(idx[k]);
    const auto before = p.stats().cache_hits;
    mv.clear();
    auto t0 = Clock::now();
    p.available(R, mv);
    const double dt = secs_since(t0);
    if (p.stats().cache_hits == before) {
      total += dt;
      ++done;
    }
  }
  return done ? 1e3 * total / done : NAN;
}

// One scene: the oracle's build and query times, then the heuristic and the
// exact solver, each on a fresh oracle.
Row measure_seed(const SceneSpec& a, const SolverChoice& exact, const SolverChoice& heur,
                 const std::string& setting, int n, int k, std::ostream& log) {
  geo::SceneGenSpec spec;
  spec.setting = setting;
  spec.objects = n;
  spec.exits = a.exits;
  spec.seed = static_cast<std::uint64_t>(k);
  const geo::Scene s = geo::generate_scene(spec);
  Row row;
  RunOptions ro;
  ro.seed = 1;
  ro.limits.time_limit_s = a.time_limit;
  {
    auto t0 = Clock::now();
    geo::SceneProblem p(s);
    row.build_s = secs_since(t0);
    row.query_ms = probe_query_ms(p, a.probes, 1000 + static_cast<std::uint64_t>(k));
    row.nodes = static_cast<double>(p.stats().nodes);
    row.edges = static_cast<double>(p.stats().edges);
  }
  {
    geo::SceneProblem p(s);
    auto t0 = Clock::now();
    row.heur = solve(geo::ClusteredProblem(p), heur, ro);
    row.heur_wall = secs_since(t0);
  }
  {
    geo::SceneProblem p(s);
    auto t0 = Clock::now();
    row.exact = solve(geo::ClusteredProblem(p), exact, ro);
    row.exact_wall = secs_since(t0);
    row.exact_queries = p.stats().queries;
  }
  log << "scene bench: " << setting << " n=" << n << " seed=" << k << " build_s=" << fmt::fixed(row.build_s, 2)
            << " query_ms=" << fmt::fixed(row.query_ms, 2) << " " << a.exact << "=" << status_name(row.exact.status)
            << " cost=" << fmt::general(row.exact.cost) << " lb=" << fmt::general(row.exact.lower_bound)
            << " time_s=" << fmt::fixed(row.exact_wall, 2) << " expanded=" << row.exact.expanded << " "
            << a.heuristic << "_cost=" << fmt::general(row.heur.cost) << " " << a.heuristic
            << "_time_s=" << fmt::fixed(row.heur_wall, 2) << "\n";
  return row;
}

// The markdown row of one (setting, n); `*proved` counts the proved seeds.
std::string table_row(const SceneSpec& a, const std::string& setting, int n, const std::vector<Row>& rows,
                      int* proved_out) {
  int proved = 0;
  std::ostringstream md;
  std::vector<double> t_exact, expd, queries, t_heur, gaps, build, qms, nodes, edges;
  bool gap_vs_lb = false;
  for (const auto& r : rows) {
    const bool ok = r.exact.status == Status::optimal || r.exact.status == Status::infeasible;
    proved += ok;
    t_exact.push_back(ok ? r.exact_wall : kInf);
    expd.push_back(static_cast<double>(r.exact.expanded));
    queries.push_back(static_cast<double>(r.exact_queries));
    t_heur.push_back(r.heur_wall);
    build.push_back(r.build_s);
    if (!std::isnan(r.query_ms)) qms.push_back(r.query_ms);
    nodes.push_back(r.nodes);
    edges.push_back(r.edges);
    const double ref = ok ? r.exact.cost : r.exact.lower_bound;
    if (!ok) gap_vs_lb = true;
    if (std::isfinite(r.heur.cost) && std::isfinite(ref) && ref > 0)
      gaps.push_back(100.0 * (r.heur.cost - ref) / ref);
  }
  const double mt = median(t_exact);
  double gmean = NAN, gmax = NAN;
  if (!gaps.empty()) {
    gmean = 0;
    for (double g : gaps) gmean += g / static_cast<double>(gaps.size());
    gmax = *std::max_element(gaps.begin(), gaps.end());
  }
  md << "| " << setting << " | " << n << " | " << proved << "/" << a.seeds << " | "
     << (std::isinf(mt) ? "> " + fmt::fixed(a.time_limit, 0) + " s" : fmt::fixed(mt, 2) + " s") << " | " << fmt::fixed(median(expd), 0)
     << " | " << fmt::fixed(median(queries), 0) << " | " << fmt::fixed(median(t_heur), 2) << " s | " << fmt::fixed(gmean, 2) << "% / "
     << fmt::fixed(gmax, 2) << "%" << (gap_vs_lb ? "*" : "") << " | " << fmt::fixed(median(build), 2) << " | "
     << fmt::fixed(median(qms), 2) << " | " << fmt::fixed(median(nodes), 0) << " / " << fmt::fixed(median(edges), 0) << " |\n";
  *proved_out = proved;
  return md.str();
}

}  // namespace

std::string run_scene(const SceneSpec& a, std::ostream& log) {
  if (a.seeds < 1) throw UsageError("scene bench: --seeds must be >= 1");
  if (!(a.time_limit > 0) || !std::isfinite(a.time_limit)) throw UsageError("scene bench: --time-limit must be > 0");
  if (a.probes < 0) throw UsageError("scene bench: --probes must be >= 0");
  const SolverChoice exact = parse_solver_spec(a.exact);
  const SolverChoice heur = parse_solver_spec(a.heuristic);
  if (!exact.info->exact) throw UsageError("scene bench: --exact '" + a.exact + "' is not an exact solver");
  for (int n : a.sizes)
    if (n < 1 || n > 100) throw UsageError("scene bench: sizes must be in [1, 100]");
  if (a.exits < 1 || a.exits > 4) throw UsageError("scene bench: --exits must be in [1, 4]");
  for (const auto& setting : a.settings) {  // reject a bad setting before any run, not midway
    geo::SceneGenSpec probe;
    probe.setting = setting;
    probe.objects = 1;
    probe.exits = a.exits;
    (void)geo::generate_scene(probe);
  }

  std::ostringstream md;
  md << "Command: `crp scene bench --settings";
  for (const auto& s : a.settings) md << " " << s;
  md << " --sizes";
  for (int n : a.sizes) md << " " << n;
  md << " --seeds " << a.seeds << " --exits " << a.exits << " --time-limit " << fmt::general(a.time_limit) << " --probes "
     << a.probes << " --exact " << a.exact << " --heuristic " << a.heuristic << (a.keep_going ? " --keep-going" : "")
     << "`; scenes `crp scene gen --setting S --objects N --exits " << a.exits
     << " --seed K` for K = 1.." << a.seeds << "; solver seed 1.\n\n";
  md << "| setting | n | " << a.exact << " proved | " << a.exact << " time (median) | " << a.exact
     << " expanded (median) | oracle queries (median) | " << a.heuristic << " time (median) | " << a.heuristic
     << " over optimum (mean / max) | oracle build s | one query ms | graph nodes / edges |\n";
  md << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";

  for (const auto& setting : a.settings) {
    bool stop = false;
    for (int n : a.sizes) {
      if (stop) {
        md << "| " << setting << " | " << n << " | not run: every seed at a smaller n hit the limit | | | | | | | | |\n";
        continue;
      }
      std::vector<Row> rows;
      for (int k = 1; k <= a.seeds; ++k) {
        rows.push_back(measure_seed(a, exact, heur, setting, n, k, log));
      }
      int proved = 0;
      md << table_row(a, setting, n, rows, &proved);
      if (proved == 0 && !a.keep_going) stop = true;
    }
  }
  md << "\nTimes are wall clock of the solver call, geometry queries included; \"oracle build s\" (grown "
        "obstacles, grasps, visibility graph) is paid once per scene on top. \"one query ms\" is the mean of "
        "uncached `available()` calls on random removed sets. A gap marked * is measured against the exact "
        "solver's lower bound where it did not prove the optimum (an over-estimate of the true gap). The time "
        "limit is checked between expansions, so a run can overshoot it by one expansion's oracle queries.\n";
  return md.str();
}

}  // namespace crp::bench
