// Internal: the oracle's queries on a built Pipeline (paper Section 3.2; the
// cost c_ij(k) of Eq. (2) for the scene setting): exit distances in a state,
// the best base pose of an option, the moves of an object, a step's
// realisation, point-to-point shortest paths, and the objects an object's
// moves can depend on (the projection memo's relevant set, docs/scene.md).
// Pure functions of the immutable Pipeline: safe from several threads at
// once (the counters are atomic).
#pragma once
#include "pipeline.hpp"
#include "stats.hpp"

#include <crp/geometry.hpp>

#include <map>
#include <optional>
#include <vector>

namespace crp::geo::detail {

// Per exit e: the shortest distance from e's node to every graph node in R.
// With `targets`, each search stops once those nodes are settled: only their
// distances (and predecessor chains) are then final.
using ExitDists = std::vector<std::vector<double>>;
ExitDists exit_dists(const Pipeline& p, const ObjectSet& R, std::vector<std::vector<std::size_t>>* preds,
                     Counters& c, const std::optional<std::vector<int>>& targets = std::nullopt);

// The graph nodes of object k's base poses (every one of its candidates).
std::vector<int> base_nodes(const Pipeline& p, int k);

// Best base candidate of object k for (enter a, leave b) in state R, or -1.
int best_base(const Pipeline& p, const ObjectSet& R, const ExitDists& D, int k, int a, int b, double& cost);

// Appends object k's available moves in state R (options in (a, b) order).
void moves_for(const Pipeline& p, const ObjectSet& R, const ExitDists& D, int k, std::vector<Move>& out);

// The grasp, base pose and two paths realising option `option` of k in R.
StepDetail realise(const Pipeline& p, const ObjectSet& R, int k, int option, Counters& c);

// Per exit, the shortest path from point q to the exit's node in state R,
// given D = exit_dists(R): the least |q v| + D[e][v] over the free nodes v
// that q sees; kInf where none (or q itself is blocked in R).
std::vector<double> point_exit_dists(const Pipeline& p, const ObjectSet& R, const ExitDists& D, Point q);

// Shortest path between two free points in R, on a query copy of the graph.
double shortest_path(const Pipeline& p, const ObjectSet& R, Point from, Point to, std::vector<Point>* path,
                     Counters& c);

// Exit distances in the states the relevance analysis needs (every object
// removed, and each base pose's blocker set), shared between objects.
class RelevanceScratch {
 public:
  const ExitDists& at(const Pipeline& p, const std::vector<int>& removed, Counters& c);
  const ExitDists& all_removed(const Pipeline& p, Counters& c);

 private:
  std::map<std::vector<int>, ExitDists> by_set_;
  std::optional<ExitDists> all_;
};

// Objects whose presence can change object k's moves (docs/scene.md,
// "Projection memo"): moves_for(k) in R equals moves_for(k) in R intersected
// with this set, for every R without k. Every object but k when some usable
// leg has no finite upper bound.
ObjectSet relevant_objects(const Pipeline& p, int k, RelevanceScratch& scratch, Counters& c);

}  // namespace crp::geo::detail
