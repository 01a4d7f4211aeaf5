// The grown obstacles of the disc robot (paper Section 3.2): objects and
// static obstacles grown by the planning radius through CGAL (cgal_ops.cpp),
// the workspace walls grown as segments with the exits left open.
#include "cspace.hpp"

#include "cgal_ops.hpp"

#include <algorithm>
#include <cmath>

namespace crp::geo::detail {

using namespace pl;

namespace {

void sort_unique(std::vector<int>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

void add_cobs(CSpace& cs, Polygon p, int owner) {
  if (polygon_area(p) < 0) std::reverse(p.begin(), p.end());
  cs.cobs.push_back(CObs{p, box_of(p), owner});
}

// Direction (rad) of the outward normal of p's longest edge: the disc
// polygon is turned to match it, so long straight sides grow exactly.
double longest_normal(const Polygon& p) {
  double best = -1, ang = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    Point d = p[(i + 1) % p.size()] - p[i];
    if (norm(d) > best) {
      best = norm(d);
      ang = std::atan2(-d.x, d.y);  // outward normal (d.y, -d.x) of a CCW edge
    }
  }
  return ang;
}

void add_grown(CSpace& cs, const Polygon& p, int owner, int sides) {
  add_cobs(cs, from_pts(cg::grow(to_pts(p), cs.radius, sides, longest_normal(p))), owner);
}

// Wall pieces of workspace edge i: the edge minus the exits on it.
void add_walls_of_edge(CSpace& cs, const Scene& s, std::size_t i, int sides) {
  const std::size_t nw = s.workspace.size();
  Point u = s.workspace[i], v = s.workspace[(i + 1) % nw];
  double L = dist(u, v);
  std::vector<std::pair<double, double>> gaps;
  for (const auto& e : s.exits)
    if (e.edge == static_cast<int>(i)) gaps.emplace_back(dot(e.a - u, v - u) / L, dot(e.b - u, v - u) / L);
  std::sort(gaps.begin(), gaps.end());
  auto piece = [&](double t0, double t1) {
    if (t1 - t0 > cs.eps) {
      Point p0 = u + (t0 / L) * (v - u), p1 = u + (t1 / L) * (v - u);
      add_cobs(cs, from_pts(cg::grow_segment({p0.x, p0.y}, {p1.x, p1.y}, cs.radius, sides)), -1);
    }
  };
  double from = 0;
  for (auto [g0, g1] : gaps) {
    piece(from, g0);
    from = g1;
  }
  piece(from, L);
}

}  // namespace

double scene_eps(const Polygon& workspace) {
  Box wb = box_of(workspace);
  return 1e-9 * std::hypot(wb.x1 - wb.x0, wb.y1 - wb.y0);
}

CSpace build_cspace(const Scene& s) {
  CSpace cs;
  cs.workspace = s.workspace;
  cs.radius = s.robot.planning_radius();
  cs.eps = scene_eps(s.workspace);
  const int sides = s.planner.disc_sides;
  for (std::size_t k = 0; k < s.objects.size(); ++k) add_grown(cs, s.objects[k].shape, static_cast<int>(k), sides);
  for (const auto& o : s.obstacles) add_grown(cs, o, -1, sides);
  for (std::size_t i = 0; i < s.workspace.size(); ++i) add_walls_of_edge(cs, s, i, sides);
  return cs;
}

std::vector<int> CSpace::segment_blockers(Point p, Point q, bool& blocked, const ObjectSet* skip_removed) const {
  blocked = false;
  std::vector<int> out;
  if (segment_leaves(workspace, p, q, eps)) {
    blocked = true;
    return out;
  }
  Box sb = box_of(p, q);
  for (const auto& c : cobs) {
    if (!c.box.overlaps(sb, eps)) continue;
    if (c.owner >= 0 && skip_removed && skip_removed->has(c.owner)) continue;
    if (!segment_enters(c.poly, p, q, eps)) continue;
    if (c.owner < 0) {
      blocked = true;
      return out;
    }
    out.push_back(c.owner);
  }
  sort_unique(out);
  return out;
}

std::vector<int> CSpace::point_blockers(Point p, bool& blocked) const {
  blocked = strictly_outside(workspace, p, eps);
  std::vector<int> out;
  if (blocked) return out;
  for (const auto& c : cobs) {
    if (!c.box.contains(p, eps) || !strictly_inside(c.poly, p, eps)) continue;
    if (c.owner < 0) {
      blocked = true;
      return {};
    }
    out.push_back(c.owner);
  }
  sort_unique(out);
  return out;
}

}  // namespace crp::geo::detail
