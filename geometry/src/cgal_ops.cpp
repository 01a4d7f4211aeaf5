// The only CGAL translation unit of crp (paper Section 3.2: objects and
// obstacles grown by the robot radius into configuration-space obstacles).
// Minkowski sums use the exact-constructions kernel (Epeck), simplicity
// tests the exact-predicates kernel (Epick). Results come back as doubles.
#include "cgal_ops.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/minkowski_sum_2.h>

#include <cmath>
#include <exception>
#include <numbers>
#include <vector>

namespace crp::geo::cg {
namespace {

using KI = CGAL::Exact_predicates_inexact_constructions_kernel;
using KE = CGAL::Exact_predicates_exact_constructions_kernel;

// Vertices of the regular polygon circumscribing the disc of radius r, with
// edge normals at normal_angle + 2*pi*i/sides. A hair of extra radius keeps
// the later rounding to double on the conservative side.
std::vector<KE::Point_2> circumscribing(double r, int sides, double normal_angle) {
  const double pi = std::numbers::pi;
  const double R = r * (1.0 + 1e-9) / std::cos(pi / sides);
  std::vector<KE::Point_2> q;
  for (int i = 0; i < sides; ++i) {
    double t = normal_angle + (2.0 * i + 1.0) * pi / sides;
    q.emplace_back(R * std::cos(t), R * std::sin(t));
  }
  return q;
}

Pts drop_collinear(const Pts& in) {
  Pts out;
  const std::size_t n = in.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Pt& a = in[(i + n - 1) % n];
    const Pt& b = in[i];
    const Pt& c = in[(i + 1) % n];
    double cr = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
    double scale = std::hypot(b[0] - a[0], b[1] - a[1]) * std::hypot(c[0] - b[0], c[1] - b[1]);
    if (std::abs(cr) <= 1e-12 * scale) continue;
    out.push_back(b);
  }
  return out;
}

}  // namespace

bool is_simple(const Pts& p) {
  if (p.size() < 3) return false;
  std::vector<KI::Point_2> v;
  v.reserve(p.size());
  for (const auto& q : p) v.emplace_back(q[0], q[1]);
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = i + 1; j < v.size(); ++j)
      if (v[i] == v[j]) return false;
  return CGAL::is_simple_2(v.begin(), v.end(), KI());
}

Pts grow(const Pts& p, double r, int sides, double normal_angle) {
  CGAL::Polygon_2<KE> P, Q;
  for (const auto& q : p) P.push_back(KE::Point_2(q[0], q[1]));
  if (P.is_clockwise_oriented()) P.reverse_orientation();
  for (const auto& q : circumscribing(r, sides, normal_angle)) Q.push_back(q);
  auto sum = CGAL::minkowski_sum_2(P, Q);
  Pts out;
  for (auto it = sum.outer_boundary().vertices_begin(); it != sum.outer_boundary().vertices_end(); ++it)
    out.push_back({CGAL::to_double(it->x()), CGAL::to_double(it->y())});
  return drop_collinear(out);
}

Pts grow_segment(Pt a, Pt b, double r, int sides) {
  double ang = std::atan2(b[1] - a[1], b[0] - a[0]) + std::numbers::pi / 2;
  std::vector<KI::Point_2> pts, hull;
  for (const auto& q : circumscribing(r, sides, ang)) {
    double qx = CGAL::to_double(q.x()), qy = CGAL::to_double(q.y());
    pts.emplace_back(a[0] + qx, a[1] + qy);
    pts.emplace_back(b[0] + qx, b[1] + qy);
  }
  CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull));
  Pts out;
  for (const auto& h : hull) out.push_back({h.x(), h.y()});
  return drop_collinear(out);
}

// The static free space of the continuous base model (docs/scene.md, "Base
// models"): the room minus every grown static obstacle, as CGAL's exact
// polygon set.
std::vector<std::vector<Pts>> uncovered_parts(const Pts& room, const std::vector<Pts>& cover, bool& ok) {
  ok = true;
  std::vector<std::vector<Pts>> out;
  auto poly = [](const Pts& p) {
    CGAL::Polygon_2<KE> P;
    for (const auto& q : p) P.push_back(KE::Point_2(q[0], q[1]));
    if (P.is_clockwise_oriented()) P.reverse_orientation();
    return P;
  };
  auto pts = [](const CGAL::Polygon_2<KE>& P) {
    Pts r;
    for (auto it = P.vertices_begin(); it != P.vertices_end(); ++it)
      r.push_back({CGAL::to_double(it->x()), CGAL::to_double(it->y())});
    return r;
  };
  try {
    for (const Pts& c : cover)
      if (!is_simple(c)) throw std::invalid_argument("not simple");
    if (!is_simple(room)) throw std::invalid_argument("not simple");
    std::vector<CGAL::Polygon_2<KE>> cov;
    for (const Pts& c : cover) cov.push_back(poly(c));
    CGAL::Polygon_set_2<KE> covered;
    covered.join(cov.begin(), cov.end());
    CGAL::Polygon_set_2<KE> free_set(poly(room));
    free_set.difference(covered);
    std::vector<CGAL::Polygon_with_holes_2<KE>> parts;
    free_set.polygons_with_holes(std::back_inserter(parts));
    for (const auto& ph : parts) {
      std::vector<Pts> part{pts(ph.outer_boundary())};
      for (auto h = ph.holes_begin(); h != ph.holes_end(); ++h) part.push_back(pts(*h));
      out.push_back(std::move(part));
    }
  } catch (const std::exception&) {
    ok = false;
    out.clear();
  }
  return out;
}

}  // namespace crp::geo::cg
