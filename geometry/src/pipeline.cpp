// The oracle's build along the pipeline's own stages (paper Section 3.2):
// C-space, visibility-graph nodes, grasps and base poses, visibility edges.
#include "pipeline.hpp"

namespace crp::geo::detail {

Pipeline build_pipeline(const Scene& scene) {
  Pipeline p;
  p.s = scene;
  p.E = static_cast<int>(scene.exits.size());
  p.n = static_cast<int>(scene.objects.size());
  p.travel = travel_closure(scene.exit_travel);
  p.cs = build_cspace(scene);
  // Node order (exits, obstacle vertices, base poses) fixes Dijkstra's tie
  // breaking, hence the paths reported for a plan.
  p.vg.add_exits(p.cs, scene.exits);
  p.vg.add_obstacle_vertices(p.cs);
  p.reach = build_bases(scene, p.cs, p.vg);
  p.vg.connect(p.cs);
  return p;
}

}  // namespace crp::geo::detail
