// The checker's exact disc shortest path (see scene_exact.hpp and
// docs/replay-checker.md, "The exact planner"): a lazy A* over the tangent
// graph of the circles of radius rho around convex corners. A node is a
// tangent point, reached along a tangent segment from one circle (or the
// start) and leaving along its own circle in one orientation; its future
// does not depend on how it was reached, so the first valid pop of a node
// is its shortest arrival (A* with a consistent heuristic on the graph of
// valid edges). Edges are checked only when popped: the segment with the
// exact disc test (disc_segment_ok), the arc before it by the exact
// arc-segment distance to every obstacle edge and wall piece.
#include "scene_exact.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <queue>
#include <unordered_map>
#include <unordered_set>

namespace crp::scene_check {

using namespace gm;

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kConeTol = 1e-9;  // a tangent point on the edge of the normal cone is kept

P right(P u) { return {u.y, -u.x}; }
P unit(P u) { return (1.0 / norm(u)) * u; }

bool in_cone(const Corner& c, P n) {
  for (int i = 0; i < c.ne; ++i)
    if (dot(n, c.e[i]) > kConeTol) return false;
  return true;
}

// Angle from n0 to u turning in orientation s, in [0, 2 pi).
double turn(P n0, P u, int s) {
  double a = std::atan2(cross(n0, u), dot(n0, u)) * s;
  if (a < 0) a = a > -1e-9 ? 0.0 : a + kTwoPi;  // a rounding step backwards is no turn
  return a;
}

// The segment leaving circle c1 (orientation s1; 0: the point c1 itself)
// tangentially and arriving tangentially at circle c2 (orientation s2):
// travel direction w, t_i = c_i + s_i rho right(w), length L.
struct Tangent {
  bool ok = false;
  P t1, t2, w;
  double len = 0;
};
Tangent tangent(P c1, int s1, P c2, int s2, double rho) {
  Tangent t;
  const P d = c2 - c1;
  const double D2 = dot(d, d);
  const double k = (s2 - s1) * rho;
  double L2 = D2 - k * k;
  if (!(D2 > 0)) return t;
  if (L2 < 0) {
    if (L2 < -1e-12 * D2) return t;  // one circle inside the other's reach: no such tangent
    L2 = 0;
  }
  const double L = std::sqrt(L2);
  t.w = unit(P{(L * d.x + k * d.y) / D2, (L * d.y - k * d.x) / D2});
  t.t1 = c1 + (s1 * rho) * right(t.w);
  t.t2 = c2 + (s2 * rho) * right(t.w);
  t.len = L;
  t.ok = true;
  return t;
}

bool arc_contains(P n0, double sweep, int s, P u) { return turn(n0, u, s) <= sweep; }

}  // namespace

double dist_arc_segment(P c, double rho, P n0, double sweep, int s, P a, P b) {
  const P p0 = c + rho * n0, p1 = c + rho * rotate(n0, s * sweep);
  double best = std::min(dist_point_segment(p0, a, b), dist_point_segment(p1, a, b));
  for (P q : {a, b}) {
    const P u = q - c;
    const double l = norm(u);
    if (l > 0 && arc_contains(n0, sweep, s, (1.0 / l) * u)) best = std::min(best, std::abs(l - rho));
  }
  const P d = b - a;
  const double dd = dot(d, d);
  if (!(dd > 0)) return best;
  const P m = (1.0 / std::sqrt(dd)) * right(d);
  for (double sg : {1.0, -1.0}) {  // both ends interior: x - y along the segment's normal and radial
    const P x = c + (sg * rho) * m;
    const double tau = dot(x - a, d) / dd;
    if (tau >= 0 && tau <= 1 && arc_contains(n0, sweep, s, sg * m)) best = std::min(best, std::abs(dot(x - a, m)));
  }
  // The segment crosses the arc: distance 0.
  const P f = a - c;
  const double B = dot(f, d), C = dot(f, f) - rho * rho, disc = B * B - dd * C;
  if (disc >= 0)
    for (double sg : {-1.0, 1.0}) {
      const double tau = (-B + sg * std::sqrt(disc)) / dd;
      if (tau >= 0 && tau <= 1 && arc_contains(n0, sweep, s, unit(f + tau * d))) return 0.0;
    }
  return best;
}

namespace {

// Wall pieces joined end to end at room corners: a corner where the room
// turns right (reflex inside) is convex for the outside; a piece's end that
// meets no other piece is a free tip.
void wall_corners(const World& w, std::vector<Corner>& out) {
  const auto& walls = w.scene->walls;
  const double tol = 1e3 * w.eps;
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const P a = walls[i].a, b = walls[i].b;
    int before = -1;
    bool after = false;
    for (std::size_t j = 0; j < walls.size(); ++j) {
      if (j == i) continue;
      if (dist(walls[j].b, a) <= tol) before = static_cast<int>(j);
      if (dist(walls[j].a, b) <= tol) after = true;
    }
    if (before < 0) out.push_back({a, {unit(b - a), {}}, 1});
    else if (cross(a - walls[before].a, b - a) < 0) out.push_back({a, {unit(walls[before].a - a), unit(b - a)}, 2});
    if (!after) out.push_back({b, {unit(a - b), {}}, 1});
  }
}

}  // namespace

std::vector<Corner> convex_corners(const World& w) {
  std::vector<Corner> out;
  for (const Poly* o : w.obstacles) {
    const Poly& p = *o;  // counter-clockwise (scene_read)
    for (std::size_t i = 0, n = p.size(); i < n; ++i) {
      const P a = p[(i + n - 1) % n], v = p[i], b = p[(i + 1) % n];
      if (cross(v - a, b - v) > 0 && dist(a, v) > 0 && dist(v, b) > 0) out.push_back({v, {unit(a - v), unit(b - v)}, 2});
    }
  }
  wall_corners(w, out);
  return out;
}

namespace {

struct Node {
  P t_dep, t_arr, w;  // the segment that reached it, and its direction
  int corner = -1;    // -1: the start, -2: the goal
  int s = 0;          // orientation round the corner (+1 counter-clockwise, -1 clockwise)
  double g = 0;
  int parent = -1;
};
struct Cand {
  double f;
  Node n;
  double sweep;  // the arc at the parent's circle before the segment
};
struct CandOrder {
  bool operator()(const Cand& a, const Cand& b) const { return a.f > b.f; }
};

std::uint64_t code(int corner, int s) { return static_cast<std::uint64_t>(corner + 2) * 2 + (s > 0 ? 1 : 0); }

struct Search {
  const World& w;
  const std::vector<Corner>& corners;
  P from, to;
  double rho, bound, need;
  std::vector<int> near;  // corners whose circle meets the ellipse
  std::vector<Node> nodes;
  std::priority_queue<Cand, std::vector<Cand>, CandOrder> open;
  std::unordered_set<std::uint64_t> closed, dead;  // dead: the key's segment failed
  ExactLeg out;

  // The segment's key: where it leaves from and where it arrives (it
  // depends on nothing else).
  std::uint64_t seg_key(const Node& n) const {
    const Node& p = nodes[static_cast<std::size_t>(n.parent)];
    return (code(p.corner, p.s) << 32) | code(n.corner, n.s);
  }
  // The node's key: the same, but the goal is one node whatever reaches it.
  std::uint64_t key(const Node& n) const { return n.corner == -2 ? 0 : seg_key(n); }

  bool arc_ok(const Node& at, double sweep) {
    if (sweep <= 0) return true;
    const Corner& c = corners[static_cast<std::size_t>(at.corner)];
    const P n0 = unit(at.t_arr - c.v);
    ++out.validations;
    // The arc lies within rho of the corner, so what is closer than rho to it
    // lies within 2 rho: the box must be grown by both.
    const double g = 2 * rho;
    const std::array<double, 4> box{c.v.x - g, c.v.y - g, c.v.x + g, c.v.y + g};
    for (std::size_t i = 0; i < w.obstacles.size(); ++i) {
      const auto& b = w.boxes[i];
      if (box[2] < b[0] || b[2] < box[0] || box[3] < b[1] || b[3] < box[1]) continue;
      const Poly& p = *w.obstacles[i];
      for (std::size_t k = 0, n = p.size(); k < n; ++k)
        if (dist_arc_segment(c.v, rho, n0, sweep, at.s, p[k], p[(k + 1) % n]) < need) return false;
    }
    for (const auto& wl : w.scene->walls)
      if (dist_arc_segment(c.v, rho, n0, sweep, at.s, wl.a, wl.b) < need) return false;
    return true;
  }

  void push(int parent, int corner, int s, const Tangent& t) {
    const Node& p = nodes[static_cast<std::size_t>(parent)];
    double sweep = 0;
    if (p.corner >= 0) {
      if (!in_cone(corners[static_cast<std::size_t>(p.corner)], (p.s * 1.0) * right(t.w))) return;
      sweep = turn(p.w, t.w, p.s);
    }
    if (corner >= 0 && !in_cone(corners[static_cast<std::size_t>(corner)], (s * 1.0) * right(t.w))) return;
    Node n{t.t1, t.t2, t.w, corner, s, p.g + rho * sweep + t.len, parent};
    const double f = n.g + (corner == -2 ? 0.0 : dist(t.t2, to));
    if (f > bound) return;
    if (closed.count(key(n)) || dead.count(seg_key(n))) return;
    open.push(Cand{f, n, sweep});
  }

  void expand(int id) {
    const Node nd = nodes[static_cast<std::size_t>(id)];
    const P c = nd.corner >= 0 ? corners[static_cast<std::size_t>(nd.corner)].v : nd.t_arr;
    ++out.expansions;
    for (int j : near) {
      if (j == nd.corner) continue;
      const P v = corners[static_cast<std::size_t>(j)].v;
      if (nd.g + dist(nd.t_arr, v) + dist(v, to) - 2 * rho > bound) continue;
      for (int s : {1, -1}) {
        const Tangent t = tangent(c, nd.s, v, s, rho);
        if (t.ok) push(id, j, s, t);
      }
    }
    const Tangent t = tangent(c, nd.s, to, 0, rho);
    if (t.ok) push(id, -2, 0, t);
  }

  // The segment (memoised per key: it depends on the key only) and the arc before it.
  bool valid(const Cand& c) {
    ++out.validations;
    if (!disc_segment_ok(w, c.n.t_dep, c.n.t_arr, rho)) {
      dead.insert(seg_key(c.n));
      return false;
    }
    const Node& p = nodes[static_cast<std::size_t>(c.n.parent)];
    return p.corner < 0 || arc_ok(p, c.sweep);
  }

  void polyline(int goal);
  void run(std::uint64_t max_expansions, bool want_path);
};

// Arcs as circumscribed polygons (tangent lines at most 0.1 degrees apart):
// every point stays at least rho from the corner, and the length grows by
// less than 3e-7 of the arc.
void Search::polyline(int goal) {
  std::vector<int> chain;
  for (int i = goal; i >= 0; i = nodes[static_cast<std::size_t>(i)].parent) chain.push_back(i);
  std::reverse(chain.begin(), chain.end());
  out.path = {from};
  for (std::size_t q = 1; q < chain.size(); ++q) {
    const Node& n = nodes[static_cast<std::size_t>(chain[q])];
    const Node& p = nodes[static_cast<std::size_t>(chain[q - 1])];
    if (p.corner >= 0) {
      const P c = corners[static_cast<std::size_t>(p.corner)].v;
      const double sweep = turn(p.w, n.w, p.s);
      const int m = static_cast<int>(std::ceil(sweep / (0.1 * std::numbers::pi / 180.0)));
      const P n0 = unit(p.t_arr - c);
      for (int i = 1; i <= m; ++i) {
        const double d = sweep / m;
        out.path.push_back(c + (rho / std::cos(d / 2)) * rotate(n0, p.s * (i - 0.5) * d));
      }
      out.path.push_back(n.t_dep);
    }
    out.path.push_back(n.t_arr);
  }
}

void Search::run(std::uint64_t max_expansions, bool want_path) {
  for (std::size_t j = 0; j < corners.size(); ++j)
    if (dist(from, corners[j].v) + dist(corners[j].v, to) <= bound + 2 * rho) near.push_back(static_cast<int>(j));
  nodes.push_back(Node{from, from, {1, 0}, -1, 0, 0.0, -1});
  expand(0);
  while (!open.empty()) {
    if (out.expansions >= max_expansions) {
      out.exhausted = true;
      out.lower_bound = open.top().f;
      return;
    }
    const Cand c = open.top();
    open.pop();
    const std::uint64_t k = key(c.n);
    if (closed.count(k) || !valid(c)) continue;
    closed.insert(k);
    nodes.push_back(c.n);
    const int id = static_cast<int>(nodes.size()) - 1;
    if (c.n.corner == -2) {
      out.found = true;
      out.length = out.lower_bound = c.n.g;
      if (want_path) polyline(id);
      return;
    }
    expand(id);
  }
  out.lower_bound = bound;  // every path of length <= bound was examined: none
}

}  // namespace

ExactLeg exact_shortest(const World& w, const std::vector<Corner>& corners, P from, P to, double rho, double bound,
                        std::uint64_t max_expansions, bool want_path) {
  ExactLeg out;
  if (disc_segment_ok(w, from, to, rho)) {  // the straight line is the shortest path
    out.found = true;
    out.length = out.lower_bound = dist(from, to);
    out.validations = 1;
    if (want_path) out.path = {from, to};
    return out;
  }
  Search s{w, corners, from, to, rho, bound, rho * (1 - kSlack), {}, {}, {}, {}, {}, {}};
  s.run(max_expansions, want_path);
  s.out.validations += 1;
  return s.out;
}

}  // namespace crp::scene_check
