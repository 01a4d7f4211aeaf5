// The oracle's stages as separate contracts (geometry/src: cspace, visgraph,
// bases, queries, caches): distance() is safe from two threads at once, the
// projection memo (docs/scene.md, "Projection memo") never changes an
// answer, and ClusteredProblem computes its groups once, on demand.
#include "fixtures.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstring>
#include <iostream>
#include <random>
#include <functional>
#include <thread>

using namespace crp::geo;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_moves(const std::vector<crp::Move>& a, const std::vector<crp::Move>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].object != b[i].object || a[i].option != b[i].option || a[i].enter != b[i].enter ||
        a[i].leave != b[i].leave || !same_bits(a[i].cost, b[i].cost))
      return false;
  return true;
}

crp::ObjectSet random_state(int n, std::mt19937_64& rng) {
  crp::ObjectSet R(n);
  for (int k = 0; k < n; ++k)
    if (rng() % 3 == 0) R.add(k);
  return R;
}

}  // namespace

TEST_CASE("distance() from two threads gives the sequential answers", "[oracle][threads]") {
  SceneGenSpec g;
  g.setting = "SRO";
  g.objects = 10;
  g.exits = 2;
  g.obstacles = 1;
  g.seed = 4;
  const Scene s = generate_scene(g);
  const SceneProblem p(s);
  const int n = p.num_objects();
  struct Query {
    crp::ObjectSet R;
    Point from, to;
  };
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> coord(0.0, 1.0);
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (auto q : s.workspace) {
    x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
  }
  std::vector<Query> qs;
  for (int i = 0; i < 40; ++i) {
    Point a = i % 2 ? s.exits[0].mid() : Point{x0 + coord(rng) * (x1 - x0), y0 + coord(rng) * (y1 - y0)};
    Point b{x0 + coord(rng) * (x1 - x0), y0 + coord(rng) * (y1 - y0)};
    qs.push_back({random_state(n, rng), a, b});
  }
  std::vector<double> seq;
  std::vector<std::vector<Point>> seq_path;
  for (const auto& q : qs) {
    std::vector<Point> path;
    seq.push_back(p.distance(q.R, q.from, q.to, &path));
    seq_path.push_back(path);
  }
  int finite = 0;
  for (double d : seq) finite += std::isfinite(d);
  CHECK(finite >= 10);  // the queries do search (not only points in collision)
  CHECK(finite < 40);

  // Both threads run every query, in opposite orders, at the same time.
  std::vector<double> ta(qs.size()), tb(qs.size());
  std::vector<std::vector<Point>> pa(qs.size()), pb(qs.size());
  std::thread A([&] {
    for (std::size_t i = 0; i < qs.size(); ++i) ta[i] = p.distance(qs[i].R, qs[i].from, qs[i].to, &pa[i]);
  });
  std::thread B([&] {
    for (std::size_t i = qs.size(); i-- > 0;) tb[i] = p.distance(qs[i].R, qs[i].from, qs[i].to, &pb[i]);
  });
  A.join();
  B.join();
  for (std::size_t i = 0; i < qs.size(); ++i) {
    INFO("query " << i);
    CHECK(same_bits(ta[i], seq[i]));
    CHECK(same_bits(tb[i], seq[i]));
    if (std::isfinite(seq[i])) {
      CHECK(pa[i].size() == seq_path[i].size());
      CHECK(pb[i].size() == seq_path[i].size());
    }
  }
  // The shared graph is untouched: the same answers once more, and the stats still count its own nodes only.
  CHECK(same_bits(p.distance(qs[1].R, qs[1].from, qs[1].to), seq[1]));
  CHECK(p.stats().nodes > 0);
}

TEST_CASE("available() and detail() from two threads give the sequential answers", "[oracle][threads]") {
  SceneGenSpec g;
  g.setting = "SRN";
  g.objects = 12;
  g.exits = 2;
  g.seed = 8;
  const Scene s = generate_scene(g);
  const SceneProblem seq_p(s), par_p(s, OracleOptions{.memo_warmup = 0});
  const int n = seq_p.num_objects();
  std::mt19937_64 rng(5);
  std::vector<crp::ObjectSet> states;
  for (int i = 0; i < 60; ++i) states.push_back(random_state(n, rng));
  std::vector<std::vector<crp::Move>> seq(states.size());
  std::vector<double> seq_detail(states.size(), -1);
  for (std::size_t i = 0; i < states.size(); ++i) {
    seq_p.available(states[i], seq[i]);
    if (!seq[i].empty()) seq_detail[i] = seq_p.detail(states[i], seq[i][0].object, seq[i][0].option).cost;
  }
  std::vector<std::vector<crp::Move>> ta(states.size()), tb(states.size());
  std::vector<double> da(states.size(), -1), db(states.size(), -1);
  auto work = [&](std::vector<std::vector<crp::Move>>& out, std::vector<double>& det, bool reverse) {
    for (std::size_t j = 0; j < states.size(); ++j) {
      const std::size_t i = reverse ? states.size() - 1 - j : j;
      par_p.available(states[i], out[i]);
      if (!out[i].empty()) det[i] = par_p.detail(states[i], out[i][0].object, out[i][0].option).cost;
    }
  };
  std::thread A(work, std::ref(ta), std::ref(da), false), B(work, std::ref(tb), std::ref(db), true);
  A.join();
  B.join();
  int moves = 0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    INFO("state " << i);
    CHECK(same_moves(ta[i], seq[i]));
    CHECK(same_moves(tb[i], seq[i]));
    CHECK(same_bits(da[i], seq_detail[i]));
    CHECK(same_bits(db[i], seq_detail[i]));
    moves += static_cast<int>(seq[i].size());
  }
  CHECK(moves > 0);
  CHECK(par_p.stats().queries == 2 * states.size());
}

TEST_CASE("projection memo on and off give bit-identical available() on random states", "[oracle][memo]") {
  const char* settings[] = {"SRN", "SRO", "SAN", "CRN", "SAO", "CAN"};
  int scenes = 0, states = 0;
  std::uint64_t memo_hits = 0;
  for (int i = 0; i < 12; ++i) {
    SceneGenSpec g;
    g.setting = settings[i % 6];
    g.objects = 8 + i % 5;
    g.exits = 1 + i % 2;
    g.obstacles = g.setting[0] == 'S' ? i % 2 : 0;  // cluttered scenes leave no room
    g.seed = static_cast<std::uint64_t>(30 + i);
    const Scene s = generate_scene(g);
    const SceneProblem on(s, OracleOptions{.memo_warmup = 0}), off(s, OracleOptions{.projection_memo = false});
    const int n = on.num_objects();
    std::mt19937_64 rng(1000 + i);
    INFO("setting " << g.setting << " objects " << g.objects << " seed " << g.seed);
    // Random states, and removal walks through the available moves (the
    // states a search visits), each answered by both oracles.
    for (int t = 0; t < 60; ++t) {
      const crp::ObjectSet R = random_state(n, rng);
      std::vector<crp::Move> a, b;
      on.available(R, a);
      off.available(R, b);
      REQUIRE(same_moves(a, b));
      ++states;
    }
    for (int walk = 0; walk < 4; ++walk) {
      crp::ObjectSet R(n);
      while (true) {
        std::vector<crp::Move> a, b;
        on.available(R, a);
        off.available(R, b);
        REQUIRE(same_moves(a, b));
        ++states;
        if (a.empty()) break;
        R.add(a[rng() % a.size()].object);
      }
    }
    CHECK(off.stats().memo_hits == 0);
    memo_hits += on.stats().memo_hits;
    ++scenes;
  }
  CHECK(scenes == 12);
  CHECK(states >= 12 * 60);
  CHECK(memo_hits > 0);  // the memo did answer (not only the state cache)
}

TEST_CASE("the memo answers far objects from states that differ elsewhere", "[oracle][memo]") {
  // Two objects in opposite corners of a large room: neither's paths come
  // near the other, so each object's moves are keyed on nothing of the other.
  nlohmann::json j = test::room();
  j["objects"].push_back(test::rect("west", 150, 800, 145, 30, 90));
  j["objects"].push_back(test::rect("east", 850, 800, 145, 30, 90));
  j["objects"].push_back(test::rect("mid", 500, 300, 145, 30, 0));
  const SceneProblem p(parse_scene(j), OracleOptions{.memo_warmup = 0});
  crp::ObjectSet none(3);
  std::vector<crp::Move> a, b;
  p.available(none, a);
  const auto before = p.stats();
  crp::ObjectSet west_gone(3);
  west_gone.add(0);
  p.available(west_gone, b);  // east and mid: their keys ignore west
  const auto after = p.stats();
  CHECK(after.cache_hits == before.cache_hits);  // a new state...
  CHECK(after.memo_hits == before.memo_hits + 2);  // ...answered from the memo
  CHECK(after.dijkstra_runs == before.dijkstra_runs);  // without a search
  const SceneProblem off(parse_scene(j), OracleOptions{.projection_memo = false});
  std::vector<crp::Move> c;
  off.available(west_gone, c);
  CHECK(same_moves(b, c));
}

TEST_CASE("ClusteredProblem forwards the oracle and proves its groups once", "[clusters]") {
  nlohmann::json j = test::room();
  j["objects"].push_back(test::rect("west", 150, 800, 145, 30, 90));
  j["objects"].push_back(test::rect("east", 850, 800, 145, 30, 90));
  const SceneProblem p(parse_scene(j));
  const ClusteredProblem cp(p);
  CHECK(cp.num_objects() == 2);
  CHECK(cp.object_name(1) == "east");
  CHECK(&cp.inner() == &p);
  const auto q0 = p.stats().queries;
  const auto adj = cp.interactions();  // the check runs now, through p
  const auto q1 = p.stats().queries;
  CHECK(q1 > q0);
  CHECK(cp.interactions() == adj);  // ...and not again
  CHECK(p.stats().queries == q1);
  REQUIRE(adj.size() == 2);
  CHECK(adj[0].empty());  // two independent groups
  CHECK(adj[1].empty());
  CHECK(cp.groups().groups == std::vector<std::vector<int>>{{0}, {1}});
  const auto bare = p.interactions();  // the oracle itself claims no independence
  CHECK(bare == std::vector<std::vector<int>>{{1}, {0}});
}

// What the memo saves on a whole search (hidden: run
// `test_geometry "[memo-bench]"`; one line per scene): the same astar run on
// memo on and off, counted in Dijkstra searches, timed for information.
TEST_CASE("projection memo: Dijkstra searches of astar runs, memo on vs off", "[.][memo-bench]") {
  for (const char* setting : {"SRN", "SAN", "SRO", "CRN"})
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      SceneGenSpec g;
      g.setting = setting;
      g.objects = 30;
      g.exits = 2;
      g.seed = seed;
      const Scene s = generate_scene(g);
      crp::Result r[2];
      std::uint64_t runs[2];
      double secs[2];
      for (int memo = 0; memo < 2; ++memo) {
        const SceneProblem p(s, OracleOptions{.projection_memo = memo == 1});
        crp::RunOptions opt;
        opt.limits.max_expansions = 3000;
        const auto t0 = std::chrono::steady_clock::now();
        r[memo] = crp::solve(ClusteredProblem(p), crp::parse_solver_spec("astar"), opt);
        secs[memo] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        runs[memo] = p.stats().dijkstra_runs;
      }
      std::cout << setting << " n=30 k=2 seed=" << seed << ": expanded " << r[0].expanded << ", dijkstra off "
                << runs[0] << " on " << runs[1] << ", s off " << secs[0] << " on " << secs[1] << "\n";
      CHECK(r[0].expanded == r[1].expanded);
      CHECK(same_bits(r[0].cost, r[1].cost));
    }
}
