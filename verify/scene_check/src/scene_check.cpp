// The scene replay checker (docs/replay-checker.md; paper Section 3.2):
// replays a crp-plan of a crp-scene from the two file texts in stages:
// read (scene_read), per-step replay (order and travel, grasp, fingers,
// base, claimed paths and costs, with its own geometry, scene_geom), the
// cross-checks of both legs (the exact planner, scene_exact; RRT*,
// scene_rrt), then the totals and the timing. Cost model (shared spec crp-abstract.md): a step
// costs travel*(robot exit, enter) + length(path_in) + length(path_out), the
// plan costs the sum of its steps.
#include <crp/scene_check.hpp>
#include <crp/input.hpp>  // crp_common: regular files, size and nesting limits, short quotes

#include "scene_exact.hpp"
#include "scene_geom.hpp"
#include "scene_model.hpp"
#include "scene_rrt.hpp"

#include <crp/error.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <tuple>

namespace crp::scene_check {

using nlohmann::json;
using namespace gm;

namespace {

constexpr double kCostRel = 1e-6;     // claimed cost vs replayed length
constexpr double kShorterRel = 1e-6;  // RRT* shorter than the claim by more: not a shortest path

struct Unreadable {
  std::string msg;
};
struct StepFail {
  std::string msg;
};

std::string num(double x) {
  std::ostringstream o;
  o << std::setprecision(10) << x;
  return o.str();
}
std::string fmt(P p) { return "(" + num(p.x) + ", " + num(p.y) + ")"; }

[[noreturn]] void unreadable(const std::string& path, const std::string& what) {
  throw Unreadable{"plan: " + path + ": " + what};
}

P read_point(const json& v, const std::string& path) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) unreadable(path, "must be a point [x, y]");
  P p{v[0].get<double>(), v[1].get<double>()};
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) unreadable(path, "must be finite");
  return p;
}
std::vector<P> read_points(const json& v, const std::string& path, std::size_t min_size) {
  if (!v.is_array() || v.size() < min_size)
    unreadable(path, "must be an array of at least " + std::to_string(min_size) + " points");
  std::vector<P> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(read_point(v[i], path + "[" + std::to_string(i) + "]"));
  return out;
}

// Unit outward normals of the object's edges that hold point c (within tol).
std::vector<P> normals_at(const Poly& shape, P c, double tol) {
  std::vector<P> out;
  for (std::size_t i = 0, n = shape.size(); i < n; ++i) {
    P a = shape[i], b = shape[(i + 1) % n];
    if (dist_point_segment(c, a, b) > tol) continue;
    P d = b - a;
    out.push_back((1.0 / norm(d)) * P{d.y, -d.x});
  }
  return out;
}

int exit_id(const SScene& s, const std::string& name) {
  for (std::size_t i = 0; i < s.exits.size(); ++i)
    if (s.exits[i].name == name) return static_cast<int>(i);
  return -1;
}

std::uint32_t leg_seed(std::uint32_t seed, int step, int leg) {
  // Reproducible per leg: a step re-run alone gets the same RRT* samples.
  std::uint64_t h = seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(step) * 4 + static_cast<std::uint64_t>(leg) + 1;
  h ^= h >> 31;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 29;
  std::uint32_t r = static_cast<std::uint32_t>(h & 0xFFFFFFFFu);
  return r == 0 ? 1 : r;
}

struct StepInput {
  int k = -1, enter = -1, leave = -1;
  double cost = 0;
  P contacts[2];
  Poly fingers[2];
  P base;
  std::vector<P> in, out;
};

// Grasp feasibility (docs/scene.md, pipeline step 3): both contacts on the
// object's boundary, within gripper.max_opening, with antiparallel contact
// normals and the fingers closing along the contact line.
void check_contacts(const SScene& s, const StepInput& st) {
  const SObject& ob = s.objects[st.k];
  const double tol = s.local_tol();
  for (int f = 0; f < 2; ++f)
    if (dist_point_boundary(st.contacts[f], ob.shape) > tol)
      throw StepFail{"grasp contact " + std::to_string(f) + " " + fmt(st.contacts[f]) + " is not on the object's boundary"};
  const double span = dist(st.contacts[0], st.contacts[1]);
  if (span > s.max_opening * (1 + 1e-9))
    throw StepFail{"grasp span " + num(span) + " exceeds gripper.max_opening " + num(s.max_opening)};
  const double cos_tol = std::cos(s.antipodal_tolerance_deg * std::numbers::pi / 180.0) - 1e-9;
  bool antipodal = false, along = false;
  const P axis = span > 0 ? (1.0 / span) * (st.contacts[1] - st.contacts[0]) : P{0, 0};
  for (P n0 : normals_at(ob.shape, st.contacts[0], tol))
    for (P n1 : normals_at(ob.shape, st.contacts[1], tol))
      if (dot(n0, n1) <= -cos_tol) {
        antipodal = true;
        // The fingers close along the contact line: within the tolerance of
        // each contact's inward normal (-n0 at contact 0, -n1 at contact 1).
        along = along || (dot(axis, -1.0 * n0) >= cos_tol && dot(-1.0 * axis, -1.0 * n1) >= cos_tol);
      }
  if (!antipodal)
    throw StepFail{"grasp contact normals are not antiparallel within planner.antipodal_tolerance " +
                   num(s.antipodal_tolerance_deg) + " degrees"};
  if (!along)
    throw StepFail{"grasp closing direction (contact 0 -> contact 1) is not within planner.antipodal_tolerance " +
                   num(s.antipodal_tolerance_deg) + " degrees of the contact normals"};
}

// Is fp a gripper.finger rectangle (sides finger_width and finger_depth)?
bool finger_rectangle(const SScene& s, const Poly& fp) {
  bool rect = fp.size() == 4;
  for (std::size_t i = 0; rect && i < 4; ++i) {
    const double side = dist(fp[i], fp[(i + 1) % 4]);
    const double want = (i % 2 == 0) == (std::abs(dist(fp[0], fp[1]) - s.finger_width) <= 1e-6 * s.finger_width)
                            ? s.finger_width
                            : s.finger_depth;
    rect = std::abs(side - want) <= 1e-6 * want;
  }
  return rect;
}

// The two fingers in the state `removed` (docs/scene.md, pipeline step 3):
// gripper.finger rectangles touching their contacts, inside the workspace,
// overlapping neither the grasped object, nor an obstacle, nor an object
// still present at the same level or above.
void check_fingers(const SScene& s, const std::vector<bool>& removed, const StepInput& st) {
  const SObject& ob = s.objects[st.k];
  const double tol = s.local_tol();
  const double farea = s.finger_width * s.finger_depth;
  for (int f = 0; f < 2; ++f) {
    const Poly fp = ccw(st.fingers[f]);
    const std::string nm = "finger " + std::to_string(f);
    if (!finger_rectangle(s, fp) || std::abs(signed_area(fp) - farea) > 1e-6 * farea)
      throw StepFail{nm + " is not a gripper.finger rectangle " + num(s.finger_width) + " x " + num(s.finger_depth) +
                     " (area " + num(std::abs(signed_area(fp))) + ")"};
    if (dist_point_boundary(st.contacts[f], fp) > tol) throw StepFail{nm + " does not touch its contact " + fmt(st.contacts[f])};
    if (!polygon_inside(fp, s.workspace, tol)) throw StepFail{nm + " is not inside the workspace"};
    const double min_overlap = 1e-7 * farea;
    if (overlap_area(fp, ob.shape) > min_overlap) throw StepFail{nm + " overlaps the grasped object '" + input::quote(ob.name) + "'"};
    for (std::size_t i = 0; i < s.obstacles.size(); ++i)
      if (overlap_area(fp, s.obstacles[i]) > min_overlap) throw StepFail{nm + " overlaps obstacles[" + std::to_string(i) + "]"};
    for (std::size_t j = 0; j < s.objects.size(); ++j) {
      if (static_cast<int>(j) == st.k || removed[j] || s.objects[j].level < ob.level) continue;
      if (overlap_area(fp, s.objects[j].shape) > min_overlap)
        throw StepFail{nm + " overlaps object '" + input::quote(s.objects[j].name) + "' (not removed, level " +
                       std::to_string(s.objects[j].level) + " >= " + std::to_string(ob.level) + ")"};
    }
  }
}

// No object still present at a higher level lies on the grasped one.
void check_uncovered(const SScene& s, const std::vector<bool>& removed, const StepInput& st) {
  const SObject& ob = s.objects[st.k];
  const double oarea = std::abs(signed_area(ob.shape));
  for (std::size_t j = 0; j < s.objects.size(); ++j) {
    if (static_cast<int>(j) == st.k || removed[j] || s.objects[j].level <= ob.level) continue;
    if (overlap_area(s.objects[j].shape, ob.shape) > 1e-7 * oarea)
      throw StepFail{"object '" + input::quote(s.objects[j].name) + "' (level " + std::to_string(s.objects[j].level) +
                     ", not removed) lies on top of it"};
  }
}

std::string fixed4(double x) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(4) << x;
  return o.str();
}

// The file's base model (docs/scene.md, "Fields", planner.base_model): in
// "discrete" the base stands at centre + reach * rot(+-a, angle) for an
// angle of planner.base_angles, a the unit grasp axis (contact 0 to contact
// 1), within 1e-6 reach; a direction not listed is not in the model.
// "continuous" allows every direction.
void check_base_direction(const SScene& s, const StepInput& st, P centre) {
  if (s.base_continuous) return;
  const P a = (1.0 / dist(st.contacts[0], st.contacts[1])) * (st.contacts[1] - st.contacts[0]);
  const double deg = std::numbers::pi / 180.0;
  for (double ang : s.base_angles)
    for (double side : {1.0, -1.0})
      if (dist(st.base, centre + s.reach * rotate(side * a, ang * deg)) <= 1e-6 * s.reach) return;
  const P d = st.base - centre;
  double phi = std::atan2(cross(a, d), dot(a, d)) / deg;  // from +a, in (-180, 180]
  const bool reversed = std::abs(phi) > 90;
  if (reversed) phi = phi > 0 ? phi - 180 : phi + 180;  // from -a
  std::string allowed;
  for (double ang : s.base_angles) allowed += (allowed.empty() ? "" : ", ") + num(ang);
  throw StepFail{"base " + fmt(st.base) + " is at " + fixed4(phi) + " degrees from the " + (reversed ? "reversed " : "") +
                 "grasp axis; planner.base_angles allows \u00b1[" + allowed + "] (planner.base_model \"discrete\")"};
}

// Base-pose feasibility (docs/scene.md, pipeline step 4), with the true
// disc radius r: at gripper.reach from the grasp centre, in a direction of
// the file's base model, in the room, and the disc there collision-free.
void check_base(const SScene& s, const StepInput& st, const World& w, double r) {
  const P centre = 0.5 * (st.contacts[0] + st.contacts[1]);
  const double d = dist(st.base, centre);
  if (std::abs(d - s.reach) > 1e-6 * s.reach)
    throw StepFail{"base " + fmt(st.base) + " is at distance " + num(d) + " from the grasp centre, gripper.reach is " + num(s.reach)};
  check_base_direction(s, st, centre);
  if (!in_room(w, st.base)) throw StepFail{"base " + fmt(st.base) + " is outside the workspace"};
  if (clearance(w, st.base) < r * (1 - kSlack))
    throw StepFail{"the robot disc (radius " + num(r) + ") at base " + fmt(st.base) + " collides (clearance " +
                   num(clearance(w, st.base)) + ")"};
}

void check_polyline(const World& w, const std::vector<P>& path, P from, P to, const char* what, const std::string& from_name,
                    const std::string& to_name, double r, double tol) {
  if (dist(path.front(), from) > tol)
    throw StepFail{std::string(what) + " starts at " + fmt(path.front()) + ", not at " + from_name + " " + fmt(from)};
  if (dist(path.back(), to) > tol)
    throw StepFail{std::string(what) + " ends at " + fmt(path.back()) + ", not at " + to_name + " " + fmt(to)};
  for (std::size_t i = 1; i < path.size(); ++i) {
    std::string why = disc_segment_problem(w, path[i - 1], path[i], r);
    if (!why.empty()) throw StepFail{std::string(what) + " segment " + std::to_string(i - 1) + ": " + why};
  }
}

StepInput read_step(const SScene& s, const json& js, const std::string& p) {
  if (!js.is_object()) unreadable(p, "must be an object");
  auto field = [&](const char* k) -> const json& {
    auto it = js.find(k);
    if (it == js.end()) unreadable(p, std::string("missing field '") + k + "'");
    return *it;
  };
  auto text = [&](const char* k) {
    const json& v = field(k);
    if (!v.is_string()) unreadable(p + "." + k, "must be a string");
    return v.get<std::string>();
  };
  StepInput st;
  const std::string obj = text("object");
  for (std::size_t i = 0; i < s.objects.size(); ++i)
    if (s.objects[i].name == obj) st.k = static_cast<int>(i);
  if (st.k < 0) throw StepFail{"unknown object '" + input::quote(obj) + "'"};
  const std::string en = text("enter"), le = text("leave");
  st.enter = exit_id(s, en);
  st.leave = exit_id(s, le);
  if (st.enter < 0) throw StepFail{"unknown exit '" + input::quote(en) + "'"};
  if (st.leave < 0) throw StepFail{"unknown exit '" + input::quote(le) + "'"};
  const json& c = field("cost");
  if (!c.is_number() || !std::isfinite(c.get<double>())) unreadable(p + ".cost", "must be a finite number");
  st.cost = c.get<double>();
  if (auto it = js.find("option"); it != js.end()) {
    const long long E = static_cast<long long>(s.exits.size());
    if (!it->is_number_integer() || it->get<long long>() != st.enter * E + st.leave)
      throw StepFail{"option " + input::quote_value(*it) + " is not enter x exits + leave = " + std::to_string(st.enter * E + st.leave)};
  }
  if (!js.contains("grasp") || !js.contains("base") || !js.contains("path_in") || !js.contains("path_out"))
    throw StepFail{"step carries no grasp/base/path_in/path_out (not a scene plan step)"};
  const json& g = js["grasp"];
  if (!g.is_object() || !g.contains("contacts") || !g.contains("fingers")) unreadable(p + ".grasp", "needs 'contacts' and 'fingers'");
  auto cs = read_points(g["contacts"], p + ".grasp.contacts", 2);
  if (cs.size() != 2) unreadable(p + ".grasp.contacts", "must hold exactly 2 points");
  st.contacts[0] = cs[0], st.contacts[1] = cs[1];
  if (!g["fingers"].is_array() || g["fingers"].size() != 2) unreadable(p + ".grasp.fingers", "must hold 2 polygons");
  for (int f = 0; f < 2; ++f) st.fingers[f] = read_points(g["fingers"][f], p + ".grasp.fingers[" + std::to_string(f) + "]", 3);
  st.base = read_point(js["base"], p + ".base");
  st.in = read_points(js["path_in"], p + ".path_in", 2);
  st.out = read_points(js["path_out"], p + ".path_out", 2);
  return st;
}

// ---------------------------------------------------------------- read ---

struct Inputs {
  SScene scene;
  json plan;
};

// Both documents parsed, the scene read by scene_read.cpp; anything it
// cannot read is Unreadable (exit 3).
Inputs read_inputs(const std::string& scene_text, const std::string& plan_text, const Options& opt) {
  json sdoc;
  Inputs in;
  // crp_common's nesting guard (checked while parsing); a syntax error or a
  // number that overflows a double (1e309) is quoted by a short prefix.
  auto parse = [](const std::string& text, const char* which) {
    try {
      return input::parse_json(text, "");
    } catch (const InputError& e) {
      throw Unreadable{std::string(which) + ": " + e.what()};
    } catch (const json::exception& e) {
      throw Unreadable{std::string(which) + ": not valid JSON: " + input::short_what(e.what())};
    }
  };
  sdoc = parse(scene_text, "scene");
  in.plan = parse(plan_text, "plan");
  try {
    in.scene = read_scene_json(sdoc);
  } catch (const InputError& e) {
    throw Unreadable{e.what()};
  }
  if (opt.footprint && !in.scene.footprint)
    throw Unreadable{"scene: robot.footprint: missing, and --footprint plans the rectangular footprint"};
  return in;
}

// The plan's top level (docs/formats.md, crp-plan): format, instance,
// status, steps, cost. Returns false when there is nothing to replay: a plan
// without steps gets its verdict here (docs/replay-checker.md, "Plans
// without steps"), an inconsistent one its failure in rep.message.
bool read_plan_header(const json& pdoc, const SScene& s, Report& rep) {
  if (!pdoc.is_object()) unreadable("(document)", "a crp-plan must be a JSON object");
  if (!pdoc.contains("format") || pdoc["format"] != "crp-plan") unreadable("format", "expected \"crp-plan\"");
  if (!pdoc.contains("status") || !pdoc["status"].is_string()) unreadable("status", "missing or not a string");
  const std::string status = pdoc["status"].get<std::string>();
  if (status != "optimal" && status != "feasible" && status != "infeasible" && status != "unknown")
    unreadable("status", "must be one of optimal, feasible, infeasible, unknown; got '" + input::quote(status) + "'");
  rep.status = status;
  if (pdoc.contains("instance") && !pdoc["instance"].is_string()) unreadable("instance", "must be a string");
  const bool solved = status == "optimal" || status == "feasible";
  if (!pdoc.contains("steps")) {
    // Without steps the name is all that ties the claim to the scene. (With
    // steps the replay does; `crp reduce --plan-for` writes the abstract
    // instance's name into scene plans, so names are not compared there.)
    const std::string named = pdoc.value("instance", std::string());
    if (!named.empty() && !s.name.empty() && named != s.name)
      rep.message = "plan names instance '" + input::quote(named) + "', the scene is '" + input::quote(s.name) + "'";
    else if (solved) rep.message = "plan has status '" + input::quote(status) + "' but no steps";
    else if (pdoc.contains("cost")) rep.message = "plan has status '" + input::quote(status) + "' and a cost: cost goes with steps";
    else if (status == "infeasible")
      rep.unconfirmed_message = "the plan claims infeasible; the checker cannot prove infeasibility (it replays steps)";
    return false;  // status unknown, no steps, no cost: the plan claims nothing (valid)
  }
  if (!pdoc["steps"].is_array()) unreadable("steps", "must be an array");
  if (!solved) {
    rep.message = "a plan with steps must have status optimal or feasible, not '" + input::quote(status) + "'";
    return false;
  }
  if (!pdoc.contains("cost") || !pdoc["cost"].is_number()) unreadable("cost", "a plan with steps needs a numeric 'cost'");
  rep.claimed_total = pdoc["cost"].get<double>();
  return true;
}

// ------------------------------------------------------------- replay ---

// The replay state (paper Section 3.2: the robot's exit and the removed
// set) and what every stage of a step reads.
struct Replay {
  const SScene& s;
  const Options& opt;
  Report& rep;
  double r = 0, r_rrt = 0, r_prime = 0, tol = 0;  // disc radius r, RRT*'s radius, witness radius r', point tolerance
  std::vector<bool> removed;
  int cur = 0;
  double step_sum = 0;

  Replay(const SScene& scene, const Options& o, Report& report) : s(scene), opt(o), rep(report) {
    r = s.disc_radius();
    r_rrt = r * (1 - kRrtSlack);
    r_prime = r / std::cos(std::numbers::pi / s.disc_sides);
    rep.radius = r;
    rep.rrt_radius = r_rrt;
    rep.witness_radius = r_prime;
    tol = s.local_tol();
    removed.assign(s.objects.size(), false);
    cur = s.start;
  }
  // Marks the row failed; the first failure of the plan becomes its message.
  void fail(StepRow& row, const std::string& msg) {
    row.status = "FAIL";
    if (row.message.empty()) row.message = msg;
    if (rep.message.empty()) rep.message = where(row) + msg;
  }
  // Only the RRT* cross-check disagrees: the row is unconfirmed (unless it failed).
  void unconfirm(StepRow& row, const std::string& msg) {
    if (row.status == "FAIL") return;
    row.status = "unconfirmed";
    if (row.message.empty()) row.message = msg;
    if (rep.unconfirmed_message.empty()) rep.unconfirmed_message = where(row) + msg;
  }
  static std::string where(const StepRow& row) {
    return "steps[" + std::to_string(row.index) + "] (object '" + input::quote(row.object) + "'): ";
  }
};

// Order and travel, grasp, fingers, base, both claimed paths and the
// claimed cost, in the state before the step. Throws StepFail.
void check_step(const Replay& rp, const StepInput& st, const StepRow& row, const World& w) {
  const SScene& s = rp.s;
  if (rp.removed[st.k]) throw StepFail{"object '" + input::quote(row.object) + "' was already removed"};
  check_contacts(s, st);
  check_fingers(s, rp.removed, st);
  check_uncovered(s, rp.removed, st);
  check_base(s, st, w, rp.r);
  check_polyline(w, st.in, s.exits[st.enter].mid(), st.base, "path_in", "the midpoint of exit '" + input::quote(row.enter) + "'",
                 "the base", rp.r, rp.tol);
  check_polyline(w, st.out, st.base, s.exits[st.leave].mid(), "path_out", "the base",
                 "the midpoint of exit '" + input::quote(row.leave) + "'", rp.r, rp.tol);
  if (std::abs(row.claimed_paths - row.replay_length) > kCostRel * std::max(1.0, std::abs(st.cost)))
    throw StepFail{"cost " + num(st.cost) + " is not travel " + num(row.travel) + " + path length " +
                   num(row.replay_length) + " = " + num(row.travel + row.replay_length)};
}

// ---------------------------------------------------- RRT* re-planning ---

// A leg RRT* found strictly shorter than the claimed one, and clear of
// every obstacle by r' (so inside the visibility planner's free space):
// an exact witness that the claimed path is not a shortest path.
bool shorter_witness(const Replay& rp, const World& w, const LegResult& leg, double claimed) {
  if (!(leg.length < claimed - kShorterRel * std::max(1.0, claimed))) return false;
  for (std::size_t i = 1; i < leg.path.size(); ++i)
    if (!disc_segment_ok(w, leg.path[i - 1], leg.path[i], rp.r_prime)) return false;
  return true;
}

// RRT*'s disc legs against the claim (docs/replay-checker.md, "Verdicts"):
// a shorter leg with clearance r' is an exact witness (FAIL); otherwise a
// difference beyond --tolerance, either way, leaves the step unconfirmed by
// RRT*: the reason is returned ("" when RRT* confirms the step).
std::string judge_rrt(Replay& rp, StepRow& row, const StepInput& st, const World& w, const LegResult& lin,
                      const LegResult& lout) {
  for (P q : lin.path) row.rrt_path_in.push_back({q.x, q.y});
  for (P q : lout.path) row.rrt_path_out.push_back({q.x, q.y});
  row.rrt_in = lin.length;
  row.rrt_out = lout.length;
  row.rrt_cost = lin.length + lout.length;
  row.diff = row.rrt_cost - row.replay_length;
  row.rel_diff = row.replay_length > 0 ? row.diff / row.replay_length : 0.0;
  rp.rep.max_rel_diff = std::max(rp.rep.max_rel_diff, row.rel_diff);
  rp.rep.rrt_total += row.travel + row.rrt_cost;
  const double claimed_in = polyline_length(st.in), claimed_out = polyline_length(st.out);
  for (const auto& [leg, claimed, name] : {std::tuple{&lin, claimed_in, "path_in"}, std::tuple{&lout, claimed_out, "path_out"}})
    if (shorter_witness(rp, w, *leg, claimed)) {
      rp.fail(row, std::string("RRT* found a shorter ") + name + " (" + num(leg->length) + " < " + num(claimed) +
                       ") that keeps clearance r' " + num(rp.r_prime) +
                       " (inside the visibility planner's free space): the claimed path is not a shortest path");
      return "";
    }
  const std::string pct = num(100 * std::abs(row.rel_diff)) + "% > --tolerance " + num(100 * rp.opt.tolerance) + "%";
  if (row.rel_diff < -rp.opt.tolerance)
    return "RRT* found a path shorter than the claim by " + pct + ", clear by r but not by r' " + num(rp.r_prime) +
           ": no proof either way";
  if (row.rel_diff > rp.opt.tolerance)
    return "RRT* is longer than the claim by " + pct +
           ": the claimed path was replayed exactly, so RRT* did not converge (raise --rrt-iterations)";
  return "";
}

// The rectangle in SE(2) (--footprint, docs/replay-checker.md): both legs
// again, reported beside the disc's cost.
void replan_footprint(Replay& rp, StepRow& row, const StepInput& st, const World& w, P a, P b) {
  const P fp = *rp.s.footprint;
  const unsigned it = rp.opt.rrt_iterations, cap = rp.opt.max_iterations();
  LegResult qin = plan_growing(Budget{it, cap, leg_seed(rp.opt.seed, row.index, 2)},
                               [&](unsigned n) { return plan_rect(w, a, st.base, fp.x, fp.y, n); });
  LegResult qout = plan_growing(Budget{it, cap, leg_seed(rp.opt.seed, row.index, 3)},
                                [&](unsigned n) { return plan_rect(w, st.base, b, fp.x, fp.y, n); });
  if (!qin.found || !qout.found) {
    rp.unconfirm(row, std::string("the SE(2) rectangle planner found no ") + (qin.found ? "path_out" : "path_in") +
                          ": " + (qin.found ? qout.note : qin.note) + " (a sampling planner's failure proves nothing)");
  } else {
    row.rect_cost = qin.length + qout.length;
    row.rect_rel_diff = row.replay_length > 0 ? (row.rect_cost - row.replay_length) / row.replay_length : 0.0;
  }
}

LegRun leg_run(const LegResult& l) { return LegRun{l.iterations, l.attempts, l.seeds, l.exhausted}; }

// Both legs of a replayed step re-planned with OMPL RRT* (scene_rrt.cpp),
// each with the growing budget (docs/replay-checker.md, "Budget"). Returns
// why RRT* does not confirm the step ("" when it does).
std::string replan_step(Replay& rp, StepRow& row, const StepInput& st, const World& w) {
  const SScene& s = rp.s;
  const P a = s.exits[st.enter].mid(), b = s.exits[st.leave].mid();
  // RRT* uses r (1 - kRrtSlack): the replay has just shown every point of
  // the claimed paths (ends included) clear by r (1 - kSlack), so they lie
  // in RRT*'s free space. The min with the ends' clearance is a guard only.
  const double r_in = std::min({rp.r_rrt, clearance(w, a), clearance(w, st.base)});
  const double r_out = std::min({rp.r_rrt, clearance(w, st.base), clearance(w, b)});
  row.rrt_radius = std::min(r_in, r_out);
  row.radius_reduced = row.rrt_radius < rp.r_rrt * (1 - 1e-12);
  const unsigned it = rp.opt.rrt_iterations, cap = rp.opt.max_iterations();
  // Only a path within the tolerance of the claim can confirm it, and a
  // shorter one refutes it: RRT* samples where such paths can lie.
  const double in_max = polyline_length(st.in) * (1 + rp.opt.tolerance) * (1 + 1e-9);
  const double out_max = polyline_length(st.out) * (1 + rp.opt.tolerance) * (1 + 1e-9);
  LegResult lin = plan_growing(Budget{it, cap, leg_seed(rp.opt.seed, row.index, 0)},
                               [&](unsigned n) { return plan_disc(w, a, st.base, r_in, n, in_max); });
  LegResult lout = plan_growing(Budget{it, cap, leg_seed(rp.opt.seed, row.index, 1)},
                                [&](unsigned n) { return plan_disc(w, st.base, b, r_out, n, out_max); });
  row.rrt_iterations = lin.iterations + lout.iterations;
  row.rrt_leg_in = leg_run(lin);
  row.rrt_leg_out = leg_run(lout);
  row.rrt_budget_exhausted = lin.exhausted || lout.exhausted;
  std::string why;
  if (!lin.found || !lout.found)
    why = "RRT* (disc radius " + num(row.rrt_radius) + ") found no " + (lin.found ? "path_out" : "path_in") + ": " +
          (lin.found ? lout.note : lin.note) + "; the claimed path was replayed exactly (raise --rrt-max-iterations)";
  else
    why = judge_rrt(rp, row, st, w, lin, lout);
  if (rp.opt.footprint && s.footprint && lin.found && lout.found) replan_footprint(rp, row, st, w, a, b);
  return why;
}

// ------------------------------------------------ exact shortest path ---

// The checker's exact planner on both legs (scene_exact.cpp,
// docs/replay-checker.md "The exact planner"). With rho = r it gives a lower
// bound L(r) on every path of the disc: the step is confirmed when the
// claimed paths are at most (L_in + L_out) (1 + tolerance). Where a leg's
// L(r) is below the claim, it plans again with r': a path shorter than the
// claim that keeps clearance r' is an exact witness (FAIL), as for RRT*.
// Returns why it does not confirm the step ("" when it does).
std::string exact_step(Replay& rp, StepRow& row, const StepInput& st, const World& w) {
  const SScene& s = rp.s;
  const std::vector<Corner> corners = convex_corners(w);
  const P ends[2][2] = {{s.exits[st.enter].mid(), st.base}, {st.base, s.exits[st.leave].mid()}};
  const double claimed[2] = {polyline_length(st.in), polyline_length(st.out)};
  const char* names[2] = {"path_in", "path_out"};
  double lower = 0;
  std::string exhausted;
  for (int l = 0; l < 2; ++l) {
    const ExactLeg e = exact_shortest(w, corners, ends[l][0], ends[l][1], rp.r, claimed[l] * (1 + kShorterRel),
                                      rp.opt.exact_max_expansions);
    (l == 0 ? row.exact_in : row.exact_out) = e.found ? e.length : -1;
    row.exact_expansions += e.expansions;
    lower += e.lower_bound;
    if (e.exhausted && exhausted.empty())
      exhausted = std::string(" (the ") + names[l] + " search used its whole budget of " +
                  std::to_string(rp.opt.exact_max_expansions) + " expansions)";
    if (!(e.lower_bound < claimed[l] - kShorterRel * std::max(1.0, claimed[l]))) continue;
    const ExactLeg wit = exact_shortest(w, corners, ends[l][0], ends[l][1], rp.r_prime,
                                        claimed[l] - kShorterRel * std::max(1.0, claimed[l]), rp.opt.exact_max_expansions,
                                        true);
    row.exact_expansions += wit.expansions;
    LegResult leg;
    leg.path = wit.path;
    leg.length = polyline_length(wit.path);
    if (wit.found && shorter_witness(rp, w, leg, claimed[l])) {
      rp.fail(row, std::string("the exact planner found a shorter ") + names[l] + " (" + num(leg.length) + " < " +
                       num(claimed[l]) + ") that keeps clearance r' " + num(rp.r_prime) +
                       " (inside the visibility planner's free space): the claimed path is not a shortest path");
      return "";
    }
  }
  row.exact_lower = lower;
  if (row.replay_length <= lower * (1 + rp.opt.tolerance)) return "";
  return "the exact shortest paths' lower bound " + num(lower) + " is below the claim " + num(row.replay_length) +
         " by more than --tolerance" + exhausted;
}

// The cross-checks of a replayed step (docs/replay-checker.md,
// "Verdicts"): the exact planner and RRT*; the step is confirmed when
// either confirms it, unconfirmed when neither does.
void cross_check(Replay& rp, StepRow& row, const StepInput& st, const World& w) {
  const bool ex = rp.opt.exact, rr = rp.opt.replan;
  if (!ex && !rr) return;
  std::string why_exact = "the exact planner is off", why_rrt = "RRT* is off";
  if (ex) why_exact = exact_step(rp, row, st, w);
  if (row.status == "FAIL") return;
  if (rr) why_rrt = replan_step(rp, row, st, w);
  if (row.status == "FAIL") return;
  const bool by_exact = ex && why_exact.empty(), by_rrt = rr && why_rrt.empty();
  row.confirmed_by = by_exact && by_rrt ? "both" : by_exact ? "exact" : by_rrt ? "rrt" : "none";
  if (!by_exact && !by_rrt) rp.unconfirm(row, rr ? why_rrt + (ex ? "; " + why_exact : "") : why_exact);
}

// One step: read, replay, re-plan, advance. False when the step cannot be
// read (the state after it is unknown, so the replay stops).
bool replay_step(Replay& rp, const json& js, std::size_t i) {
  const SScene& s = rp.s;
  StepRow row;
  row.index = static_cast<int>(i);
  if (js.is_object() && js.contains("object") && js["object"].is_string()) row.object = js["object"].get<std::string>();
  StepInput st;
  try {
    st = read_step(s, js, "steps[" + std::to_string(i) + "]");
  } catch (const StepFail& f) {
    rp.fail(row, f.msg);
    rp.rep.steps.push_back(row);
    return false;
  }
  row.enter = s.exits[st.enter].name;
  row.leave = s.exits[st.leave].name;
  row.claimed_cost = st.cost;
  rp.step_sum += st.cost;
  row.travel = s.travel[rp.cur][st.enter];
  row.claimed_paths = st.cost - row.travel;
  row.replay_length = polyline_length(st.in) + polyline_length(st.out);
  const World w = make_world(s, rp.removed);  // the carried object stays an obstacle on both legs
  try {
    check_step(rp, st, row, w);
  } catch (const StepFail& f) {
    rp.fail(row, f.msg);
  }
  if (row.status != "FAIL") cross_check(rp, row, st, w);
  rp.rep.replay_total += row.travel + row.replay_length;
  rp.removed[st.k] = true;
  rp.cur = st.leave;
  rp.rep.steps.push_back(row);
  return true;
}

// ------------------------------------------------------ totals, timing ---

// After the steps: every object removed, the plan's cost the sum of its
// steps and of travel + path lengths, and the optional execution time
// (docs/scene.md "timing": distance / speed + steps x (grasp + release)).
void check_totals(const Replay& rp, const json& pdoc) {
  const SScene& s = rp.s;
  Report& rep = rp.rep;
  if (rep.message.empty()) {
    for (std::size_t k = 0; k < s.objects.size(); ++k)
      if (!rp.removed[k]) {
        rep.message = "object '" + input::quote(s.objects[k].name) + "' is never removed";
        break;
      }
  }
  const double claimed_tol = kCostRel * std::max(1.0, std::abs(rep.claimed_total));
  if (rep.message.empty() && std::abs(rp.step_sum - rep.claimed_total) > claimed_tol)
    rep.message = "plan cost " + num(rep.claimed_total) + " is not the sum of its step costs " + num(rp.step_sum);
  if (rep.message.empty() && std::abs(rep.replay_total - rep.claimed_total) > claimed_tol)
    rep.message = "plan cost " + num(rep.claimed_total) + " is not travel + path lengths " + num(rep.replay_total);
  if (!rep.message.empty() || !pdoc.contains("execution_time_s")) return;
  if (!s.timing) rep.message = "plan carries execution_time_s but the scene has no timing block";
  else if (!pdoc["execution_time_s"].is_number()) unreadable("execution_time_s", "must be a number");
  else {
    const double t = rep.replay_total / s.speed + static_cast<double>(pdoc["steps"].size()) * (s.grasp_s + s.release_s);
    const double claimed = pdoc["execution_time_s"].get<double>();
    if (std::abs(t - claimed) > kCostRel * std::max(1.0, std::abs(t)))
      rep.message = "execution_time_s " + num(claimed) + " is not distance / speed + steps x (grasp_s + release_s) = " + num(t);
  }
}

Report run(const std::string& scene_text, const std::string& plan_text, const Options& opt) {
  Report rep;
  rep.options = opt;
  rep.seed = opt.seed;
  const Inputs in = read_inputs(scene_text, plan_text, opt);
  rep.base_model = in.scene.base_continuous ? "continuous" : "discrete";
  if (!in.scene.base_continuous) rep.base_angles = in.scene.base_angles;
  if (read_plan_header(in.plan, in.scene, rep)) {
    Replay rp(in.scene, opt, rep);
    const json& steps = in.plan["steps"];
    for (std::size_t i = 0; i < steps.size(); ++i)
      if (!replay_step(rp, steps[i], i)) break;
    check_totals(rp, in.plan);
  }
  for (const auto& row : rep.steps) rep.unconfirmed_steps += row.status == "unconfirmed";
  // Exact geometry decides invalid; RRT* alone can only leave it unconfirmed.
  if (!rep.message.empty()) rep.verdict = Verdict::invalid;
  else if (!rep.unconfirmed_message.empty()) rep.verdict = Verdict::unconfirmed, rep.message = rep.unconfirmed_message;
  else rep.verdict = Verdict::valid;
  rep.ok = rep.verdict == Verdict::valid;
  return rep;
}

}  // namespace

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::valid: return "valid";
    case Verdict::unconfirmed: return "unconfirmed";
    case Verdict::invalid: break;
  }
  return "invalid";
}

Report check(const std::string& scene_json, const std::string& plan_json, const Options& opt) {
  auto t0 = std::chrono::steady_clock::now();
  Report rep;
  try {
    rep = run(scene_json, plan_json, opt);
  } catch (const Unreadable& u) {
    rep = Report{};
    rep.options = opt;
    rep.seed = opt.seed;
    rep.readable = false;
    rep.ok = false;
    rep.message = u.msg;
  } catch (const json::exception& e) {  // a field of an unexpected JSON type somewhere not checked above
    rep = Report{};
    rep.options = opt;
    rep.seed = opt.seed;
    rep.readable = false;
    rep.ok = false;
    rep.message = std::string("malformed scene or plan: ") + input::short_what(e.what());
  }
  rep.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

Report check_files(const std::string& scene_path, const std::string& plan_path, const Options& opt) {
  std::string a, b;
  Report rep;
  rep.options = opt;
  rep.seed = opt.seed;
  rep.readable = false;
  try {  // regular files only, at most input::kMaxFileBytes (docs/formats.md, "Input limits")
    a = input::read_file(scene_path);
    b = input::read_file(plan_path);
  } catch (const InputError& e) {
    rep.message = e.what();
    return rep;
  }
  rep = check(a, b, opt);
  if (!rep.readable) rep.message = (rep.message.rfind("plan:", 0) == 0 ? plan_path : scene_path) + ": " + rep.message;
  return rep;
}

namespace {

json leg_json(const LegRun& l) {
  return {{"iterations", l.iterations}, {"attempts", l.attempts}, {"seeds", l.seeds}, {"exhausted", l.exhausted}};
}

json row_json(const StepRow& s) {
  json x{{"index", s.index},         {"object", s.object},
         {"enter", s.enter},         {"leave", s.leave},
         {"claimed_cost", s.claimed_cost}, {"travel", s.travel},
         {"replay_length", s.replay_length}, {"status", s.status},
         {"message", s.message}};
  if (s.rrt_cost >= 0 || s.rrt_iterations > 0) {
    x["rrt_iterations"] = s.rrt_iterations;
    x["rrt_budget_exhausted"] = s.rrt_budget_exhausted;
    x["rrt_in_run"] = leg_json(s.rrt_leg_in);
    x["rrt_out_run"] = leg_json(s.rrt_leg_out);
    x["rrt_radius"] = s.rrt_radius;
    x["radius_reduced"] = s.radius_reduced;
  }
  if (s.rrt_cost >= 0) {
    x["rrt_in"] = s.rrt_in;
    x["rrt_out"] = s.rrt_out;
    x["rrt_cost"] = s.rrt_cost;
    x["diff"] = s.diff;
    x["rel_diff"] = s.rel_diff;
    x["rrt_path_in"] = s.rrt_path_in;
    x["rrt_path_out"] = s.rrt_path_out;
  }
  if (!s.confirmed_by.empty()) x["confirmed_by"] = s.confirmed_by;
  if (s.exact_in >= 0 || s.exact_out >= 0 || s.exact_expansions > 0) {
    x["exact_in"] = s.exact_in;
    x["exact_out"] = s.exact_out;
    x["exact_lower_bound"] = s.exact_lower;
    x["exact_expansions"] = s.exact_expansions;
  }
  if (s.rect_cost >= 0) {
    x["rect_cost"] = s.rect_cost;
    x["rect_rel_diff"] = s.rect_rel_diff;
  }
  return x;
}

}  // namespace

std::string report_json(const Report& r) {
  json j;
  j["format"] = "crp-scene-check";
  j["version"] = 1;
  j["readable"] = r.readable;
  j["verdict"] = r.readable ? verdict_name(r.verdict) : "unreadable";
  j["ok"] = r.ok;
  j["message"] = r.message;
  j["unconfirmed_steps"] = r.unconfirmed_steps;
  j["unconfirmed_message"] = r.unconfirmed_message;
  j["status"] = r.status;
  j["seed"] = r.seed;
  j["options"] = {{"tolerance", r.options.tolerance},
                  {"rrt_iterations", r.options.rrt_iterations},
                  {"rrt_max_iterations", r.options.max_iterations()},
                  {"seed", r.options.seed},
                  {"footprint", r.options.footprint},
                  {"replan", r.options.replan},
                  {"exact", r.options.exact},
                  {"exact_max_expansions", r.options.exact_max_expansions}};
  j["radius"] = r.radius;
  j["rrt_radius"] = r.rrt_radius;
  j["witness_radius"] = r.witness_radius;
  j["base_model"] = r.base_model;
  if (r.base_model == "discrete") j["base_angles"] = r.base_angles;
  j["claimed_total"] = r.claimed_total;
  j["replay_total"] = r.replay_total;
  j["rrt_total"] = r.rrt_total;
  j["max_rel_diff"] = r.max_rel_diff;
  j["time_s"] = r.time_s;
  json rows = json::array();
  for (const auto& s : r.steps) rows.push_back(row_json(s));
  j["steps"] = rows;
  return j.dump(2) + "\n";
}

std::string report_table(const Report& r) {
  std::ostringstream o;
  o << std::fixed;
  o << "step  object        enter>leave   claimed      replayed     rrt          diff%    rrt_it   "
    << (r.options.footprint ? "rect%    " : "") << "status\n";
  for (const auto& s : r.steps) {
    o << std::setw(4) << s.index << "  " << std::left << std::setw(12) << s.object.substr(0, 12) << "  " << std::setw(12)
      << (s.enter + ">" + s.leave).substr(0, 12) << std::right << std::setprecision(3) << std::setw(11) << s.claimed_cost
      << "  " << std::setw(11) << s.replay_length << "  ";
    if (s.rrt_cost >= 0) o << std::setw(11) << s.rrt_cost << "  " << std::setw(7) << 100 * s.rel_diff << "  ";
    else o << std::setw(11) << "-" << "  " << std::setw(7) << "-" << "  ";
    o << std::setw(6) << s.rrt_iterations << (s.rrt_budget_exhausted ? "!" : " ") << "  ";
    if (r.options.footprint) {
      if (s.rect_cost >= 0) o << std::setw(7) << 100 * s.rect_rel_diff << "  ";
      else o << std::setw(7) << "-" << "  ";
    }
    o << s.status;
    if (!s.message.empty()) o << "  " << s.message;
    o << "\n";
  }
  o << std::setprecision(6);
  o << verdict_name(r.verdict) << " status=" << r.status << " cost=" << r.claimed_total << " replayed=" << r.replay_total;
  if (r.options.replan) o << " rrt=" << r.rrt_total << " max_diff=" << 100 * r.max_rel_diff << "%";
  o << " r=" << r.radius << " r_rrt=" << r.rrt_radius << " r'=" << r.witness_radius << " seed=" << r.seed
    << " rrt_iterations=" << r.options.rrt_iterations << ".." << r.options.max_iterations()
    << " tolerance=" << r.options.tolerance << " unconfirmed_steps=" << r.unconfirmed_steps
    << " time_s=" << std::setprecision(2) << r.time_s << "\n";
  if (r.verdict == Verdict::invalid) o << "first failure: " << r.message << "\n";
  if (r.verdict == Verdict::invalid && r.unconfirmed_steps > 0) o << "also unconfirmed: " << r.unconfirmed_message << "\n";
  return o.str();
}

}  // namespace crp::scene_check
