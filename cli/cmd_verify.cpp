// `crp verify reduction`: the checker of the NP-hardness construction
// (paper Section 4.4, Lemma 1, Theorem 1, Corollary 1) over files, random
// formulas or every small formula (MPSAT enumerator), with 3 and/or 2 exits.
// Failures are shrunk by delta debugging and written as DIMACS + the plan
// that breaks the claim. Exit 0 only if every check passed. docs/reduction.md.
#include "command.hpp"

#include <crp/error.hpp>
#include <crp/mpsat.hpp>
#include <crp/verify.hpp>
#include <crp/verify_geometric.hpp>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>

namespace crp::cli {
namespace {

using nlohmann::json;

struct VerifyArgs {
  std::vector<std::string> files;
  int random = 0;
  int vars_min = 1, vars_max = 5, clauses_min = 1, clauses_max = 6;
  std::uint64_t seed = 1;
  bool exhaustive = false;
  int max_vars = 3, max_clauses = 4;
  std::string exits = "3";
  std::string report;
  std::string cex_dir = "counterexamples";
  bool no_progress = false;
  bool no_shrink = false;
  std::string construction = "normalised";
  std::string gray = "lowest";
  bool no_extras = false;
  std::string solver = "astar";
  int dp_max = 0;
  int allplans_max = 16;
  int permutations = 1;
  int models = 64;
  std::uint64_t max_states = 5'000'000;
  std::uint64_t max_expansions = 0;
  bool geometric = false;        // --geometric: the gadgets as a scene (docs/reduction.md)
  unsigned rrt_iterations = 3000;  // --geometric: 0 = replay without RRT* re-planning
};

struct Item {
  std::string source;  // file name, "random #k seed s" or "exhaustive #k"
  mpsat::Formula f;
};

void write_text(const std::string& path, const std::string& text) {
  std::ofstream os(path, std::ios::binary);
  if (!os) throw InputError(path + ": cannot open for writing");
  os << text;
}

json largest_entry(const Item& it, const verify::FormulaCheck& c, int exits) {
  return {{"source", it.source}, {"exits", exits}, {"vars", c.vars}, {"clauses", c.clauses},
          {"gadget_vars", c.gadget_vars}, {"gadget_clauses", c.gadget_clauses}, {"objects", c.objects}, {"opt", c.opt}, {"threshold", c.threshold}, {"time_s", c.time_s},
          {"dimacs", mpsat::to_dimacs(it.f)}};
}

int run_verify(const VerifyArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  verify::Options base;
  if (a.construction == "normalised") base.params.construction = reduction::Construction::normalised;
  else if (a.construction == "paper") base.params.construction = reduction::Construction::paper;
  else throw UsageError("--construction must be 'normalised' or 'paper', got '" + a.construction + "'");
  if (a.gray == "lowest") base.params.gray = reduction::GrayRule::lowest;
  else if (a.gray == "all") base.params.gray = reduction::GrayRule::all;
  else throw UsageError("--gray must be 'lowest' or 'all', got '" + a.gray + "'");
  base.params.extras = !a.no_extras;
  base.solver = a.solver;
  (void)parse_solver_spec(a.solver);
  base.dp_max_objects = a.dp_max;
  base.allplans_max_objects = a.allplans_max;
  base.permutations = a.permutations;
  base.forward_max_models = a.models;
  base.seed = a.seed;
  base.limits.max_states = a.max_states;
  if (a.max_expansions > 0) base.limits.max_expansions = a.max_expansions;
  std::vector<int> exit_modes;
  if (a.exits == "3") exit_modes = {3};
  else if (a.exits == "2") exit_modes = {2};
  else if (a.exits == "both") exit_modes = {3, 2};
  else throw UsageError("--exits must be 3, 2 or both, got '" + a.exits + "'");
  if (a.vars_min < 1 || a.vars_max < a.vars_min || a.clauses_min < 0 || a.clauses_max < a.clauses_min)
    throw UsageError("--vars-min/--vars-max/--clauses-min/--clauses-max: empty or negative range");
  if (a.random < 0) throw UsageError("--random must be >= 0");

  // Gather every formula first (bad files fail before any output).
  std::vector<Item> items;
  for (const auto& file : a.files) items.push_back({file, mpsat::read_file(file)});
  std::mt19937_64 rng(a.seed);
  for (int k = 0; k < a.random; ++k) {
    mpsat::GenSpec g;
    g.vars = a.vars_min + static_cast<int>(rng() % std::uint64_t(a.vars_max - a.vars_min + 1));
    g.clauses = a.clauses_min + static_cast<int>(rng() % std::uint64_t(a.clauses_max - a.clauses_min + 1));
    g.seed = rng();
    items.push_back({"random #" + std::to_string(k) + " (vars " + std::to_string(g.vars) + ", clauses " +
                         std::to_string(g.clauses) + ", gen seed " + std::to_string(g.seed) + ")",
                     mpsat::generate(g)});
  }
  if (a.exhaustive) {
    auto all = mpsat::enumerate(a.max_vars, a.max_clauses);
    for (std::size_t k = 0; k < all.size(); ++k) items.push_back({"exhaustive #" + std::to_string(k), all[k]});
  }
  if (items.empty()) throw UsageError("verify reduction: no formulas (give FILES, --random N or --exhaustive)");

  if (a.geometric) {
    verify::GeoOptions g;
    g.params = base.params;
    g.solver = a.solver;
    g.forward_max_models = a.models == 64 ? 4 : a.models;
    g.seed = a.seed;
    g.replay.seed = static_cast<std::uint32_t>(a.seed);
    g.replay.replan = a.rrt_iterations > 0;
    if (a.rrt_iterations > 0) g.replay.rrt_iterations = a.rrt_iterations;
    g.limits = base.limits;
    std::vector<verify::GeoItem> gi;
    for (const Item& it : items) gi.push_back({it.source, it.f});
    const auto run = verify::run_geometric(gi, exit_modes, g, !a.no_shrink, a.cex_dir, a.no_progress ? nullptr : &std::cerr);
    std::cout << run.summary;
    if (!a.report.empty()) write_text(a.report, run.report);
    return run.fail == 0 && run.unknown == 0 ? kExitOk : kExitInvalid;
  }
  const bool progress = !a.no_progress && isatty(2) && items.size() * exit_modes.size() > 1;
  const std::size_t total = items.size() * exit_modes.size();
  std::map<std::string, int> counts{{"pass", 0}, {"fail", 0}, {"unknown", 0}, {"sat", 0}, {"unsat", 0}};
  std::map<std::string, int> by_claim;
  std::map<int, std::map<std::string, int>> by_exits;
  json largest = json::object();
  json failures = json::array(), unknowns = json::array();
  int largest_sat_obj = -1, largest_unsat_obj = -1;
  double slowest = -1;
  std::size_t done = 0;
  for (int ex : exit_modes) {
    verify::Options opt = base;
    opt.params.exits = ex;
    for (const Item& it : items) {
      verify::FormulaCheck c = verify::check_formula(it.f, opt);
      ++done;
      const std::string oc = verify::outcome_name(c.outcome);
      counts[oc]++;
      by_exits[ex][oc]++;
      if (c.allplans) counts["all_plans_checked"]++;
      counts["forward_plans"] += c.models_checked;
      counts["plans_decoded"] += c.plans_decoded;
      if (c.outcome != verify::Outcome::unknown) {
        counts[c.sat ? "sat" : "unsat"]++;
        by_exits[ex][c.sat ? "sat" : "unsat"]++;
      }
      if (c.outcome == verify::Outcome::pass) {
        int& best = c.sat ? largest_sat_obj : largest_unsat_obj;
        if (c.objects > best) {
          best = c.objects;
          largest[c.sat ? "sat" : "unsat"] = largest_entry(it, c, ex);
        }
        if (c.time_s > slowest) {
          slowest = c.time_s;
          largest["slowest"] = largest_entry(it, c, ex);
        }
      }
      if (c.outcome == verify::Outcome::unknown)
        unknowns.push_back({{"source", it.source}, {"exits", ex}, {"message", c.message}, {"dimacs", mpsat::to_dimacs(it.f)}});
      if (c.outcome == verify::Outcome::fail) {
        by_claim[c.claim]++;
        json fj = {{"source", it.source}, {"exits", ex}, {"claim", c.claim}, {"message", c.message},
                   {"dimacs", mpsat::to_dimacs(it.f)}};
        verify::Shrunk s{it.f, c, 0};
        if (!a.no_shrink) s = verify::shrink(it.f, opt, c.claim);
        std::filesystem::create_directories(a.cex_dir);
        const std::string stem = a.cex_dir + "/cex-" + std::to_string(failures.size()) + "-e" + std::to_string(ex);
        mpsat::Formula out = s.formula;
        out.comments = {"crp verify reduction counterexample (" + std::to_string(ex) + " exits, construction " +
                            a.construction + ")",
                        "claim " + s.check.claim + ": " + s.check.message, "from " + it.source};
        write_text(stem + ".cnf", mpsat::to_dimacs(out));
        write_text(stem + ".instance.json", s.check.instance_json + "\n");
        if (!s.check.bad_plan_json.empty()) write_text(stem + ".plan.json", s.check.bad_plan_json + "\n");
        fj["shrunk"] = {{"dimacs", mpsat::to_dimacs(s.formula)}, {"message", s.check.message},
                        {"tests", s.tests}, {"files", stem + ".{cnf,instance.json,plan.json}"}};
        failures.push_back(fj);
        if (progress) std::cerr << "\r\033[K";
        std::cerr << "FAIL (" << ex << " exits) " << it.source << ": " << c.claim << ": " << c.message << "\n"
                  << "  shrunk after " << s.tests << " tests to " << s.formula.num_vars << " vars, "
                  << s.formula.clauses.size() << " clauses -> " << stem << ".cnf\n";
      }
      if (progress && (done % 5 == 0 || done == total)) {
        const int w = 30;
        const int fill = static_cast<int>(w * done / total);
        std::cerr << "\r[" << std::string(fill, '#') << std::string(w - fill, '.') << "] " << done << "/" << total
                  << " fail=" << counts["fail"] << " unknown=" << counts["unknown"] << std::flush;
      }
    }
  }
  if (progress) std::cerr << "\n";
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::cout << "verify reduction: " << items.size() << " formulas x exits " << a.exits << " (construction "
            << a.construction << ", seed " << a.seed << "): " << counts["pass"] << " pass, " << counts["fail"]
            << " fail, " << counts["unknown"] << " unknown; " << counts["sat"] << " SAT, " << counts["unsat"]
            << " UNSAT; " << secs << " s\n"
            << "  every plan <= T checked exhaustively on " << counts["all_plans_checked"] << " instances; "
            << counts["forward_plans"] << " forward plans replayed; " << counts["plans_decoded"]
            << " plans (or cap states) decoded\n";
  for (const char* k : {"sat", "unsat"})
    if (largest.contains(k))
      std::cout << "  largest " << k << ": " << largest[k]["vars"] << " vars, " << largest[k]["clauses"] << " clauses ("
                << largest[k]["gadget_vars"] << "/" << largest[k]["gadget_clauses"] << " as gadgets), "
                << largest[k]["objects"] << " objects (" << largest[k]["exits"] << " exits), "
                << largest[k]["time_s"].get<double>() << " s\n";
  for (const auto& [claim, n] : by_claim) std::cout << "  failed claim " << claim << ": " << n << "\n";

  if (!a.report.empty()) {
    json rep;
    rep["format"] = "crp-verify-report";
    rep["version"] = 1;
    rep["seed"] = a.seed;
    rep["settings"] = {{"construction", a.construction}, {"gray", a.gray}, {"extras", !a.no_extras},
                       {"exits", a.exits}, {"solver", a.solver}, {"files", a.files}, {"random", a.random},
                       {"vars", {a.vars_min, a.vars_max}}, {"clauses", {a.clauses_min, a.clauses_max}},
                       {"exhaustive", a.exhaustive}, {"max_vars", a.max_vars}, {"max_clauses", a.max_clauses},
                       {"allplans_max_objects", a.allplans_max}, {"permutations", a.permutations},
                       {"dp_max_objects", a.dp_max}, {"max_states", a.max_states}};
    rep["formulas"] = items.size();
    rep["checks"] = total;
    rep["counts"] = counts;
    rep["failed_claims"] = by_claim;
    json be = json::object();
    for (const auto& [ex, m] : by_exits) be[std::to_string(ex)] = m;
    rep["by_exits"] = be;
    rep["largest"] = largest;
    rep["failures"] = failures;
    rep["unknown"] = unknowns;
    rep["time_s"] = secs;
    write_text(a.report, rep.dump(1) + "\n");
  }
  return counts["fail"] == 0 && counts["unknown"] == 0 ? kExitOk : kExitInvalid;
}

const Registrar reg([](CLI::App& root, int* exit_code) {
  CLI::App* v = root.add_subcommand("verify", "cross-validation harnesses");
  v->require_subcommand(1);
  auto a = std::make_shared<VerifyArgs>();
  CLI::App* c = v->add_subcommand("reduction", "check Lemma 1 / Theorem 1 / Corollary 1 of the reduction against CryptoMiniSat");
  c->add_option("files", a->files, "MPSAT formulas to check");
  c->add_option("--random", a->random, "check N random formulas");
  c->add_option("--vars-min", a->vars_min, "random: fewest variables (default 1)");
  c->add_option("--vars-max", a->vars_max, "random: most variables (default 5)");
  c->add_option("--clauses-min", a->clauses_min, "random: fewest clauses (default 1)");
  c->add_option("--clauses-max", a->clauses_max, "random: most clauses (default 6)");
  c->add_option("--seed", a->seed, "seed of the random formulas and the shuffles (default 1)");
  c->add_flag("--exhaustive", a->exhaustive, "check every valid formula up to --max-vars / --max-clauses");
  c->add_option("--max-vars", a->max_vars, "exhaustive: most variables (default 3)");
  c->add_option("--max-clauses", a->max_clauses, "exhaustive: most clauses (default 4)");
  c->add_option("--exits", a->exits, "3, 2 or both (default 3)");
  c->add_option("--report", a->report, "write a JSON report");
  c->add_option("--counterexample-dir", a->cex_dir, "where shrunk counterexamples go (default ./counterexamples)");
  c->add_flag("--no-progress", a->no_progress, "no progress bar on stderr");
  c->add_flag("--no-shrink", a->no_shrink, "write failing formulas as found");
  c->add_option("--construction", a->construction, "normalised (default) or paper (the raw reading)");
  c->add_option("--gray", a->gray, "lowest (default) or all");
  c->add_flag("--no-extras", a->no_extras, "omit the post-cap options beyond the reading");
  c->add_option("--solver", a->solver, "exact solver for the optimum (default astar)");
  c->add_option("--dp-max", a->dp_max, "also solve with dp up to this many objects (default 0: never)");
  c->add_option("--allplans-max", a->allplans_max, "exhaustive plan-space check up to this many objects (default 16, at most 22)")
      ->check(CLI::Range(0, 22));
  c->add_option("--permutations", a->permutations, "extra exact solves on shuffled copies (default 1)");
  c->add_option("--models", a->models, "forward certificates for at most this many models (default 64)");
  c->add_option("--max-states", a->max_states, "exact solver's stored-state cap (default 5e6)");
  c->add_option("--max-expansions", a->max_expansions, "exact solver's expansion budget (default none)");
  c->add_flag("--geometric", a->geometric, "check the gadgets built as a scene with the motion/grasp pipeline");
  c->add_option("--rrt-iterations", a->rrt_iterations, "--geometric: RRT* iterations per leg of the replay checker (default 3000; 0: exact replay only)");
  c->callback([a, exit_code] { *exit_code = run_verify(*a); });
});

}  // namespace
}  // namespace crp::cli
