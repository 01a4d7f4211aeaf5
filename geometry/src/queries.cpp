// The scene oracle's queries (paper Section 3.2): for each option (enter a,
// leave b) of object k, cost = min over usable base poses c of
// d_R(a, c) + d_R(c, b), with d_R the shortest path in the visibility graph
// filtered to state R.
#include "queries.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace crp::geo::detail {

using namespace pl;

namespace {

// The path of the shortest-path tree `pred` from node v back to node root.
std::vector<Point> chain(const Pipeline& p, const std::vector<std::size_t>& pred, std::size_t v, std::size_t root) {
  std::vector<Point> pts{p.vg.nodes[v].p};
  while (v != root) {
    v = pred[v];
    pts.push_back(p.vg.nodes[v].p);
  }
  return pts;
}

}  // namespace

std::vector<int> base_nodes(const Pipeline& p, int k) {
  std::vector<int> out;
  for (const BaseCand& bc : p.reach.bases[k]) out.push_back(bc.node);
  return out;
}

ExitDists exit_dists(const Pipeline& p, const ObjectSet& R, std::vector<std::vector<std::size_t>>* preds,
                     Counters& c, const std::optional<std::vector<int>>& targets) {
  ExitDists D(p.E);
  if (preds) preds->assign(p.E, {});
  for (int e = 0; e < p.E; ++e) {
    if (p.vg.exit_node[e] < 0) {
      D[e].assign(boost::num_vertices(p.vg.g), kInf);
      continue;
    }
    if (p.vg.dijkstra(R, static_cast<std::size_t>(p.vg.exit_node[e]), D[e], preds ? &(*preds)[e] : nullptr,
                      targets ? &*targets : nullptr))
      ++c.dijkstra_runs;
  }
  return D;
}

int best_base(const Pipeline& p, const ObjectSet& R, const ExitDists& D, int k, int a, int b, double& cost) {
  int best = -1;
  cost = kInf;
  const auto& bases = p.reach.bases[k];
  for (std::size_t c = 0; c < bases.size(); ++c) {
    const BaseCand& bc = bases[c];
    if (!all_removed(bc.blockers, R)) continue;
    double v = D[a][bc.node] + D[b][bc.node];
    if (v < cost) {
      cost = v;
      best = static_cast<int>(c);
    }
  }
  return best;
}

void moves_for(const Pipeline& p, const ObjectSet& R, const ExitDists& D, int k, std::vector<Move>& out) {
  const int E = p.E;
  for (int a = 0; a < E; ++a)
    for (int b = 0; b < E; ++b) {
      double c;
      if (best_base(p, R, D, k, a, b, c) >= 0 && std::isfinite(c)) out.push_back(Move{k, a * E + b, a, b, c});
    }
}

StepDetail realise(const Pipeline& p, const ObjectSet& R, int k, int option, Counters& counters) {
  StepDetail sd;
  if (k < 0 || k >= p.n || R.has(k) || option < 0 || option >= p.E * p.E) return sd;
  const int a = option / p.E, b = option % p.E;
  std::vector<std::vector<std::size_t>> pred;
  const ExitDists D = exit_dists(p, R, &pred, counters, base_nodes(p, k));
  double cost;
  const int c = best_base(p, R, D, k, a, b, cost);
  if (c < 0 || !std::isfinite(cost)) return sd;
  const BaseCand& bc = p.reach.bases[k][c];
  const auto node = static_cast<std::size_t>(bc.node);
  sd.path_out = chain(p, pred[b], node, static_cast<std::size_t>(p.vg.exit_node[b]));  // base -> exit
  sd.path_in = chain(p, pred[a], node, static_cast<std::size_t>(p.vg.exit_node[a]));
  std::reverse(sd.path_in.begin(), sd.path_in.end());
  sd.ok = true;
  sd.grasp = p.reach.grasps[k][bc.grasp];
  sd.base = BasePose{bc.grasp, p.vg.nodes[bc.node].p};
  sd.cost = cost;
  return sd;
}

std::vector<double> point_exit_dists(const Pipeline& p, const ObjectSet& R, const ExitDists& D, Point q) {
  std::vector<double> out(p.E, kInf);
  bool blocked = false;
  if (auto b = p.cs.point_blockers(q, blocked); blocked || !all_removed(b, R)) return out;
  const VisGraph& vg = p.vg;
  for (std::size_t v = 0; v < vg.nodes.size(); ++v) {
    if (!vg.node_free(v, R)) continue;
    auto b = p.cs.segment_blockers(q, vg.nodes[v].p, blocked, &R);
    if (blocked || !b.empty()) continue;
    const double w = dist(q, vg.nodes[v].p);
    for (int e = 0; e < p.E; ++e) out[e] = std::min(out[e], D[e][v] + w);
  }
  return out;
}

double shortest_path(const Pipeline& p, const ObjectSet& R, Point from, Point to, std::vector<Point>* path,
                     Counters& c) {
  const VisGraph& vg = p.vg;
  bool blocked = false;
  for (Point q : {from, to}) {
    auto b = p.cs.point_blockers(q, blocked);
    if (blocked || !all_removed(b, R)) return kInf;
  }
  // The query graph: a copy of the shared graph (O(V + E), the order of the
  // search itself) plus the two ends, so the shared graph is never written.
  Graph q = vg.g;
  const std::size_t V = vg.nodes.size();
  const std::size_t s = boost::add_vertex(q), t = boost::add_vertex(q);
  const Point pts[2] = {from, to};
  const std::size_t ids[2] = {s, t};
  for (int w = 0; w < 2; ++w)
    for (std::size_t v = 0; v < V; ++v) {
      if (!vg.node_free(v, R)) continue;
      auto b = p.cs.segment_blockers(pts[w], vg.nodes[v].p, blocked, &R);
      if (!blocked && b.empty()) boost::add_edge(ids[w], v, EdgeProp{dist(pts[w], vg.nodes[v].p), 0, 0}, q);
    }
  if (auto b = p.cs.segment_blockers(from, to, blocked, &R); !blocked && b.empty())
    boost::add_edge(s, t, EdgeProp{dist(from, to), 0, 0}, q);
  std::vector<double> d;
  std::vector<std::size_t> pred;
  if (vg.dijkstra(q, R, s, d, &pred)) ++c.dijkstra_runs;
  const double out = d[t];
  if (path && std::isfinite(out)) {
    path->clear();
    for (std::size_t v = t;; v = pred[v]) {
      path->push_back(v == s ? from : v == t ? to : vg.nodes[v].p);
      if (v == s) break;
    }
    std::reverse(path->begin(), path->end());
  }
  return out;
}

const ExitDists& RelevanceScratch::at(const Pipeline& p, const std::vector<int>& removed, Counters& c) {
  auto it = by_set_.find(removed);
  if (it == by_set_.end()) {
    ObjectSet B(p.n);
    for (int x : removed) B.add(x);
    it = by_set_.emplace(removed, exit_dists(p, B, nullptr, c)).first;
  }
  return it->second;
}

const ExitDists& RelevanceScratch::all_removed(const Pipeline& p, Counters& c) {
  if (!all_) {
    ObjectSet all(p.n);
    for (int j = 0; j < p.n; ++j) all.add(j);
    all_ = exit_dists(p, all, nullptr, c);
  }
  return *all_;
}

ObjectSet relevant_objects(const Pipeline& p, int k, RelevanceScratch& scratch, Counters& c) {
  ObjectSet rel(p.n), everything(p.n);
  for (int j = 0; j < p.n; ++j)
    if (j != k) everything.add(j);
  // A leg unreachable with every object gone is unreachable in every state
  // (monotonicity): it never matters.
  const ExitDists& lowest = scratch.all_removed(p, c);
  std::vector<VisGraph::Ellipse> region;
  for (const BaseCand& bc : p.reach.bases[k]) {
    for (int x : bc.blockers) rel.add(x);
    const ExitDists& at_b = scratch.at(p, bc.blockers, c);  // exactly B_c removed: the least usable state
    for (int e = 0; e < p.E; ++e) {
      if (p.vg.exit_node[e] < 0 || !std::isfinite(lowest[e][bc.node])) continue;
      const double u = at_b[e][bc.node];  // an upper bound on the leg in every state where bc is usable
      if (!std::isfinite(u)) return everything;
      // Padded far beyond floating-point rounding of path sums (docs/scene.md).
      const double bound = u * (1 + 1e-9) + p.cs.eps;
      region.push_back({p.vg.nodes[p.vg.exit_node[e]].p, p.vg.nodes[bc.node].p, bound});
    }
  }
  // The union of the legs' ellipses: a superset of each, so still sound.
  p.vg.region_blockers(region, rel);
  rel.remove(k);
  return rel;
}

}  // namespace crp::geo::detail
