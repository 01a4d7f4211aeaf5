// Internal: the visibility graph of the grown obstacles (paper Section 3.2:
// exact shortest paths for the robot base), built once for the empty removed
// set. Every node and edge records the objects whose grown footprint blocks
// it ("blockers"); the graph of a state R is this one filtered to the nodes
// and edges whose blockers are all in R. A shortest path bends only at convex
// vertices of present obstacles, and those are all nodes, so the filtered
// graph gives exact shortest paths among the grown obstacles still present.
// Immutable after construction: every const member is safe to call from
// several threads at once.
#pragma once
#include "cspace.hpp"

#include <boost/graph/adjacency_list.hpp>

#include <cstdint>
#include <vector>

namespace crp::geo::detail {

// Whether every object of a blocker list is removed in R (a node, an edge or
// a base pose is usable in state R exactly then).
inline bool all_removed(const std::vector<int>& blockers, const ObjectSet& R) {
  for (int x : blockers)
    if (!R.has(x)) return false;
  return true;
}

enum NodeKind { kExit, kVertex, kBase };

struct Node {
  Point p;
  NodeKind kind = kVertex;
  Point prev, next;           // polygon neighbours (kVertex), for the tangency test
  std::vector<int> blockers;  // objects whose grown footprint contains the node
};

struct EdgeProp {
  double w = 0.0;
  std::uint32_t b0 = 0, b1 = 0;  // blockers: VisGraph::blk[b0, b1)
};
using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property, EdgeProp>;

struct VisGraph {
  std::vector<Node> nodes;
  std::vector<int> exit_node;  // per exit: its node, or -1 when static geometry blocks it
  std::vector<int> blk;        // the edges' blocker lists, concatenated
  Graph g;                     // built by connect()
  // The same edges as g in compressed rows (both directions), built by
  // connect(): node v's arcs are arcs[arc_begin[v], arc_begin[v + 1]).
  struct Arc {
    std::uint32_t to = 0;
    std::uint32_t b0 = 0, b1 = 0;  // blockers: blk[b0, b1)
    double w = 0.0;
  };
  std::vector<std::uint32_t> arc_begin;
  std::vector<Arc> arcs;

  // Stage 1: one node per exit midpoint.
  void add_exits(const CSpace& cs, const std::vector<Exit>& exits);
  // Stage 2: the convex vertices of every grown obstacle (reflex ones are
  // never bend points).
  void add_obstacle_vertices(const CSpace& cs);
  // Adds a node unless static geometry blocks it; its index, or -1.
  int add_node(const CSpace& cs, Node nd);
  // Stage 4 (after the base poses, bases.hpp): the edges between mutually
  // visible, tangent node pairs, with their blocker lists.
  void connect(const CSpace& cs);

  bool node_free(std::size_t v, const ObjectSet& R) const;
  // Dijkstra in state R from `src` on `graph`, a query copy of g whose
  // extra vertices (past nodes.size()) are always free. d gets kInf where
  // unreachable; false (and all kInf) when src itself is blocked in R.
  bool dijkstra(const Graph& graph, const ObjectSet& R, std::size_t src, std::vector<double>& d,
                std::vector<std::size_t>* pred) const;
  // The same on g itself, over the compressed rows (the oracle's hot path:
  // every state query runs one per exit). With `targets`, the search stops
  // once each of them is settled: their d and pred are final, other nodes'
  // may not be.
  bool dijkstra(const ObjectSet& R, std::size_t src, std::vector<double>& d, std::vector<std::size_t>* pred,
                const std::vector<int>* targets = nullptr) const;
  // One ellipse {v : |a - v| + |v - b| <= bound}.
  struct Ellipse {
    Point a, b;
    double bound = 0.0;
  };
  // Adds to `out` the blockers of every node inside the union of the
  // ellipses and of every edge with both ends in that union.
  void region_blockers(const std::vector<Ellipse>& region, ObjectSet& out) const;
};

}  // namespace crp::geo::detail
