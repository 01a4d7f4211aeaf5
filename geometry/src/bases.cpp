// Grasps and base poses (paper Section 3.2): which grasps the fingers can
// take without hitting the workspace, obstacles or the object itself, which
// objects they (or stacking) wait for, and where the base stands for each.
// Candidates are the uniform samples plus one per exact grasp window
// (docs/scene.md, "Exact grasp windows"), so whether an object can be
// grasped in a state never depends on `grasp_positions`.
#include "bases.hpp"

#include "internal.hpp"
#include "plane.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace crp::geo::detail {

using namespace pl;

namespace {

void merge_into(std::vector<int>& a, const std::vector<int>& b) {
  a.insert(a.end(), b.begin(), b.end());
  std::sort(a.begin(), a.end());
  a.erase(std::unique(a.begin(), a.end()), a.end());
}

// Objects stacked on top of object k (higher level, overlapping footprint).
std::vector<int> stacked_on(const Scene& s, int k, double eps) {
  std::vector<int> cover;
  const SceneObject& ok = s.objects[k];
  for (int j = 0; j < static_cast<int>(s.objects.size()); ++j)
    if (j != k && s.objects[j].level > ok.level && interiors_overlap(s.objects[j].shape, ok.shape, eps)) cover.push_back(j);
  return cover;
}

// Appends to `fb` the objects grasp `gr`'s fingers overlap (at k's level or
// above); false when static geometry or the object itself makes it unusable.
bool finger_blockers(const Scene& s, int k, const Grasp& gr, double eps, std::vector<int>& fb) {
  const SceneObject& ok = s.objects[k];
  const int n = static_cast<int>(s.objects.size());
  bool bad = false;
  for (const auto& f : gr.finger) {
    if (!polygon_inside(f, s.workspace, eps) || interiors_overlap(f, ok.shape, eps)) bad = true;
    for (const auto& o : s.obstacles)
      if (interiors_overlap(f, o, eps)) bad = true;
    for (int j = 0; j < n && !bad; ++j)
      if (j != k && s.objects[j].level >= ok.level && interiors_overlap(f, s.objects[j].shape, eps)) fb.push_back(j);
  }
  return !bad;
}

// The base poses of grasp gi of object k: both sides of the grasp axis, each
// base angle; a pose standing on k itself is dropped.
void add_circle_poses(const Scene& s, const CSpace& cs, const StaticReach& sr, VisGraph& vg, int k, int gi,
                      const Grasp& gr, const std::vector<int>& fb, std::vector<BaseCand>& out);

void add_poses(const Scene& s, const CSpace& cs, const StaticReach& sr, VisGraph& vg, int k, int gi, const Grasp& gr,
               const std::vector<int>& fb, std::vector<BaseCand>& out) {
  if (s.planner.continuous_base) return add_circle_poses(s, cs, sr, vg, k, gi, gr, fb, out);
  const double deg = std::acos(-1.0) / 180.0;
  for (int side : {1, -1})
    for (double ang : s.planner.base_angles) {
      Point dir = rotate(static_cast<double>(side) * gr.axis, ang * deg);
      Node nd;
      nd.kind = kBase;
      nd.p = gr.centre + s.gripper.reach * dir;
      int id = vg.add_node(cs, nd);
      if (id < 0) continue;
      if (std::binary_search(vg.nodes[id].blockers.begin(), vg.nodes[id].blockers.end(), k)) {
        vg.nodes.pop_back();  // the base would stand on the object itself
        continue;
      }
      BaseCand bc{id, gi, fb};
      merge_into(bc.blockers, vg.nodes[id].blockers);
      out.push_back(std::move(bc));
    }
}

// ---------------------------------------------------- exact windows ---
// docs/scene.md, "Exact grasp windows": along each pair span the fingers and
// every base pose translate linearly in u, so their blocker sets are constant
// between the parameters where a moving polygon touches a static one.

// Windows narrower than this (in units of the scene tolerance) are touching
// contacts, dropped: the predicates cannot tell them from a collision.
constexpr double kWindowEps = 100.0;

struct Ctx {
  const Scene& s;
  const CSpace& cs;
  int k;
  std::vector<int> cover;  // objects stacked on k
};

pl::Box swept_box(const Polygon& F, Point v, double lo, double hi) {
  pl::Box b;
  for (const Point& p : F) {
    b.add(p + lo * v);
    b.add(p + hi * v);
  }
  return b;
}

// Parameters u in (u0, u1) where a finger of the span starts or stops
// touching the room's boundary, an obstacle, k itself or an object at k's
// level or above.
void finger_events(const Ctx& c, const PairSpan& sp, const Grasp& ref, std::vector<double>& out) {
  const double lo = sp.u0 - sp.ref, hi = sp.u1 - sp.ref;
  std::vector<double> tau;
  for (int f = 0; f < 2; ++f) {
    const Point v = f == 0 ? sp.t : sp.v2;
    const pl::Box fb = swept_box(ref.finger[f], v, lo, hi);
    auto against = [&](const Polygon& Q) {
      if (fb.overlaps(box_of(Q), c.cs.eps)) translation_events(ref.finger[f], v, Q, lo, hi, tau);
    };
    against(c.s.workspace);
    for (const auto& o : c.s.obstacles) against(o);
    for (std::size_t j = 0; j < c.s.objects.size(); ++j)
      if (static_cast<int>(j) == c.k || c.s.objects[j].level >= c.s.objects[c.k].level) against(c.s.objects[j].shape);
  }
  for (double t : tau) out.push_back(sp.ref + t);
}

// Parameters where the base pose at `at_ref` (for u = ref), moving by vc per
// unit of u, crosses the room's boundary or a grown obstacle's.
void base_events(const Ctx& c, const PairSpan& sp, Point at_ref, Point vc, std::vector<double>& out) {
  const double lo = sp.u0 - sp.ref, hi = sp.u1 - sp.ref;
  const Polygon pt{at_ref};
  const pl::Box bb = swept_box(pt, vc, lo, hi);
  std::vector<double> tau;
  translation_events(pt, vc, c.cs.workspace, lo, hi, tau);
  for (const auto& co : c.cs.cobs)
    if (co.box.overlaps(bb, c.cs.eps)) translation_events(pt, vc, co.poly, lo, hi, tau);
  for (double t : tau) out.push_back(sp.ref + t);
}

// The grasp at u on span sp with its base in direction `dir` (relative to the
// grasp axis): its blocker set (cover, fingers, base disc), or none when
// static geometry or k itself makes it unusable.
std::optional<std::vector<int>> status_at(const Ctx& c, const PairSpan& sp, double u, Point dir, Grasp* out) {
  const SceneObject& ok = c.s.objects[c.k];
  std::size_t partner = 0;
  auto gr = grasp_at(ok.shape, c.s.gripper, sp.edge, u, c.s.planner.antipodal_tolerance, c.cs.eps, &partner);
  if (!gr || partner != sp.partner) return std::nullopt;
  std::vector<int> b = c.cover;
  if (!finger_blockers(c.s, c.k, *gr, c.cs.eps, b)) return std::nullopt;
  bool blocked = false;
  const std::vector<int> nb = c.cs.point_blockers(gr->centre + c.s.gripper.reach * dir, blocked);
  if (blocked || std::binary_search(nb.begin(), nb.end(), c.k)) return std::nullopt;
  merge_into(b, nb);
  if (out) *out = *gr;
  return b;
}

// A maximal stretch of a span on which one base direction's candidate has
// one blocker set; `safe` is the middle of its widest elementary interval.
struct Run {
  double u0 = 0.0, u1 = 0.0, safe = 0.0, widest = 0.0;
  std::vector<int> blockers;
  bool joins_next = false;  // the next run starts where this one ends (no unusable stretch between)
};

// Does run a need strictly more objects gone than run b?
bool needs_more(const Run& a, const Run& b) {
  return a.blockers.size() > b.blockers.size() &&
         std::includes(a.blockers.begin(), a.blockers.end(), b.blockers.begin(), b.blockers.end());
}

// Drops every run that needs strictly more than a run next to it: whenever
// it is clear, so is that neighbour, in the same clear interval. Chains end
// at a kept run (the inclusion is strict), so every clear interval of every
// state still holds a kept run, hence a candidate.
std::vector<Run> drop_dominated(std::vector<Run> runs) {
  std::vector<Run> kept;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const bool left = i > 0 && runs[i - 1].joins_next && needs_more(runs[i], runs[i - 1]);
    const bool right = i + 1 < runs.size() && runs[i].joins_next && needs_more(runs[i], runs[i + 1]);
    if (!left && !right) kept.push_back(runs[i]);
  }
  return kept;
}

// The runs between consecutive sorted cuts, by `status(x)` at each
// interval's middle (a blocker set, or none where nothing can be used):
// maximal stretches of one blocker set, dominated ones dropped.
template <class Status>
std::vector<Run> runs_between(const std::vector<double>& cuts, double weps, Status status) {
  std::vector<Run> runs;
  bool open = false;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double x0 = cuts[i], x1 = cuts[i + 1];
    if (x1 - x0 <= weps) continue;
    const double mid = 0.5 * (x0 + x1);
    auto st = status(mid);
    if (!st) {
      open = false;
      continue;
    }
    if (open && runs.back().blockers == *st) {
      runs.back().u1 = x1;
    } else {
      if (open) runs.back().joins_next = true;
      runs.push_back(Run{x0, x1, mid, 0.0, std::move(*st)});
      open = true;
    }
    if (x1 - x0 > runs.back().widest) runs.back().widest = x1 - x0, runs.back().safe = mid;
  }
  return drop_dominated(std::move(runs));
}

// The runs of span sp between the cuts, by `status(u)`.
template <class Status>
std::vector<Run> runs_by(const Ctx& c, const PairSpan& sp, std::vector<double> cuts, Status status) {
  cuts.push_back(sp.u0);
  cuts.push_back(sp.u1);
  std::sort(cuts.begin(), cuts.end());
  return runs_between(cuts, kWindowEps * c.cs.eps, status);
}

std::vector<Run> runs_of(const Ctx& c, const PairSpan& sp, Point dir, std::vector<double> cuts) {
  return runs_by(c, sp, std::move(cuts), [&](double u) { return status_at(c, sp, u, dir, nullptr); });
}

// ------------------------------------------------ continuous base model ---
// docs/scene.md, "Base models": with planner.base_model "continuous" the base
// may stand anywhere on the circle of radius `reach` around the grasp centre.
// The circle is cut where it crosses the room's boundary or the boundary of a
// grown polygon; between two cuts the set of grown polygons holding the base
// is constant, so one candidate per arc decides, exactly over the circle,
// whether the grasp can be used in a state. Costs are taken at a few points
// of each arc (the middle of its widest piece, near both ends, the grasp
// axis): upper bounds, as for grasp windows. Arcs outside the static free
// space reachable from an exit are unreachable in every state (monotonicity)
// and get no candidate.

// Angles in (-pi, pi] where the circle (c, R) meets an edge of Q.
void circle_cuts(Point c, double R, const Polygon& Q, std::vector<double>& out) {
  const std::size_t n = Q.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point a = Q[i] - c, d = Q[(i + 1) % n] - Q[i];
    const double A = dot(d, d), B = 2 * dot(a, d), C = dot(a, a) - R * R;
    const double disc = B * B - 4 * A * C;
    if (A <= 0 || disc < 0) continue;
    const double sq = std::sqrt(disc);
    for (double t : {(-B - sq) / (2 * A), (-B + sq) / (2 * A)})
      if (t >= 0 && t <= 1) {
        const Point p = a + t * d;
        out.push_back(std::atan2(p.y, p.x));
      }
  }
}

// Does the circle (c, R) miss box b (b inside the disc, or outside it, by more than eps)?
bool circle_misses(const pl::Box& b, Point c, double R, double eps) {
  const double nx = std::max({b.x0 - c.x, 0.0, c.x - b.x1}), ny = std::max({b.y0 - c.y, 0.0, c.y - b.y1});
  if (std::hypot(nx, ny) > R + eps) return true;
  const double fx = std::max(std::fabs(b.x0 - c.x), std::fabs(b.x1 - c.x));
  const double fy = std::max(std::fabs(b.y0 - c.y), std::fabs(b.y1 - c.y));
  return std::hypot(fx, fy) < R - eps;
}

// The arcs (in angle) of the circle (c, R) on which the base disc is clear of
// static geometry and of object k, one blocker set each; an arc that needs
// strictly more than a neighbour it joins is dropped (drop_dominated).
std::vector<Run> circle_arcs(const CSpace& cs, int k, Point c, double R) {
  std::vector<double> cuts;
  circle_cuts(c, R, cs.workspace, cuts);
  for (const CObs& co : cs.cobs)
    if (!circle_misses(co.box, c, R, cs.eps)) circle_cuts(c, R, co.poly, cuts);
  std::sort(cuts.begin(), cuts.end());
  const double pi = std::acos(-1.0);
  if (cuts.empty()) cuts.push_back(-pi);
  cuts.push_back(cuts.front() + 2 * pi);
  return runs_between(cuts, kWindowEps * cs.eps / R, [&](double mid) -> std::optional<std::vector<int>> {
    bool blocked = false;
    std::vector<int> b = cs.point_blockers(c + R * Point{std::cos(mid), std::sin(mid)}, blocked);
    if (blocked || std::binary_search(b.begin(), b.end(), k)) return std::nullopt;
    return b;
  });
}

bool in_part(const std::vector<Polygon>& part, Point p) {
  if (!pl::crossing_inside(part[0], p)) return false;
  for (std::size_t h = 1; h < part.size(); ++h)
    if (pl::crossing_inside(part[h], p)) return false;
  return true;
}

}  // namespace

StaticReach static_reach(const Scene& s, const CSpace& cs) {
  StaticReach sr;
  std::vector<cg::Pts> cover;
  for (const CObs& co : cs.cobs)
    if (co.owner < 0) cover.push_back(to_pts(co.poly));
  bool ok = false;
  const auto parts = cg::uncovered_parts(to_pts(s.workspace), cover, ok);
  if (!ok) return sr;  // no pruning: every arc keeps its candidates (still exact)
  // A part is reachable when it holds a point just inside an exit's opening.
  std::vector<Point> entries;
  for (const Exit& e : s.exits) {
    const Point d = e.b - e.a, m = e.mid();
    const Point nrm = (1.0 / norm(d)) * Point{-d.y, d.x};
    const double h = std::max(1e3 * cs.eps, 1e-3 * cs.radius);
    for (Point q : {m + h * nrm, m - h * nrm})
      if (pl::strictly_inside(s.workspace, q, cs.eps)) entries.push_back(q);
  }
  for (const auto& part : parts) {
    std::vector<Polygon> P;
    for (const cg::Pts& ring : part) P.push_back(from_pts(ring));
    bool reach = false;
    for (Point q : entries) reach = reach || in_part(P, q);
    if (!reach) continue;
    sr.boxes.push_back(box_of(P[0]));
    sr.parts.push_back(std::move(P));
  }
  sr.known = true;
  // A grown polygon can bound a face that holds a reachable base pose only
  // if it meets the reachable parts: a vertex inside one, or an edge across
  // a part's boundary.
  sr.relevant.assign(cs.cobs.size(), 0);
  for (std::size_t i = 0; i < cs.cobs.size(); ++i) {
    const Polygon& Q = cs.cobs[i].poly;
    bool rel = false;
    for (std::size_t v = 0; v < Q.size() && !rel; ++v) rel = sr.may_reach(Q[v]);
    for (std::size_t pi = 0; pi < sr.parts.size() && !rel; ++pi) {
      if (!cs.cobs[i].box.overlaps(sr.boxes[pi], cs.eps)) continue;
      for (const Polygon& ring : sr.parts[pi])
        for (std::size_t e = 0; e < Q.size() && !rel; ++e)
          for (std::size_t f = 0; f < ring.size() && !rel; ++f)
            rel = pl::segments_intersect(Q[e], Q[(e + 1) % Q.size()], ring[f], ring[(f + 1) % ring.size()], cs.eps);
    }
    sr.relevant[i] = rel ? 1 : 0;
  }
  return sr;
}

bool StaticReach::may_reach(Point p) const {
  if (!known) return true;
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (boxes[i].contains(p, 0.0) && in_part(parts[i], p)) return true;
  return false;
}

namespace {

// The base poses of grasp gi of object k in the continuous model: a few per
// arc of its circle, each with its exact blocker set.
void add_circle_poses(const Scene& s, const CSpace& cs, const StaticReach& sr, VisGraph& vg, int k, int gi,
                      const Grasp& gr, const std::vector<int>& fb, std::vector<BaseCand>& out) {
  const double R = s.gripper.reach;
  auto add_dir = [&](Point dir) {
    Node nd;
    nd.kind = kBase;
    nd.p = gr.centre + R * dir;
    if (!sr.may_reach(nd.p)) return;
    for (const BaseCand& bc : out)
      if (bc.grasp == gi && dist(vg.nodes[bc.node].p, nd.p) <= 1e-9 * R) return;
    const int id = vg.add_node(cs, nd);
    if (id < 0) return;
    if (std::binary_search(vg.nodes[id].blockers.begin(), vg.nodes[id].blockers.end(), k)) {
      vg.nodes.pop_back();
      return;
    }
    BaseCand bc{id, gi, fb};
    merge_into(bc.blockers, vg.nodes[id].blockers);
    out.push_back(std::move(bc));
  };
  auto at = [](double th) { return Point{std::cos(th), std::sin(th)}; };
  // The grasp axis first (both sides): the discrete model's [0] poses, bit
  // for bit, so the continuous model's costs never exceed the discrete ones.
  for (int side : {1, -1}) add_dir(static_cast<double>(side) * gr.axis);
  for (const Run& a : circle_arcs(cs, k, gr.centre, R)) {
    const double inset = std::min(0.05 * (a.u1 - a.u0), 1e-4);
    add_dir(at(a.safe));
    add_dir(at(a.u0 + inset));
    add_dir(at(a.u1 - inset));
  }
}

// Does some candidate of k already stand inside run `rn` (same blocker set,
// base on the run's open stretch of the base line)?
bool represented(const VisGraph& vg, const std::vector<BaseCand>& have, const Run& rn, Point at_ref, Point vc,
                 double ref, double scale) {
  const double v2 = dot(vc, vc);
  for (const BaseCand& bc : have) {
    if (bc.blockers != rn.blockers) continue;
    const Point p = vg.nodes[bc.node].p;
    const double u = ref + dot(p - at_ref, vc) / v2;
    if (u <= rn.u0 || u >= rn.u1) continue;
    if (dist(p, at_ref + (u - ref) * vc) <= 1e-6 * scale) return true;
  }
  return false;
}

// Adds one candidate per run of every span and base direction of object k
// that no existing candidate represents (after the uniform samples, so their
// grasp and node indices stay as they were).
// The grasp at u on span sp: the objects its fingers and stacking wait for,
// or none when static geometry or k itself makes it unusable.
std::optional<std::vector<int>> finger_status(const Ctx& c, const PairSpan& sp, double u, Grasp* out) {
  std::size_t partner = 0;
  auto gr = grasp_at(c.s.objects[c.k].shape, c.s.gripper, sp.edge, u, c.s.planner.antipodal_tolerance, c.cs.eps, &partner);
  if (!gr || partner != sp.partner) return std::nullopt;
  std::vector<int> b = c.cover;
  if (!finger_blockers(c.s, c.k, *gr, c.cs.eps, b)) return std::nullopt;
  if (out) *out = *gr;
  return b;
}

// Where two segments cross (or touch), if they do.
bool crossing(Point a, Point b, Point c, Point d, Point& x) {
  const Point e = b - a, f = d - c;
  const double den = cross(e, f);
  if (den == 0) return false;
  const double t = cross(c - a, f) / den, w = cross(c - a, e) / den;
  if (t < 0 || t > 1 || w < 0 || w > 1) return false;
  x = a + t * e;
  return true;
}

// The grasp parameters u in (u0, u1) of a finger run where the circle of
// radius R around the grasp centre c(u) = c_ref + (u - ref) vc changes the
// sequence of faces it crosses (docs/scene.md, "Base models"): where it passes
// through a vertex of a grown polygon, or through a crossing of two of them,
// and where it touches an edge's line within the edge. Between two of them
// every face the circles meet is met by each circle.
std::vector<double> circle_events(const CSpace& cs, const StaticReach& sr, const PairSpan& sp, const Point cref,
                                  Point vc, double R, double u0, double u1) {
  std::vector<double> ev;
  const double A = dot(vc, vc);
  if (!(A > 0)) return ev;
  auto through = [&](Point v) {
    const Point w = v - cref;
    const double B = -2 * dot(w, vc), C = dot(w, w) - R * R, disc = B * B - 4 * A * C;
    if (disc < 0) return;
    const double sq = std::sqrt(disc);
    for (double t : {(-B - sq) / (2 * A), (-B + sq) / (2 * A)})
      if (sp.ref + t > u0 && sp.ref + t < u1) ev.push_back(sp.ref + t);
  };
  pl::Box ring;
  ring.add(cref + (u0 - sp.ref) * vc);
  ring.add(cref + (u1 - sp.ref) * vc);
  ring.x0 -= R, ring.y0 -= R, ring.x1 += R, ring.y1 += R;
  std::vector<const CObs*> near;
  for (std::size_t i = 0; i < cs.cobs.size(); ++i)
    if (sr.relevant_cob(i) && cs.cobs[i].box.overlaps(ring, cs.eps)) near.push_back(&cs.cobs[i]);
  for (const CObs* co : near) {
    const Polygon& P = co->poly;
    for (std::size_t j = 0; j < P.size(); ++j) {
      const Point p = P[j], q = P[(j + 1) % P.size()], d = q - p;
      through(p);
      const double L = norm(d);
      if (!(L > 0)) continue;
      const Point nn{-d.y / L, d.x / L};
      const double s0 = dot(cref - p, nn), s1 = dot(vc, nn);
      if (s1 == 0) continue;
      for (double sg : {1.0, -1.0}) {
        const double u = sp.ref + (sg * R - s0) / s1;
        if (u <= u0 || u >= u1) continue;
        const double along = dot(cref + (u - sp.ref) * vc - sg * R * nn - p, d) / (L * L);
        if (along >= 0 && along <= 1) ev.push_back(u);
      }
    }
  }
  for (std::size_t i = 0; i < near.size(); ++i)
    for (std::size_t j = i + 1; j < near.size(); ++j) {
      if (!near[i]->box.overlaps(near[j]->box, cs.eps)) continue;
      const Polygon &P = near[i]->poly, &Q = near[j]->poly;
      for (std::size_t a = 0; a < P.size(); ++a)
        for (std::size_t b = 0; b < Q.size(); ++b) {
          Point x;
          if (crossing(P[a], P[(a + 1) % P.size()], Q[b], Q[(b + 1) % Q.size()], x)) through(x);
        }
    }
  std::sort(ev.begin(), ev.end());
  ev.erase(std::unique(ev.begin(), ev.end()), ev.end());
  return ev;
}

// The circle of grasp gr: a candidate on every arc whose face no candidate
// of k represents yet. Represented: a candidate with the same blocker set,
// joined to the arc's point by a segment that needs nothing more (so, in
// every state where either can be used, both can and they are connected).
void add_face_poses(const Scene& s, const CSpace& cs, const StaticReach& sr, VisGraph& vg, int k, Reach& r,
                    const Grasp& gr, const std::vector<int>& fb) {
  const double R = s.gripper.reach;
  int gi = -1;
  for (const Run& a : circle_arcs(cs, k, gr.centre, R)) {
    const Point p = gr.centre + R * Point{std::cos(a.safe), std::sin(a.safe)};
    if (!sr.may_reach(p)) continue;
    std::vector<int> all = fb;
    merge_into(all, a.blockers);
    bool known = false;
    for (const BaseCand& bc : r.bases[k]) {
      if (bc.blockers != all) continue;
      bool blocked = false;
      const std::vector<int> seg = cs.segment_blockers(vg.nodes[bc.node].p, p, blocked);
      if (!blocked && std::includes(all.begin(), all.end(), seg.begin(), seg.end())) {
        known = true;
        break;
      }
    }
    if (known) continue;
    Node nd;
    nd.kind = kBase;
    nd.p = p;
    const int id = vg.add_node(cs, nd);
    if (id < 0) continue;
    if (gi < 0) {
      r.grasps[k].push_back(gr);
      gi = static_cast<int>(r.grasps[k].size()) - 1;
    }
    BaseCand bc{id, gi, fb};
    merge_into(bc.blockers, vg.nodes[id].blockers);
    r.bases[k].push_back(std::move(bc));
  }
}

// Continuous base model: one more grasp per finger run of a span (its widest
// stretch's middle) unless a sampled grasp of k already lies in the run, with
// its circle's candidates (add_circle_poses); then one circle between every
// two events of the run (circle_events), whose new faces get a candidate
// each (add_face_poses): availability is exact over the run's (u, angle).
void add_circle_windows(const Ctx& c, const PairSpan& sp, const Grasp& ref, const std::vector<double>& fcuts,
                        const StaticReach& sr, VisGraph& vg, Reach& r) {
  const Point a = c.s.objects[c.k].shape[sp.edge];
  const std::size_t sampled = r.grasps[c.k].size();
  const Point vc = 0.5 * (sp.t + sp.v2);
  for (const Run& rn : runs_by(c, sp, fcuts, [&](double u) { return finger_status(c, sp, u, nullptr); })) {
    bool have = false;
    for (std::size_t gi = 0; gi < sampled && !have; ++gi) {
      const Point q = r.grasps[c.k][gi].contact[0] - a;
      const double u = dot(q, sp.t);
      have = std::fabs(cross(sp.t, q)) <= 1e-9 * (1.0 + norm(q)) && u > rn.u0 && u < rn.u1;
    }
    Grasp gr;
    auto st = have ? std::nullopt : finger_status(c, sp, rn.safe, &gr);
    if (st && *st == rn.blockers) {
      r.grasps[c.k].push_back(gr);
      add_circle_poses(c.s, c.cs, sr, vg, c.k, static_cast<int>(r.grasps[c.k].size()) - 1, gr, *st, r.bases[c.k]);
    }
    const std::vector<double> ev = circle_events(c.cs, sr, sp, ref.centre, vc, c.s.gripper.reach, rn.u0, rn.u1);
    std::vector<double> cut{rn.u0};
    cut.insert(cut.end(), ev.begin(), ev.end());
    cut.push_back(rn.u1);
    for (std::size_t i = 0; i + 1 < cut.size(); ++i) {
      if (cut[i + 1] - cut[i] <= kWindowEps * c.cs.eps) continue;
      Grasp g;
      auto fs = finger_status(c, sp, 0.5 * (cut[i] + cut[i + 1]), &g);
      if (fs && *fs == rn.blockers) add_face_poses(c.s, c.cs, sr, vg, c.k, r, g, *fs);
    }
  }
}

void add_windows(const Scene& s, const CSpace& cs, const StaticReach& sr, VisGraph& vg, int k, Reach& r) {
  const Ctx c{s, cs, k, stacked_on(s, k, cs.eps)};
  const double deg = std::acos(-1.0) / 180.0;
  const Polygon& P = s.objects[k].shape;
  for (const PairSpan& sp : pair_spans(P, s.gripper, s.planner.antipodal_tolerance, cs.eps)) {
    auto ref = grasp_at(P, s.gripper, sp.edge, sp.ref, s.planner.antipodal_tolerance, cs.eps, nullptr);
    if (!ref) continue;
    std::vector<double> fcuts;
    finger_events(c, sp, *ref, fcuts);
    // Continuous: the circles of the finger runs, and the windows of the
    // grasp axis as in the discrete model [0] (the continuous model's poses
    // include the discrete [0] model's).
    if (s.planner.continuous_base) add_circle_windows(c, sp, *ref, fcuts, sr, vg, r);
    const std::vector<double> angles = s.planner.continuous_base ? std::vector<double>{0.0} : s.planner.base_angles;
    const Point vc = 0.5 * (sp.t + sp.v2);
    for (int side : {1, -1})
      for (double ang : angles) {
        const Point dir = rotate(static_cast<double>(side) * ref->axis, ang * deg);
        const Point at_ref = ref->centre + s.gripper.reach * dir;
        std::vector<double> cuts = fcuts;
        base_events(c, sp, at_ref, vc, cuts);
        for (Run& rn : runs_of(c, sp, dir, std::move(cuts))) {
          if (represented(vg, r.bases[k], rn, at_ref, vc, sp.ref, sp.u1 - sp.u0 + s.gripper.reach)) continue;
          Grasp gr;
          double u = 0.5 * (rn.u0 + rn.u1);
          auto st = status_at(c, sp, u, dir, &gr);
          if (!st || *st != rn.blockers) st = status_at(c, sp, u = rn.safe, dir, &gr);
          if (!st || *st != rn.blockers) continue;  // cannot happen between events; keep the old set then
          Node nd;
          nd.kind = kBase;
          nd.p = gr.centre + s.gripper.reach * dir;
          const int id = vg.add_node(cs, nd);
          if (id < 0) continue;
          r.grasps[k].push_back(gr);
          r.bases[k].push_back(BaseCand{id, static_cast<int>(r.grasps[k].size()) - 1, std::move(*st)});
        }
      }
  }
}

}  // namespace

Reach build_bases(const Scene& s, const CSpace& cs, VisGraph& vg) {
  const int n = static_cast<int>(s.objects.size());
  const StaticReach sr = s.planner.continuous_base ? static_reach(s, cs) : StaticReach{};
  Reach r;
  r.grasps.resize(n);
  r.bases.resize(n);
  for (int k = 0; k < n; ++k) {
    r.grasps[k] = sample_grasps(s.objects[k].shape, s.gripper, s.planner.grasp_positions,
                                s.planner.antipodal_tolerance, cs.eps);
    const std::vector<int> cover = stacked_on(s, k, cs.eps);
    for (std::size_t gi = 0; gi < r.grasps[k].size(); ++gi) {
      std::vector<int> fb = cover;
      if (!finger_blockers(s, k, r.grasps[k][gi], cs.eps, fb)) continue;
      add_poses(s, cs, sr, vg, k, static_cast<int>(gi), r.grasps[k][gi], fb, r.bases[k]);
    }
  }
  for (int k = 0; k < n; ++k) add_windows(s, cs, sr, vg, k, r);
  return r;
}

}  // namespace crp::geo::detail
