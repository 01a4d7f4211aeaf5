// Collision model and OMPL RRT* planners of the scene replay checker (see
// scene_rrt.hpp and docs/replay-checker.md; paper Section 6 uses RRT*). The motion validators
// are exact (disc) or conservative-exact (rectangle, swept convex hulls with
// bisection): OMPL's DiscreteMotionValidator is never used.
#include "scene_rrt.hpp"

#include <ompl/base/Goal.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace crp::scene_check {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace gm;

World make_world(const SScene& s, const std::vector<bool>& removed) {
  World w;
  w.scene = &s;
  w.eps = 1e-9 * s.scale;
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    w.obstacles.push_back(&s.obstacles[i]);
    w.names.push_back("obstacles[" + std::to_string(i) + "]");
  }
  for (std::size_t k = 0; k < s.objects.size(); ++k)
    if (k >= removed.size() || !removed[k]) {
      w.obstacles.push_back(&s.objects[k].shape);
      w.names.push_back("object '" + s.objects[k].name + "'");
    }
  for (const Poly* o : w.obstacles) {
    std::array<double, 4> b{INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (P q : *o) b = {std::min(b[0], q.x), std::min(b[1], q.y), std::max(b[2], q.x), std::max(b[3], q.y)};
    w.boxes.push_back(b);
  }
  return w;
}

namespace {

// Bounding box of a point set grown by `margin`.
std::array<double, 4> box_of(std::initializer_list<P> pts, double margin) {
  std::array<double, 4> b{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (P q : pts) b = {std::min(b[0], q.x), std::min(b[1], q.y), std::max(b[2], q.x), std::max(b[3], q.y)};
  return {b[0] - margin, b[1] - margin, b[2] + margin, b[3] + margin};
}
std::array<double, 4> box_of(const Poly& pts, double margin) {
  std::array<double, 4> b{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (P q : pts) b = {std::min(b[0], q.x), std::min(b[1], q.y), std::max(b[2], q.x), std::max(b[3], q.y)};
  return {b[0] - margin, b[1] - margin, b[2] + margin, b[3] + margin};
}
// Disjoint boxes: the exact test cannot fail (distance > margin), skip it.
bool apart(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  return a[2] < b[0] || b[2] < a[0] || a[3] < b[1] || b[3] < a[1];
}

}  // namespace

bool in_room(const World& w, P p) {
  const Poly& ws = w.scene->workspace;
  return point_in_polygon(p, ws) || dist_point_boundary(p, ws) <= w.scene->local_tol();
}

double clearance(const World& w, P p) {
  double d = INFINITY;
  for (const Poly* o : w.obstacles) d = std::min(d, point_in_polygon(p, *o) ? 0.0 : dist_point_boundary(p, *o));
  for (const auto& wl : w.scene->walls) d = std::min(d, dist_point_segment(p, wl.a, wl.b));
  return d;
}

bool disc_ok(const World& w, P p, double r) { return in_room(w, p) && clearance(w, p) >= r * (1 - kSlack); }

namespace {

// Does segment ab cross an exit opening properly (from one side of it to the
// other), i.e. leave the room between two in-room points?
bool crosses_exit(const World& w, P a, P b) {
  for (const auto& e : w.scene->exits) {
    const double la = dist(a, b), le = dist(e.a, e.b);
    double o1 = cross(b - a, e.a - a), o2 = cross(b - a, e.b - a);
    double o3 = cross(e.b - e.a, a - e.a), o4 = cross(e.b - e.a, b - e.a);
    const double t1 = w.eps * la, t3 = w.eps * le;
    bool ab_splits = (o1 < -t1 && o2 > t1) || (o1 > t1 && o2 < -t1);
    bool e_splits = (o3 < -t3 && o4 > t3) || (o3 > t3 && o4 < -t3);
    if (ab_splits && e_splits) return true;
  }
  return false;
}

}  // namespace

std::string disc_segment_problem(const World& w, P a, P b, double r) {
  auto fmt = [](P p) { return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")"; };
  if (!in_room(w, a)) return "point " + fmt(a) + " is outside the workspace";
  if (!in_room(w, b)) return "point " + fmt(b) + " is outside the workspace";
  if (crosses_exit(w, a, b)) return "segment " + fmt(a) + "-" + fmt(b) + " leaves the room through an exit";
  const double need = r * (1 - kSlack);
  for (std::size_t i = 0; i < w.obstacles.size(); ++i) {
    double d = dist_segment_polygon(a, b, *w.obstacles[i]);
    if (d < need)
      return "segment " + fmt(a) + "-" + fmt(b) + " passes at " + std::to_string(d) + " < radius " + std::to_string(r) +
             " from " + w.names[i];
  }
  for (const auto& wl : w.scene->walls) {
    double d = dist_segment_segment(a, b, wl.a, wl.b);
    if (d < need)
      return "segment " + fmt(a) + "-" + fmt(b) + " passes at " + std::to_string(d) + " < radius " + std::to_string(r) +
             " from the wall " + fmt(wl.a) + "-" + fmt(wl.b);
  }
  return "";
}

bool disc_segment_ok(const World& w, P a, P b, double r) {
  if (!in_room(w, a) || !in_room(w, b) || crosses_exit(w, a, b)) return false;
  const double need = r * (1 - kSlack);
  const auto sb = box_of({a, b}, r);
  for (std::size_t i = 0; i < w.obstacles.size(); ++i)
    if (!apart(sb, w.boxes[i]) && dist_segment_polygon(a, b, *w.obstacles[i]) < need) return false;
  for (const auto& wl : w.scene->walls)
    if (!apart(sb, box_of({wl.a, wl.b}, 0)) && dist_segment_segment(a, b, wl.a, wl.b) < need) return false;
  return true;
}

// ------------------------------------------------------------ rectangle ---

Poly rect_at(P p, double theta, double length, double width) {
  Poly out;
  for (P q : {P{-0.5, -0.5}, P{0.5, -0.5}, P{0.5, 0.5}, P{-0.5, 0.5}})
    out.push_back(p + rotate({q.x * length, q.y * width}, theta));
  return out;
}

namespace {

double wrap(double a) {  // to (-pi, pi]
  a = std::remainder(a, 2 * std::numbers::pi);
  if (a <= -std::numbers::pi) a += 2 * std::numbers::pi;
  return a;
}

bool convex_clear(const World& w, const Poly& c) {
  const auto cb = box_of(c, 2 * w.eps);
  for (std::size_t i = 0; i < w.obstacles.size(); ++i)
    if (!apart(cb, w.boxes[i]) && polygons_intersect(c, *w.obstacles[i], w.eps)) return false;
  for (const auto& wl : w.scene->walls) {
    if (apart(cb, box_of({wl.a, wl.b}, 0))) continue;
    for (std::size_t i = 0; i < c.size(); ++i)
      if (segments_intersect(c[i], c[(i + 1) % c.size()], wl.a, wl.b, w.eps)) return false;
    if (point_in_polygon(wl.a, c)) return false;
  }
  return true;
}

}  // namespace

bool rect_ok(const World& w, P p, double theta, double length, double width) {
  return in_room(w, p) && convex_clear(w, rect_at(p, theta, length, width));
}

Poly swept_hull(P p0, double t0, P p1, double t1, double length, double width) {
  const double d = wrap(t1 - t0);
  const double tm = t0 + d / 2;
  const double grow = 1.0 / std::cos(d / 2);
  std::vector<P> K;
  for (P q : {P{-0.5, -0.5}, P{0.5, -0.5}, P{0.5, 0.5}, P{-0.5, 0.5}}) {
    P k{q.x * length, q.y * width};
    K.push_back(rotate(k, t0));
    K.push_back(rotate(k, t0 + d));
    K.push_back(grow * rotate(k, tm));  // where the tangents at both arc ends meet
  }
  std::vector<P> pts;
  for (P k : K) {
    pts.push_back(p0 + k);
    pts.push_back(p1 + k);
  }
  return convex_hull(pts);
}

bool rect_motion_ok(const World& w, P p0, double t0, P p1, double t1, double length, double width, int max_depth) {
  if (!in_room(w, p0) || !in_room(w, p1) || crosses_exit(w, p0, p1)) return false;
  const double d = wrap(t1 - t0);
  if (std::abs(d) <= std::numbers::pi / 8 && convex_clear(w, swept_hull(p0, t0, p1, t1, length, width))) return true;
  if (max_depth <= 0) return false;
  P pm = 0.5 * (p0 + p1);
  double tm = t0 + d / 2;
  return rect_motion_ok(w, p0, t0, pm, tm, length, width, max_depth - 1) &&
         rect_motion_ok(w, pm, tm, p1, t0 + d, length, width, max_depth - 1);
}

double polyline_length(const std::vector<P>& p) {
  double s = 0;
  for (std::size_t i = 1; i < p.size(); ++i) s += dist(p[i - 1], p[i]);
  return s;
}

// ----------------------------------------------------------------- OMPL ---

std::uint32_t attempt_seed(std::uint32_t leg_seed, unsigned attempt) {
  if (attempt == 0) return leg_seed;
  // splitmix64 of (leg seed, attempt): a fresh, reproducible seed per retry.
  std::uint64_t h = (static_cast<std::uint64_t>(leg_seed) << 32 | attempt) + 0x9E3779B97F4A7C15ull;
  h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ull;
  h = (h ^ (h >> 27)) * 0x94D049BB133111EBull;
  h ^= h >> 31;
  const auto r = static_cast<std::uint32_t>(h & 0xFFFFFFFFu);
  return r == 0 ? 1 : r;
}

void seed_ompl(std::uint32_t seed) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(seed == 0 ? 1 : seed);
}

namespace {

P pos_of(const ob::State* s, bool se2) {
  if (se2) {
    const auto* q = s->as<ob::SE2StateSpace::StateType>();
    return {q->getX(), q->getY()};
  }
  const auto* q = s->as<ob::RealVectorStateSpace::StateType>();
  return {q->values[0], q->values[1]};
}
double yaw_of(const ob::State* s) { return s->as<ob::SE2StateSpace::StateType>()->getYaw(); }

class DiscMotion final : public ob::MotionValidator {
 public:
  DiscMotion(const ob::SpaceInformationPtr& si, const World& w, double r) : ob::MotionValidator(si), w_(w), r_(r) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    bool ok = disc_segment_ok(w_, pos_of(a, false), pos_of(b, false), r_);
    if (ok) ++valid_;
    else ++invalid_;
    return ok;
  }
  // Last valid point by bisection on the exact segment test (used only by
  // planners that extend partially; the answer is a valid prefix).
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last) const override {
    if (checkMotion(a, b)) return true;
    P pa = pos_of(a, false), pb = pos_of(b, false);
    double lo = 0, hi = 1;
    if (!disc_ok(w_, pa, r_)) hi = 0;
    for (int i = 0; i < 40 && hi > 0; ++i) {
      double m = 0.5 * (lo + hi);
      if (disc_segment_ok(w_, pa, pa + m * (pb - pa), r_)) lo = m;
      else hi = m;
    }
    if (last.first) si_->getStateSpace()->interpolate(a, b, lo, last.first);
    last.second = lo;
    return false;
  }

 private:
  const World& w_;
  double r_;
};

class RectMotion final : public ob::MotionValidator {
 public:
  RectMotion(const ob::SpaceInformationPtr& si, const World& w, double L, double W)
      : ob::MotionValidator(si), w_(w), L_(L), W_(W) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    bool ok = rect_motion_ok(w_, pos_of(a, true), yaw_of(a), pos_of(b, true), yaw_of(b), L_, W_);
    if (ok) ++valid_;
    else ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last) const override {
    if (checkMotion(a, b)) return true;
    double lo = 0, hi = 1;
    ob::State* tmp = si_->allocState();
    if (!si_->isValid(a)) hi = 0;
    for (int i = 0; i < 30 && hi > 0; ++i) {
      double m = 0.5 * (lo + hi);
      si_->getStateSpace()->interpolate(a, b, m, tmp);
      if (checkMotion(a, tmp)) lo = m;
      else hi = m;
    }
    si_->freeState(tmp);
    if (last.first) si_->getStateSpace()->interpolate(a, b, lo, last.first);
    last.second = lo;
    return false;
  }

 private:
  const World& w_;
  double L_, W_;
};

// Path length of the positions only: the rectangle turns in place for free.
class PlanarLength final : public ob::PathLengthOptimizationObjective {
 public:
  explicit PlanarLength(const ob::SpaceInformationPtr& si) : ob::PathLengthOptimizationObjective(si) {}
  ob::Cost motionCost(const ob::State* a, const ob::State* b) const override {
    return ob::Cost(dist(pos_of(a, true), pos_of(b, true)));
  }
  ob::Cost motionCostHeuristic(const ob::State* a, const ob::State* b) const override { return motionCost(a, b); }
};

// Goal: a position, any valid orientation (sampled among the valid ones).
class PositionGoal final : public ob::GoalSampleableRegion {
 public:
  PositionGoal(const ob::SpaceInformationPtr& si, P at, std::vector<double> yaws, double threshold)
      : ob::GoalSampleableRegion(si), at_(at), yaws_(std::move(yaws)) {
    setThreshold(threshold);
  }
  double distanceGoal(const ob::State* s) const override { return dist(pos_of(s, true), at_); }
  void sampleGoal(ob::State* s) const override {
    auto* q = s->as<ob::SE2StateSpace::StateType>();
    q->setXY(at_.x, at_.y);
    q->setYaw(yaws_[next_++ % yaws_.size()]);
  }
  unsigned int maxSampleCount() const override { return static_cast<unsigned>(yaws_.size()); }

 private:
  P at_;
  std::vector<double> yaws_;
  mutable std::size_t next_ = 0;
};

ob::RealVectorBounds room_bounds(const World& w) {
  ob::RealVectorBounds b(2);
  b.setLow(0, INFINITY), b.setLow(1, INFINITY), b.setHigh(0, -INFINITY), b.setHigh(1, -INFINITY);
  for (P q : w.scene->workspace) {
    b.low[0] = std::min(b.low[0], q.x), b.low[1] = std::min(b.low[1], q.y);
    b.high[0] = std::max(b.high[0], q.x), b.high[1] = std::max(b.high[1], q.y);
  }
  return b;
}

// The room's bounds, cut down to the box around the ellipse with foci a and
// b and major axis L (every path from a to b of length <= L lies inside).
ob::RealVectorBounds leg_bounds(const World& w, P a, P b, double L) {
  ob::RealVectorBounds room = room_bounds(w);
  const double d = dist(a, b);
  if (!std::isfinite(L) || L <= d) return room;
  const double ha = L / 2, hb = std::sqrt(std::max(0.0, ha * ha - d * d / 4));
  const double c = d > 0 ? (b.x - a.x) / d : 1.0, s = d > 0 ? (b.y - a.y) / d : 0.0;
  const double ex = std::sqrt(ha * ha * c * c + hb * hb * s * s), ey = std::sqrt(ha * ha * s * s + hb * hb * c * c);
  const double cx = (a.x + b.x) / 2, cy = (a.y + b.y) / 2;
  room.low[0] = std::max(room.low[0], cx - ex), room.high[0] = std::min(room.high[0], cx + ex);
  room.low[1] = std::max(room.low[1], cy - ey), room.high[1] = std::min(room.high[1], cy + ey);
  return room;
}

// One attempt: `iterations` counted iterations on the planner's fresh tree
// (the growing budget restarts with a new seed, scene_rrt.hpp plan_growing).
unsigned grow(og::RRTstar& planner, unsigned iterations) {
  ob::IterationTerminationCondition itc(iterations);
  planner.solve(itc);
  return iterations;
}

LegResult extract(const ob::ProblemDefinitionPtr& pdef, const ob::SpaceInformationPtr& si,
                  const ob::OptimizationObjectivePtr& obj, bool se2, unsigned iterations) {
  LegResult r;
  r.iterations = iterations;
  if (!pdef->hasExactSolution()) {
    r.note = "RRT* found no path within " + std::to_string(iterations) + " iterations";
    return r;
  }
  auto path = std::static_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
  og::PathGeometric p(*path);
  // Counted simplification: vertex reduction and shortcutting, each candidate
  // shortcut checked by the exact motion validator above.
  og::PathSimplifier simp(si, pdef->getGoal(), obj);
  simp.reduceVertices(p, 0, 0, 1.0);
  for (int round = 0; round < 8; ++round) {
    // Denser vertices let shortcuts cut closer around corners (taut string).
    p.interpolate(std::max<unsigned>(40, 4 * static_cast<unsigned>(p.getStateCount())));
    simp.shortcutPath(p, 400, 100, 1.0, 0.001);
    simp.reduceVertices(p, 200, 50, 1.0);
  }
  for (std::size_t i = 0; i < p.getStateCount(); ++i) {
    r.path.push_back(pos_of(p.getState(i), se2));
    if (se2) r.angles.push_back(yaw_of(p.getState(i)));
  }
  r.found = true;
  r.length = polyline_length(r.path);
  return r;
}

std::vector<double> candidate_yaws(const World& w, P p, double L, double W) {
  std::vector<double> out;
  for (int k = 0; k < 16; ++k) {
    double t = -std::numbers::pi / 2 + k * std::numbers::pi / 16;
    if (rect_ok(w, p, t, L, W)) out.push_back(t);
  }
  return out;
}

}  // namespace

LegResult plan_disc(const World& w, P from, P to, double r, unsigned iterations, double within) {
  LegResult res;
  if (!disc_ok(w, from, r) || !disc_ok(w, to, r)) {
    res.note = "the disc of radius " + std::to_string(r) + " does not fit at the leg's " +
               (disc_ok(w, from, r) ? "end" : "start");
    return res;
  }
  if (disc_segment_ok(w, from, to, r)) {  // straight line: already the shortest path
    res.found = true;
    res.path = {from, to};
    res.length = dist(from, to);
    res.iterations = 0;
    return res;
  }
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(leg_bounds(w, from, to, within));
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&w, r](const ob::State* s) { return disc_ok(w, pos_of(s, false), r); });
  si->setMotionValidator(std::make_shared<DiscMotion>(si, w, r));
  si->setup();
  ob::ScopedState<> start(space), goal(space);
  start[0] = from.x, start[1] = from.y, goal[0] = to.x, goal[1] = to.y;
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal, w.eps);
  auto obj = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  pdef->setOptimizationObjective(obj);
  auto planner = std::make_shared<og::RRTstar>(si);
  // Informed sampling (RRT*'s own option): once a path is known, samples are
  // drawn only where a shorter one could pass, which finds a better homotopy
  // class far more often within the same budget (docs/replay-checker.md).
  planner->setInformedSampling(true);
  planner->setProblemDefinition(pdef);
  planner->setup();
  return extract(pdef, si, obj, false, grow(*planner, iterations));
}

LegResult plan_rect(const World& w, P from, P to, double length, double width, unsigned iterations) {
  LegResult res;
  std::vector<double> y0 = candidate_yaws(w, from, length, width), y1 = candidate_yaws(w, to, length, width);
  if (y0.empty() || y1.empty()) {
    res.note = std::string("the rectangle fits at the leg's ") + (y0.empty() ? "start" : "end") +
               " in none of 16 orientations";
    return res;
  }
  // A straight drive (turning on the way if needed) is already the shortest planar path.
  for (double t0 : y0)
    for (double t1 : y1)
      if (rect_motion_ok(w, from, t0, to, t1, length, width)) {
        res.found = true;
        res.path = {from, to};
        res.angles = {t0, t1};
        res.length = dist(from, to);
        res.iterations = 0;
        return res;
      }
  auto space = std::make_shared<ob::SE2StateSpace>();
  space->setBounds(room_bounds(w));
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&w, length, width](const ob::State* s) {
    return rect_ok(w, pos_of(s, true), yaw_of(s), length, width);
  });
  si->setMotionValidator(std::make_shared<RectMotion>(si, w, length, width));
  si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  for (double t : y0) {
    ob::ScopedState<ob::SE2StateSpace> s(space);
    s->setXY(from.x, from.y);
    s->setYaw(t);
    pdef->addStartState(s);
  }
  pdef->setGoal(std::make_shared<PositionGoal>(si, to, y1, w.eps));
  auto obj = std::make_shared<PlanarLength>(si);
  pdef->setOptimizationObjective(obj);
  auto planner = std::make_shared<og::RRTstar>(si);
  planner->setProblemDefinition(pdef);
  planner->setup();
  return extract(pdef, si, obj, true, grow(*planner, iterations));
}

}  // namespace crp::scene_check
