// The NP-hardness reduction of the paper (Tang & Yu, Section 4.2-4.4:
// variable gadget, clause gadget, Fig. 6 assembly, Lemma 1, Theorem 1 and,
// with two exits, Corollary 1) from a monotone planar 3-SAT formula to a
// crp-abstract instance, plus its two certificates:
//  - forward: a satisfying assignment -> the plan of Lemma 1's proof;
//  - backward: any plan -> an assignment, read from which literal objects
//    (green G_i = true, orange O_i = false) went before the black cap.
// The construction, its numbers and the delicate cases are explained in
// docs/reduction.md. `crp verify reduction` (verify/) checks the claims.
#pragma once

#include <crp/mpsat.hpp>
#include <crp/model.hpp>

#include <string>
#include <vector>

namespace crp::reduction {

// Which construction to build.
//  normalised: the default. Pure literals are eliminated (repeatedly) and
//    unused variables dropped before the gadgets are built, so every
//    remaining variable has a lime AND a yellow. Equisatisfiable.
//  paper: the raw reading (shared design note), kept to show that it breaks
//    the threshold on pure/unused variables (docs/reduction.md).
enum class Construction { normalised, paper };

// Which clause a gray object waits for: the lowest-placed clause of its side
// (the clause of the lowest lime/yellow of the lowest variable that has one)
// or every clause of that side.
enum class GrayRule { lowest, all };

struct Params {
  int exits = 3;     // 3: Theorem 1 (M, L, R); 2: Corollary 1 (M, S)
  double w1 = 0.0;   // <= 0: default 1
  double w2 = 0.0;   // <= 0: default 4 (n + 2) w1, n = variable gadgets
  double eps = 0.0;  // <= 0: default, the largest power of two <= w1 / (4 * objects)
  Construction construction = Construction::normalised;
  GrayRule gray = GrayRule::lowest;
  // Options that the geometry allows once the cap is gone but the reading
  // does not list (grasping G_i's left end from L, a lime's right end from
  // L, a clause from M on the way to L, ...). Each costs its travel plus the
  // 2 eps of a local grasp (W + 2 eps, or 2 w2 + 2 eps from the side exit).
  // They must not break the claims.
  bool extras = true;
};

enum class Role { green, orange, purple, lime, yellow, clause, cap, gray_left, gray_right };
std::string role_name(Role r);

// What one object of the instance stands for. Variables and clauses are
// numbered as in the INPUT formula (var 1..N, clause 0..M-1, named c1..cM).
struct Piece {
  Role role = Role::cap;
  int var = 0;      // green/orange/purple/lime/yellow; 0 otherwise
  int clause = -1;  // lime/yellow/clause; -1 otherwise
};

struct Reduced {
  Instance instance;            // the crp-abstract instance (meta filled)
  mpsat::Formula input;         // as given
  mpsat::Formula encoded;       // the formula the gadgets encode (after normalisation)
  std::vector<int> var_of;      // encoded var (1..n) -> input var; index 0 unused
  std::vector<int> clause_of;   // encoded clause -> input clause
  std::vector<int> forced;      // per input var: +1 / -1 set by pure-literal elimination, 0 otherwise
  std::vector<bool> used;       // per input var: occurs in some clause
  Params params;                // with the defaults filled in
  int n = 0;                    // variable gadgets
  int m = 0;                    // clause gadgets
  double bound = 0.0;           // Lemma 1: (2n+4)w1 + 4w2, or (2n+2)w1 + 2w2 with two exits
  double threshold = 0.0;       // T: SAT <=> OPT <= T
  double unsat_gap = 0.0;       // claimed: UNSAT => OPT >= T + unsat_gap
  int eps_removals = 0;         // K: eps-priced removals in the forward plan
  std::vector<Piece> pieces;    // per object
  int cap = -1;                 // object indices
  std::vector<int> green, orange, purple;  // per encoded var (index 0 unused)
  std::vector<std::string> warnings;       // violated inequalities of the proof
};

// Builds the instance. Throws InputError if f is not a valid MPSAT formula
// and UsageError for bad parameters (exits not 2 or 3, non-finite weights).
Reduced reduce(const mpsat::Formula& f, const Params& p = {});

// Forward certificate: the plan of Lemma 1's proof for an assignment of the
// INPUT formula (a[v], v in 1..N, index 0 unused). Throws InputError if the
// assignment has the wrong size or does not satisfy the formula. Step costs
// include exit travel; the plan is a valid plan of r.instance.
std::vector<Step> forward_plan(const Reduced& r, const std::vector<bool>& assignment);

// Backward certificate. R_cap is the set of objects removed before the cap.
// Encoded var i is true iff G_i is in R_cap. Variables removed by
// normalisation get their pure polarity; unused ones false. `exactly_one`
// says whether each encoded variable had exactly one of G_i, O_i in R_cap
// (true for every plan of cost <= T, docs/reduction.md).
struct Decoded {
  std::vector<bool> assignment;  // input vars, index 0 unused
  bool exactly_one = true;
  bool cap_removed = false;
};
Decoded decode(const Reduced& r, const std::vector<Step>& steps);
// The same rule from the set of objects removed before the cap.
Decoded decode_set(const Reduced& r, const std::vector<bool>& removed_before_cap);

// Whether an assignment (index 0 unused) satisfies the formula's clauses.
bool satisfies(const mpsat::Formula& f, const std::vector<bool>& assignment);

// crp-plan v1 JSON of a step list (solver field "reduction-forward").
std::string plan_json_text(const Reduced& r, const std::vector<Step>& steps, const std::string& solver);

// Draws the gadget layout after the paper's Fig. 6 (schematic, unequal
// scale, colours as in the paper). The format follows the extension of
// `path`: .svg or .png. Throws InputError if the file cannot be written.
void render(const Reduced& r, const std::string& path);


// ======================================================================
// The gadgets in geometry (paper Section 4.2-4.4, Fig. 5-6, built to
// scale): a crp-scene v1 whose pieces are the instance's objects, with the
// same names and order (docs/reduction.md, "The construction in geometry").
// Data only: the scene oracle and the checkers live in geometry/ and
// verify/.
// ======================================================================

struct SceneParams {
  int exits = 0;              // 0: r.params.exits; 3 (M, L, R) or 2 (M, S)
  double robot_radius = 30.0; // every length of the layout scales with radius / 30
  double w1 = 0.0;            // <= 0: the smallest round w1 above the small terms
  bool continuous_base = true; // planner.base_model written into the scene: "continuous" (the base anywhere
                               // on the reach circle) or "discrete" with base_angles [0] (docs/scene.md)
  // For the lemma checks' mutation tests only (docs/reduction.md, "Lemmas"):
  // "" (none), "no-door-shift" (the doors, hence the side columns, within
  // reach of the clause tabs), "no-reach-shift" (tabs at their nominal
  // positions: tilted base poses get closer than the reading's distances),
  // "no-filler" (the static filler over the block removed: the outer hall
  // opens onto the top rows' reach circles), "no-chicanes" (the hall's
  // chicanes dropped: they serve astar's free-removal rule, not the proof).
  std::string mutation;
};

struct SceneBuild {
  nlohmann::json scene;     // crp-scene v1; meta holds the numbers below and per-object roles
  double w1 = 0, w2 = 0;    // the scene's w1, w2 (w2 / w1 as in the abstract instance)
  double reach = 0;         // gripper reach chosen by the construction
  double bound = 0;         // Lemma 1's nominal bound with these w1, w2
  double threshold = 0;     // T_geo: upper bound on Lemma 1's plan of every model
  double small_bound = 0;   // T_geo - bound: all small terms of that plan
  double unsat_gap = 0;     // bound + min(2 w1, 2 W - 2 n w1, W) - T_geo
};

// Throws UsageError for impossible parameters (non-positive radius, a w1 too
// small for the small terms, a bad exit count).
SceneBuild build_scene(const Reduced& r, const SceneParams& p = {});
nlohmann::json reduce_scene(const Reduced& r, const SceneParams& p = {});

// The part of a gadget scene inside [x0, x1] x [y0, y1] as a scene of its
// own (pieces clipped, split into parts where the window cuts them), for
// pictures: the whole scene is far wider than high (w2 >> w1).
nlohmann::json scene_window(const nlohmann::json& scene, double x0, double y0, double x1, double y1);

}  // namespace crp::reduction
