// Public interface of the geometric pipeline (paper Sections 2 and 3.2):
// crp-scene v1 files (docs/scene.md), exact shortest paths for a disc robot
// on a visibility graph, antipodal 2-finger grasp sampling, and the cost
// oracle SceneProblem that feeds every solver through crp::Problem.
// Plain data types only; CGAL and Boost.Graph stay inside geometry/src.
#pragma once

#include <crp/error.hpp>
#include <crp/problem.hpp>
#include <crp/solver.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace crp::geo {

struct Point {
  double x = 0.0;
  double y = 0.0;
};
// A simple polygon, counter-clockwise after parsing, no repeated last vertex.
using Polygon = std::vector<Point>;

// ---------------------------------------------------------------- scene ---

struct Exit {
  std::string name;
  Point a, b;        // the opening, a segment on one workspace edge
  int edge = 0;      // index i of the workspace edge (v[i], v[i+1]) holding it
  Point mid() const { return {(a.x + b.x) / 2, (a.y + b.y) / 2}; }
};

struct SceneObject {
  std::string name;
  Polygon shape;     // footprint on the ground plane (CCW)
  int level = 0;     // stacking order: higher levels lie on top of lower ones
  nlohmann::json source = nlohmann::json::object();  // the object as written (rectangle/piece/polygon)
};

struct Robot {
  double radius = 30.0;                  // disc robot
  std::optional<Point> footprint;        // optional rectangle (length, width) as {x, y}
  // Radius the planner uses: the disc, or the disc circumscribing the footprint.
  double planning_radius() const;
};

struct Gripper {
  double max_opening = 40.0;  // widest object span the two fingers can grasp
  double finger_width = 26.0; // finger size along the contact edge
  double finger_depth = 14.0; // finger size along the closing direction
  double reach = 48.0;        // distance from the base centre to the grasp centre
};

// Optional execution-time model (paper Section 6.1: a 2.1x distance ratio
// became 1.4x in execution time because grasping takes the same time for
// every plan): time = distance / speed + objects x (grasp_s + release_s).
struct Timing {
  bool given = false;
  double speed = 1.0;      // base speed, distance units per second
  double grasp_s = 0.0;    // seconds per grasp
  double release_s = 0.0;  // seconds per release (outside the exit)
};

struct PlannerSettings {
  int disc_sides = 16;                        // sides of the polygon circumscribing the robot disc
  int grasp_positions = 3;                    // grasp samples per object edge
  // The base model (docs/scene.md, "Base models"). Discrete: the base stands
  // at `reach` from the grasp centre along the grasp axis (both sides) turned
  // by one of base_angles. Continuous: anywhere on the circle of radius
  // `reach` around the grasp centre (base_angles unused).
  bool continuous_base = false;
  std::vector<double> base_angles{0.0};  // base directions (deg) relative to the grasp axis, both sides
  double antipodal_tolerance = 5.0;           // max angle (deg) between the two contact normals' opposition
};

struct Scene {
  std::string name;
  Polygon workspace;
  std::vector<Polygon> obstacles;
  std::vector<std::string> obstacle_names;
  std::vector<Exit> exits;
  int start = 0;
  std::vector<std::vector<double>> exit_travel;  // as given, or derived (travel_derived)
  bool travel_derived = true;
  std::vector<SceneObject> objects;
  Robot robot;
  Gripper gripper;
  PlannerSettings planner;
  Timing timing;
  nlohmann::json meta = nlohmann::json::object();
};

// crp-scene v1 (docs/scene.md). Every violation throws crp::InputError naming
// the rule and the JSON path, e.g. "objects[2].polygon: self-intersecting".
Scene parse_scene(const nlohmann::json& doc, std::string_view source = "");
Scene read_scene(const std::string& path);
nlohmann::json scene_to_json(const Scene& s);

// Derived exit travel: shortest walk along the workspace boundary between
// exit midpoints (the robot drives around the outside of the boundary).
std::vector<std::vector<double>> boundary_travel(const Polygon& workspace, const std::vector<Exit>& exits);

// ----------------------------------------------------------- geometry ---

double polygon_area(const Polygon& p);  // signed, > 0 for CCW
// Rectangle with centre, size (length along the angle, width across) and angle (deg).
Polygon rectangle(Point centre, double length, double width, double angle_deg);
// Tetris-like piece ("I","O","T","S","Z","L","J") of square cells, centred on
// its bounding box centre, rotated by angle_deg. Throws InputError for an unknown kind.
Polygon tetris_piece(std::string_view kind, Point centre, double cell, double angle_deg);

// ---------------------------------------------------------- planning ---

struct Grasp {
  Point contact[2];       // the two finger contacts on the object's boundary
  Point centre;           // midpoint of the contacts
  Point axis;             // unit closing direction (contact[0] -> contact[1])
  Polygon finger[2];      // finger footprints just outside the contacts
};

struct BasePose {
  int grasp = 0;          // index into the object's grasps
  Point at;               // base centre, at `reach` from the grasp centre
};

// The pipeline's answer for one step: where the robot grasps and stands, and
// the two shortest paths (exit -> base, base -> exit).
struct StepDetail {
  bool ok = false;
  Grasp grasp;
  BasePose base;
  std::vector<Point> path_in;
  std::vector<Point> path_out;
  double cost = kInf;     // length(path_in) + length(path_out)
};

struct OracleStats {
  std::uint64_t queries = 0;      // available() calls
  std::uint64_t cache_hits = 0;   // ... answered whole by the state cache
  std::uint64_t memo_hits = 0;    // object move lists answered by the projection memo
  std::uint64_t dijkstra_runs = 0;
  std::size_t nodes = 0;          // visibility-graph nodes
  std::size_t edges = 0;          // candidate edges (each with its blocker list)
};

struct OracleOptions {
  // Memoise each object's moves on the removed set projected onto the objects
  // they can depend on (docs/scene.md, "Projection memo"). Answers are
  // bit-identical either way; only speed and the counters differ.
  bool projection_memo = true;
  // Computed (uncached) states answered before the memo starts, -1 = the
  // object count: its relevance analysis costs a few searches per object,
  // which only searches longer than a greedy pass repay.
  int memo_warmup = -1;
  std::size_t cache_bytes = std::size_t{256} << 20;  // both caches; cleared together past this
};

// The cost oracle of a scene (paper Section 3.2). Options of every object are
// indexed by (enter, leave): option = enter * num_exits + leave. The cost of
// an option, given the removed set R, is min over usable base poses p of
// d_R(enter, p) + d_R(p, leave), with d_R the exact shortest path among the
// grown obstacles still present (the object itself stays an obstacle).
//
// Built once in the constructor along the pipeline's stages (geometry/src:
// cspace, visgraph, bases, pipeline), then immutable; queries (queries.cpp)
// only read it. Thread safety: every member may be called from several
// threads at once. distance() and detail() run fully in parallel (each
// search has its own distance arrays, distance() its own query graph);
// available() serialises on an internal mutex that guards its caches;
// bounds() is computed once (std::call_once); stats() reads atomic counters
// (a snapshot, possibly mid-update of a concurrent query).
class SceneProblem final : public Problem {
 public:
  explicit SceneProblem(const Scene& scene, OracleOptions opt = {});
  ~SceneProblem() override;
  SceneProblem(const SceneProblem&) = delete;
  SceneProblem& operator=(const SceneProblem&) = delete;

  int num_objects() const override;                  // immutable data: thread-safe
  int num_exits() const override;                    // immutable data: thread-safe
  int start() const override;                        // immutable data: thread-safe
  double travel(int from, int to) const override;    // immutable data: thread-safe
  // Thread-safe (serialised on the cache mutex).
  void available(const ObjectSet& removed, std::vector<Move>& out) const override;
  // Thread-safe (computed once, then immutable).
  const std::vector<OptionBound>& bounds(int object) const override;
  std::vector<RequirementBound> requirement_bounds(int object) const override;
  // Every object with every other: the oracle does no interaction analysis
  // itself. Wrap it in ClusteredProblem for proved independent groups.
  // Thread-safe (a pure function of the object count).
  std::vector<std::vector<int>> interactions() const override;
  std::string object_name(int k) const override;     // immutable data: thread-safe
  std::string exit_name(int e) const override;       // immutable data: thread-safe
  // Voronoi regions (paper Section 5.4, docs/heuristics.md#voronoi): per
  // object, the exit with the shortest geodesic distance from its midpoint to
  // the object's centroid among the static obstacles only (every object
  // removed), for the robot's disc; Euclidean when the disc cannot reach the
  // centroid. Ties go to the lower exit index. Computed on first use; thread-safe.
  std::vector<int> exit_regions() const override;

  const Scene& scene() const;                        // immutable data: thread-safe
  // Every grasp candidate of object k: the uniform samples (before any
  // clearance check), then one per exact grasp window that no other
  // candidate represents (docs/scene.md, "Exact grasp windows"). Thread-safe.
  const std::vector<Grasp>& grasps(int k) const;
  // Every base-pose candidate of object k (docs/scene.md, "Base models"): the
  // base centre, its grasp (index into grasps(k)) and the objects that must be
  // gone before it can be used (fingers, objects on top, the base disc; not
  // the paths). Immutable data: thread-safe.
  struct BaseCandidate {
    Point at;
    int grasp = 0;
    std::vector<int> blockers;
  };
  std::vector<BaseCandidate> base_candidates(int k) const;
  // Grasp, base pose and paths realising option `option` of object k with
  // `removed` gone; ok=false when that option is unavailable. Thread-safe,
  // concurrent (no cache).
  StepDetail detail(const ObjectSet& removed, int k, int option) const;
  // Exact shortest path length between two points of the free space with
  // `removed` gone (kInf when disconnected or a point is in collision).
  // Thread-safe, concurrent: it searches its own copy of the graph.
  double distance(const ObjectSet& removed, Point from, Point to, std::vector<Point>* path = nullptr) const;
  OracleStats stats() const;                         // thread-safe snapshot

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// ------------------------------------------------------- clusters ---

// Independent object groups of a scene (paper Section 5.1, object clustering),
// each proved by an exhaustive check through available() (geometry/src/
// clusters.cpp): every group P is independent of its complement Q, i.e. for
// every S subset of P the moves of P's objects in state S equal (bitwise)
// those in state S + Q. By monotonicity each object's moves then depend only
// on what is removed in its own group. Sound, but not always the finest such
// partition (failed checks merge whole groups; the caps merge everything).
struct IndependentGroups {
  std::vector<std::vector<int>> groups;  // a partition; each sorted, ordered by smallest object
  std::uint64_t states = 0;        // states S compared (one or two available() queries each)
  std::uint64_t skipped = 0;       // states S settled without a query (every object at its bound)
  std::uint64_t queries = 0;       // available() calls made by the check (culprit searches included)
  int candidates = 0;              // geometric candidate groups the check started from
  int merges = 0;                  // groups merged after a failed check
  bool fallback = false;           // a group outgrew max_group or the state budget: one group of all
};
// max_group caps |P| (2^|P| - 1 states per group check); max_states caps the
// states compared over the whole run. Past either cap the answer is the single
// group of every object (sound, no clustering). Deterministic.
IndependentGroups independent_groups(const SceneProblem& p, int max_group = 12,
                                     std::uint64_t max_states = 4096);

// A scene oracle with object clustering (paper Section 5.1): forwards every
// query to `inner` (which must outlive it) and answers interactions() from
// independent_groups(inner, max_group, max_states), computed on the first
// call (astar asks only after its flat probe) and then kept: objects interact
// when they share a group. Thread safety: as the inner oracle's; the groups
// are computed once (std::call_once).
class ClusteredProblem final : public Problem {
 public:
  explicit ClusteredProblem(const SceneProblem& inner, int max_group = 12, std::uint64_t max_states = 4096);
  int num_objects() const override;
  int num_exits() const override;
  int start() const override;
  double travel(int from, int to) const override;
  void available(const ObjectSet& removed, std::vector<Move>& out) const override;
  const std::vector<OptionBound>& bounds(int object) const override;
  std::vector<RequirementBound> requirement_bounds(int object) const override;
  std::vector<std::vector<int>> interactions() const override;
  std::string object_name(int k) const override;
  std::string exit_name(int e) const override;
  std::vector<int> exit_regions() const override;
  const SceneProblem& inner() const { return inner_; }
  // The groups behind interactions() (computed on first use).
  const IndependentGroups& groups() const;

 private:
  const SceneProblem& inner_;
  int max_group_;
  std::uint64_t max_states_;
  mutable std::once_flag once_;
  mutable IndependentGroups groups_;
};

// ------------------------------------------------------ generators ---

struct SceneGenSpec {
  std::string setting = "SRN";  // S|C, R|A, O|N (paper Section 6.1)
  int objects = 10;             // 1..100 (the paper uses 5-40)
  int exits = 1;                // 1..4
  int obstacles = 0;            // static rectangular obstacles
  double pieces = 0.0;          // fraction of objects that are Tetris-like pieces
  double size = 0.0;            // workspace side; 0 = chosen from the object count
  std::uint64_t seed = 1;
  // "first-top": exit e1 at the middle of the top side, further exits at
  // seeded random places; "random": every exit at a seeded random place
  // along the boundary (paper Section 6.2, Fig. 13). docs/scene.md.
  std::string exit_placement = "first-top";
  // setting "badcase" only: copies of the Section 6.1 bad-case pattern
  // placed side by side, one exit each (docs/scene.md, "badcase"); objects,
  // exits and the other knobs are then fixed by the pattern.
  int repeat = 1;
};
// What one generate_scene call spent (counted, for tests and benchmarks).
struct SceneGenStats {
  int draws = 0;             // whole scenes drawn (meta.generator.attempt + 1)
  long candidates = 0;       // candidate placements drawn
  int local_checks = 0;      // neighbourhood sub-scenes tested for a removal order
  int local_rejections = 0;  // candidates whose neighbourhood had none
  int full_checks = 0;       // whole-scene feasibility tests (one oracle build each)
};
// Deterministic in spec (seed included); throws UsageError for a bad spec or
// a room too full for the objects (a placement or draw budget ran out).
Scene generate_scene(const SceneGenSpec& spec, SceneGenStats* stats = nullptr);

// The paper's first author's test-case text format (docs/scene.md#import).
// exit_specs: "top", "bottom", "left", "right" (midpoint of that side) or
// "x1,y1,x2,y2"; empty means one exit at the midpoint of the top side.
struct ImportOptions {
  std::vector<std::string> exits;
  double exit_width = 0.0;      // 0 = 4 x robot radius
  Gripper gripper;              // authors' constants by default
};
Scene import_authors(const std::string& text, const ImportOptions& opt, std::string_view source = "");

// --------------------------------------------------------- rendering ---

// Draws the scene and, if given, a plan produced by `crp scene solve` (its
// steps' grasp, base and path fields) to PNG or SVG, chosen by the file
// extension. `upto` < 0 draws the whole plan, else the state before step
// `upto` (objects removed so far greyed out, the step's grasp and paths).
void render(const Scene& s, const nlohmann::json* plan, const std::string& out_path, int upto = -1,
            int pixels = 900);

// crp-plan v1 of a scene solve: plan_to_json plus, per step, the grasp, base
// pose and paths (from SceneProblem::detail along the plan).
nlohmann::json scene_plan_to_json(const SceneProblem& p, const SolverChoice& choice, const RunOptions& opt,
                                  const Result& r);

}  // namespace crp::geo
