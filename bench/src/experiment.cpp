// The paper's Section 6 experiments as resumable, shardable sweeps
// (crp/experiment.hpp, docs/experiments.md): the cases of Figs. 11-13 and of
// the Section 6.1 bad-case family, one row per solver run, with the paper's
// rule that a point gets no data once one of its cases exceeds the limit.
#include "runs.hpp"

#include <crp/error.hpp>
#include <crp/experiment.hpp>
#include <crp/format.hpp>
#include <crp/geometry.hpp>
#include <crp/input.hpp>
#include <crp/solver.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

namespace crp::bench {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

std::vector<int> range(int lo, int hi, int step) {
  std::vector<int> v;
  for (int x = lo; x <= hi; x += step) v.push_back(x);
  return v;
}

std::vector<std::uint64_t> seeds(std::uint64_t lo, std::uint64_t hi) {
  std::vector<std::uint64_t> v;
  for (std::uint64_t x = lo; x <= hi; ++x) v.push_back(x);
  return v;
}

double secs_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// "k=v,..." of every parameter, defaults filled in (the registry's order).
std::string params_text(const SolverChoice& c) {
  std::string out;
  for (const auto& [k, v] : c.params) {
    std::string val = fmt::shortest(v);
    for (const auto& ps : c.info->params)
      if (ps.name == k && !ps.choices.empty()) val = ps.choices.at(static_cast<std::size_t>(v));
    out += (out.empty() ? "" : ",") + k + "=" + val;
  }
  return out;
}

// A setting is the generator's three letters, optionally with "+oK" (K
// static obstacles) and "+pF" (a fraction F of Tetris-like pieces), the two
// extra factors of paper Section 6.1: e.g. "SRN+o3", "SRN+p1".
geo::SceneGenSpec scene_spec(const Row& r) {
  geo::SceneGenSpec g;
  g.setting = r.setting.substr(0, r.setting.find('+'));
  for (std::size_t p = r.setting.find('+'); p != std::string::npos;) {
    const std::size_t q = r.setting.find('+', p + 1);
    const std::string mod = r.setting.substr(p + 1, q == std::string::npos ? std::string::npos : q - p - 1);
    const std::string bad = "setting '" + r.setting + "': a modifier must be +oK (obstacles) or +pF (pieces)";
    if (mod.size() < 2 || (mod[0] != 'o' && mod[0] != 'p')) throw UsageError(bad);
    std::size_t used = 0;
    try {
      if (mod[0] == 'o') g.obstacles = std::stoi(mod.substr(1), &used);
      else g.pieces = std::stod(mod.substr(1), &used);
    } catch (const std::exception&) {
      throw UsageError(bad);
    }
    if (used != mod.size() - 1) throw UsageError(bad);
    p = q;
  }
  g.seed = r.seed;
  if (r.setting == "badcase") {
    g.repeat = r.repeat;
  } else {
    g.objects = r.n;
    g.exits = r.exits;
    g.exit_placement = r.exit_placement;
  }
  return g;
}

// A number field of a row, -1 standing for "none" (JSON null).
json num(double x) { return x < 0 || !std::isfinite(x) ? json(nullptr) : json(x); }

}  // namespace

ExperimentSpec experiment_defaults(const std::string& e) {
  ExperimentSpec s;
  s.experiment = e;
  s.sizes = range(5, 40, 5);
  s.seeds = seeds(1, 20);
  s.settings = {"SRN"};
  if (e == "fig11") {
    s.settings = {"SRN", "SRO", "SAN", "CRN"};
    s.solvers = {"astar"};
  } else if (e == "fig12") {
    s.solvers = {"greedy", "lookahead", "mcts", "astar"};
  } else if (e == "fig13") {
    s.exits = 3;
    s.exit_placement = "random";
    s.solvers = {"astar", "greedy", "voronoi:inner=greedy"};
  } else if (e == "badcase") {
    s.settings = {"badcase"};
    s.sizes = range(1, 4, 1);  // repeats k; 2k objects
    s.seeds = {1};             // the pattern draws nothing: one case per k
    s.solvers = {"greedy", "astar"};
  } else {
    throw UsageError("unknown experiment '" + e + "' (fig11, fig12, fig13, badcase)");
  }
  return s;
}

void check_spec(const ExperimentSpec& s) {
  if (s.settings.empty() || s.sizes.empty() || s.seeds.empty() || s.solvers.empty())
    throw UsageError("experiment: --settings, --objects, --seeds and --solvers must not be empty");
  if (!(s.time_limit > 0) || !std::isfinite(s.time_limit))
    throw UsageError("experiment: --time-limit must be a finite number of seconds > 0");
  if (s.shards < 1 || s.shard < 0 || s.shard >= s.shards)
    throw UsageError("experiment: --shard must be i/N with 0 <= i < N");
  for (const auto& sv : s.solvers) (void)parse_solver_spec(sv);
  for (const auto& st : s.settings) {
    for (int n : s.sizes) {
      Row r;
      r.setting = st;
      r.n = n;
      r.repeat = st == "badcase" ? n : 0;
      r.exits = s.exits;
      r.exit_placement = s.exit_placement;
      if (st == "badcase" && (n < 1 || n > 12)) throw UsageError("experiment: badcase repeats must be in [1, 12]");
      if (st != "badcase" && (n < 1 || n > 100)) throw UsageError("experiment: object counts must be in [1, 100]");
      geo::SceneGenSpec g = scene_spec(r);
      if (st != "badcase") g.objects = 1;  // the spec check only; no scene of size n yet
      (void)geo::generate_scene(g);
    }
  }
}

std::string row_key(const Row& r) {
  return r.experiment + "|" + r.setting + "|" + std::to_string(r.n) + "|" + std::to_string(r.repeat) + "|" +
         std::to_string(r.seed) + "|" + std::to_string(r.exits) + "|" + r.exit_placement + "|" + r.solver;
}

// A proven optimum is never a failure, whatever stop_reason says (astar's
// clustering probe can report the limit of its own short probe search on a
// result it proved optimal); any other result stopped by a limit is one.
bool row_failed(const Row& r) {
  if (r.status == "optimal") return r.cost < 0;
  return r.status != "feasible" || !r.stop_reason.empty() || r.cost < 0;
}

std::uint64_t case_index(const Row& r) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : row_key(r)) h = (h ^ c) * 1099511628211ull;
  return h;
}

// nlohmann::json keeps its keys sorted: one fixed order for every row.
std::string row_to_json(const Row& r) {
  json j = json::object();
  j["experiment"] = r.experiment;
  j["setting"] = r.setting;
  j["n"] = r.n;
  j["repeat"] = r.repeat;
  j["seed"] = r.seed;
  j["exits"] = r.exits;
  j["exit_placement"] = r.exit_placement;
  j["solver"] = r.solver;
  j["solver_name"] = r.solver_name;
  j["params"] = r.params;
  j["solver_seed"] = r.solver_seed;
  j["time_limit"] = r.time_limit;
  j["status"] = r.status;
  j["stop_reason"] = r.stop_reason;
  j["cost"] = num(r.cost);
  j["lower_bound"] = num(r.lower_bound);
  j["execution_time_s"] = num(r.execution_time_s);
  j["steps"] = r.steps;
  j["expanded"] = r.expanded;
  j["oracle_queries"] = r.oracle_queries;
  j["peak_bytes"] = r.peak_bytes;
  j["peak_rss_kib"] = r.peak_rss_kib;
  j["time_s"] = r.time_s;
  j["build_s"] = r.build_s;
  j["gen_s"] = r.gen_s;
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

Row row_from_json(const std::string& line, const std::string& where) {
  json j;
  try {
    j = input::parse_json(line, where);
  } catch (const json::exception& e) {
    throw InputError(where + ": not a JSON object: " + e.what());
  }
  if (!j.is_object()) throw InputError(where + ": not a JSON object");
  auto get = [&](const char* k) -> const json& {
    auto it = j.find(k);
    if (it == j.end()) throw InputError(where + ": missing field '" + k + "'");
    return *it;
  };
  Row r;
  try {
    r.experiment = get("experiment").get<std::string>();
    r.setting = get("setting").get<std::string>();
    r.n = get("n").get<int>();
    r.repeat = get("repeat").get<int>();
    r.seed = get("seed").get<std::uint64_t>();
    r.exits = get("exits").get<int>();
    r.exit_placement = get("exit_placement").get<std::string>();
    r.solver = get("solver").get<std::string>();
    r.solver_name = get("solver_name").get<std::string>();
    r.params = get("params").get<std::string>();
    r.solver_seed = get("solver_seed").get<std::uint64_t>();
    r.time_limit = get("time_limit").get<double>();
    r.status = get("status").get<std::string>();
    r.stop_reason = get("stop_reason").get<std::string>();
    auto opt = [&](const char* k) { const json& v = get(k); return v.is_null() ? -1.0 : v.get<double>(); };
    r.cost = opt("cost");
    r.lower_bound = opt("lower_bound");
    r.execution_time_s = opt("execution_time_s");
    r.steps = get("steps").get<int>();
    r.expanded = get("expanded").get<std::uint64_t>();
    r.oracle_queries = get("oracle_queries").get<std::uint64_t>();
    r.peak_bytes = get("peak_bytes").get<std::uint64_t>();
    r.peak_rss_kib = get("peak_rss_kib").get<long>();
    r.time_s = get("time_s").get<double>();
    r.build_s = get("build_s").get<double>();
    r.gen_s = get("gen_s").get<double>();
  } catch (const json::exception& e) {
    throw InputError(where + ": a field has the wrong type: " + e.what());
  }
  return r;
}

std::vector<Row> sweep_cases(const ExperimentSpec& s) {
  std::vector<Row> out;
  for (const auto& st : s.settings)
    for (const auto& sv : s.solvers) {
      const SolverChoice c = parse_solver_spec(sv);
      for (int n : s.sizes)
        for (std::uint64_t seed : s.seeds) {
          Row r;
          r.experiment = s.experiment;
          r.setting = st;
          const bool bad = st == "badcase";
          r.repeat = bad ? n : 0;
          r.n = bad ? 2 * n : n;
          r.exits = bad ? n : s.exits;
          r.exit_placement = bad ? "first-top" : s.exit_placement;
          r.seed = seed;
          r.solver = sv;
          r.solver_name = c.info->name;
          r.params = params_text(c);
          r.time_limit = s.time_limit;
          out.push_back(r);
        }
    }
  return out;
}

Row run_case(const ExperimentSpec& s, const Row& id) {
  Row r = id;
  const SolverChoice c = parse_solver_spec(r.solver);
  RunOptions ro;
  ro.seed = r.solver_seed;
  ro.limits.time_limit_s = s.time_limit;
  if (s.max_memory) ro.limits.max_bytes = ro.limits.max_resident = s.max_memory;
  if (s.max_expansions) ro.limits.max_expansions = s.max_expansions;
  auto t0 = Clock::now();
  geo::Scene scene;
  try {
    scene = geo::generate_scene(scene_spec(r));
  } catch (const UsageError& e) {  // a room too full for the objects
    r.status = "error";
    r.stop_reason = std::string("generator: ") + e.what();
    r.gen_s = secs_since(t0);
    return r;
  }
  r.gen_s = secs_since(t0);
  t0 = Clock::now();
  geo::SceneProblem p(scene);
  r.build_s = secs_since(t0);
  const Result res = solve(geo::ClusteredProblem(p), c, ro);
  r.status = std::string(status_name(res.status));
  r.stop_reason = res.stop_reason;
  r.cost = std::isfinite(res.cost) ? res.cost : -1;
  r.lower_bound = std::isfinite(res.lower_bound) ? res.lower_bound : -1;
  r.steps = static_cast<int>(res.steps.size());
  if (scene.timing.given && r.cost >= 0)
    r.execution_time_s = r.cost / scene.timing.speed + r.steps * (scene.timing.grasp_s + scene.timing.release_s);
  r.expanded = res.expanded;
  r.oracle_queries = p.stats().queries;
  r.peak_bytes = res.peak_bytes;
  r.time_s = res.time_s;
  r.peak_rss_kib = peak_rss_kib();
  return r;
}

void run_sweep(const ExperimentSpec& s, const std::vector<Row>& existing,
               const std::function<void(const Row&)>& emit,
               const std::function<void(const SweepProgress&)>& progress) {
  check_spec(s);
  std::map<std::string, const Row*> have;
  for (const auto& r : existing) have.emplace(row_key(r), &r);
  std::vector<Row> cases;
  for (auto& r : sweep_cases(s))
    if (case_index(r) % static_cast<std::uint64_t>(s.shards) == static_cast<std::uint64_t>(s.shard))
      cases.push_back(r);
  // The skip rule (paper Section 6.1: a point with a case over the limit has
  // no data): a failed case fails its point (setting, solver, n); the point's
  // other cases and every larger n of that setting and solver are skipped.
  std::set<std::tuple<std::string, std::string>> failed_line;  // (setting, solver)
  std::set<std::tuple<std::string, std::string, int>> failed_point;
  SweepProgress pr;
  pr.total = cases.size();
  for (const Row& id : cases) {
    const auto line = std::make_tuple(id.setting, id.solver);
    const auto point = std::make_tuple(id.setting, id.solver, id.n);
    Row r;
    auto it = have.find(row_key(id));
    pr.resumed = it != have.end();
    if (pr.resumed) {
      r = *it->second;
    } else if (s.skip_after_failure && (failed_point.count(point) || failed_line.count(line))) {
      r = id;
      r.status = "skipped";
      r.stop_reason = failed_point.count(point) ? "another case of this point failed" : "a smaller n failed";
    } else {
      r = run_case(s, id);
    }
    if (!pr.resumed) emit(r);
    if (row_failed(r)) {
      failed_point.insert(point);
      failed_line.insert(line);
    }
    ++pr.done;
    pr.row = &r;
    if (progress) progress(pr);
  }
}

std::vector<Row> merge_rows(const std::vector<Row>& rows) {
  std::vector<Row> out;
  std::set<std::string> seen;
  for (const auto& r : rows)
    if (seen.insert(row_key(r)).second) out.push_back(r);
  auto order = [](const Row& r) {
    return std::make_tuple(r.experiment, r.setting, r.solver, r.exits, r.exit_placement, r.n, r.repeat, r.seed);
  };
  std::stable_sort(out.begin(), out.end(), [&](const Row& a, const Row& b) { return order(a) < order(b); });
  return out;
}

std::vector<std::uint64_t> parse_range(const std::string& text, const std::string& option) {
  const std::string bad = option + " must be LO:HI[:STEP] or a comma-separated list of integers, got '" + text + "'";
  auto number = [&](const std::string& t) {
    if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos || t.size() > 18) throw UsageError(bad);
    return std::stoull(t);
  };
  std::vector<std::uint64_t> out;
  if (text.find(':') != std::string::npos) {
    std::vector<std::string> part;
    std::size_t p0 = 0;
    for (std::size_t p; (p = text.find(':', p0)) != std::string::npos; p0 = p + 1) part.push_back(text.substr(p0, p - p0));
    part.push_back(text.substr(p0));
    if (part.size() > 3) throw UsageError(bad);
    const std::uint64_t lo = number(part[0]), hi = number(part[1]), step = part.size() == 3 ? number(part[2]) : 1;
    if (step == 0 || lo > hi || (hi - lo) / step > 100000) throw UsageError(bad);
    for (std::uint64_t x = lo; x <= hi; x += step) out.push_back(x);
    return out;
  }
  std::size_t p0 = 0;
  for (std::size_t p; (p = text.find(',', p0)) != std::string::npos; p0 = p + 1) out.push_back(number(text.substr(p0, p - p0)));
  out.push_back(number(text.substr(p0)));
  return out;
}

}  // namespace crp::bench
