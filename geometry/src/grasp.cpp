// Grasp sampling for a 2-finger gripper closing on an object's top face
// (paper Section 3.2, "Grasp planning": sample normals of the top face for
// antipodal pairs). Works for non-convex (Tetris-like) outlines: the partner
// contact is the first boundary point hit by the inward normal ray.
#include "internal.hpp"
#include "plane.hpp"

#include <cmath>
#include <numbers>

namespace crp::geo::detail {

using namespace pl;

std::vector<Grasp> sample_grasps(const Polygon& P, const Gripper& g, int positions, double tolerance_deg,
                                 double eps) {
  std::vector<Grasp> out;
  const std::size_t n = P.size();
  const double cos_tol = std::cos(tolerance_deg * std::numbers::pi / 180.0);
  for (std::size_t i = 0; i < n; ++i) {
    Point a = P[i], b = P[(i + 1) % n];
    double len = dist(a, b);
    if (len <= eps) continue;
    // The contact frame stays written out, not Eigen: normalized() divides
    // by sqrt(x^2 + y^2) where this divides by hypot (other bits, and the
    // shipped plans' grasps would move), and a quarter-turn Rotation2D is not
    // exact (cos(pi/2) != 0) where the swap below is.
    Point t = (1.0 / len) * (b - a);
    Point nin{-t.y, t.x};  // inward normal of a CCW polygon
    for (int j = 1; j <= positions; ++j) {
      Point c1 = a + (len * j / (positions + 1.0)) * t;
      // First hit of the ray c1 + s * nin, s > eps.
      double best = 1e300;
      std::size_t hit = n;
      for (std::size_t e = 0; e < n; ++e) {
        if (e == i) continue;
        Point u = P[e], v = P[(e + 1) % n];
        Point d = v - u;
        double den = cross(nin, d);
        if (std::abs(den) < 1e-15 * norm(d)) continue;
        double s = cross(u - c1, d) / den;
        double w = cross(u - c1, nin) / den;
        if (s > eps && w >= 0 && w <= 1 && s < best) {
          best = s;
          hit = e;
        }
      }
      if (hit == n || best > g.max_opening) continue;
      Point u = P[hit], v = P[(hit + 1) % n];
      Point c2 = c1 + best * nin;
      if (dist(c2, u) <= 1e-6 * len || dist(c2, v) <= 1e-6 * len) continue;  // at a corner: no normal
      Point t2 = (1.0 / dist(u, v)) * (v - u);
      Point n2{-t2.y, t2.x};
      if (dot(n2, nin) > -cos_tol) continue;  // not antipodal
      Grasp gr;
      gr.contact[0] = c1;
      gr.contact[1] = c2;
      gr.centre = 0.5 * (c1 + c2);
      gr.axis = nin;
      // Each finger lies flat against its own contact edge, just outside it
      // (the two edges may be a little off parallel, within the tolerance).
      const double deg = 180.0 / std::numbers::pi;
      gr.finger[0] = rectangle(c1 - (0.5 * g.finger_depth) * nin, g.finger_width, g.finger_depth, std::atan2(t.y, t.x) * deg);
      gr.finger[1] = rectangle(c2 - (0.5 * g.finger_depth) * n2, g.finger_width, g.finger_depth, std::atan2(t2.y, t2.x) * deg);
      bool dup = false;
      for (const auto& o : out)
        if (dist(o.centre, gr.centre) <= 1e-3 * len && std::abs(cross(o.axis, gr.axis)) < 1e-2) dup = true;
      if (!dup) out.push_back(gr);
    }
  }
  return out;
}

}  // namespace crp::geo::detail
