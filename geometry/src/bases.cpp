// Grasps and base poses (paper Section 3.2): which grasps the fingers can
// take without hitting the workspace, obstacles or the object itself, which
// objects they (or stacking) wait for, and where the base stands for each.
#include "bases.hpp"

#include "internal.hpp"
#include "plane.hpp"

#include <algorithm>
#include <cmath>

namespace crp::geo::detail {

using namespace pl;

namespace {

void merge_into(std::vector<int>& a, const std::vector<int>& b) {
  a.insert(a.end(), b.begin(), b.end());
  std::sort(a.begin(), a.end());
  a.erase(std::unique(a.begin(), a.end()), a.end());
}

// Objects stacked on top of object k (higher level, overlapping footprint).
std::vector<int> stacked_on(const Scene& s, int k, double eps) {
  std::vector<int> cover;
  const SceneObject& ok = s.objects[k];
  for (int j = 0; j < static_cast<int>(s.objects.size()); ++j)
    if (j != k && s.objects[j].level > ok.level && interiors_overlap(s.objects[j].shape, ok.shape, eps)) cover.push_back(j);
  return cover;
}

// Appends to `fb` the objects grasp `gr`'s fingers overlap (at k's level or
// above); false when static geometry or the object itself makes it unusable.
bool finger_blockers(const Scene& s, int k, const Grasp& gr, double eps, std::vector<int>& fb) {
  const SceneObject& ok = s.objects[k];
  const int n = static_cast<int>(s.objects.size());
  bool bad = false;
  for (const auto& f : gr.finger) {
    if (!polygon_inside(f, s.workspace, eps) || interiors_overlap(f, ok.shape, eps)) bad = true;
    for (const auto& o : s.obstacles)
      if (interiors_overlap(f, o, eps)) bad = true;
    for (int j = 0; j < n && !bad; ++j)
      if (j != k && s.objects[j].level >= ok.level && interiors_overlap(f, s.objects[j].shape, eps)) fb.push_back(j);
  }
  return !bad;
}

// The base poses of grasp gi of object k: both sides of the grasp axis, each
// base angle; a pose standing on k itself is dropped.
void add_poses(const Scene& s, const CSpace& cs, VisGraph& vg, int k, int gi, const Grasp& gr,
               const std::vector<int>& fb, std::vector<BaseCand>& out) {
  const double deg = std::acos(-1.0) / 180.0;
  for (int side : {1, -1})
    for (double ang : s.planner.base_angles) {
      Point dir = rotate(static_cast<double>(side) * gr.axis, ang * deg);
      Node nd;
      nd.kind = kBase;
      nd.p = gr.centre + s.gripper.reach * dir;
      int id = vg.add_node(cs, nd);
      if (id < 0) continue;
      if (std::binary_search(vg.nodes[id].blockers.begin(), vg.nodes[id].blockers.end(), k)) {
        vg.nodes.pop_back();  // the base would stand on the object itself
        continue;
      }
      BaseCand bc{id, gi, fb};
      merge_into(bc.blockers, vg.nodes[id].blockers);
      out.push_back(std::move(bc));
    }
}

}  // namespace

Reach build_bases(const Scene& s, const CSpace& cs, VisGraph& vg) {
  const int n = static_cast<int>(s.objects.size());
  Reach r;
  r.grasps.resize(n);
  r.bases.resize(n);
  for (int k = 0; k < n; ++k) {
    r.grasps[k] = sample_grasps(s.objects[k].shape, s.gripper, s.planner.grasp_positions,
                                s.planner.antipodal_tolerance, cs.eps);
    const std::vector<int> cover = stacked_on(s, k, cs.eps);
    for (std::size_t gi = 0; gi < r.grasps[k].size(); ++gi) {
      std::vector<int> fb = cover;
      if (!finger_blockers(s, k, r.grasps[k][gi], cs.eps, fb)) continue;
      add_poses(s, cs, vg, k, static_cast<int>(gi), r.grasps[k][gi], fb, r.bases[k]);
    }
  }
  return r;
}

}  // namespace crp::geo::detail
