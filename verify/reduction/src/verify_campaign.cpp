// The campaign of `crp verify reduction` (docs/reduction.md): gathers the
// formulas (files, --random, --exhaustive), checks each against Lemma 1,
// Theorem 1 and Corollary 1 (paper Section 4.4) with check_formula, shrinks
// every failure by delta debugging, writes the counterexamples, keeps the
// counts, and composes the summary and the JSON report. The command line
// only parses options, calls run_campaign and prints.
#include <crp/error.hpp>
#include <crp/format.hpp>
#include <crp/verify.hpp>
#include <crp/verify_geometric.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
#include <map>
#include <ostream>
#include <random>
#include <sstream>

namespace crp::verify {
namespace {

using nlohmann::json;

struct Item {
  std::string source;  // file name, "random #k (...)" or "exhaustive #k"
  mpsat::Formula f;
};

// The per-check options and the exit modes; UsageError for bad settings.
Options options_from(const CampaignSpec& a, std::vector<int>* exit_modes) {
  Options base;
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
  if (a.exits == "3") *exit_modes = {3};
  else if (a.exits == "2") *exit_modes = {2};
  else if (a.exits == "both") *exit_modes = {3, 2};
  else throw UsageError("--exits must be 3, 2 or both, got '" + a.exits + "'");
  if (a.vars_min < 1 || a.vars_max < a.vars_min || a.clauses_min < 0 || a.clauses_max < a.clauses_min)
    throw UsageError("--vars-min/--vars-max/--clauses-min/--clauses-max: empty or negative range");
  if (a.random < 0) throw UsageError("--random must be >= 0");
  return base;
}

// Every formula, gathered first (bad files fail before any output).
std::vector<Item> gather(const CampaignSpec& a) {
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
  return items;
}

json largest_entry(const Item& it, const FormulaCheck& c, int exits) {
  return {{"source", it.source}, {"exits", exits}, {"vars", c.vars}, {"clauses", c.clauses},
          {"gadget_vars", c.gadget_vars}, {"gadget_clauses", c.gadget_clauses}, {"objects", c.objects},
          {"opt", c.opt}, {"threshold", c.threshold}, {"time_s", c.time_s}, {"dimacs", mpsat::to_dimacs(it.f)}};
}

// The counts and records of a campaign, filled one check at a time.
struct Tally {
  std::map<std::string, int> counts{{"pass", 0}, {"fail", 0}, {"unknown", 0}, {"sat", 0}, {"unsat", 0}};
  std::map<std::string, int> by_claim;
  std::map<int, std::map<std::string, int>> by_exits;
  json largest = json::object();
  json failures = json::array(), unknowns = json::array();
  int largest_sat_obj = -1, largest_unsat_obj = -1;
  double slowest = -1;

  void record(const Item& it, const FormulaCheck& c, int ex) {
    const std::string oc = outcome_name(c.outcome);
    counts[oc]++;
    by_exits[ex][oc]++;
    if (c.allplans) counts["all_plans_checked"]++;
    counts["forward_plans"] += c.models_checked;
    counts["plans_decoded"] += c.plans_decoded;
    if (c.outcome != Outcome::unknown) {
      counts[c.sat ? "sat" : "unsat"]++;
      by_exits[ex][c.sat ? "sat" : "unsat"]++;
    }
    if (c.outcome == Outcome::pass) {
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
    if (c.outcome == Outcome::unknown)
      unknowns.push_back({{"source", it.source}, {"exits", ex}, {"message", c.message}, {"dimacs", mpsat::to_dimacs(it.f)}});
    if (c.outcome == Outcome::fail) by_claim[c.claim]++;
  }
};

// A failed check: shrink it, write the counterexample files, record it and
// tell the log.
void on_failure(const CampaignSpec& a, const CampaignIO& io, const Options& opt, const Item& it,
                const FormulaCheck& c, int ex, Tally& t) {
  json fj = {{"source", it.source}, {"exits", ex}, {"claim", c.claim}, {"message", c.message},
             {"dimacs", mpsat::to_dimacs(it.f)}};
  Shrunk s{it.f, c, 0};
  if (!a.no_shrink) s = shrink(it.f, opt, c.claim);
  const std::string stem = a.cex_dir + "/cex-" + std::to_string(t.failures.size()) + "-e" + std::to_string(ex);
  mpsat::Formula out = s.formula;
  out.comments = {"crp verify reduction counterexample (" + std::to_string(ex) + " exits, construction " +
                      a.construction + ")",
                  "claim " + s.check.claim + ": " + s.check.message, "from " + it.source};
  io.write_file(stem + ".cnf", mpsat::to_dimacs(out));
  io.write_file(stem + ".instance.json", s.check.instance_json + "\n");
  if (!s.check.bad_plan_json.empty()) io.write_file(stem + ".plan.json", s.check.bad_plan_json + "\n");
  fj["shrunk"] = {{"dimacs", mpsat::to_dimacs(s.formula)}, {"message", s.check.message},
                  {"tests", s.tests}, {"files", stem + ".{cnf,instance.json,plan.json}"}};
  t.failures.push_back(fj);
  std::ostream& log = *io.log;
  if (io.progress) log << "\r\033[K";
  log << "FAIL (" << ex << " exits) " << it.source << ": " << c.claim << ": " << c.message << "\n"
      << "  shrunk after " << s.tests << " tests to " << s.formula.num_vars << " vars, "
      << s.formula.clauses.size() << " clauses -> " << stem << ".cnf\n";
}

void draw_progress(std::ostream& log, std::size_t done, std::size_t total, Tally& t) {
  const int w = 30;
  const int fill = static_cast<int>(w * done / total);
  log << "\r[" << std::string(fill, '#') << std::string(w - fill, '.') << "] " << done << "/" << total
      << " fail=" << t.counts["fail"] << " unknown=" << t.counts["unknown"] << std::flush;
}

std::string summary(const CampaignSpec& a, std::size_t formulas, Tally& t, double secs) {
  std::ostringstream os;
  auto& counts = t.counts;
  os << "verify reduction: " << formulas << " formulas x exits " << a.exits << " (construction " << a.construction
     << ", seed " << a.seed << "): " << counts["pass"] << " pass, " << counts["fail"] << " fail, "
     << counts["unknown"] << " unknown; " << counts["sat"] << " SAT, " << counts["unsat"] << " UNSAT; "
     << fmt::general(secs) << " s\n"
     << "  every plan <= T checked exhaustively on " << counts["all_plans_checked"] << " instances; "
     << counts["forward_plans"] << " forward plans replayed; " << counts["plans_decoded"]
     << " plans (or cap states) decoded\n";
  for (const char* k : {"sat", "unsat"})
    if (t.largest.contains(k)) {
      const json& l = t.largest[k];
      os << "  largest " << k << ": " << l["vars"] << " vars, " << l["clauses"] << " clauses (" << l["gadget_vars"]
         << "/" << l["gadget_clauses"] << " as gadgets), " << l["objects"] << " objects (" << l["exits"]
         << " exits), " << fmt::general(l["time_s"].get<double>()) << " s\n";
    }
  for (const auto& [claim, n] : t.by_claim) os << "  failed claim " << claim << ": " << n << "\n";
  return os.str();
}

std::string report(const CampaignSpec& a, std::size_t formulas, std::size_t checks, const Tally& t, double secs) {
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
  rep["formulas"] = formulas;
  rep["checks"] = checks;
  rep["counts"] = t.counts;
  rep["failed_claims"] = t.by_claim;
  json be = json::object();
  for (const auto& [ex, m] : t.by_exits) be[std::to_string(ex)] = m;
  rep["by_exits"] = be;
  rep["largest"] = t.largest;
  rep["failures"] = t.failures;
  rep["unknown"] = t.unknowns;
  rep["time_s"] = secs;
  return rep.dump(1) + "\n";
}

// `--geometric`: the same formulas through the gadget scenes and the
// motion/grasp pipeline (verify_geometric.hpp).
CampaignResult geometric_campaign(const CampaignSpec& a, const CampaignIO& io, const Options& base,
                                  const std::vector<int>& exit_modes, const std::vector<Item>& items) {
  GeoOptions g;
  g.params = base.params;
  g.solver = a.solver;
  g.forward_max_models = a.models == 64 ? 4 : a.models;  // the scene checker replays each: 4 by default
  g.seed = a.seed;
  g.replay.seed = static_cast<std::uint32_t>(a.seed);
  g.replay.replan = a.rrt_iterations > 0;
  if (a.rrt_iterations > 0) g.replay.rrt_iterations = a.rrt_iterations;
  g.limits = base.limits;
  g.scene.continuous_base = !a.discrete_base;
  std::vector<GeoItem> gi;
  for (const Item& it : items) gi.push_back({it.source, it.f});
  const GeoRun run = run_geometric(gi, exit_modes, g, !a.no_shrink, a.cex_dir, io.log);
  CampaignResult r;
  r.summary = run.summary;
  r.report_json = run.report;
  // Unconfirmed scene checks (exact replay passed, RRT* did not confirm) are
  // counted in the summary and report, and do not fail a claim: exit 0.
  r.passed = run.fail == 0 && run.unknown == 0;
  return r;
}

}  // namespace

CampaignResult run_campaign(const CampaignSpec& a, const CampaignIO& io) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<int> exit_modes;
  const Options base = options_from(a, &exit_modes);
  const std::vector<Item> items = gather(a);
  if (a.geometric) return geometric_campaign(a, io, base, exit_modes, items);
  const std::size_t total = items.size() * exit_modes.size();
  CampaignIO out = io;
  out.progress = io.progress && total > 1;
  Tally t;
  std::size_t done = 0;
  for (int ex : exit_modes) {
    Options opt = base;
    opt.params.exits = ex;
    for (const Item& it : items) {
      const FormulaCheck c = check_formula(it.f, opt);
      ++done;
      t.record(it, c, ex);
      if (c.outcome == Outcome::fail) on_failure(a, out, opt, it, c, ex, t);
      if (out.progress && (done % 5 == 0 || done == total)) draw_progress(*out.log, done, total, t);
    }
  }
  if (out.progress) *out.log << "\n";
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CampaignResult r;
  r.summary = summary(a, items.size(), t, secs);
  r.report_json = report(a, items.size(), total, t, secs);
  r.passed = t.counts["fail"] == 0 && t.counts["unknown"] == 0;
  return r;
}

}  // namespace crp::verify
