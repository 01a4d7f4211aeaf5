// Internal: the built stages of the scene oracle (paper Section 3.2,
// "General algorithm structure"), in build order: the configuration space
// (cspace.hpp), the visibility graph's exit and vertex nodes (visgraph.hpp),
// grasps and base poses (bases.hpp), then the graph's edges. Immutable once
// built: every query reads it, none writes it.
#pragma once
#include "bases.hpp"
#include "cspace.hpp"
#include "visgraph.hpp"

#include <crp/geometry.hpp>

#include <vector>

namespace crp::geo::detail {

struct Pipeline {
  Scene s;
  int E = 0;  // exits
  int n = 0;  // objects
  std::vector<std::vector<double>> travel;  // exit travel, closed under paths
  CSpace cs;
  VisGraph vg;
  Reach reach;
};

Pipeline build_pipeline(const Scene& scene);

}  // namespace crp::geo::detail
