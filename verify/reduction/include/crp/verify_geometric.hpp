// `crp verify reduction --geometric`: the paper's gadgets (Section 4.2-4.4,
// Fig. 5-6; Lemma 1, Theorem 1) built as a real scene by
// crp::reduction::build_scene and checked by crp's motion and grasp pipeline:
// the scene oracle (geometry/), the exact solver on it, CryptoMiniSat for the
// ground truth, and the independent scene replay checker (crp_scene_check,
// OMPL RRT*) for every certificate plan. It also compiles the scene back into
// moves and compares them with the abstract reading (the abstraction check).
// docs/reduction.md, "The construction in geometry".
#pragma once

#include <crp/geometry.hpp>
#include <crp/mpsat.hpp>
#include <crp/reduction.hpp>
#include <crp/scene_check.hpp>
#include <crp/solver.hpp>
#include <crp/verify.hpp>

#include <cstdint>
#include <map>
#include <tuple>
#include <string>
#include <vector>

namespace crp::verify {

struct GeoOptions {
  reduction::Params params;          // construction, gray rule, exits (of the abstract reading)
  reduction::SceneParams scene;      // scene layout (exits are taken from params)
  std::string solver = "astar";      // exact solver on the scene oracle
  int forward_max_models = 4;        // Lemma 1's plans replayed for up to this many models
  scene_check::Options replay;       // the independent checker (RRT* iterations, seed)
  int random_states = 8;             // abstraction check: random reachable states (seeded)
  int scene_walks = 8;               // lemma "dominance": seeded random walks of the scene's own moves
  double lemma_tolerance = 1e-9;     // relative tolerance of every comparison (lemma "margin")
  std::uint64_t seed = 1;
  Limits limits;                     // per exact solve
};

// Moves of the scene oracle against the abstract instance built with the
// scene's w1 and w2, per (object, enter, leave) at the same removed set.
struct OneSidedMove {
  std::string side;      // "scene" (only the geometry has it) or "abstract"
  std::string object, enter, leave;
  double cost = 0;
  std::string state;     // removed objects, by name
  bool dominated = false;  // a move of the other side, plus outside travel, is no dearer
};
struct AbstractionReport {
  std::uint64_t states = 0;          // removed sets compared
  std::uint64_t moves = 0;           // (object, enter, leave) present on both sides
  double max_deviation = 0;          // largest |scene cost - abstract cost| over those
  std::string max_deviation_move;
  std::uint64_t scene_only = 0, abstract_only = 0;
  std::uint64_t scene_only_undominated = 0, abstract_only_undominated = 0;
  std::vector<OneSidedMove> examples;  // the first few of each kind
};

// One lemma of the geometric theorem checked on one scene (docs/reduction.md,
// "The geometric theorem, as lemmas"): travel, positions, cap-access,
// dominance, margin.
struct LemmaResult {
  std::string name;
  bool ok = true;
  std::string detail;  // the figures, or the first violation
};

struct GeoCheck {
  Outcome outcome = Outcome::pass;
  std::string claim;     // valid | forward | threshold | gap | backward (as in check_formula)
  std::string message;
  int exits = 3;
  bool sat = false;
  double opt = kInf, threshold = 0, bound = 0, unsat_gap = 0, w1 = 0;
  int vars = 0, clauses = 0, objects = 0, gadget_vars = 0, gadget_clauses = 0;
  int models_checked = 0;
  int unconfirmed = 0;               // of those, scene checks that exact replay passed but RRT* did not confirm
  std::string unconfirmed_message;   // the first such reason
  double forward_max_cost = 0;       // the dearest forward plan (oracle cost)
  double forward_max_replay = 0;     // its replayed cost in the independent checker
  std::uint64_t expanded = 0;
  double build_s = 0, solve_s = 0, time_s = 0;
  std::string decoded;               // the optimal plan's assignment, "1 -2 ..."
  int grasps = 0;                    // grasps the pipeline samples on the pieces
  int stray_grasps = 0;              // of those, grasps not on a handle of meta.handles
  std::string stray_example;
  AbstractionReport abstraction;
  std::vector<LemmaResult> lemmas;   // every lemma checked, in order
  std::string certificate;           // what decided: "lemma1-plan" (SAT), "lemmas" (UNSAT, astar's optimum a cross-check)
  std::string scene_json, bad_plan_json;
};

GeoCheck check_geometric(const mpsat::Formula& f, const GeoOptions& opt);

// Delta debugging of a formula whose geometric check fails with `claim`.
struct GeoShrunk {
  mpsat::Formula formula;
  GeoCheck check;
  int tests = 0;
};
GeoShrunk shrink_geometric(const mpsat::Formula& f, const GeoOptions& opt, const std::string& claim, int max_tests = 200);

// The abstract reading with the scene's w1, w2 (for comparisons).
reduction::Reduced reduce_like_scene(const mpsat::Formula& f, const reduction::Params& p, const reduction::SceneBuild& sb);

// Lemma 1's plan for assignment a (input variables, index 0 unused) in the
// scene: the abstract forward plan's order and (enter, leave), each step
// evaluated by the scene oracle. Throws InputError naming the first step the
// oracle does not offer.
Result scene_forward_plan(const geo::SceneProblem& sp, const reduction::Reduced& r, const std::vector<bool>& a);
// crp-plan v1 of such a plan (grasps, bases, paths; solver "reduction-forward").
nlohmann::json scene_plan_json(const geo::SceneProblem& sp, const Result& res, const std::string& solver);

// The abstraction check over the given removed sets.
AbstractionReport compare_abstraction(const geo::SceneProblem& sp, const reduction::Reduced& r,
                                      const std::vector<ObjectSet>& states);

// A problem's moves at R, cheapest per (object, enter, leave).
using TripKey = std::tuple<int, int, int>;
std::map<TripKey, double> moves_by_trip(const Problem& p, const ObjectSet& R);

// The lemmas on one scene: `lb` is the reading with the scene's w1, w2 and
// eps = 2^-40 (its local moves cost next to nothing, so it bounds the scene
// from below), `states` the removed sets at which "dominance" is checked.
std::vector<LemmaResult> check_lemmas(const geo::SceneProblem& sp, const reduction::Reduced& lb,
                                      const reduction::SceneBuild& sb, const std::vector<ObjectSet>& states,
                                      double tolerance);
// Seeded random walks of p's moves (rng seeded with `mix`), each of a random
// length below the object count: every state on them, or only their ends.
void add_random_walks(const Problem& p, int walks, std::uint64_t mix, bool every_step, std::vector<ObjectSet>& states);
// Seeded random walks of the scene's own moves: every state on them.
void add_scene_walks(const geo::SceneProblem& sp, int walks, std::uint64_t seed, std::vector<ObjectSet>& states);

// Steps of a scene plan (objects by name) -> the assignment it encodes.
reduction::Decoded decode_scene_plan(const reduction::Reduced& r, const nlohmann::json& plan, const std::string& where);

std::string geo_check_json(const GeoCheck& c);  // one report row (no scene text)

// The whole run of `crp verify reduction --geometric` over formulas and exit
// counts: checks, shrinking of failures (written to cex_dir as DIMACS, the
// scene and the breaking plan), and the JSON report. `log` gets one line per
// failure and a progress line per formula (may be null).
struct GeoItem {
  std::string source;
  mpsat::Formula f;
};
struct GeoRun {
  int pass = 0, fail = 0, unknown = 0, sat = 0, unsat = 0;
  int unconfirmed = 0;   // unconfirmed scene checks (counted apart: not failures, exit 0)
  std::string summary;   // printed lines
  std::string report;    // crp-verify-report JSON text (geometric)
};
GeoRun run_geometric(const std::vector<GeoItem>& items, const std::vector<int>& exits, const GeoOptions& base,
                     bool shrink, const std::string& cex_dir, std::ostream* log);

}  // namespace crp::verify
