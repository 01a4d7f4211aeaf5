// Grasp planning for a 2-finger gripper closing on an object's top face
// (paper Section 3.2, "Grasp planning": sample normals of the top face for
// antipodal pairs). Works for non-convex (Tetris-like) outlines: the partner
// contact is the first boundary point hit by the inward normal ray. Besides
// the uniform samples, this file gives the exact structure the window pass
// of bases.cpp needs (docs/scene.md, "Exact grasp windows"): the stretches
// of each edge with one antipodal partner, and the parameters at which a
// translating polygon starts or stops touching another.
#include "internal.hpp"
#include "plane.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace crp::geo::detail {

using namespace pl;

namespace {

// First hit of the ray c1 + s * nin (s > eps) on P's edges other than i:
// the edge index (n when none) and s.
std::size_t first_hit(const Polygon& P, std::size_t i, Point c1, Point nin, double eps, double& best) {
  const std::size_t n = P.size();
  best = 1e300;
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
  return hit;
}

}  // namespace

std::optional<Grasp> grasp_at(const Polygon& P, const Gripper& g, std::size_t i, double u, double tolerance_deg,
                              double eps, std::size_t* partner) {
  const std::size_t n = P.size();
  const double cos_tol = std::cos(tolerance_deg * std::numbers::pi / 180.0);
  Point a = P[i], b = P[(i + 1) % n];
  double len = dist(a, b);
  if (len <= eps) return std::nullopt;
  // The contact frame stays written out, not Eigen: normalized() divides
  // by sqrt(x^2 + y^2) where this divides by hypot (other bits, and the
  // shipped plans' grasps would move), and a quarter-turn Rotation2D is not
  // exact (cos(pi/2) != 0) where the swap below is.
  Point t = (1.0 / len) * (b - a);
  Point nin{-t.y, t.x};  // inward normal of a CCW polygon
  Point c1 = a + u * t;
  double best;
  const std::size_t hit = first_hit(P, i, c1, nin, eps, best);
  if (hit == n || best > g.max_opening) return std::nullopt;
  Point pu = P[hit], pv = P[(hit + 1) % n];
  Point c2 = c1 + best * nin;
  if (dist(c2, pu) <= 1e-6 * len || dist(c2, pv) <= 1e-6 * len) return std::nullopt;  // at a corner: no normal
  Point t2 = (1.0 / dist(pu, pv)) * (pv - pu);
  Point n2{-t2.y, t2.x};
  if (dot(n2, nin) > -cos_tol) return std::nullopt;  // not antipodal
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
  if (partner) *partner = hit;
  return gr;
}

std::vector<Grasp> sample_grasps(const Polygon& P, const Gripper& g, int positions, double tolerance_deg,
                                 double eps) {
  std::vector<Grasp> out;
  const std::size_t n = P.size();
  for (std::size_t i = 0; i < n; ++i) {
    double len = dist(P[i], P[(i + 1) % n]);
    if (len <= eps) continue;
    for (int j = 1; j <= positions; ++j) {
      auto gr = grasp_at(P, g, i, len * j / (positions + 1.0), tolerance_deg, eps, nullptr);
      if (!gr) continue;
      bool dup = false;
      for (const auto& o : out)
        if (dist(o.centre, gr->centre) <= 1e-3 * len && std::abs(cross(o.axis, gr->axis)) < 1e-2) dup = true;
      if (!dup) out.push_back(*gr);
    }
  }
  return out;
}

namespace {

// Parameters in (0, len) of edge i where the grasp's partner edge can change:
// the projections of P's vertices (the inward ray passes a vertex) and, per
// other edge, where its distance across reaches max_opening.
std::vector<double> partner_breaks(const Polygon& P, const Gripper& g, std::size_t i, double len, double eps) {
  const std::size_t n = P.size();
  const Point a = P[i];
  const Point t = (1.0 / len) * (P[(i + 1) % n] - a);
  const Point nin{-t.y, t.x};
  std::vector<double> br{0.0, len};
  auto keep = [&](double u) {
    if (u > eps && u < len - eps) br.push_back(u);
  };
  for (std::size_t v = 0; v < n; ++v) keep(dot(P[v] - a, t));
  for (std::size_t e = 0; e < n; ++e) {
    const Point d = P[(e + 1) % n] - P[e];
    const double den = cross(nin, d), ct = cross(t, d);
    if (e == i || std::abs(den) < 1e-15 * norm(d) || std::abs(ct) < 1e-15 * norm(d)) continue;
    keep((cross(P[e] - a, d) - g.max_opening * den) / ct);  // s(u) = max_opening
  }
  std::sort(br.begin(), br.end());
  return br;
}

}  // namespace

std::vector<PairSpan> pair_spans(const Polygon& P, const Gripper& g, double tolerance_deg, double eps) {
  std::vector<PairSpan> out;
  const std::size_t n = P.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double len = dist(P[i], P[(i + 1) % n]);
    if (len <= eps) continue;
    const std::vector<double> br = partner_breaks(P, g, i, len, eps);
    for (std::size_t b = 0; b + 1 < br.size(); ++b) {
      if (br[b + 1] - br[b] <= eps) continue;
      std::size_t partner = n;
      if (!grasp_at(P, g, i, 0.5 * (br[b] + br[b + 1]), tolerance_deg, eps, &partner)) continue;
      if (!out.empty() && out.back().edge == i && out.back().partner == partner && out.back().u1 == br[b]) {
        out.back().u1 = br[b + 1];
        continue;
      }
      PairSpan sp;
      sp.edge = i;
      sp.partner = partner;
      sp.u0 = br[b];
      sp.u1 = br[b + 1];
      sp.ref = 0.5 * (br[b] + br[b + 1]);
      sp.t = (1.0 / len) * (P[(i + 1) % n] - P[i]);
      const Point nin{-sp.t.y, sp.t.x}, d = P[(partner + 1) % n] - P[partner];
      sp.v2 = sp.t - (cross(sp.t, d) / cross(nin, d)) * nin;  // d c2 / du: c2 slides along the partner edge
      out.push_back(sp);
    }
  }
  return out;
}

void translation_events(const Polygon& F, Point v, const Polygon& Q, double lo, double hi, std::vector<double>& out) {
  const double slack = 1e-6;  // extra events only refine the partition
  auto vertex_edges = [&](const Polygon& A, const Polygon& B, double sign) {
    const std::size_t nb = B.size();
    if (nb < 2) return;
    for (const Point& f : A)
      for (std::size_t e = 0; e < nb; ++e) {
        const Point qa = B[e], ed = B[(e + 1) % nb] - qa;
        const double den = cross(sign * v, ed), l2 = dot(ed, ed);
        if (std::abs(den) <= 1e-15 * norm(v) * std::sqrt(l2)) continue;  // moving along the edge
        const double tau = cross(qa - f, ed) / den;                        // f + tau * sign * v on its line
        const double w = dot(f + (tau * sign) * v - qa, ed) / l2;
        if (tau > lo && tau < hi && w >= -slack && w <= 1 + slack) out.push_back(tau);
      }
  };
  vertex_edges(F, Q, 1.0);   // a vertex of the moving F meets an edge of Q
  vertex_edges(Q, F, -1.0);  // a vertex of Q meets an edge of F (Q moves by -v relative to F)
}

}  // namespace crp::geo::detail
