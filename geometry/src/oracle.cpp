// The scene cost oracle (paper Section 3.2, "General algorithm structure"):
// exact shortest paths for a disc robot on the visibility graph of the grown
// (configuration-space) obstacles, searched with Boost.Graph's Dijkstra, plus
// the grasp / base-pose reasoning that decides which objects are removable.
//
// Incremental by construction: the visibility graph is built once over every
// obstacle vertex, base pose and exit, and each edge and node records the
// objects whose grown footprint blocks it ("blockers"). Removing objects never
// rebuilds anything; a state's graph is the original one filtered to the
// edges and nodes whose blockers are all removed. Since a shortest path bends
// only at convex vertices of present obstacles, and those are all nodes,
// the filtered graph gives exact shortest paths among the grown obstacles.
#include "cgal_ops.hpp"
#include "internal.hpp"
#include "plane.hpp"

#include <crp/geometry.hpp>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/filtered_graph.hpp>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace crp::geo {

using namespace pl;

namespace {

struct EdgeProp {
  double w = 0.0;
  std::uint32_t b0 = 0, b1 = 0;  // blockers: blk[b0, b1)
};
using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property, EdgeProp>;

struct CObs {
  Polygon poly;
  Box box;
  int owner = -1;  // object index, or -1 for static (obstacle / wall)
};

enum NodeKind { kExit, kVertex, kBase };

struct Node {
  Point p;
  NodeKind kind = kVertex;
  Point prev, next;             // polygon neighbours (kVertex), for the tangency test
  std::vector<int> blockers;    // objects whose grown footprint contains the node
};

struct BaseCand {
  int node = 0;
  int grasp = 0;
  std::vector<int> blockers;    // node blockers + finger blockers + objects stacked on top
};

bool all_removed(const std::vector<int>& b, const ObjectSet& R) {
  for (int x : b)
    if (!R.has(x)) return false;
  return true;
}

void merge_into(std::vector<int>& a, const std::vector<int>& b) {
  a.insert(a.end(), b.begin(), b.end());
  std::sort(a.begin(), a.end());
  a.erase(std::unique(a.begin(), a.end()), a.end());
}

}  // namespace

struct SceneProblem::Impl {
  Scene s;
  double radius = 0, eps = 0;
  int E = 0, n = 0;
  std::vector<std::vector<double>> travel;
  std::vector<CObs> cobs;
  std::vector<Node> nodes;
  std::vector<int> exit_node;  // -1 when the exit is blocked by static geometry
  std::vector<std::vector<Grasp>> grasps;
  std::vector<std::vector<BaseCand>> bases;
  std::vector<int> blk;
  mutable Graph g;
  mutable std::vector<std::vector<OptionBound>> bnds;  // computed on first use
  mutable bool bnds_ready = false;
  mutable std::optional<std::vector<std::vector<int>>> inter;  // interactions(), computed on first use
  void compute_bounds() const;
  mutable std::unordered_map<std::string, std::vector<Move>> cache;
  mutable std::size_t cache_bytes = 0;
  mutable OracleStats st;

  // Objects blocking segment p-q; sets `blocked` if static geometry does.
  std::vector<int> segment_blockers(Point p, Point q, bool& blocked, const ObjectSet* skip_removed = nullptr) const {
    blocked = false;
    std::vector<int> out;
    if (segment_leaves(s.workspace, p, q, eps)) {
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
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  std::vector<int> point_blockers(Point p, bool& blocked) const {
    blocked = strictly_outside(s.workspace, p, eps);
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
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  static bool tangent_ok(const Node& u, Point q) {
    if (u.kind != kVertex) return true;
    Point d = q - u.p;
    double c1 = cross(d, u.prev - u.p), c2 = cross(d, u.next - u.p);
    double tol = 1e-12 * dot(d, d) * norm(u.prev - u.p) * norm(u.next - u.p);
    return c1 * c2 >= -tol;
  }

  void build();
  struct EdgeOk {
    const Impl* im = nullptr;
    const ObjectSet* R = nullptr;
    bool operator()(const Graph::edge_descriptor& e) const {
      const EdgeProp& p = im->g[e];
      for (std::uint32_t i = p.b0; i < p.b1; ++i)
        if (!R->has(im->blk[i])) return false;
      return true;
    }
  };
  struct VertOk {
    const Impl* im = nullptr;
    const ObjectSet* R = nullptr;
    bool operator()(const Graph::vertex_descriptor& v) const {
      return v >= im->nodes.size() || all_removed(im->nodes[v].blockers, *R);
    }
  };

  void dijkstra(const ObjectSet& R, std::size_t src, std::vector<double>& d, std::vector<std::size_t>* pred) const {
    const std::size_t V = boost::num_vertices(g);
    d.assign(V, kInf);
    if (src < nodes.size() && !all_removed(nodes[src].blockers, R)) return;
    ++st.dijkstra_runs;
    boost::filtered_graph<Graph, EdgeOk, VertOk> fg(g, EdgeOk{this, &R}, VertOk{this, &R});
    std::vector<std::size_t> pr(V);
    for (std::size_t i = 0; i < V; ++i) pr[i] = i;
    auto idx = boost::get(boost::vertex_index, g);
    boost::dijkstra_shortest_paths(
        fg, src,
        boost::distance_map(boost::make_iterator_property_map(d.begin(), idx))
            .predecessor_map(boost::make_iterator_property_map(pr.begin(), idx))
            .weight_map(boost::get(&EdgeProp::w, g))
            .distance_inf(kInf));
    if (pred) *pred = std::move(pr);
  }

  // Distances from every exit in state R.
  std::vector<std::vector<double>> exit_dists(const ObjectSet& R, std::vector<std::vector<std::size_t>>* preds) const {
    std::vector<std::vector<double>> D(E);
    if (preds) preds->assign(E, {});
    for (int e = 0; e < E; ++e) {
      if (exit_node[e] < 0) {
        D[e].assign(boost::num_vertices(g), kInf);
        continue;
      }
      dijkstra(R, static_cast<std::size_t>(exit_node[e]), D[e], preds ? &(*preds)[e] : nullptr);
    }
    return D;
  }

  // Best base candidate of object k for (a, b) in state R; -1 if none.
  int best_base(const ObjectSet& R, const std::vector<std::vector<double>>& D, int k, int a, int b, double& cost) const {
    int best = -1;
    cost = kInf;
    for (std::size_t c = 0; c < bases[k].size(); ++c) {
      const BaseCand& bc = bases[k][c];
      if (!all_removed(bc.blockers, R)) continue;
      double v = D[a][bc.node] + D[b][bc.node];
      if (v < cost) {
        cost = v;
        best = static_cast<int>(c);
      }
    }
    return best;
  }

  void moves_for(const ObjectSet& R, const std::vector<std::vector<double>>& D, int k, std::vector<Move>& out) const {
    for (int a = 0; a < E; ++a)
      for (int b = 0; b < E; ++b) {
        double c;
        if (best_base(R, D, k, a, b, c) >= 0 && std::isfinite(c)) out.push_back(Move{k, a * E + b, a, b, c});
      }
  }
};

void SceneProblem::Impl::build() {
  E = static_cast<int>(s.exits.size());
  n = static_cast<int>(s.objects.size());
  radius = s.robot.planning_radius();
  Box wb = box_of(s.workspace);
  eps = 1e-9 * std::hypot(wb.x1 - wb.x0, wb.y1 - wb.y0);
  travel = travel_closure(s.exit_travel);
  const int sides = s.planner.disc_sides;

  auto add_cobs = [&](Polygon p, int owner) {
    if (polygon_area(p) < 0) std::reverse(p.begin(), p.end());
    cobs.push_back(CObs{p, box_of(p), owner});
  };
  auto longest_normal = [](const Polygon& p) {
    double best = -1, ang = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      Point d = p[(i + 1) % p.size()] - p[i];
      if (norm(d) > best) {
        best = norm(d);
        ang = std::atan2(-d.x, d.y);  // outward normal (d.y, -d.x) of a CCW edge
      }
    }
    return ang;
  };
  for (int k = 0; k < n; ++k) add_cobs(from_pts(cg::grow(to_pts(s.objects[k].shape), radius, sides, longest_normal(s.objects[k].shape))), k);
  for (const auto& o : s.obstacles) add_cobs(from_pts(cg::grow(to_pts(o), radius, sides, longest_normal(o))), -1);
  // Walls: the boundary minus the exits, each piece grown as a segment.
  const std::size_t nw = s.workspace.size();
  for (std::size_t i = 0; i < nw; ++i) {
    Point u = s.workspace[i], v = s.workspace[(i + 1) % nw];
    double L = dist(u, v);
    std::vector<std::pair<double, double>> gaps;
    for (const auto& e : s.exits)
      if (e.edge == static_cast<int>(i)) gaps.emplace_back(dot(e.a - u, v - u) / L, dot(e.b - u, v - u) / L);
    std::sort(gaps.begin(), gaps.end());
    double from = 0;
    auto piece = [&](double t0, double t1) {
      if (t1 - t0 > eps) {
        Point p0 = u + (t0 / L) * (v - u), p1 = u + (t1 / L) * (v - u);
        add_cobs(from_pts(cg::grow_segment({p0.x, p0.y}, {p1.x, p1.y}, radius, sides)), -1);
      }
    };
    for (auto [g0, g1] : gaps) {
      piece(from, g0);
      from = g1;
    }
    piece(from, L);
  }

  // Nodes: exits, convex vertices of grown obstacles, base poses.
  auto add_node = [&](Node nd) -> int {
    bool blocked = false;
    nd.blockers = point_blockers(nd.p, blocked);
    if (blocked) return -1;
    nodes.push_back(std::move(nd));
    return static_cast<int>(nodes.size()) - 1;
  };
  exit_node.assign(E, -1);
  for (int e = 0; e < E; ++e) {
    Node nd;
    nd.p = s.exits[e].mid();
    nd.kind = kExit;
    exit_node[e] = add_node(nd);
  }
  for (const auto& c : cobs) {
    const std::size_t m = c.poly.size();
    for (std::size_t i = 0; i < m; ++i) {
      Node nd;
      nd.kind = kVertex;
      nd.p = c.poly[i];
      nd.prev = c.poly[(i + m - 1) % m];
      nd.next = c.poly[(i + 1) % m];
      if (cross(nd.p - nd.prev, nd.next - nd.p) <= 0) continue;  // reflex: never a bend point
      add_node(nd);
    }
  }
  grasps.resize(n);
  bases.resize(n);
  const double deg = std::acos(-1.0) / 180.0;
  for (int k = 0; k < n; ++k) {
    const SceneObject& ok = s.objects[k];
    grasps[k] = detail::sample_grasps(ok.shape, s.gripper, s.planner.grasp_positions, s.planner.antipodal_tolerance, eps);
    std::vector<int> cover;  // objects stacked on top of k
    for (int j = 0; j < n; ++j)
      if (j != k && s.objects[j].level > ok.level && interiors_overlap(s.objects[j].shape, ok.shape, eps)) cover.push_back(j);
    for (std::size_t gi = 0; gi < grasps[k].size(); ++gi) {
      const Grasp& gr = grasps[k][gi];
      bool bad = false;
      std::vector<int> fb = cover;
      for (const auto& f : gr.finger) {
        if (!polygon_inside(f, s.workspace, eps) || interiors_overlap(f, ok.shape, eps)) bad = true;
        for (const auto& o : s.obstacles)
          if (interiors_overlap(f, o, eps)) bad = true;
        for (int j = 0; j < n && !bad; ++j)
          if (j != k && s.objects[j].level >= ok.level && interiors_overlap(f, s.objects[j].shape, eps)) fb.push_back(j);
      }
      if (bad) continue;
      for (int side : {1, -1})
        for (double ang : s.planner.base_angles) {
          Point dir = rotate(static_cast<double>(side) * gr.axis, ang * deg);
          Node nd;
          nd.kind = kBase;
          nd.p = gr.centre + s.gripper.reach * dir;
          int id = add_node(nd);
          if (id < 0) continue;
          if (std::binary_search(nodes[id].blockers.begin(), nodes[id].blockers.end(), k)) {
            nodes.pop_back();  // the base would stand on the object itself
            continue;
          }
          BaseCand bc{id, static_cast<int>(gi), fb};
          merge_into(bc.blockers, nodes[id].blockers);
          bases[k].push_back(std::move(bc));
        }
    }
  }

  // Edges with their blocker lists.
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
      auto b = segment_blockers(nodes[i].p, nodes[j].p, blocked);
      if (blocked) continue;
      EdgeProp ep;
      ep.w = dist(nodes[i].p, nodes[j].p);
      ep.b0 = static_cast<std::uint32_t>(blk.size());
      blk.insert(blk.end(), b.begin(), b.end());
      ep.b1 = static_cast<std::uint32_t>(blk.size());
      boost::add_edge(i, j, ep, g);
    }
  st.nodes = V;
  st.edges = boost::num_edges(g);
}

void SceneProblem::Impl::compute_bounds() const {
  // Lower bounds: each object with every other object removed (monotonicity).
  bnds_ready = true;
  bnds.resize(n);
  for (int k = 0; k < n; ++k) {
    ObjectSet R(n);
    for (int j = 0; j < n; ++j)
      if (j != k) R.add(j);
    auto D = exit_dists(R, nullptr);
    std::vector<Move> mv;
    moves_for(R, D, k, mv);
    for (const auto& m : mv) bnds[k].push_back(OptionBound{m.enter, m.leave, m.cost});
  }
}

SceneProblem::SceneProblem(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  impl_->s = scene;
  impl_->build();
}
SceneProblem::~SceneProblem() = default;

int SceneProblem::num_objects() const { return impl_->n; }
int SceneProblem::num_exits() const { return impl_->E; }
int SceneProblem::start() const { return impl_->s.start; }
double SceneProblem::travel(int from, int to) const { return impl_->travel[from][to]; }
const Scene& SceneProblem::scene() const { return impl_->s; }
const std::vector<Grasp>& SceneProblem::grasps(int k) const { return impl_->grasps.at(k); }
std::string SceneProblem::object_name(int k) const { return impl_->s.objects[k].name; }
std::string SceneProblem::exit_name(int e) const { return impl_->s.exits[e].name; }
const std::vector<OptionBound>& SceneProblem::bounds(int object) const {
  if (!impl_->bnds_ready) impl_->compute_bounds();
  return impl_->bnds[object];
}
OracleStats SceneProblem::stats() const { return impl_->st; }

std::vector<std::vector<int>> SceneProblem::interactions() const {
  // Sound (geometry/src/clusters.cpp): objects interact when they share an
  // independent group, proved through available() once, then cached.
  if (!impl_->inter) {
    std::vector<std::vector<int>> adj(impl_->n);
    for (const auto& g : independent_groups(*this).groups)
      for (int k : g)
        for (int j : g)
          if (j != k) adj[k].push_back(j);
    impl_->inter = std::move(adj);
  }
  return *impl_->inter;
}

void SceneProblem::available(const ObjectSet& removed, std::vector<Move>& out) const {
  Impl& im = *impl_;
  ++im.st.queries;
  std::string key(reinterpret_cast<const char*>(removed.data()), sizeof(std::uint64_t) * removed.words());
  if (auto it = im.cache.find(key); it != im.cache.end()) {
    ++im.st.cache_hits;
    out.insert(out.end(), it->second.begin(), it->second.end());
    return;
  }
  auto D = im.exit_dists(removed, nullptr);
  std::vector<Move> mv;
  for (int k = 0; k < im.n; ++k)
    if (!removed.has(k)) im.moves_for(removed, D, k, mv);
  out.insert(out.end(), mv.begin(), mv.end());
  std::size_t bytes = key.size() + mv.size() * sizeof(Move) + 64;
  if (im.cache_bytes + bytes > (std::size_t{256} << 20)) {
    im.cache.clear();
    im.cache_bytes = 0;
  }
  im.cache_bytes += bytes;
  im.cache.emplace(std::move(key), std::move(mv));
}

StepDetail SceneProblem::detail(const ObjectSet& removed, int k, int option) const {
  const Impl& im = *impl_;
  StepDetail sd;
  if (k < 0 || k >= im.n || removed.has(k) || option < 0 || option >= im.E * im.E) return sd;
  const int a = option / im.E, b = option % im.E;
  std::vector<std::vector<std::size_t>> pred;
  auto D = im.exit_dists(removed, &pred);
  double cost;
  int c = im.best_base(removed, D, k, a, b, cost);
  if (c < 0 || !std::isfinite(cost)) return sd;
  const BaseCand& bc = im.bases[k][c];
  auto chain = [&](int e) {
    std::vector<Point> pts;
    std::size_t v = static_cast<std::size_t>(bc.node);
    pts.push_back(im.nodes[v].p);
    while (v != static_cast<std::size_t>(im.exit_node[e])) {
      v = pred[e][v];
      pts.push_back(im.nodes[v].p);
    }
    return pts;  // base -> exit
  };
  sd.path_out = chain(b);
  sd.path_in = chain(a);
  std::reverse(sd.path_in.begin(), sd.path_in.end());
  sd.ok = true;
  sd.grasp = im.grasps[k][bc.grasp];
  sd.base = BasePose{bc.grasp, im.nodes[bc.node].p};
  sd.cost = cost;
  return sd;
}

double SceneProblem::distance(const ObjectSet& removed, Point from, Point to, std::vector<Point>* path) const {
  Impl& im = *impl_;
  bool blocked = false;
  for (Point p : {from, to}) {
    auto b = im.point_blockers(p, blocked);
    if (blocked || !all_removed(b, removed)) return kInf;
  }
  const std::size_t V = im.nodes.size();
  const std::size_t s = boost::add_vertex(im.g), t = boost::add_vertex(im.g);
  const Point pts[2] = {from, to};
  const std::size_t ids[2] = {s, t};
  for (int w = 0; w < 2; ++w)
    for (std::size_t v = 0; v < V; ++v) {
      if (!all_removed(im.nodes[v].blockers, removed)) continue;
      auto b = im.segment_blockers(pts[w], im.nodes[v].p, blocked, &removed);
      if (!blocked && b.empty()) boost::add_edge(ids[w], v, EdgeProp{dist(pts[w], im.nodes[v].p), 0, 0}, im.g);
    }
  {
    auto b = im.segment_blockers(from, to, blocked, &removed);
    if (!blocked && b.empty()) boost::add_edge(s, t, EdgeProp{dist(from, to), 0, 0}, im.g);
  }
  std::vector<double> d;
  std::vector<std::size_t> pred;
  im.dijkstra(removed, s, d, &pred);
  double out = d[t];
  if (path && std::isfinite(out)) {
    path->clear();
    for (std::size_t v = t;; v = pred[v]) {
      path->push_back(v == s ? from : v == t ? to : im.nodes[v].p);
      if (v == s) break;
    }
    std::reverse(path->begin(), path->end());
  }
  boost::clear_vertex(t, im.g);
  boost::clear_vertex(s, im.g);
  boost::remove_vertex(t, im.g);
  boost::remove_vertex(s, im.g);
  return out;
}

}  // namespace crp::geo
