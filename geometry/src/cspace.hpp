// Internal: the configuration space of the disc robot (paper Section 3.2,
// "robot-base motion planning"): every object, static obstacle and wall piece
// grown by the planning radius, and the two collision queries the visibility
// graph is built from. Immutable after build_cspace(), so every member is
// safe to call from several threads at once.
#pragma once
#include "plane.hpp"

#include <crp/geometry.hpp>

#include <vector>

namespace crp::geo::detail {

// One grown (configuration-space) obstacle.
struct CObs {
  Polygon poly;   // CCW
  pl::Box box;
  int owner = -1; // object index, or -1 for static geometry (obstacle / wall)
};

struct CSpace {
  Polygon workspace;
  double radius = 0.0;  // planning radius of the robot
  double eps = 0.0;     // absolute tolerance, 1e-9 of the workspace diagonal
  std::vector<CObs> cobs;

  // Objects whose grown footprint the segment p-q enters, sorted; sets
  // `blocked` when static geometry does (the list is then meaningless).
  // Objects in *skip_removed are ignored.
  std::vector<int> segment_blockers(Point p, Point q, bool& blocked, const ObjectSet* skip_removed = nullptr) const;
  // Objects whose grown footprint contains p, sorted; `blocked` when static
  // geometry does or p lies outside the workspace.
  std::vector<int> point_blockers(Point p, bool& blocked) const;
};

// Tolerance of a scene: 1e-9 of its workspace's bounding-box diagonal.
double scene_eps(const Polygon& workspace);

// Stages: objects (owner k), then static obstacles, then the walls (the
// boundary minus the exits, each piece grown as a segment). The order is the
// order of `cobs`, which fixes the visibility graph's node order.
CSpace build_cspace(const Scene& s);

}  // namespace crp::geo::detail
