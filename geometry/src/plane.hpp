// Internal: plain double-precision planar predicates used by the scene
// validator, the visibility graph and the grasp planner (paper Section 3.2),
// and the bridge between the public Point and Eigen's 2D vectors.
// Convention: "touching" is free, only proper interior overlap collides, with
// an absolute tolerance eps (the grown obstacles are conservative, so a robot
// touching one still clears the real object).
#pragma once
#include "cgal_ops.hpp"

#include <crp/geometry.hpp>

#include <Eigen/Geometry>

#include <cmath>

namespace crp::geo::pl {

inline Point operator+(Point a, Point b) { return {a.x + b.x, a.y + b.y}; }
inline Point operator-(Point a, Point b) { return {a.x - b.x, a.y - b.y}; }
inline Point operator*(double s, Point a) { return {s * a.x, s * a.y}; }
inline double dot(Point a, Point b) { return a.x * b.x + a.y * b.y; }
inline double cross(Point a, Point b) { return a.x * b.y - a.y * b.x; }
inline double norm(Point a) { return std::hypot(a.x, a.y); }
inline double dist(Point a, Point b) { return norm(a - b); }
// Eigen at the boundary of the plain public Point: 2D linear algebra
// (rotations, frames) goes through Eigen's fixed-size types.
inline Eigen::Vector2d vec(Point a) { return {a.x, a.y}; }
inline Point pt(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }
// Rotation by `rad` counter-clockwise. Eigen's product computes
// c*x + (-s)*y, bit-identical to the written-out c*x - s*y.
inline Point rotate(Point a, double rad) { return pt(Eigen::Rotation2Dd(rad) * vec(a)); }

struct Box {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  void add(Point p) {
    x0 = std::min(x0, p.x); y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x); y1 = std::max(y1, p.y);
  }
  bool overlaps(const Box& o, double eps) const {
    return x0 <= o.x1 + eps && o.x0 <= x1 + eps && y0 <= o.y1 + eps && o.y0 <= y1 + eps;
  }
  bool contains(Point p, double eps) const {
    return p.x >= x0 - eps && p.x <= x1 + eps && p.y >= y0 - eps && p.y <= y1 + eps;
  }
};
Box box_of(const Polygon& p);
Box box_of(Point a, Point b);

double dist_point_segment(Point p, Point a, Point b);
double dist_to_boundary(const Polygon& poly, Point p);
bool crossing_inside(const Polygon& poly, Point p);  // even-odd rule, boundary ambiguous
bool strictly_inside(const Polygon& poly, Point p, double eps);
bool strictly_outside(const Polygon& poly, Point p, double eps);
// Does segment p-q pass through the interior of poly (deeper than eps)?
bool segment_enters(const Polygon& poly, Point p, Point q, double eps);
// Does segment p-q leave the closed polygon poly (by more than eps)?
bool segment_leaves(const Polygon& poly, Point p, Point q, double eps);
// Do the interiors of a and b overlap?
bool interiors_overlap(const Polygon& a, const Polygon& b, double eps);
// Is a contained in the closed polygon b (b simple)?
bool polygon_inside(const Polygon& a, const Polygon& b, double eps);
// A point strictly inside a simple polygon.
Point interior_point(const Polygon& poly);
// Does segment a-b properly cross (or touch) segment c-d?
bool segments_intersect(Point a, Point b, Point c, Point d, double eps);
double path_length(const std::vector<Point>& path);

inline cg::Pts to_pts(const Polygon& p) {
  cg::Pts out;
  for (auto q : p) out.push_back({q.x, q.y});
  return out;
}
inline Polygon from_pts(const cg::Pts& p) {
  Polygon out;
  for (auto q : p) out.push_back({q[0], q[1]});
  return out;
}

}  // namespace crp::geo::pl
