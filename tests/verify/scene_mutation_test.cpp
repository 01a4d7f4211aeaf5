// A seeded, counted mutation campaign against the scene replay checker
// (docs/testing.md, "Mutation campaign"; docs/replay-checker.md, "What is
// checked"). Valid plans (astar through crp_geometry and crp_sequencing, test
// code only: the checker links neither) on generated, gadget, shipped and
// imported scenes are each broken in exactly one way: a base pose outside the
// file's model, a path clipping an obstacle or a wall, a grasp with a finger
// in an object or wider than max_opening, an object removed before one of its
// blockers, a wrong exit, a claimed cost below the path length. Every mutant
// must be `invalid` with a message, under the exact checks alone (replay and
// the exact planner, no RRT*). The default run is counted (>= 600 mutants);
// the hidden tag [.campaign] runs >= 10 000.
#include <crp/scene_check.hpp>

#include "../../verify/scene_check/src/scene_geom.hpp"
#include "../../verify/scene_check/src/scene_model.hpp"
#include "../../verify/scene_check/src/scene_rrt.hpp"

#include <crp/geometry.hpp>
#include <crp/mpsat.hpp>
#include <crp/reduction.hpp>
#include <crp/verify_geometric.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using nlohmann::json;
namespace sc = crp::scene_check;
using sc::gm::P;

namespace {

// ------------------------------------------------------------- subjects ---

struct Subject {
  std::string family, name;
  json scene, plan;
  sc::SScene s;  // the checker's reading, for the state of each step
};

json solve_scene(const json& scene) {
  crp::geo::SceneProblem prob(crp::geo::parse_scene(scene));
  crp::SolverChoice ch = crp::parse_solver_spec("astar");
  crp::RunOptions opt;
  crp::Result r = crp::solve(prob, ch, opt);
  return crp::geo::scene_plan_to_json(prob, ch, opt, r);
}

sc::Options exact_only() {
  sc::Options o;
  o.replan = false;  // no RRT*: the replay and the exact planner
  return o;
}

Subject subject(const std::string& family, const std::string& name, const json& scene, const json& plan = nullptr) {
  Subject sb{family, name, scene, plan.is_null() ? solve_scene(scene) : plan, sc::read_scene_json(scene)};
  const sc::Report rep = sc::check(scene.dump(), sb.plan.dump(), exact_only());
  INFO(family << " " << name << "\n" << sc::report_table(rep));
  REQUIRE(rep.verdict == sc::Verdict::valid);  // the mutants start from a valid plan
  REQUIRE(!sb.plan["steps"].empty());
  return sb;
}

json read_json(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in);
  return json::parse(in);
}

// ------------------------------------------------------------ utilities ---

P pt(const json& v) { return {v[0].get<double>(), v[1].get<double>()}; }
json js(P p) { return {p.x, p.y}; }
double length(const json& path) {
  double s = 0;
  for (std::size_t i = 1; i < path.size(); ++i) s += sc::gm::dist(pt(path[i - 1]), pt(path[i]));
  return s;
}
P unit(P u) { return (1.0 / sc::gm::norm(u)) * u; }

int object_index(const sc::SScene& s, const std::string& name) {
  for (std::size_t k = 0; k < s.objects.size(); ++k)
    if (s.objects[k].name == name) return static_cast<int>(k);
  FAIL("object " << name << " not in the scene");
  return -1;
}
int exit_index(const sc::SScene& s, const std::string& name) {
  for (std::size_t e = 0; e < s.exits.size(); ++e)
    if (s.exits[e].name == name) return static_cast<int>(e);
  FAIL("exit " << name << " not in the scene");
  return -1;
}

// Objects removed before plan step i.
std::vector<bool> removed_before(const sc::SScene& s, const json& plan, std::size_t i) {
  std::vector<bool> removed(s.objects.size(), false);
  for (std::size_t q = 0; q < i; ++q) removed[object_index(s, plan["steps"][q]["object"])] = true;
  return removed;
}

// Every step's cost = exit travel + path lengths, the plan's cost their sum
// (and the execution time, when the scene has timing): a mutant is then
// wrong only where it was made wrong.
void reprice(const sc::SScene& s, json& plan) {
  int cur = s.start;
  double total = 0;
  for (auto& st : plan["steps"]) {
    const int en = exit_index(s, st["enter"]), le = exit_index(s, st["leave"]);
    st["option"] = en * static_cast<int>(s.exits.size()) + le;
    st["cost"] = s.travel[cur][en] + length(st["path_in"]) + length(st["path_out"]);
    total += st["cost"].get<double>();
    cur = le;
  }
  plan["cost"] = total;
  if (plan.contains("execution_time_s"))
    plan["execution_time_s"] =
        total / s.speed + static_cast<double>(plan["steps"].size()) * (s.grasp_s + s.release_s);
}

// -------------------------------------------------------------- mutants ---

enum Kind { kBase, kPath, kGrasp, kOrder, kExit, kCost, kDetour, kKinds };
const char* const kKindName[kKinds] = {"base outside the model", "path clips an obstacle", "grasp blocked or too wide",
                                       "removed before a blocker",  "wrong exit",             "cost below the length",
                                       "detour (not a shortest path)"};

struct Mutant {
  json plan;
  std::string expect;  // a fragment the first failure names when only the intended fault is there
};

using Rng = std::mt19937_64;
double uniform(Rng& g, double a, double b) { return std::uniform_real_distribution<double>(a, b)(g); }
std::size_t pick(Rng& g, std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(g); }

struct Ctx {
  const Subject& sb;
  Rng& g;
  const sc::SScene& s() const { return sb.s; }
  double r() const { return sb.s.disc_radius(); }
};

// Continuous scenes: every direction is in the model, the distance is not:
// the base moved along its radius to reach (1 +- d), d in [1e-5, 0.2]
// (the checker allows 1e-6), paths following it.
std::optional<Mutant> reach_mutant(const Ctx& c) {
  Mutant m{c.sb.plan, "gripper.reach"};
  const std::size_t i = pick(c.g, m.plan["steps"].size());
  json& st = m.plan["steps"][i];
  const P centre = 0.5 * (pt(st["grasp"]["contacts"][0]) + pt(st["grasp"]["contacts"][1]));
  const P dir = unit(pt(st["base"]) - centre);
  const double d = std::pow(10.0, uniform(c.g, -5, std::log10(0.2))) * (uniform(c.g, 0, 1) < 0.5 ? -1 : 1);
  const P b = centre + (c.s().reach * (1 + d)) * dir;
  st["base"] = js(b);
  st["path_in"].back() = js(b);
  st["path_out"].front() = js(b);
  reprice(c.s(), m.plan);
  return m;
}

// The base turned about the grasp centre by an angle that is no direction
// of planner.base_angles (discrete scenes), its disc kept clear if possible:
// a large turn, or (one in three) a tiny one of 0.001-1 degree, which moves
// the base by 1.7e-5 to 1.7e-2 reach, above the checker's 1e-6 reach.
std::optional<Mutant> base_mutant(const Ctx& c) {
  if (c.s().base_continuous) return reach_mutant(c);
  Mutant m{c.sb.plan, "degrees from the"};
  const std::size_t i = pick(c.g, m.plan["steps"].size());
  json& st = m.plan["steps"][i];
  const P c0 = pt(st["grasp"]["contacts"][0]), c1 = pt(st["grasp"]["contacts"][1]);
  const P centre = 0.5 * (c0 + c1), a = unit(c1 - c0), base = pt(st["base"]);
  const sc::World w = sc::make_world(c.s(), removed_before(c.s(), m.plan, i));
  const double deg = std::numbers::pi / 180.0, reach = c.s().reach;
  std::optional<P> chosen;
  const bool tiny = uniform(c.g, 0, 1) < 1.0 / 3;
  for (int attempt = 0; attempt < 40; ++attempt) {
    const double size = tiny ? std::pow(10.0, uniform(c.g, -3, 0)) : uniform(c.g, 2.0, 178.0);
    const double turn = size * (uniform(c.g, 0, 1) < 0.5 ? -1 : 1);
    const P b = centre + sc::gm::rotate(base - centre, turn * deg);
    bool listed = false;
    for (double ang : c.s().base_angles)
      for (double side : {1.0, -1.0})
        listed = listed || sc::gm::dist(b, centre + reach * sc::gm::rotate(side * a, ang * deg)) <= 1e-5 * reach;
    if (listed) continue;
    chosen = b;
    if (sc::disc_ok(w, b, c.r())) break;  // the disc is clear: only the direction is wrong
  }
  if (!chosen) return std::nullopt;
  st["base"] = js(*chosen);
  st["path_in"].back() = js(*chosen);
  st["path_out"].front() = js(*chosen);
  reprice(c.s(), m.plan);
  return m;
}

// A point of something still in the way at step i: a vertex of an object
// not yet removed (the carried one included) or of a static obstacle, or a
// point of a wall piece.
P obstacle_point(const Ctx& c, const std::vector<bool>& removed) {
  std::vector<const sc::gm::Poly*> polys;
  for (std::size_t k = 0; k < c.s().objects.size(); ++k)
    if (!removed[k]) polys.push_back(&c.s().objects[k].shape);
  for (const auto& o : c.s().obstacles) polys.push_back(&o);
  const double u = uniform(c.g, 0, 1);
  if (u < 0.2 && !c.s().walls.empty()) {
    const auto& wl = c.s().walls[pick(c.g, c.s().walls.size())];
    return wl.a + uniform(c.g, 0, 1) * (wl.b - wl.a);
  }
  const sc::gm::Poly& p = *polys[pick(c.g, polys.size())];
  return p[pick(c.g, p.size())];
}

// A point just too close to an obstacle vertex: r (1 - d) from it along
// the bisector of its edges, d in [1e-7, 1e-2] (the checker's slack is
// 1e-9); inside the polygon, at clearance 0, when the vertex is reflex.
std::optional<P> near_miss(const Ctx& c, const std::vector<bool>& removed) {
  std::vector<const sc::gm::Poly*> polys;
  for (std::size_t k = 0; k < c.s().objects.size(); ++k)
    if (!removed[k]) polys.push_back(&c.s().objects[k].shape);
  for (const auto& o : c.s().obstacles) polys.push_back(&o);
  const sc::gm::Poly& p = *polys[pick(c.g, polys.size())];
  const std::size_t n = p.size(), v = pick(c.g, n);
  const P out = unit(p[v] - p[(v + n - 1) % n]) + unit(p[v] - p[(v + 1) % n]);
  if (!(sc::gm::norm(out) > 1e-6)) return std::nullopt;
  return p[v] + (c.r() * (1 - std::pow(10.0, uniform(c.g, -7, -2)))) * unit(out);
}

// One leg clips an obstacle or a wall: an interior vertex moved onto it (or
// one inserted there), or just too close to it, or the leg replaced by its
// straight segment where that segment collides.
std::optional<Mutant> path_mutant(const Ctx& c) {
  Mutant m{c.sb.plan, ""};
  const std::size_t i = pick(c.g, m.plan["steps"].size());
  const char* leg = uniform(c.g, 0, 1) < 0.5 ? "path_in" : "path_out";
  m.expect = std::string(leg) + " segment";
  json& path = m.plan["steps"][i][leg];
  const std::vector<bool> removed = removed_before(c.s(), m.plan, i);
  const sc::World w = sc::make_world(c.s(), removed);
  const P from = pt(path.front()), to = pt(path.back());
  if (uniform(c.g, 0, 1) < 0.3 && !sc::disc_segment_ok(w, from, to, c.r())) {
    path = json::array({js(from), js(to)});
  } else {
    const std::optional<P> close = uniform(c.g, 0, 1) < 0.3 ? near_miss(c, removed) : std::nullopt;
    const P x = close ? *close : obstacle_point(c, removed);
    if (path.size() > 2) path[1 + pick(c.g, path.size() - 2)] = js(x);
    else path = json::array({js(from), js(x), js(to)});
  }
  reprice(c.s(), m.plan);
  return m;
}

// The object's edge holding point q: its unit direction and outward normal.
std::pair<P, P> edge_at(const sc::gm::Poly& shape, P q) {
  double best = INFINITY;
  std::pair<P, P> out{{1, 0}, {0, 1}};
  for (std::size_t e = 0, n = shape.size(); e < n; ++e) {
    const P a = shape[e], b = shape[(e + 1) % n];
    const double d = sc::gm::dist_point_segment(q, a, b);
    if (d < best) best = d, out = {unit(b - a), unit(P{(b - a).y, -(b - a).x})};
  }
  return out;
}

// A grasp the file forbids: a finger mirrored into the grasped object across
// its contact edge (it still touches its contact), the grasp lifted off the
// object (contact 0 and its finger moved 1e-3 to 5 outward along the grasp
// axis, the base after the centre: only the contact is wrong), a finger moved
// onto an object still present, or contact 1 moved along the outline beyond
// gripper.max_opening.
std::optional<Mutant> grasp_mutant(const Ctx& c) {
  Mutant m{c.sb.plan, ""};
  const std::size_t i = pick(c.g, m.plan["steps"].size());
  json& gr = m.plan["steps"][i]["grasp"];
  const int k = object_index(c.s(), m.plan["steps"][i]["object"]);
  const sc::gm::Poly& shape = c.s().objects[static_cast<std::size_t>(k)].shape;
  const int f = static_cast<int>(pick(c.g, 2));
  const double u = uniform(c.g, 0, 1);
  if (u < 0.4) {  // mirrored into the grasped object
    const P cf = pt(gr["contacts"][f]);
    const P n = edge_at(shape, cf).second;
    for (auto& v : gr["fingers"][f]) v = js(pt(v) - (2 * sc::gm::dot(pt(v) - cf, n)) * n);
    m.expect = "overlaps the grasped object";
    return m;
  }
  if (u < 0.55) {  // lifted off: contact 0, its finger and the base follow the axis outward
    json& st = m.plan["steps"][i];
    const P c0 = pt(gr["contacts"][0]), c1 = pt(gr["contacts"][1]);
    const P off = -std::pow(10.0, uniform(c.g, -3, std::log10(5.0))) * unit(c1 - c0);
    gr["contacts"][0] = js(c0 + off);
    for (auto& v : gr["fingers"][0]) v = js(pt(v) + off);
    const P b = pt(st["base"]) + 0.5 * off;
    st["base"] = js(b);
    st["path_in"].back() = js(b);
    st["path_out"].front() = js(b);
    reprice(c.s(), m.plan);
    m.expect = "is not on the object's boundary";
    return m;
  }
  if (u < 0.75) {  // too wide: contact 1 on the outline, farther than max_opening from contact 0
    const P c0 = pt(gr["contacts"][0]);
    std::vector<P> far;
    for (std::size_t e = 0, n = shape.size(); e < n; ++e)
      for (int t = 0; t < 8; ++t) {
        const P q = shape[e] + (t / 8.0) * (shape[(e + 1) % n] - shape[e]);
        if (sc::gm::dist(q, c0) > c.s().max_opening * 1.001) far.push_back(q);
      }
    if (!far.empty()) {
      gr["contacts"][1] = js(far[pick(c.g, far.size())]);
      m.expect = "exceeds gripper.max_opening";
      return m;
    }
  }
  // A finger onto an object still present (or, when none is, onto the grasped one).
  const std::vector<bool> removed = removed_before(c.s(), m.plan, i);
  std::vector<std::size_t> present;
  for (std::size_t j = 0; j < c.s().objects.size(); ++j)
    if (!removed[j] && static_cast<int>(j) != k && c.s().objects[j].level >= c.s().objects[static_cast<std::size_t>(k)].level)
      present.push_back(j);
  const sc::gm::Poly& target = present.empty() ? shape : c.s().objects[present[pick(c.g, present.size())]].shape;
  P centroid{0, 0};
  for (const auto& v : gr["fingers"][f]) centroid = centroid + (1.0 / gr["fingers"][f].size()) * pt(v);
  const P shift = target[pick(c.g, target.size())] - centroid;
  for (auto& v : gr["fingers"][f]) v = js(pt(v) + shift);
  m.expect = "finger " + std::to_string(f);
  return m;
}

// Does the object removed at step i stand in the way of step j (> i): its
// disc paths, its base disc, its fingers, or lying on top of it?
bool blocks(const Ctx& c, const json& plan, std::size_t i, std::size_t j) {
  const json& sj = plan["steps"][j];
  const std::size_t oi = static_cast<std::size_t>(object_index(c.s(), plan["steps"][i]["object"]));
  const std::size_t oj = static_cast<std::size_t>(object_index(c.s(), sj["object"]));
  std::vector<bool> removed = removed_before(c.s(), plan, j);
  removed[oi] = false;
  const sc::World w = sc::make_world(c.s(), removed);
  for (const char* leg : {"path_in", "path_out"})
    for (std::size_t q = 1; q < sj[leg].size(); ++q)
      if (!sc::disc_segment_ok(w, pt(sj[leg][q - 1]), pt(sj[leg][q]), c.r())) return true;
  if (!sc::disc_ok(w, pt(sj["base"]), c.r())) return true;
  const auto& A = c.s().objects[oi];
  const auto& B = c.s().objects[oj];
  if (A.level > B.level && sc::gm::overlap_area(A.shape, B.shape) > 1e-6) return true;
  if (A.level >= B.level)
    for (const auto& fp : sj["grasp"]["fingers"]) {
      sc::gm::Poly poly;
      for (const auto& v : fp) poly.push_back(pt(v));
      if (sc::gm::overlap_area(poly, A.shape) > 1e-6) return true;
    }
  return false;
}

// Two steps swapped where the later one's object needed the earlier one gone.
std::optional<Mutant> order_mutant(const Ctx& c) {
  const json& steps = c.sb.plan["steps"];
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t j = 1; j < steps.size(); ++j)
    for (std::size_t i = 0; i < j; ++i)
      if (blocks(c, c.sb.plan, i, j)) pairs.emplace_back(i, j);
  if (pairs.empty()) return std::nullopt;
  const auto [i, j] = pairs[pick(c.g, pairs.size())];
  Mutant m{c.sb.plan, "steps[" + std::to_string(i) + "]"};
  std::swap(m.plan["steps"][i], m.plan["steps"][j]);
  reprice(c.s(), m.plan);
  return m;
}

// enter or leave changed to another exit, the paths kept (costs repriced).
std::optional<Mutant> exit_mutant(const Ctx& c) {
  const std::size_t E = c.s().exits.size();
  if (E < 2) return std::nullopt;
  Mutant m{c.sb.plan, ""};
  const std::size_t i = pick(c.g, m.plan["steps"].size());
  const bool enter = uniform(c.g, 0, 1) < 0.5;
  json& st = m.plan["steps"][i];
  const int old = exit_index(c.s(), st[enter ? "enter" : "leave"]);
  const std::size_t other = (static_cast<std::size_t>(old) + 1 + pick(c.g, E - 1)) % E;
  st[enter ? "enter" : "leave"] = c.s().exits[other].name;
  m.expect = enter ? "path_in starts at" : "path_out ends at";
  reprice(c.s(), m.plan);
  return m;
}

// One step's cost (and the plan's) lowered by at least 1e-4 relative.
std::optional<Mutant> cost_mutant(const Ctx& c) {
  Mutant m{c.sb.plan, "is not travel"};
  const std::size_t i = pick(c.g, m.plan["steps"].size());
  json& st = m.plan["steps"][i];
  const double rel = std::pow(10.0, uniform(c.g, -4, -1));  // 1e-4 .. 1e-1
  const double d = st["cost"].get<double>() * rel;
  st["cost"] = st["cost"].get<double>() - d;
  m.plan["cost"] = m.plan["cost"].get<double>() - d;
  return m;
}

// A collision-free detour: one segment of a leg that is clear by r' bent
// out sideways by 5-40 % of its length, both new segments clear by r, costs
// repriced. The old leg is an r' path shorter than the claim, so one exists
// and the exact planner must find one: an exact witness, invalid
// (docs/replay-checker.md, "Verdicts"). A detour of a leg clear by r only
// can be within --tolerance of the optimum with no r' witness: that is
// valid by the rules, and not made here.
std::optional<Mutant> detour_mutant(const Ctx& c) {
  Mutant m{c.sb.plan, "not a shortest path"};
  const std::size_t i = pick(c.g, m.plan["steps"].size());
  const sc::World w = sc::make_world(c.s(), removed_before(c.s(), m.plan, i));
  const double r_prime = c.r() / std::cos(std::numbers::pi / c.s().disc_sides);
  for (int attempt = 0; attempt < 20; ++attempt) {
    const char* leg = uniform(c.g, 0, 1) < 0.5 ? "path_in" : "path_out";
    json& path = m.plan["steps"][i][leg];
    bool r_prime_clear = true;
    for (std::size_t e = 1; e < path.size(); ++e)
      r_prime_clear = r_prime_clear && sc::disc_segment_ok(w, pt(path[e - 1]), pt(path[e]), r_prime);
    if (!r_prime_clear) continue;
    const std::size_t q = 1 + pick(c.g, path.size() - 1);
    const P a = pt(path[q - 1]), b = pt(path[q]);
    const double l = sc::gm::dist(a, b);
    if (l <= 0) continue;
    const P side = (uniform(c.g, 0, 1) < 0.5 ? 1.0 : -1.0) * unit(P{(b - a).y, -(b - a).x});
    const P x = 0.5 * (a + b) + (uniform(c.g, 0.05, 0.4) * l) * side;
    if (!sc::disc_segment_ok(w, a, x, c.r()) || !sc::disc_segment_ok(w, x, b, c.r())) continue;
    path.insert(path.begin() + static_cast<std::ptrdiff_t>(q), js(x));
    reprice(c.s(), m.plan);
    return m;
  }
  return std::nullopt;
}

std::optional<Mutant> make_mutant(Kind kind, const Ctx& c) {
  switch (kind) {
    case kBase: return base_mutant(c);
    case kPath: return path_mutant(c);
    case kGrasp: return grasp_mutant(c);
    case kOrder: return order_mutant(c);
    case kExit: return exit_mutant(c);
    case kCost: return cost_mutant(c);
    case kDetour: return detour_mutant(c);
    case kKinds: break;
  }
  return std::nullopt;
}

// ------------------------------------------------------------- campaign ---

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

struct Tally {
  std::uint64_t seed = 0;
  long made[kKinds] = {}, rejected[kKinds] = {}, intended[kKinds] = {};
  std::map<std::string, long> family_made, family_rejected;
  std::map<std::string, int> family_plans;
  std::vector<std::string> accepted;  // mutants the checker did not reject (checker bugs)
  long total() const {
    long t = 0;
    for (long x : made) t += x;
    return t;
  }
};

// `per_kind` mutants of every kind from one subject's valid plan; mutant n
// of kind k of subject number si draws from the seed splitmix(seed, si, k, n).
void run_subject(const Subject& sb, int si, int per_kind, Tally& t) {
  ++t.family_plans[sb.family];
  const sc::Options o = exact_only();
  const std::string scene_text = sb.scene.dump();
  for (int k = 0; k < kKinds; ++k)
    for (int n = 0; n < per_kind; ++n) {
      Rng g(splitmix(t.seed ^ splitmix((static_cast<std::uint64_t>(si) << 32) | (static_cast<std::uint64_t>(k) << 16) |
                                       static_cast<std::uint64_t>(n))));
      const std::optional<Mutant> m = make_mutant(static_cast<Kind>(k), Ctx{sb, g});
      if (!m) continue;  // the kind does not apply here (continuous model, one exit, no blocker) or no draw fit
      const sc::Report rep = sc::check(scene_text, m->plan.dump(), o);
      ++t.made[k];
      ++t.family_made[sb.family];
      const bool rejected = rep.readable && rep.verdict == sc::Verdict::invalid && !rep.message.empty();
      if (rejected) {
        ++t.rejected[k];
        ++t.family_rejected[sb.family];
        t.intended[k] += rep.message.find(m->expect) != std::string::npos;
      } else {
        t.accepted.push_back(sb.family + " " + sb.name + " " + kKindName[k] + " #" + std::to_string(n) + ": " +
                             crp::scene_check::verdict_name(rep.verdict) + " " + rep.message);
      }
    }
}

std::string summary(const Tally& t) {
  std::ostringstream o;
  o << "mutation campaign seed " << t.seed << ": " << t.total() << " mutants\n";
  for (int k = 0; k < kKinds; ++k)
    o << "  " << kKindName[k] << ": " << t.made[k] << " made, " << t.rejected[k] << " rejected, " << t.intended[k]
      << " by the intended check\n";
  for (const auto& [fam, n] : t.family_made)
    o << "  family " << fam << ": " << t.family_plans.at(fam) << " plans, " << n << " mutants, "
      << t.family_rejected.at(fam) << " rejected\n";
  for (const auto& a : t.accepted) o << "  ACCEPTED " << a << "\n";
  return o.str();
}

void store(const Tally& t, const std::string& file) {
  json j{{"seed", t.seed}, {"mutants", t.total()}, {"accepted", t.accepted}};
  for (int k = 0; k < kKinds; ++k)
    j["kinds"][kKindName[k]] = {{"made", t.made[k]}, {"rejected", t.rejected[k]}, {"intended", t.intended[k]}};
  for (const auto& [fam, n] : t.family_made)
    j["families"][fam] = {{"plans", t.family_plans.at(fam)}, {"mutants", n}, {"rejected", t.family_rejected.at(fam)}};
  std::ofstream(std::string(CRP_TEST_TMP) + "/" + file) << j.dump(2) << "\n";
}

std::uint64_t campaign_seed() {
  const char* env = std::getenv("CRP_MUTATION_SEED");
  return env ? std::strtoull(env, nullptr, 10) : 20261223;
}

json generated(const std::string& setting, int objects, int exits, std::uint64_t seed) {
  crp::geo::SceneGenSpec spec;
  spec.setting = setting;
  spec.objects = objects;
  spec.exits = exits;
  spec.pieces = 0.25;
  spec.seed = seed;
  return crp::geo::scene_to_json(crp::geo::generate_scene(spec));
}

// The gadget scene of a random 8-variable formula (crp mpsat gen --vars 8
// --clauses 16 --seed 3 --planted) with two exits, 68 objects in a room
// 2.1e8 wide, and Lemma 1's plan for the planted model (docs/reduction.md):
// the scale where polygon areas in absolute coordinates lost precision.
Subject reduced_subject() {
  const char* text =
      "c mpsat-order 1 2 3 4 5 6 7 8\np cnf 8 16\n1 3 8 0\n-6 -7 -8 0\n-3 -6 -8 0\n-4 -6 0\n4 7 0\n3 7 8 0\n"
      "4 7 0\n-3 -4 -6 0\n-2 -3 -8 0\n5 6 7 0\n3 4 7 0\n-4 -5 -6 0\n4 5 7 0\n-1 -2 -8 0\n-5 -6 0\n3 4 0\n";
  const auto f = crp::mpsat::parse(text, "f8");
  crp::reduction::Params p;
  p.exits = 2;
  const crp::reduction::Reduced r0 = crp::reduction::reduce(f, p);
  crp::reduction::SceneParams sp_params;
  sp_params.exits = 2;
  sp_params.continuous_base = true;  // as `crp reduce --scene` writes it
  const crp::reduction::SceneBuild b = crp::reduction::build_scene(r0, sp_params);
  const crp::reduction::Reduced r = crp::verify::reduce_like_scene(f, r0.params, b);
  const crp::geo::SceneProblem sp(crp::geo::parse_scene(b.scene, "f8 two exits"));
  // The planted model 1 2 3 4 5 -6 7 -8 (index 0 unused).
  const crp::Result fr = crp::verify::scene_forward_plan(sp, r, {false, true, true, true, true, true, false, true, false});
  return subject("reduced", "f8-2exits", b.scene, crp::verify::scene_plan_json(sp, fr, "reduction-forward"));
}

// Every subject of one run: generated scenes (settings x exits x seeds), the
// shipped gadget and other scenes, and the authors' test cases imported
// (when ../shared is there).
void run_campaign(Tally& t, int objects, int seeds, int per_kind, const std::vector<std::string>& authors,
                  bool reduced = false) {
  int si = 0;
  if (reduced) run_subject(reduced_subject(), si++, per_kind, t);
  for (const char* setting : {"SRN", "SRO", "SAN", "CRN"})
    for (int exits = 1; exits <= 3; ++exits)
      for (int seed = 1; seed <= seeds; ++seed)
        run_subject(subject("generated", std::string(setting) + "-" + std::to_string(exits) + "x-s" + std::to_string(seed),
                            generated(setting, objects, exits, static_cast<std::uint64_t>(seed))),
                    si++, per_kind, t);
  const std::string data = std::string(CRP_SOURCE_DIR) + "/instances/data/";
  for (const char* f : {"scene-gadget-xor2-2exits.json", "scene-gadget-unsat_units.json"})
    run_subject(subject("gadget", f, read_json(data + f)), si++, per_kind, t);
  for (const char* f : {"scene-cao10-pieces.json", "scene-srn15-2exits.json", "scene-example.json", "scene-fig8-trap.json"})
    run_subject(subject("shipped", f, read_json(data + f)), si++, per_kind, t);
  const std::string dir = std::string(CRP_SHARED_DIR) + "/external/authors-testcases/";
  for (const std::string& name : authors) {
    std::ifstream in(dir + name);
    if (!in) {
      WARN(dir << name << " absent (a clone without ../shared): the imported family is skipped");
      continue;
    }
    std::stringstream text;
    text << in.rdbuf();
    const json scene = crp::geo::scene_to_json(crp::geo::import_authors(text.str(), crp::geo::ImportOptions{}, name));
    run_subject(subject("imported", name, scene), si++, per_kind, t);
  }
}

void require_all_rejected(const Tally& t, long at_least) {
  WARN(summary(t));
  CHECK(t.accepted.empty());
  REQUIRE(t.total() >= at_least);
  for (int k = 0; k < kKinds; ++k) {
    INFO(kKindName[k]);
    CHECK(t.made[k] > 0);
    CHECK(t.rejected[k] == t.made[k]);
    CHECK(t.intended[k] == t.made[k]);  // and each by the check that names the fault made
  }
  // Without ../shared the shipped families alone carry the count.
  long shipped = 0;
  for (const char* fam : {"generated", "gadget", "shipped", "reduced"})
    if (t.family_made.count(fam)) shipped += t.family_made.at(fam);
  CHECK(shipped >= at_least * 9 / 10);
}

}  // namespace

TEST_CASE("scene_check mutation campaign: every mutant of a valid plan is invalid (counted, seeded)", "[scene_check]") {
  // 24 generated scenes of 8 objects (seeds 1 and 2), 2 gadget, 4 shipped, 2
  // imported; 10 mutants of each kind per plan (fewer where a kind does not apply).
  Tally t;
  t.seed = campaign_seed();
  run_campaign(t, 8, 2, 10, {"20_0.txt", "small_env_15_20_0.txt"});
  store(t, "scene_mutation.json");
  require_all_rejected(t, 600);
}

TEST_CASE("scene_check mutation campaign, the long run (by hand)", "[.campaign]") {
  // 48 generated scenes of 12 objects, 2 gadget, 4 shipped, 9 imported, and
  // one reduced 8-variable formula's scene; 30 mutants of each kind per plan.
  Tally t;
  t.seed = campaign_seed();
  run_campaign(t, 12, 4, 30,
               {"5_0.txt", "10_0.txt", "20_0.txt", "30_0.txt", "40_0.txt", "50_0.txt", "2500_env_tetris_10_0.txt",
                "gazebo_env_5_5_0.txt", "small_env_15_20_0.txt"},
               true);
  store(t, "scene_mutation_campaign.json");
  require_all_rejected(t, 10000);
}
