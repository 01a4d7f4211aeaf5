// Plain-double planar primitives for the scene replay checker (verify/):
// point-in-polygon, segment distances, polygon overlap, convex hull. Written
// independently of geometry/ (which uses CGAL) so that the checker shares no
// code with the pipeline it checks (docs/replay-checker.md).
// Points stay a plain struct, not Eigen vectors: the only linear algebra is
// one 2x2 rotation (rotate, used for the rectangle and piece poses), lengths
// are std::hypot (Eigen's norm() rounds differently), and wrapping the
// few pose formulas in Eigen types would add conversions, not clarity.
#pragma once

#include <vector>

namespace crp::scene_check::gm {

struct P {
  double x = 0.0;
  double y = 0.0;
};
using Poly = std::vector<P>;

inline P operator+(P a, P b) { return {a.x + b.x, a.y + b.y}; }
inline P operator-(P a, P b) { return {a.x - b.x, a.y - b.y}; }
inline P operator*(double s, P a) { return {s * a.x, s * a.y}; }
double dot(P a, P b);
double cross(P a, P b);
double norm(P a);
double dist(P a, P b);
P rotate(P a, double radians);

double signed_area(const Poly& p);  // > 0 for counter-clockwise
Poly ccw(Poly p);                   // the same polygon, counter-clockwise

double dist_point_segment(P p, P a, P b);
// Euclidean distance between two closed segments (0 when they meet).
double dist_segment_segment(P a, P b, P c, P d);
// Proper or touching intersection of two closed segments, with tolerance eps.
bool segments_intersect(P a, P b, P c, P d, double eps);
// Distance from p to the polygon's boundary.
double dist_point_boundary(P p, const Poly& poly);
// Even-odd point-in-polygon (the boundary may go either way; use
// dist_point_boundary to decide points near it).
bool point_in_polygon(P p, const Poly& poly);
// Distance from a closed segment to a polygon region (0 when they meet or the
// segment lies inside).
double dist_segment_polygon(P a, P b, const Poly& poly);
// Do two polygon regions share a point (closed sets, with tolerance eps)?
bool polygons_intersect(const Poly& A, const Poly& B, double eps);
// Area of the intersection of two simple polygons (any shape: both are
// triangulated by ear clipping and triangle pairs are clipped).
double overlap_area(const Poly& A, const Poly& B);
// Ear-clipping triangulation of a simple polygon (any orientation).
std::vector<Poly> triangulate(const Poly& p);
// Convex hull (Andrew's monotone chain), counter-clockwise, no collinear points.
Poly convex_hull(std::vector<P> pts);
// Is polygon A inside polygon B (closed, with tolerance eps)?
bool polygon_inside(const Poly& A, const Poly& B, double eps);

}  // namespace crp::scene_check::gm
