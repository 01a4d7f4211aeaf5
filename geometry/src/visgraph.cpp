// The visibility graph of the grown obstacles and its searches (paper
// Section 3.2): Dijkstra on the state-filtered graph, over compressed rows for
// the shared graph and with Boost.Graph on a query's copy of it.
#include "visgraph.hpp"

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/filtered_graph.hpp>

#include <cmath>
#include <functional>
#include <queue>
#include <utility>

namespace crp::geo::detail {

using namespace pl;

namespace {

// Can a shortest path pass vertex u towards q? Only if q lies outside the
// obstacle's wedge at u (the path wraps around u, it does not cut into it).
bool tangent_ok(const Node& u, Point q) {
  if (u.kind != kVertex) return true;
  Point d = q - u.p;
  double c1 = cross(d, u.prev - u.p), c2 = cross(d, u.next - u.p);
  double tol = 1e-12 * dot(d, d) * norm(u.prev - u.p) * norm(u.next - u.p);
  return c1 * c2 >= -tol;
}

struct EdgeOk {
  const Graph* g = nullptr;
  const std::vector<int>* blk = nullptr;
  const ObjectSet* R = nullptr;
  bool operator()(const Graph::edge_descriptor& e) const {
    const EdgeProp& p = (*g)[e];
    for (std::uint32_t i = p.b0; i < p.b1; ++i)
      if (!R->has((*blk)[i])) return false;
    return true;
  }
};
struct VertOk {
  const std::vector<Node>* nodes = nullptr;
  const ObjectSet* R = nullptr;
  bool operator()(const Graph::vertex_descriptor& v) const {
    return v >= nodes->size() || all_removed((*nodes)[v].blockers, *R);
  }
};

}  // namespace

int VisGraph::add_node(const CSpace& cs, Node nd) {
  bool blocked = false;
  nd.blockers = cs.point_blockers(nd.p, blocked);
  if (blocked) return -1;
  nodes.push_back(std::move(nd));
  return static_cast<int>(nodes.size()) - 1;
}

void VisGraph::add_exits(const CSpace& cs, const std::vector<Exit>& exits) {
  exit_node.assign(exits.size(), -1);
  for (std::size_t e = 0; e < exits.size(); ++e) {
    Node nd;
    nd.p = exits[e].mid();
    nd.kind = kExit;
    exit_node[e] = add_node(cs, nd);
  }
}

void VisGraph::add_obstacle_vertices(const CSpace& cs) {
  for (const auto& c : cs.cobs) {
    const std::size_t m = c.poly.size();
    for (std::size_t i = 0; i < m; ++i) {
      Node nd;
      nd.kind = kVertex;
      nd.p = c.poly[i];
      nd.prev = c.poly[(i + m - 1) % m];
      nd.next = c.poly[(i + 1) % m];
      if (cross(nd.p - nd.prev, nd.next - nd.p) <= 0) continue;  // reflex: never a bend point
      add_node(cs, nd);
    }
  }
}

void VisGraph::connect(const CSpace& cs) {
  const std::size_t V = nodes.size();
  g = Graph(V);
  for (std::size_t i = 0; i < V; ++i)
    for (std::size_t j = i + 1; j < V; ++j) {
      // Shortest paths bend only at obstacle vertices: exits and base poses
      // are path ends, so edges between two of them are needed only for the
      // direct exit-to-base segment.
      if (nodes[i].kind != kVertex && nodes[j].kind != kVertex && nodes[i].kind == nodes[j].kind) continue;
      if (!tangent_ok(nodes[i], nodes[j].p) || !tangent_ok(nodes[j], nodes[i].p)) continue;
      bool blocked = false;
      auto b = cs.segment_blockers(nodes[i].p, nodes[j].p, blocked);
      if (blocked) continue;
      EdgeProp ep;
      ep.w = dist(nodes[i].p, nodes[j].p);
      ep.b0 = static_cast<std::uint32_t>(blk.size());
      blk.insert(blk.end(), b.begin(), b.end());
      ep.b1 = static_cast<std::uint32_t>(blk.size());
      boost::add_edge(i, j, ep, g);
    }
  arc_begin.assign(V + 1, 0);
  for (auto [e, end] = boost::edges(g); e != end; ++e) {
    ++arc_begin[boost::source(*e, g) + 1];
    ++arc_begin[boost::target(*e, g) + 1];
  }
  for (std::size_t v = 0; v < V; ++v) arc_begin[v + 1] += arc_begin[v];
  arcs.assign(arc_begin[V], Arc{});
  std::vector<std::uint32_t> fill(arc_begin.begin(), arc_begin.end() - 1);
  for (auto [e, end] = boost::edges(g); e != end; ++e) {
    const EdgeProp& ep = g[*e];
    const auto u = static_cast<std::uint32_t>(boost::source(*e, g)), v = static_cast<std::uint32_t>(boost::target(*e, g));
    arcs[fill[u]++] = Arc{v, ep.b0, ep.b1, ep.w};
    arcs[fill[v]++] = Arc{u, ep.b0, ep.b1, ep.w};
  }
}

bool VisGraph::node_free(std::size_t v, const ObjectSet& R) const {
  return v >= nodes.size() || all_removed(nodes[v].blockers, R);
}

bool VisGraph::dijkstra(const Graph& graph, const ObjectSet& R, std::size_t src, std::vector<double>& d,
                        std::vector<std::size_t>* pred) const {
  const std::size_t V = boost::num_vertices(graph);
  d.assign(V, kInf);
  if (!node_free(src, R)) return false;
  boost::filtered_graph<Graph, EdgeOk, VertOk> fg(graph, EdgeOk{&graph, &blk, &R}, VertOk{&nodes, &R});
  std::vector<std::size_t> pr(V);
  for (std::size_t i = 0; i < V; ++i) pr[i] = i;
  auto idx = boost::get(boost::vertex_index, graph);
  boost::dijkstra_shortest_paths(fg, src,
                                 boost::distance_map(boost::make_iterator_property_map(d.begin(), idx))
                                     .predecessor_map(boost::make_iterator_property_map(pr.begin(), idx))
                                     .weight_map(boost::get(&EdgeProp::w, graph))
                                     .distance_inf(kInf));
  if (pred) *pred = std::move(pr);
  return true;
}

bool VisGraph::dijkstra(const ObjectSet& R, std::size_t src, std::vector<double>& d,
                        std::vector<std::size_t>* pred, const std::vector<int>* targets) const {
  const std::size_t V = nodes.size();
  d.assign(V, kInf);
  if (pred) {
    pred->resize(V);
    for (std::size_t i = 0; i < V; ++i) (*pred)[i] = i;
  }
  if (!node_free(src, R)) return false;
  std::vector<char> done(V, 0);
  for (std::size_t v = 0; v < V; ++v)
    if (!all_removed(nodes[v].blockers, R)) done[v] = 1;  // blocked: never entered
  std::vector<char> wanted;
  std::size_t left = 0;  // targets not yet settled
  if (targets) {
    wanted.assign(V, 0);
    for (int t : *targets)
      if (!done[t] && !wanted[t]) wanted[t] = 1, ++left;
    if (left == 0) return true;
  }
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  d[src] = 0.0;
  open.push({0.0, static_cast<std::uint32_t>(src)});
  while (!open.empty()) {
    const auto [du, u] = open.top();
    open.pop();
    if (done[u]) continue;  // settled, or a stale entry
    done[u] = 1;
    if (targets && wanted[u] && --left == 0) break;
    for (std::uint32_t a = arc_begin[u]; a < arc_begin[u + 1]; ++a) {
      const Arc& arc = arcs[a];
      if (done[arc.to]) continue;
      const double dv = du + arc.w;
      if (!(dv < d[arc.to])) continue;
      bool free = true;
      for (std::uint32_t i = arc.b0; i < arc.b1 && free; ++i) free = R.has(blk[i]);
      if (!free) continue;
      d[arc.to] = dv;
      if (pred) (*pred)[arc.to] = u;
      open.push({dv, arc.to});
    }
  }
  return true;
}

void VisGraph::region_blockers(const std::vector<Ellipse>& region, ObjectSet& out) const {
  const std::size_t V = nodes.size();
  std::vector<char> in(V, 0);
  for (std::size_t v = 0; v < V; ++v) {
    const Point q = nodes[v].p;
    for (const Ellipse& el : region) {
      // Cheap rejection first: the ellipse lies in the disc of radius
      // bound / 2 around the midpoint of its foci.
      const Point m = 0.5 * (el.a + el.b), d = q - m;
      if (dot(d, d) > 0.25 * el.bound * el.bound) continue;
      if (dist(el.a, q) + dist(q, el.b) > el.bound) continue;
      in[v] = 1;
      break;
    }
    if (in[v])
      for (int x : nodes[v].blockers) out.add(x);
  }
  for (std::size_t v = 0; v < V; ++v) {
    if (!in[v]) continue;
    for (auto [e, end] = boost::out_edges(v, g); e != end; ++e) {
      const std::size_t u = boost::target(*e, g);
      if (u < v || !in[u]) continue;  // each edge once, both ends inside
      const EdgeProp& p = g[*e];
      for (std::uint32_t i = p.b0; i < p.b1; ++i) out.add(blk[i]);
    }
  }
}

}  // namespace crp::geo::detail
