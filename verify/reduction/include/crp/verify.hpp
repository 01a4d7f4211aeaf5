// `crp verify reduction`: cross-validates the NP-hardness reduction (paper
// Section 4.4, Lemma 1, Theorem 1, Corollary 1) on many formulas. Ground truth
// comes from CryptoMiniSat (crp_sat), optima from the exact solvers of the
// suite and, on small instances, from an exhaustive plan-space search of this
// module; plans are replayed by the independent checker (crp_check). A
// failing formula is shrunk by delta debugging. docs/reduction.md.
#pragma once

#include <crp/mpsat.hpp>
#include <crp/reduction.hpp>
#include <crp/solver.hpp>

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace crp::verify {

struct Options {
  reduction::Params params;            // construction, exits, numbers
  std::string solver = "astar";        // exact solver for OPT (must be exact)
  int dp_max_objects = 0;              // also run dp (and compare) up to this many objects; 0 = never
  int allplans_max_objects = 16;       // exhaustive plan-space check up to this many objects
  int forward_max_models = 64;         // forward certificates for up to this many models
  int permutations = 1;                // extra exact solves on shuffled copies (tie breaking)
  std::uint64_t seed = 1;              // for the shuffles
  Limits limits;                       // per exact solve
};

enum class Outcome { pass, fail, unknown };
std::string outcome_name(Outcome o);

// The result for one formula. `claim` names the first claim that failed:
//  valid      the reduced instance does not re-parse, or meta is incomplete
//  threshold  CryptoMiniSat's answer != [OPT <= T]
//  gap        UNSAT but OPT < T + unsat_gap
//  lemma1     SAT but OPT < bound (Lemma 1's lower bound)
//  solvers    two exact optima disagree
//  forward    a satisfying assignment's plan is invalid or costs more than T
//  backward   a plan of cost <= T decodes to a non-satisfying assignment
struct FormulaCheck {
  Outcome outcome = Outcome::pass;
  std::string claim;
  std::string message;
  bool sat = false;
  double opt = kInf;
  double bound = 0.0, threshold = 0.0, unsat_gap = 0.0;
  int vars = 0, clauses = 0, objects = 0;  // input formula size, instance objects
  int gadget_vars = 0, gadget_clauses = 0; // after normalisation (n, m of the gadgets)
  int models_checked = 0;                  // forward certificates replayed
  int plans_decoded = 0;                   // plans passed through the backward map
  bool allplans = false;                   // the exhaustive plan-space check ran
  std::uint64_t expanded = 0;              // exact-solver expansions (sum)
  double time_s = 0.0;
  std::string instance_json;               // the reduced instance (for counterexamples)
  std::string bad_plan_json;               // a plan that breaks the claim, if any
};

FormulaCheck check_formula(const mpsat::Formula& f, const Options& opt);

// Delta debugging over clauses, variables and literals: the smallest valid
// formula found that still fails with the same claim. `tests` counts the
// candidate checks.
struct Shrunk {
  mpsat::Formula formula;
  FormulaCheck check;
  int tests = 0;
};
Shrunk shrink(const mpsat::Formula& f, const Options& opt, const std::string& claim, int max_tests = 2000);
// The delta debugger behind shrink() and the geometric shrinker: from f
// (comments dropped), tries smaller valid formulas (halving chunks of
// clauses, each variable with or without its clauses, single literals) and
// keeps each for which `still_fails` holds, until nothing shrinks or
// max_tests candidates were tried (`tests` receives the count).
mpsat::Formula shrink_formula(const mpsat::Formula& f, const std::function<bool(const mpsat::Formula&)>& still_fails,
                              int max_tests, int* tests = nullptr);

// ---- exhaustive plan space (small instances; independent of the solvers) --
// Forward and backward shortest-path tables over (removed set, exit), with
// the set as a bitmask (at most 24 objects). opt is the exact optimum; for
// every state where the cap can be removed on a plan of cost <= limit,
// `visit(before_cap_mask, plan_cost_through_it)` is called once per state.
struct PlanSpace {
  double opt = kInf;
  std::uint64_t states = 0;
};
PlanSpace plan_space(const Instance& inst, int pivot_object, double limit,
                     const std::function<bool(std::uint32_t before_pivot, double cost)>& visit,
                     std::vector<Step>* witness);

// ---- the campaign of `crp verify reduction` (verify_campaign.cpp) ---------
// Formulas from files, random ones (mpsat::generate with sizes drawn from the
// ranges) and every small one (mpsat::enumerate), each checked with 3 and/or
// 2 exits; failures shrunk and written as counterexample files. The field
// names are the command line's options (docs/reduction.md).
struct CampaignSpec {
  std::vector<std::string> files;
  int random = 0;
  int vars_min = 1, vars_max = 5, clauses_min = 1, clauses_max = 6;
  std::uint64_t seed = 1;
  bool exhaustive = false;
  int max_vars = 3, max_clauses = 4;
  std::string exits = "3";                       // "3", "2" or "both"
  std::string cex_dir = "counterexamples";
  bool no_shrink = false;
  std::string construction = "normalised";       // or "paper"
  std::string gray = "lowest";                   // or "all"
  bool no_extras = false;
  std::string solver = "astar";
  int dp_max = 0;
  int allplans_max = 16;
  int permutations = 1;
  int models = 64;
  std::uint64_t max_states = 5'000'000;
  std::uint64_t max_expansions = 0;              // 0: no budget
  bool geometric = false;                        // the gadgets as a scene (docs/reduction.md), run_geometric
  unsigned rrt_iterations = 3000;                // geometric: RRT* iterations per leg; 0 = exact replay only
  bool discrete_base = false;                    // geometric: scenes with base_model "discrete" [0] (default continuous)
};

// Where the campaign talks: `log` gets one FAIL block per failure and, when
// `progress`, a progress bar; `write_file(path, text)` writes each
// counterexample file (the caller creates directories and writes atomically).
struct CampaignIO {
  std::ostream* log = nullptr;
  bool progress = false;
  std::function<void(const std::string& path, const std::string& text)> write_file;
};

struct CampaignResult {
  std::string summary;      // the lines `crp verify reduction` prints on stdout
  std::string report_json;  // the crp-verify-report (version 1), with a final newline
  bool passed = false;      // no claim failed and none is unknown
};

// Throws crp::UsageError for bad settings (before any check) and
// crp::InputError for unreadable formula files (before any check).
CampaignResult run_campaign(const CampaignSpec& spec, const CampaignIO& io);

}  // namespace crp::verify
