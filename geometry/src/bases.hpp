// Internal: grasps and base poses of every object (paper Section 3.2, "grasp
// planning" and "robot-base motion planning"): the antipodal grasps sampled
// on the object's top face, and for each usable grasp the base poses at
// `reach` from its centre, each added to the visibility graph as a node and
// tagged with the objects that must be gone before it can be used.
// Immutable after build_bases(): safe to read from several threads at once.
#pragma once
#include "visgraph.hpp"

#include <vector>

namespace crp::geo::detail {

struct BaseCand {
  int node = 0;               // its visibility-graph node
  int grasp = 0;              // index into the object's grasps
  std::vector<int> blockers;  // node blockers + finger blockers + objects stacked on top, sorted
};

struct Reach {
  std::vector<std::vector<Grasp>> grasps;    // per object, every sampled grasp
  std::vector<std::vector<BaseCand>> bases;  // per object, its usable base poses
};

// Continuous base model (docs/scene.md, "Base models"): the parts of the
// static free space (the room minus the grown static obstacles) that hold a
// point just inside an exit. A base outside them is unreachable in every
// state. `known` is false when the parts could not be computed: then every
// point may reach.
struct StaticReach {
  bool known = false;
  std::vector<std::vector<Polygon>> parts;  // outer boundary, then holes
  std::vector<pl::Box> boxes;               // of each part's outer boundary
  std::vector<char> relevant;               // per grown polygon of the C-space: it meets those parts
  bool may_reach(Point p) const;
  bool relevant_cob(std::size_t i) const { return !known || relevant[i] != 0; }
};
StaticReach static_reach(const Scene& s, const CSpace& cs);

// Stage 3 of the oracle's build (after the exits and obstacle vertices, before
// the edges): adds every base pose to `vg` as a kBase node.
Reach build_bases(const Scene& s, const CSpace& cs, VisGraph& vg);

}  // namespace crp::geo::detail
