// Planar predicates in double precision (see plane.hpp). Segment/polygon
// tests split the segment at every boundary contact and classify the middle
// of each piece, which is robust for non-convex polygons and grazing contacts.
#include "plane.hpp"

#include <algorithm>
#include <vector>

namespace crp::geo::pl {

Box box_of(const Polygon& p) {
  Box b;
  for (const auto& q : p) b.add(q);
  return b;
}
Box box_of(Point a, Point b) {
  Box x;
  x.add(a);
  x.add(b);
  return x;
}

double dist_point_segment(Point p, Point a, Point b) {
  Point d = b - a;
  double l2 = dot(d, d);
  double t = l2 > 0 ? std::clamp(dot(p - a, d) / l2, 0.0, 1.0) : 0.0;
  return dist(p, a + t * d);
}

double dist_to_boundary(const Polygon& poly, Point p) {
  double best = 1e300;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) best = std::min(best, dist_point_segment(p, poly[i], poly[(i + 1) % n]));
  return best;
}

bool crossing_inside(const Polygon& poly, Point p) {
  bool in = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point& a = poly[i];
    const Point& b = poly[j];
    if ((a.y > p.y) != (b.y > p.y)) {
      double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x) in = !in;
    }
  }
  return in;
}

bool strictly_inside(const Polygon& poly, Point p, double eps) {
  return crossing_inside(poly, p) && dist_to_boundary(poly, p) > eps;
}
bool strictly_outside(const Polygon& poly, Point p, double eps) {
  return !crossing_inside(poly, p) && dist_to_boundary(poly, p) > eps;
}

namespace {
// Parameters t in [0,1] where p + t (q - p) meets the boundary of poly.
void contacts(const Polygon& poly, Point p, Point q, double eps, std::vector<double>& ts) {
  ts.clear();
  ts.push_back(0.0);
  ts.push_back(1.0);
  Point d = q - p;
  double len = norm(d);
  if (len <= 0) return;
  const std::size_t n = poly.size();
  auto proj = [&](Point x) {
    // A vertex whose distance to the segment's line, |cross| / len, exceeds
    // 2 eps is farther than eps from the segment: skip the exact distance
    // (this is the hot path of the visibility graph's build).
    if (std::abs(cross(d, x - p)) > 2 * eps * len) return;
    if (dist_point_segment(x, p, q) <= eps) ts.push_back(std::clamp(dot(x - p, d) / (len * len), 0.0, 1.0));
  };
  for (std::size_t i = 0; i < n; ++i) {
    Point a = poly[i], b = poly[(i + 1) % n];
    proj(a);
    Point e = b - a;
    double den = cross(d, e);
    // |den| > 1e-15 len |e|, with |e| computed only when its bounds
    // max(|e.x|, |e.y|) <= |e| <= |e.x| + |e.y| do not already decide it.
    const double ax = std::abs(e.x), ay = std::abs(e.y), lim = 1e-15 * len;
    const bool crosses = std::abs(den) > lim * (ax + ay) ||
                         (std::abs(den) > lim * std::max(ax, ay) && std::abs(den) > lim * norm(e));
    if (crosses) {
      double t = cross(a - p, e) / den;
      double u = cross(a - p, d) / den;
      if (t >= 0 && t <= 1 && u >= 0 && u <= 1) ts.push_back(t);
    }
  }
  std::sort(ts.begin(), ts.end());
}
}  // namespace

bool segment_enters(const Polygon& poly, Point p, Point q, double eps) {
  std::vector<double> ts;
  contacts(poly, p, q, eps, ts);
  Point d = q - p;
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    if ((ts[i + 1] - ts[i]) * norm(d) <= eps) continue;
    if (strictly_inside(poly, p + (0.5 * (ts[i] + ts[i + 1])) * d, eps)) return true;
  }
  return false;
}

bool segment_leaves(const Polygon& poly, Point p, Point q, double eps) {
  std::vector<double> ts;
  contacts(poly, p, q, eps, ts);
  Point d = q - p;
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    if ((ts[i + 1] - ts[i]) * norm(d) <= eps) continue;
    if (strictly_outside(poly, p + (0.5 * (ts[i] + ts[i + 1])) * d, eps)) return true;
  }
  return false;
}

Point interior_point(const Polygon& poly) {
  const std::size_t n = poly.size();
  double scale = 0;
  for (std::size_t i = 0; i < n; ++i) scale = std::max(scale, dist(poly[i], poly[(i + 1) % n]));
  double sign = polygon_area(poly) >= 0 ? 1.0 : -1.0;
  for (double step = 1e-2; step > 1e-9; step *= 0.1)
    for (std::size_t i = 0; i < n; ++i) {
      Point a = poly[i], b = poly[(i + 1) % n];
      Point m = 0.5 * (a + b);
      Point t = b - a;
      double l = norm(t);
      if (l <= 0) continue;
      Point inward{-t.y / l * sign, t.x / l * sign};
      Point c = m + (step * scale) * inward;
      if (strictly_inside(poly, c, 1e-12 * scale)) return c;
    }
  return poly[0];
}

bool interiors_overlap(const Polygon& a, const Polygon& b, double eps) {
  if (!box_of(a).overlaps(box_of(b), -eps)) return false;
  const std::size_t na = a.size(), nb = b.size();
  for (std::size_t i = 0; i < na; ++i)
    if (segment_enters(b, a[i], a[(i + 1) % na], eps)) return true;
  for (std::size_t i = 0; i < nb; ++i)
    if (segment_enters(a, b[i], b[(i + 1) % nb], eps)) return true;
  // No edge enters the other polygon: either disjoint, or one inside the other
  // with boundaries on each other's boundary (e.g. identical polygons).
  if (strictly_inside(b, interior_point(a), eps)) return true;
  if (strictly_inside(a, interior_point(b), eps)) return true;
  return false;
}

bool polygon_inside(const Polygon& a, const Polygon& b, double eps) {
  const std::size_t na = a.size();
  for (std::size_t i = 0; i < na; ++i)
    if (segment_leaves(b, a[i], a[(i + 1) % na], eps)) return false;
  return true;
}

bool segments_intersect(Point a, Point b, Point c, Point d, double eps) {
  if (!box_of(a, b).overlaps(box_of(c, d), eps)) return false;
  if (dist_point_segment(a, c, d) <= eps || dist_point_segment(b, c, d) <= eps ||
      dist_point_segment(c, a, b) <= eps || dist_point_segment(d, a, b) <= eps)
    return true;
  double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

double path_length(const std::vector<Point>& path) {
  double s = 0;
  for (std::size_t i = 1; i < path.size(); ++i) s += dist(path[i - 1], path[i]);
  return s;
}

}  // namespace crp::geo::pl
