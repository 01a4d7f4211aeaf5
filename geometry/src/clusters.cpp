// Independent object groups of a scene, for astar's object clustering (paper
// Section 5.1: "objects that do not interact are solved apart"). The scene
// oracle cannot say in closed form which objects interact (a path may be
// blocked or lengthened by an object far away), so groups are proposed from
// geometry and then checked exactly through the public cost oracle.
//
// Criterion (sound by monotonicity of availability and cost): a group P is
// independent of its complement Q iff, for every S subset of P, the moves of
// P's objects (options and costs, compared bitwise) with S removed equal those
// with S + Q removed. For any R_Q subset of Q, moves(S) <= moves(S + R_Q) <=
// moves(S + Q), so equal extremes force equality in between. When every group
// of a partition passes, each object's moves depend only on what is removed in
// its own group, which is what solving groups apart needs.
//
// Algorithm: candidates are the connected components of "grown footprints
// overlap" (shapes closer than 2 r', r' the circumradius of the grown disc
// polygon). Every group is first screened on the states S = {} and S = P
// minus one object, and only when all groups pass a screen is the smallest
// one checked on its other 2^|P| - |P| - 2 proper subsets (cheap failures
// before costly passes). On a failure the move that got better with Q gone is
// realised (detail()); the objects of Q its paths, base disc, fingers or
// stacking touch are the culprits, and P merges with their groups (with the
// nearest group if none is found). A merged group is screened and checked
// again; a verified group stays verified (its criterion involves only itself).
// A group larger than max_group, or running past max_states, makes the answer
// the single group of all objects: sound, it just disables clustering.
// Saturation shortcut (also monotonicity): once an object's moves in state S
// equal its bounds() (computed with every other object removed), they are the
// same in every superset of S, with or without Q, so it is not compared there
// again; a state whose every unremoved object is settled costs no query.
// No CGAL here: plain double predicates from plane.hpp.
#include "plane.hpp"

#include <crp/geometry.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>

namespace crp::geo {

using namespace pl;

namespace {

// Distance between segments a-b and c-d (0 when they meet).
double segment_distance(Point a, Point b, Point c, Point d, double eps) {
  if (segments_intersect(a, b, c, d, eps)) return 0.0;
  return std::min({dist_point_segment(a, c, d), dist_point_segment(b, c, d), dist_point_segment(c, a, b),
                   dist_point_segment(d, a, b)});
}

// Distance from segment a-b to the closed polygon `poly` (0 when it touches or is inside).
double segment_polygon_distance(Point a, Point b, const Polygon& poly, double eps) {
  if (crossing_inside(poly, a) || crossing_inside(poly, b)) return 0.0;
  double best = 1e300;
  const std::size_t m = poly.size();
  for (std::size_t i = 0; i < m; ++i) best = std::min(best, segment_distance(a, b, poly[i], poly[(i + 1) % m], eps));
  return best;
}

double point_polygon_distance(Point p, const Polygon& poly) {
  if (crossing_inside(poly, p)) return 0.0;
  return dist_to_boundary(poly, p);
}

double polygon_distance(const Polygon& a, const Polygon& b, double eps) {
  if (interiors_overlap(a, b, eps) || crossing_inside(b, a[0]) || crossing_inside(a, b[0])) return 0.0;
  double best = 1e300;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j)
      best = std::min(best, segment_distance(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()], eps));
  return best;
}

class Checker {
 public:
  Checker(const SceneProblem& p, int max_group, std::uint64_t max_states)
      : p_(p), s_(p.scene()), n_(p.num_objects()), max_group_(max_group), max_states_(max_states) {
    const double sides = s_.planner.disc_sides;
    rgrown_ = s_.robot.planning_radius() / std::cos(std::acos(-1.0) / sides);
    Box wb = box_of(s_.workspace);
    eps_ = 1e-9 * std::hypot(wb.x1 - wb.x0, wb.y1 - wb.y0);
    tol_ = 1e-6 * std::hypot(wb.x1 - wb.x0, wb.y1 - wb.y0);
    dist_.assign(static_cast<std::size_t>(n_) * n_, 0.0);
    settled_at_.resize(n_);
    boxes_.resize(n_);
    for (int k = 0; k < n_; ++k) boxes_[k] = box_of(s_.objects[k].shape);
    for (int k = 0; k < n_; ++k)
      for (int j = k + 1; j < n_; ++j) {
        const double d = polygon_distance(s_.objects[k].shape, s_.objects[j].shape, eps_);
        dist_[k * n_ + j] = dist_[j * n_ + k] = d;
      }
  }

  IndependentGroups run();

 private:
  double d(int k, int j) const { return dist_[static_cast<std::size_t>(k) * n_ + j]; }
  // P's moves with `removed` gone, in the oracle's order.
  std::vector<Move> moves_of(const ObjectSet& removed, const std::vector<char>& in_p) {
    buf_.clear();
    p_.available(removed, buf_);
    ++out_.queries;
    std::vector<Move> mv;
    for (const auto& m : buf_)
      if (in_p[m.object]) mv.push_back(m);
    return mv;
  }
  static bool same(const std::vector<Move>& a, const std::vector<Move>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (a[i].object != b[i].object || a[i].option != b[i].option || a[i].enter != b[i].enter ||
          a[i].leave != b[i].leave || a[i].cost != b[i].cost)
        return false;
    return true;
  }
  // Is k's move list in `mv` exactly its bounds (options and costs)?
  bool at_bound(int k, const std::vector<Move>& mv) const {
    const auto& bd = p_.bounds(k);
    std::size_t i = 0;
    for (const auto& m : mv) {
      if (m.object != k) continue;
      if (i >= bd.size() || bd[i].enter != m.enter || bd[i].leave != m.leave || bd[i].cost != m.cost) return false;
      ++i;
    }
    return i == bd.size();
  }
  bool settled(int k, const ObjectSet& S) const {
    for (const auto& T : settled_at_[k])
      if (S.contains_all(T)) return true;
    return false;
  }
  enum class Verdict { pass, fail, budget };
  // screen: only S = {} and S = P minus one object (cheap, catches most
  // interactions); otherwise every other proper subset (after a screen passed).
  Verdict check(const std::vector<int>& P, bool screen, ObjectSet& fail_state, Move& fail_move);
  std::vector<int> culprits(const std::vector<int>& P, const ObjectSet& state, const Move& m) const;
  // Group bookkeeping: gid_[k] is the label (smallest object) of k's group.
  void relabel(int from, int to) {
    for (int& g : gid_)
      if (g == from) g = to;
  }
  std::vector<int> members(int g) const {
    std::vector<int> v;
    for (int k = 0; k < n_; ++k)
      if (gid_[k] == g) v.push_back(k);
    return v;
  }
  std::vector<int> labels() const {
    std::vector<int> v(gid_);
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
  }
  void candidate_groups();
  int next_group(const std::vector<int>& level, bool& screen) const;
  // Returns the merged group's label.
  int merge_failed(int next, const std::vector<int>& P, const ObjectSet& fail_state, const Move& fail_move);
  void all_in_one() {
    out_.fallback = true;
    out_.groups.assign(1, {});
    for (int k = 0; k < n_; ++k) out_.groups[0].push_back(k);
  }

  const SceneProblem& p_;
  const Scene& s_;
  int n_;
  int max_group_;
  std::uint64_t max_states_;
  double rgrown_ = 0, eps_ = 0, tol_ = 0;
  std::vector<double> dist_;
  std::vector<Box> boxes_;
  std::vector<Move> buf_;
  std::vector<std::vector<ObjectSet>> settled_at_;  // per object: removed sets where it is at its bound
  std::vector<int> gid_;
  IndependentGroups out_;
};

Checker::Verdict Checker::check(const std::vector<int>& P, bool screen, ObjectSet& fail_state, Move& fail_move) {
  const int m = static_cast<int>(P.size());
  // States S, fewest removed first (interactions usually show early).
  std::vector<std::uint32_t> masks;
  for (std::uint32_t mask = 0; mask + 1 < (std::uint32_t{1} << m); ++mask) {
    const int c = std::popcount(mask);
    if ((c == 0 || c == m - 1) == screen) masks.push_back(mask);
  }
  std::stable_sort(masks.begin(), masks.end(),
                   [](std::uint32_t a, std::uint32_t b) { return std::popcount(a) < std::popcount(b); });
  std::vector<char> need(n_, 0);
  for (std::uint32_t mask : masks) {
    ObjectSet S(n_), SQ(n_);
    for (int k = 0; k < n_; ++k) SQ.add(k);
    for (int i = 0; i < m; ++i) {
      if (mask >> i & 1u)
        S.add(P[i]);
      else
        SQ.remove(P[i]);
    }
    // Objects already at their bound in a subset of S are settled here too.
    bool any = false;
    for (int i = 0; i < m; ++i) {
      const int k = P[i];
      need[k] = !(mask >> i & 1u) && !settled(k, S);
      any = any || need[k];
    }
    if (!any) {
      ++out_.skipped;
      continue;
    }
    if (out_.states >= max_states_) return Verdict::budget;
    ++out_.states;
    const auto a = moves_of(S, need);
    // Saturation: moves equal to the bounds (everything else removed) cannot
    // improve, so by monotonicity they are the same in every superset of S.
    any = false;
    for (int i = 0; i < m; ++i) {
      const int k = P[i];
      if (!need[k]) continue;
      if (at_bound(k, a)) {
        settled_at_[k].push_back(S);
        need[k] = 0;
      }
      any = any || need[k];
    }
    if (!any) continue;
    std::vector<Move> a_need;
    for (const auto& mv : a)
      if (need[mv.object]) a_need.push_back(mv);
    const auto b = moves_of(SQ, need);
    if (same(a_need, b)) continue;
    fail_state = SQ;
    // A move that is new or cheaper with Q gone (monotonicity: b improves on a).
    fail_move = b.empty() ? a_need.front() : b.front();
    for (const auto& mb : b) {
      bool match = false;
      for (const auto& ma : a_need)
        if (ma.object == mb.object && ma.option == mb.option && ma.cost == mb.cost) match = true;
      if (!match) {
        fail_move = mb;
        break;
      }
    }
    return Verdict::fail;
  }
  return Verdict::pass;
}

// Objects outside P that touch the realisation of move `m` in `state`
// (everything outside P removed): they may be what made it better.
std::vector<int> Checker::culprits(const std::vector<int>& P, const ObjectSet& state, const Move& m) const {
  std::vector<char> in_p(n_, 0);
  for (int k : P) in_p[k] = 1;
  std::vector<int> out;
  const StepDetail sd = p_.detail(state, m.object, m.option);
  if (!sd.ok) return out;
  const SceneObject& ok = s_.objects[m.object];
  const double reach = rgrown_ + tol_;
  for (int j = 0; j < n_; ++j) {
    if (in_p[j]) continue;
    const Polygon& sj = s_.objects[j].shape;
    bool hit = false;
    for (const auto* path : {&sd.path_in, &sd.path_out})
      for (std::size_t i = 0; i + 1 < path->size() && !hit; ++i) {
        Box b = box_of((*path)[i], (*path)[i + 1]);
        if (!b.overlaps(boxes_[j], reach)) continue;
        hit = segment_polygon_distance((*path)[i], (*path)[i + 1], sj, eps_) < reach;
      }
    if (!hit) hit = point_polygon_distance(sd.base.at, sj) < reach;
    for (const auto& f : sd.grasp.finger)
      if (!hit && !f.empty()) hit = polygon_distance(f, sj, eps_) < tol_;
    if (!hit && s_.objects[j].level > ok.level) hit = polygon_distance(ok.shape, sj, eps_) < tol_;
    if (hit) out.push_back(j);
  }
  return out;
}

// Candidate groups: components of "grown footprints overlap" (shapes closer
// than 2 r': the robot cannot pass between them; stacked objects overlap).
void Checker::candidate_groups() {
  const double D = 2.0 * rgrown_;
  gid_.resize(n_);
  std::iota(gid_.begin(), gid_.end(), 0);
  for (int k = 0; k < n_; ++k)
    for (int j = k + 1; j < n_; ++j)
      if (d(k, j) < D && gid_[k] != gid_[j]) relabel(std::max(gid_[k], gid_[j]), std::min(gid_[k], gid_[j]));
}

// Screen every unscreened group first; then fully check the smallest
// screened one. Cheap failures (and merges) come before costly passes.
// level per label: 0 unchecked, 1 screened, 2 verified; -1 when all verified.
int Checker::next_group(const std::vector<int>& level, bool& screen) const {
  screen = false;
  for (int g : labels())
    if (level[g] == 0) {
      screen = true;
      return g;
    }
  int next = -1;
  std::size_t best = 0;
  for (int g : labels())
    if (level[g] == 1 && (next < 0 || members(g).size() < best)) {
      next = g;
      best = members(g).size();
    }
  return next;
}

// Group `next` (members P) failed: merge it with the groups of the culprits
// of the failing move, or with the nearest group if none is found.
int Checker::merge_failed(int next, const std::vector<int>& P, const ObjectSet& fail_state, const Move& fail_move) {
  std::vector<int> merge_with;
  for (int j : culprits(P, fail_state, fail_move)) merge_with.push_back(gid_[j]);
  if (merge_with.empty()) {
    int best = -1;
    double best_d = 1e300;
    for (int j = 0; j < n_; ++j) {
      if (gid_[j] == next) continue;
      double dj = 1e300;
      for (int k : P) dj = std::min(dj, d(k, j));
      if (dj < best_d) {
        best_d = dj;
        best = j;
      }
    }
    merge_with.push_back(gid_[best]);
  }
  int target = next;
  for (int g : merge_with) target = std::min(target, g);
  relabel(next, target);
  for (int g : merge_with) relabel(g, target);
  ++out_.merges;
  return target;
}

IndependentGroups Checker::run() {
  out_ = IndependentGroups{};
  if (n_ == 0) return out_;
  candidate_groups();
  out_.candidates = static_cast<int>(labels().size());
  std::vector<int> level(n_, 0);
  while (true) {
    bool screen = false;
    const int next = next_group(level, screen);
    if (next < 0) break;
    const std::vector<int> P = members(next);
    if (static_cast<int>(P.size()) == n_) {  // no complement: trivially independent
      level[next] = 2;
      continue;
    }
    if (static_cast<int>(P.size()) > max_group_) {
      all_in_one();
      return out_;
    }
    ObjectSet fail_state;
    Move fail_move;
    const Verdict v = check(P, screen, fail_state, fail_move);
    if (v == Verdict::budget) {
      all_in_one();
      return out_;
    }
    if (v == Verdict::pass) {
      level[next] = screen ? 1 : 2;
      continue;
    }
    level[merge_failed(next, P, fail_state, fail_move)] = 0;  // the merged group is checked afresh
  }
  for (int g : labels()) out_.groups.push_back(members(g));
  return out_;
}

}  // namespace

IndependentGroups independent_groups(const SceneProblem& p, int max_group, std::uint64_t max_states) {
  if (max_group < 1 || max_group > 24)
    throw UsageError("independent_groups: max_group must be in 1..24 (got " + std::to_string(max_group) + ")");
  Checker c(p, max_group, max_states);
  return c.run();
}

}  // namespace crp::geo

namespace crp::geo {

ClusteredProblem::ClusteredProblem(const SceneProblem& inner, int max_group, std::uint64_t max_states)
    : inner_(inner), max_group_(max_group), max_states_(max_states) {}

int ClusteredProblem::num_objects() const { return inner_.num_objects(); }
int ClusteredProblem::num_exits() const { return inner_.num_exits(); }
int ClusteredProblem::start() const { return inner_.start(); }
double ClusteredProblem::travel(int from, int to) const { return inner_.travel(from, to); }
void ClusteredProblem::available(const ObjectSet& removed, std::vector<Move>& out) const {
  inner_.available(removed, out);
}
const std::vector<OptionBound>& ClusteredProblem::bounds(int object) const { return inner_.bounds(object); }
std::vector<RequirementBound> ClusteredProblem::requirement_bounds(int object) const {
  return inner_.requirement_bounds(object);
}
std::string ClusteredProblem::object_name(int k) const { return inner_.object_name(k); }
std::string ClusteredProblem::exit_name(int e) const { return inner_.exit_name(e); }
std::vector<int> ClusteredProblem::exit_regions() const { return inner_.exit_regions(); }

const IndependentGroups& ClusteredProblem::groups() const {
  std::call_once(once_, [this] { groups_ = independent_groups(inner_, max_group_, max_states_); });
  return groups_;
}

std::vector<std::vector<int>> ClusteredProblem::interactions() const {
  // Objects interact when they share an independent group (proved above).
  std::vector<std::vector<int>> adj(inner_.num_objects());
  for (const auto& g : groups().groups)
    for (int k : g)
      for (int j : g)
        if (j != k) adj[k].push_back(j);
  return adj;
}

}  // namespace crp::geo
