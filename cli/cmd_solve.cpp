// The shared spec's command-line contract for abstract instances
// (crp-abstract.md, "Command-line contract"): `crp solve`, `crp check`,
// `crp solvers`, plus `crp export pddl`. Thin glue only: reading and solving
// live in crp_sequencing, replay checking in crp_check (verify/), and every
// error is an InputError (exit 3) or UsageError (exit 2) mapped by main.cpp.
// Outputs go through cli/output.hpp (atomic; a failure leaves none).
// `crp scene solve` is the same verb (add_solve_verb) with scene_only set.
#include "command.hpp"
#include "output.hpp"

#include <crp/check.hpp>
#include <crp/scene_check.hpp>
#include <crp/error.hpp>
#include <crp/input.hpp>
#include <crp/solver.hpp>
#include <crp/geometry.hpp>
#include <crp/format.hpp>

#include <charconv>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <system_error>

namespace crp::cli {
namespace {

using fmt::shortest;

// ---------------------------------------------------------------- solve ---

struct SolveArgs {
  std::string file;
  std::string solver = "astar";
  double time_limit = 0.0;  // 0: none
  std::string seed = "1";   // parsed strictly: CLI11 would wrap "-5" into a huge unsigned
  std::string max_states;   // empty: the solver default
  std::string max_memory;   // empty: crp::default_max_memory()
  std::string out;
};

// A decimal unsigned 64-bit integer, nothing else (no sign, no spaces).
std::uint64_t parse_count(const std::string& text, const char* option) {
  std::uint64_t v = 0;
  auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size())
    throw UsageError(std::string(option) + " must be an integer in [0, 18446744073709551615], got '" + text + "'");
  return v;
}

// A memory size: a decimal integer of bytes, or with a binary suffix K, M, G
// or T (KiB ... TiB), at least 1 MiB.
std::uint64_t parse_memory(const std::string& text) {
  const std::string bad = "--max-memory must be a size such as 512M, 4G or 1073741824 (>= 1M), got '" + text + "'";
  std::uint64_t v = 0;
  auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc()) throw UsageError(bad);
  const std::string unit(r.ptr, text.data() + text.size());
  int shift = 0;
  if (unit == "K") shift = 10;
  else if (unit == "M") shift = 20;
  else if (unit == "G") shift = 30;
  else if (unit == "T") shift = 40;
  else if (!unit.empty()) throw UsageError(bad);
  if (v > (UINT64_MAX >> shift) || (v << shift) < (1ull << 20)) throw UsageError(bad);
  return v << shift;
}

// The "format" field of a JSON file, or "" when the file is unreadable or not
// JSON (the real reader then reports the error with its path).
// The file's "format" field, or "" when it cannot be read (the reader then
// reports why, with the input guards of crp/input.hpp).
std::string declared_format(const std::string& path) {
  nlohmann::json doc;
  try {
    doc = input::parse_json(input::read_file(path), path);
  } catch (const std::exception&) {
    return "";
  }
  if (!doc.is_object()) return "";
  auto it = doc.find("format");
  return it != doc.end() && it->is_string() ? it->get<std::string>() : "";
}

// A crp-scene: the same solvers on the scene cost oracle (paper Section 3.2).
// `crp scene solve` (scene_only) also records the oracle's statistics. The
// time limit counts from opt.limits.started (docs/solvers.md "Limits"), so
// reading and building the oracle count too.
nlohmann::json solve_scene(const std::string& file, const SolverChoice& choice, const RunOptions& opt,
                           bool oracle_stats, Result* r, double* build_s) {
  geo::Scene scene = geo::read_scene(file);
  const auto t0 = std::chrono::steady_clock::now();
  geo::SceneProblem problem(scene);
  *build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  *r = solve(geo::ClusteredProblem(problem), choice, opt);  // astar clusters through it
  nlohmann::json plan = geo::scene_plan_to_json(problem, choice, opt, *r);
  if (oracle_stats) {
    const auto st = problem.stats();
    plan["oracle"] = {{"build_s", *build_s},         {"queries", st.queries}, {"cache_hits", st.cache_hits},
                      {"dijkstra_runs", st.dijkstra_runs}, {"nodes", st.nodes},     {"edges", st.edges}};
  }
  return plan;
}

// The one `solve` verb (`crp solve`, and `crp scene solve` with scene_only).
int run_solve(const SolveArgs& a, CLI::App* sub, bool scene_only) {
  const auto started = std::chrono::steady_clock::now();
  SolverChoice choice = parse_solver_spec(a.solver);  // UsageError first: nothing read yet
  RunOptions opt;
  opt.limits.started = started;  // the limit covers reading and building too
  opt.seed = parse_count(a.seed, "--seed");
  if (sub->count("--time-limit")) {
    if (!std::isfinite(a.time_limit) || a.time_limit <= 0)
      throw UsageError("--time-limit must be a finite number of seconds > 0, got " + shortest(a.time_limit));
    opt.limits.time_limit_s = a.time_limit;
  }
  if (sub->count("--max-states")) {
    opt.limits.max_states = parse_count(a.max_states, "--max-states");
    if (opt.limits.max_states == 0) throw UsageError("--max-states must be at least 1");
  }
  if (sub->count("--max-memory")) opt.limits.max_bytes = opt.limits.max_resident = parse_memory(a.max_memory);
  Result r;
  nlohmann::json plan;
  double build_s = -1;  // scenes only
  if (scene_only || declared_format(a.file) == "crp-scene") {
    plan = solve_scene(a.file, choice, opt, scene_only, &r, &build_s);
  } else {
    Instance inst = read_instance(a.file);
    AbstractProblem problem(inst);
      r = solve(problem, choice, opt);
    plan = plan_to_json(problem, inst.name, choice, opt, r);
  }
  write_output(a.out, plan.dump(2) + "\n");
  std::cerr << (scene_only ? "crp scene solve" : "crp solve") << ": solver=" << choice.info->name
            << " seed=" << plan.value("seed", opt.seed) << " status=" << status_name(r.status);
  // `crp scene solve` has always printed the cost with 6 significant digits.
  if (plan.contains("cost")) std::cerr << " cost=" << (scene_only ? fmt::general(r.cost) : shortest(r.cost));
  std::cerr << " expanded=" << r.expanded << " time_s=" << fmt::general(r.time_s);
  if (scene_only) std::cerr << " oracle_build_s=" << fmt::general(build_s);
  if (!r.stop_reason.empty()) std::cerr << " stop=" << r.stop_reason;
  std::cerr << "\n";
  return kExitOk;
}

// ---------------------------------------------------------------- check ---

struct CheckArgs {
  std::string instance, plan;
  double tolerance = 0.05;          // scene checks only
  std::string rrt_iterations = "3000";
  std::string rrt_max_iterations;   // default: 32 x --rrt-iterations
  std::string seed = "1";
  bool footprint = false;
  std::string report;
};

// `crp check scene.json plan.json`: the independent scene replay checker
// (verify/, crp_scene_check: own geometry plus OMPL RRT*), see docs/replay-checker.md.
int run_scene_check(const CheckArgs& a) {
  if (!std::isfinite(a.tolerance) || a.tolerance < 0)
    throw UsageError("--tolerance must be a finite number >= 0, got " + shortest(a.tolerance));
  scene_check::Options opt;
  opt.tolerance = a.tolerance;
  std::uint64_t it = parse_count(a.rrt_iterations, "--rrt-iterations");
  if (it < 1 || it > 100000000) throw UsageError("--rrt-iterations must be in [1, 100000000], got " + a.rrt_iterations);
  opt.rrt_iterations = static_cast<unsigned>(it);
  if (!a.rrt_max_iterations.empty()) {
    std::uint64_t cap = parse_count(a.rrt_max_iterations, "--rrt-max-iterations");
    if (cap < it || cap > 1600000000)
      throw UsageError("--rrt-max-iterations must be in [--rrt-iterations, 1600000000], got " + a.rrt_max_iterations);
    opt.rrt_max_iterations = static_cast<unsigned>(cap);
  }
  std::uint64_t seed = parse_count(a.seed, "--seed");
  if (seed < 1 || seed > 4294967295ull) throw UsageError("--seed must be in [1, 4294967295] for the scene checker (OMPL seed), got " + a.seed);
  opt.seed = static_cast<std::uint32_t>(seed);
  opt.footprint = a.footprint;
  scene_check::Report r = scene_check::check_files(a.instance, a.plan, opt);
  if (!r.readable) throw InputError(r.message);
  if (!a.report.empty()) write_outputs({{a.report, scene_check::report_json(r)}});
  std::cout << scene_check::report_table(r) << std::flush;
  if (r.verdict == scene_check::Verdict::invalid) {
    std::cout << "invalid: " << r.message << "\n";
    return kExitInvalid;
  }
  if (r.verdict == scene_check::Verdict::unconfirmed) {
    std::cout << "unconfirmed: " << r.message << "\n";
    return kExitUnconfirmed;
  }
  return kExitOk;
}

int run_check(const CheckArgs& a, CLI::App* sub) {
  if (declared_format(a.instance) == "crp-scene") return run_scene_check(a);
  for (const char* o : {"--tolerance", "--rrt-iterations", "--rrt-max-iterations", "--seed", "--footprint", "--report"})
    if (sub->count(o)) throw UsageError(std::string(o) + " applies to crp-scene instances only");
  const std::string& instance = a.instance;
  const std::string& plan = a.plan;
  check::Verdict v = check::check_plan_files(instance, plan);
  if (!v.readable) throw InputError(v.message);
  if (!v.valid) {
    std::cout << "invalid: " << v.message << "\n";
    return kExitInvalid;
  }
  // A plan without steps (status infeasible or unknown) has no cost to print.
  if (v.status == "infeasible" || v.status == "unknown") std::cout << "valid status=" << v.status << "\n";
  else std::cout << "valid cost=" << shortest(v.cost) << "\n";
  return kExitOk;
}

// -------------------------------------------------------------- solvers ---

int run_solvers() {
  for (const auto& s : solver_registry()) {
    std::cout << s.name << "  (" << (s.exact ? "exact" : "heuristic, not exact") << (s.scenes_only ? ", scenes only" : "")
              << ")  " << s.summary << "\n";
    if (s.params.empty()) std::cout << "    no parameters\n";
    for (const auto& p : s.params) {
      if (!p.choices.empty()) {
        std::string names;
        for (const auto& c : p.choices) names += (names.empty() ? "" : "|") + c;
        std::cout << "    " << p.name << "  choice  default " << p.choices.at(static_cast<std::size_t>(p.def))
                  << "  one of " << names << "  " << p.help << "\n";
        continue;
      }
      std::cout << "    " << p.name << "  " << (p.integer ? "integer" : "real") << "  default " << shortest(p.def)
                << "  range [" << shortest(p.lo) << ", " << shortest(p.hi) << "]  " << p.help << "\n";
    }
  }
  std::cout << "usage: crp solve FILE --solver NAME[:key=value,...]\n";
  return kExitOk;
}

// --------------------------------------------------------- export pddl ---

int run_export_pddl(const std::string& instance, const std::string& domain, const std::string& problem,
                    double scale, bool scale_given) {
  if (scale_given && (!std::isfinite(scale) || scale <= 0))
    throw UsageError("--scale must be a finite number > 0, got " + shortest(scale));
  Instance inst = read_instance(instance);
  PddlText t = to_pddl(inst, scale_given ? scale : 0.0);
  write_outputs({{domain, t.domain}, {problem, t.problem}});
  std::cout << "scale=" << shortest(t.scale) << "\n";
  return kExitOk;
}

}  // namespace

std::uint64_t parse_memory_size(const std::string& text) { return parse_memory(text); }

void add_solve_verb(CLI::App& parent, bool scene_only, int* exit_code) {
  auto a = std::make_shared<SolveArgs>();
  CLI::App* sub = scene_only
      ? parent.add_subcommand("solve", "solve a crp-scene and write a crp-plan with grasps, bases and paths")
      : parent.add_subcommand("solve", "solve a crp-abstract instance (or a crp-scene) and write a crp-plan");
  sub->add_option("FILE", a->file, scene_only ? "crp-scene (JSON)" : "crp-abstract instance or crp-scene (JSON)")
      ->required();
  sub->add_option("--solver", a->solver, "NAME[:key=value,...] (see `crp solvers`)")->capture_default_str();
  sub->add_option("--time-limit", a->time_limit, "wall-clock limit in seconds");
  sub->add_option("--seed", a->seed, "random seed (stored in the plan)")->capture_default_str();
  sub->add_option("--max-states", a->max_states, "cap on stored search states");
  sub->add_option("--max-memory", a->max_memory,
                  "memory cap (tables and process), e.g. 4G; default: half the RAM");
  sub->add_option("-o,--output", a->out, "write the plan here (default: stdout)");
  sub->callback([a, sub, scene_only, exit_code] { *exit_code = run_solve(*a, sub, scene_only); });
}

void add_solve(CLI::App& root, int* exit_code) { add_solve_verb(root, false, exit_code); }

void add_check(CLI::App& root, int* exit_code) {
  auto a = std::make_shared<CheckArgs>();
  CLI::App* sub = root.add_subcommand("check", "replay a crp-plan against its instance (independent checker)");
  sub->add_option("INSTANCE", a->instance, "crp-abstract instance or crp-scene (JSON)")->required();
  sub->add_option("PLAN", a->plan, "crp-plan (JSON)")->required();
  sub->add_option("--tolerance", a->tolerance,
                  "scene: unconfirmed when RRT* and a step's claim differ by more (relative)")
      ->capture_default_str();
  sub->add_option("--rrt-iterations", a->rrt_iterations, "scene: counted RRT* iterations of a leg's first attempt")
      ->capture_default_str();
  sub->add_option("--rrt-max-iterations", a->rrt_max_iterations,
                  "scene: cap of one attempt; a leg without a path retries with doubled iterations up to it "
                  "(default 32 x --rrt-iterations)");
  sub->add_option("--seed", a->seed, "scene: OMPL seed (stored in the report)")->capture_default_str();
  sub->add_flag("--footprint", a->footprint, "scene: also plan the rectangular robot.footprint in SE(2)");
  sub->add_option("--report", a->report, "scene: write the JSON report (every step, seed, options) here");
  sub->callback([a, sub, exit_code] { *exit_code = run_check(*a, sub); });
}

void add_solvers(CLI::App& root, int* exit_code) {
  CLI::App* sub = root.add_subcommand("solvers", "list every solver with its parameters");
  sub->callback([exit_code] { *exit_code = run_solvers(); });
}

void add_export(CLI::App& root, int* exit_code) {
  CLI::App* ex = root.add_subcommand("export", "export an instance to another format");
  ex->require_subcommand(1);
  struct Args {
    std::string instance, domain, problem;
    double scale = 0.0;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = ex->add_subcommand("pddl", "write a classical planning task with action costs");
  sub->add_option("INSTANCE", a->instance, "crp-abstract instance (JSON)")->required();
  sub->add_option("DOMAIN", a->domain, "output PDDL domain file")->required();
  sub->add_option("PROBLEM", a->problem, "output PDDL problem file")->required();
  CLI::Option* sc = sub->add_option("--scale", a->scale, "cost multiplier before rounding (default: automatic)");
  sub->callback([a, sc, exit_code] {
    *exit_code = run_export_pddl(a->instance, a->domain, a->problem, a->scale, sc->count() > 0);
  });
}

}  // namespace crp::cli
