// Plain-double planar primitives of the scene replay checker (see
// scene_geom.hpp). No CGAL and nothing from geometry/: the checker must not
// share code with the visibility-graph planner it verifies
// (docs/replay-checker.md).
#include "scene_geom.hpp"

#include <algorithm>
#include <cmath>

namespace crp::scene_check::gm {

double dot(P a, P b) { return a.x * b.x + a.y * b.y; }
double cross(P a, P b) { return a.x * b.y - a.y * b.x; }
double norm(P a) { return std::hypot(a.x, a.y); }
double dist(P a, P b) { return norm(a - b); }
P rotate(P a, double t) {
  double c = std::cos(t), s = std::sin(t);
  return {c * a.x - s * a.y, s * a.x + c * a.y};
}

// In coordinates local to the first vertex: the shoelace sum in absolute
// coordinates cancels catastrophically far from the origin (a 26 x 14
// finger at x = -2.1e8 came out 364.002, 5e-6 off; the gadget scenes of
// larger formulas are that wide, docs/replay-checker.md).
double signed_area(const Poly& p) {
  if (p.empty()) return 0.0;
  double s = 0;
  for (std::size_t i = 1, n = p.size(); i + 1 < n; ++i) s += cross(p[i] - p[0], p[i + 1] - p[0]);
  return 0.5 * s;
}

Poly ccw(Poly p) {
  if (signed_area(p) < 0) std::reverse(p.begin(), p.end());
  return p;
}

double dist_point_segment(P p, P a, P b) {
  P d = b - a;
  double L2 = dot(d, d);
  if (L2 <= 0) return dist(p, a);
  double t = std::clamp(dot(p - a, d) / L2, 0.0, 1.0);
  return dist(p, a + t * d);
}

double dist_segment_segment(P a, P b, P c, P d) {
  double o1 = cross(b - a, c - a), o2 = cross(b - a, d - a);
  double o3 = cross(d - c, a - c), o4 = cross(d - c, b - c);
  if (((o1 < 0 && o2 > 0) || (o1 > 0 && o2 < 0)) && ((o3 < 0 && o4 > 0) || (o3 > 0 && o4 < 0))) return 0.0;
  return std::min({dist_point_segment(a, c, d), dist_point_segment(b, c, d), dist_point_segment(c, a, b),
                   dist_point_segment(d, a, b)});
}

bool segments_intersect(P a, P b, P c, P d, double eps) { return dist_segment_segment(a, b, c, d) <= eps; }

double dist_point_boundary(P p, const Poly& poly) {
  double best = INFINITY;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) best = std::min(best, dist_point_segment(p, poly[i], poly[(i + 1) % n]));
  return best;
}

bool point_in_polygon(P p, const Poly& poly) {
  bool in = false;
  for (std::size_t i = 0, n = poly.size(), j = n - 1; i < n; j = i++) {
    const P& a = poly[i];
    const P& b = poly[j];
    if ((a.y > p.y) != (b.y > p.y)) {
      double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x) in = !in;
    }
  }
  return in;
}

double dist_segment_polygon(P a, P b, const Poly& poly) {
  if (point_in_polygon(a, poly) || point_in_polygon(b, poly)) return 0.0;
  double best = INFINITY;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i)
    best = std::min(best, dist_segment_segment(a, b, poly[i], poly[(i + 1) % n]));
  return best;
}

bool polygons_intersect(const Poly& A, const Poly& B, double eps) {
  for (std::size_t i = 0; i < A.size(); ++i)
    for (std::size_t j = 0; j < B.size(); ++j)
      if (segments_intersect(A[i], A[(i + 1) % A.size()], B[j], B[(j + 1) % B.size()], eps)) return true;
  return (!A.empty() && point_in_polygon(A[0], B)) || (!B.empty() && point_in_polygon(B[0], A));
}

namespace {

// Sutherland-Hodgman: clip polygon `subject` by the convex CCW polygon `clip`.
Poly clip_convex(Poly subject, const Poly& clip) {
  for (std::size_t i = 0, n = clip.size(); i < n && !subject.empty(); ++i) {
    P a = clip[i], b = clip[(i + 1) % n];
    Poly out;
    for (std::size_t k = 0, m = subject.size(); k < m; ++k) {
      P p = subject[k], q = subject[(k + 1) % m];
      double sp = cross(b - a, p - a), sq = cross(b - a, q - a);
      if (sp >= 0) out.push_back(p);
      if ((sp >= 0) != (sq >= 0)) {
        double t = sp / (sp - sq);
        out.push_back(p + t * (q - p));
      }
    }
    subject = std::move(out);
  }
  return subject;
}

bool in_triangle_closed(P p, P a, P b, P c) {
  return cross(b - a, p - a) >= 0 && cross(c - b, p - b) >= 0 && cross(a - c, p - c) >= 0;
}

}  // namespace

std::vector<Poly> triangulate(const Poly& poly) {
  Poly p = ccw(poly);
  std::vector<std::size_t> idx(p.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::vector<Poly> tris;
  std::size_t guard = 0;
  while (idx.size() > 3 && guard < 4 * p.size() * p.size() + 16) {
    ++guard;
    bool clipped = false;
    const std::size_t m = idx.size();
    for (std::size_t k = 0; k < m && !clipped; ++k) {
      P a = p[idx[(k + m - 1) % m]], b = p[idx[k]], c = p[idx[(k + 1) % m]];
      double cr = cross(b - a, c - b);
      if (cr < 0) continue;  // reflex
      bool ear = true;
      if (cr > 0)
        for (std::size_t j = 0; j < m && ear; ++j) {
          if (j == k || j == (k + m - 1) % m || j == (k + 1) % m) continue;
          P q = p[idx[j]];
          if ((q.x == a.x && q.y == a.y) || (q.x == b.x && q.y == b.y) || (q.x == c.x && q.y == c.y)) continue;
          if (in_triangle_closed(q, a, b, c)) ear = false;
        }
      if (!ear) continue;
      if (cr > 0) tris.push_back({a, b, c});  // collinear vertices are dropped without a triangle
      idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
    }
    if (!clipped) break;  // not simple: give up on the rest (caller validated simplicity)
  }
  if (idx.size() == 3) {
    Poly t{p[idx[0]], p[idx[1]], p[idx[2]]};
    if (signed_area(t) > 0) tris.push_back(t);
  }
  return tris;
}

double overlap_area(const Poly& A0, const Poly& B0) {
  if (A0.empty() || B0.empty()) return 0.0;
  // Disjoint boxes overlap in nothing; otherwise both polygons in
  // coordinates local to A's first vertex (exact differences for nearby
  // points), so that clipping far from the origin keeps its precision.
  double ax0 = INFINITY, ay0 = INFINITY, ax1 = -INFINITY, ay1 = -INFINITY, bx0 = INFINITY, by0 = INFINITY,
         bx1 = -INFINITY, by1 = -INFINITY;
  for (P q : A0) ax0 = std::min(ax0, q.x), ay0 = std::min(ay0, q.y), ax1 = std::max(ax1, q.x), ay1 = std::max(ay1, q.y);
  for (P q : B0) bx0 = std::min(bx0, q.x), by0 = std::min(by0, q.y), bx1 = std::max(bx1, q.x), by1 = std::max(by1, q.y);
  if (ax1 < bx0 || bx1 < ax0 || ay1 < by0 || by1 < ay0) return 0.0;
  const P o = A0[0];
  Poly A, B;
  for (P q : A0) A.push_back(q - o);
  for (P q : B0) B.push_back(q - o);
  auto ta = triangulate(A), tb = triangulate(B);
  double s = 0;
  for (const auto& x : ta)
    for (const auto& y : tb) {
      Poly c = clip_convex(x, y);
      if (c.size() >= 3) s += std::abs(signed_area(c));
    }
  return s;
}

Poly convex_hull(std::vector<P> pts) {
  std::sort(pts.begin(), pts.end(), [](P a, P b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (pts.size() < 3) return pts;
  Poly h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 1] - h[k - 2], pts[i] - h[k - 2]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 1] - h[k - 2], pts[i] - h[k - 2]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h;
}

bool polygon_inside(const Poly& A, const Poly& B, double eps) {
  for (const P& v : A)
    if (!point_in_polygon(v, B) && dist_point_boundary(v, B) > eps) return false;
  double a = std::abs(signed_area(A));
  return a - overlap_area(A, B) <= 1e-9 * a + eps * eps;
}

}  // namespace crp::scene_check::gm
