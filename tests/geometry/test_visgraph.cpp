// White-box tests of the scene oracle's searches (geometry/src/visgraph.hpp,
// queries.hpp; paper Section 3.2's shortest paths among the obstacles still
// present). The hot-path Dijkstra over compressed rows is checked against
// Boost.Graph's on the same graph, its early stop against the full search,
// and the one-search-per-exit point distances (the Voronoi regions') against
// the query-graph shortest path, in random states of generated scenes with
// static obstacles.
#include "../../geometry/src/pipeline.hpp"  // white-box: the built stages
#include "../../geometry/src/queries.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace crp;
using namespace crp::geo;
using namespace crp::geo::detail;

namespace {

Pipeline scene_pipeline(const char* setting, int exits, std::uint64_t seed) {
  SceneGenSpec g;
  g.setting = setting;
  g.objects = 16;
  g.exits = exits;
  g.obstacles = 3;
  g.seed = seed;
  return build_pipeline(generate_scene(g));
}

// A random removed set: each object gone with probability q.
ObjectSet random_state(int n, double q, std::mt19937_64& rng) {
  std::bernoulli_distribution gone(q);
  ObjectSet R(n);
  for (int k = 0; k < n; ++k)
    if (gone(rng)) R.add(k);
  return R;
}

}  // namespace

TEST_CASE("the compressed-row Dijkstra equals Boost.Graph's, and its early stop the full search", "[visgraph]") {
  std::mt19937_64 rng(11);
  int searches = 0, reached = 0, stopped_early = 0;
  for (const char* setting : {"SRN", "CAO"})
    for (int exits = 1; exits <= 3; ++exits) {
      const Pipeline p = scene_pipeline(setting, exits, 70 + static_cast<std::uint64_t>(exits));
      for (int trial = 0; trial < 6; ++trial) {
        const ObjectSet R = random_state(p.n, 0.2 * trial, rng);
        for (int e = 0; e < p.E; ++e) {
          if (p.vg.exit_node[e] < 0) continue;
          const auto src = static_cast<std::size_t>(p.vg.exit_node[e]);
          std::vector<double> fast, boost_d;
          std::vector<std::size_t> fast_pred, boost_pred;
          const bool ok = p.vg.dijkstra(R, src, fast, &fast_pred);
          REQUIRE(ok == p.vg.dijkstra(p.vg.g, R, src, boost_d, &boost_pred));
          REQUIRE(fast.size() == boost_d.size());
          for (std::size_t v = 0; v < fast.size(); ++v) {
            INFO(setting << " exits " << exits << " trial " << trial << " exit " << e << " node " << v);
            // The same sums along shortest paths: equal up to ties between
            // paths whose lengths differ only by rounding.
            if (std::isinf(boost_d[v])) CHECK(std::isinf(fast[v]));
            else CHECK(fast[v] == Approx(boost_d[v]).epsilon(1e-12));
            reached += std::isfinite(fast[v]);
          }
          // Early stop at one object's base poses: those are final.
          const int k = static_cast<int>(rng() % static_cast<std::uint64_t>(p.n));
          const std::vector<int> targets = base_nodes(p, k);
          std::vector<double> part;
          std::vector<std::size_t> part_pred;
          p.vg.dijkstra(R, src, part, &part_pred, &targets);
          std::size_t settled_unreached = 0;
          for (int t : targets) {
            CHECK(part[t] == fast[t]);
            CHECK(part_pred[t] == fast_pred[t]);
          }
          for (std::size_t v = 0; v < part.size(); ++v) settled_unreached += std::isinf(part[v]) && std::isfinite(fast[v]);
          stopped_early += settled_unreached > 0;
          ++searches;
        }
      }
    }
  CHECK(searches > 50);
  CHECK(reached > 10000);
  CHECK(stopped_early > 0);  // the early stop really skips part of the graph
}

TEST_CASE("point distances from one search per exit equal the query-graph shortest paths", "[visgraph]") {
  std::mt19937_64 rng(12);
  int finite = 0, blocked = 0;
  for (const char* setting : {"SRN", "CAO"})
    for (int exits = 2; exits <= 3; ++exits) {
      const Pipeline p = scene_pipeline(setting, exits, 70 + static_cast<std::uint64_t>(exits));
      Counters c;
      double x0 = kInf, y0 = kInf, x1 = -kInf, y1 = -kInf;
      for (const Point& v : p.s.workspace) x0 = std::min(x0, v.x), y0 = std::min(y0, v.y), x1 = std::max(x1, v.x), y1 = std::max(y1, v.y);
      std::uniform_real_distribution<double> ux(x0, x1), uy(y0, y1);
      for (int trial = 0; trial < 4; ++trial) {
        const ObjectSet R = random_state(p.n, 0.3 * trial, rng);
        const ExitDists D = exit_dists(p, R, nullptr, c);
        for (int i = 0; i < 25; ++i) {
          const Point q{ux(rng), uy(rng)};
          const std::vector<double> d = point_exit_dists(p, R, D, q);
          for (int e = 0; e < p.E; ++e) {
            const double ref = shortest_path(p, R, p.s.exits[e].mid(), q, nullptr, c);
            INFO(setting << " exits " << exits << " trial " << trial << " point " << q.x << "," << q.y << " exit " << e);
            if (std::isinf(ref)) {
              CHECK(std::isinf(d[e]));
              ++blocked;
            } else {
              CHECK(d[e] == Approx(ref).epsilon(1e-12));
              ++finite;
            }
          }
        }
      }
    }
  CHECK(finite > 200);
  CHECK(blocked > 0);  // points inside obstacles or walled off are met too
}
