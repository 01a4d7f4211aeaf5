// Object clustering on scenes (paper Section 5.1: an independent-clusters
// scene where the solvers' cluster decomposition must match a whole-scene
// solve): the exact, sound group check of geometry/src/clusters.cpp behind
// ClusteredProblem::interactions(), and astar's decomposition against dp.
#include "fixtures.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <numeric>

using namespace crp::geo;
using nlohmann::json;

namespace {

json box(double x0, double y0, double x1, double y1) {
  return {{"polygon", {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}};
}

// `count` horizontal 145 x 30 rectangles stacked upwards from (cx, y0), 60
// apart (30 between long sides): an inner one has a neighbour inside its base
// disc on both sides, so it waits until one of them is gone.
void add_stack(json& j, const std::string& prefix, double cx, double y0, int count) {
  for (int i = 0; i < count; ++i) j["objects"].push_back(test::rect(prefix + std::to_string(i), cx, y0 + 60.0 * i, 145, 30, 0));
}

// `count` 145 x 30 rectangles side by side, long axes at `angle` (pointing at
// the exit), 60 apart across: the inner ones wait for a neighbour, and each
// one's cheapest base pose lies where a neighbour stands, so not every object
// can get its lower bound and the search has work to do.
void add_row(json& j, const std::string& prefix, double cx, double cy, double angle, int count) {
  const double a = angle * std::acos(-1.0) / 180.0;
  const double px = -std::sin(a), py = std::cos(a);  // across the long axis
  for (int i = 0; i < count; ++i) {
    const double t = 60.0 * (i - (count - 1) / 2.0);
    j["objects"].push_back(test::rect(prefix + std::to_string(i), cx + t * px, cy + t * py, 145, 30, angle));
  }
}

// Three well-separated rows (4 + 3 + 3 objects) in the 1000 x 1000 room:
// lower left, lower right, and top centre; each points at exit S, and the
// paths from S to one row pass far from the others.
json clusters_scene(bool two_exits) {
  json j = test::room(two_exits);
  j["name"] = "independent-clusters";
  add_row(j, "a", 220, 330, 130, 4);
  add_row(j, "b", 780, 330, 50, 3);
  add_row(j, "c", 500, 720, 90, 3);
  return j;
}

std::vector<std::vector<int>> components_of(const crp::Problem& p) {
  const int n = p.num_objects();
  std::vector<int> root(n);
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int x) {
    while (root[x] != x) x = root[x];
    return x;
  };
  const auto adj = p.interactions();
  REQUIRE(static_cast<int>(adj.size()) == n);
  for (int k = 0; k < n; ++k)
    for (int j : adj[k]) {
      REQUIRE(j >= 0);
      REQUIRE(j < n);
      root[std::max(find(k), find(j))] = std::min(find(k), find(j));
    }
  std::vector<std::vector<int>> out;
  std::vector<int> at(n, -1);
  for (int k = 0; k < n; ++k) {
    const int r = find(k);
    if (at[r] < 0) {
      at[r] = static_cast<int>(out.size());
      out.emplace_back();
    }
    out[at[r]].push_back(k);
  }
  return out;
}

bool offers(const crp::Problem& p, const crp::ObjectSet& R, int k) {
  std::vector<crp::Move> mv;
  p.available(R, mv);
  return std::any_of(mv.begin(), mv.end(), [&](const crp::Move& m) { return m.object == k; });
}

crp::Result run(const crp::Problem& p, const char* spec) {
  crp::RunOptions opt;
  opt.seed = 7;
  return crp::solve(p, crp::parse_solver_spec(spec), opt);
}

// Exhaustive soundness: with everything outside k's group put back, every
// object's moves are unchanged, in every state (n <= 10).
void require_moves_local(const crp::Problem& p, const std::vector<std::vector<int>>& groups) {
  const int n = p.num_objects();
  std::vector<int> group_of(n, -1);
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (int k : groups[g]) group_of[k] = static_cast<int>(g);
  for (std::uint32_t mask = 0; mask < (1u << n); ++mask) {
    crp::ObjectSet R(n);
    for (int k = 0; k < n; ++k)
      if (mask >> k & 1u) R.add(k);
    std::vector<crp::Move> all;
    p.available(R, all);
    for (std::size_t g = 0; g < groups.size(); ++g) {
      crp::ObjectSet local(n);
      for (int k : groups[g])
        if (R.has(k)) local.add(k);
      std::vector<crp::Move> mine, there;
      p.available(local, there);
      for (const auto& m : all)
        if (group_of[m.object] == static_cast<int>(g)) mine.push_back(m);
      std::vector<crp::Move> there_g;
      for (const auto& m : there)
        if (group_of[m.object] == static_cast<int>(g)) there_g.push_back(m);
      INFO("state mask " << mask << " group " << g);
      REQUIRE(mine.size() == there_g.size());
      for (std::size_t i = 0; i < mine.size(); ++i) {
        CHECK(mine[i].object == there_g[i].object);
        CHECK(mine[i].option == there_g[i].option);
        CHECK(mine[i].cost == there_g[i].cost);
      }
    }
  }
}

}  // namespace

TEST_CASE("independent clusters: interactions() finds the rows and astar's decomposition matches dp", "[clusters]") {
  const json doc = clusters_scene(false);
  {
    std::ofstream f(std::string(CRP_TEST_TMP) + "/clusters-scene.json");
    f << doc.dump(1) << "\n";  // for `crp scene render` by hand
  }
  SceneProblem p(parse_scene(doc));
  const ClusteredProblem cp(p);
  REQUIRE(p.num_objects() == 10);
  const crp::ObjectSet none(10);
  CHECK(offers(p, none, 0));
  CHECK_FALSE(offers(p, none, 1));  // a1 and a2 wait for a neighbour
  CHECK_FALSE(offers(p, none, 2));
  CHECK_FALSE(offers(p, none, 5));  // b1
  CHECK_FALSE(offers(p, none, 8));  // c1

  const std::vector<std::vector<int>> expected = {{0, 1, 2, 3}, {4, 5, 6}, {7, 8, 9}};
  const IndependentGroups ig = independent_groups(p);
  CHECK_FALSE(ig.fallback);
  CHECK(ig.groups == expected);
  CHECK(ig.candidates == 3);
  CHECK(ig.merges == 0);
  CHECK(ig.states + ig.skipped == 15 + 7 + 7);  // every proper subset of every group, once
  CHECK(ig.queries <= 2 * ig.states);
  CHECK(components_of(cp) == expected);
  CHECK(cp.groups().groups == expected);
  // The bare oracle does no interaction analysis: one component.
  CHECK(components_of(p).size() == 1);

  const auto dp = run(p, "dp");
  // Level 2: the requirement landmarks (level 3, the default) pay for every
  // row's wait at the root and close the search with no expansion (checked
  // at the end), which would hide what clustering saves.
  const auto as = run(cp, "astar:bound=2");
  const auto flat = run(cp, "astar:bound=2,clustering=0");
  const auto bare = run(p, "astar:bound=2");
  REQUIRE(bare.status == crp::Status::optimal);
  CHECK(bare.cost == Approx(dp.cost).epsilon(1e-9));
  CHECK(bare.expanded > as.expanded);  // no groups: the probe, then the flat search
  REQUIRE(dp.status == crp::Status::optimal);
  REQUIRE(as.status == crp::Status::optimal);
  REQUIRE(flat.status == crp::Status::optimal);
  CHECK(as.cost == Approx(dp.cost).epsilon(1e-9));
  CHECK(flat.cost == Approx(dp.cost).epsilon(1e-9));
  REQUIRE(as.steps.size() == 10);
  CHECK(crp::plan_cost(p, as.steps) == Approx(as.cost).epsilon(1e-9));
  std::cout << "clusters scene: dp " << dp.cost << " expanded " << dp.expanded << "; astar " << as.expanded << "; flat " << flat.expanded << "\n";
  CHECK(as.expanded < flat.expanded);
  // Far below the whole-scene search: at most the groups' 2^4 + 2^3 + 2^3 sets.
  CHECK(as.expanded <= 16 + 8 + 8);
  const auto lm = run(p, "astar");
  REQUIRE(lm.status == crp::Status::optimal);
  CHECK(lm.cost == Approx(dp.cost).epsilon(1e-9));
  CHECK(lm.expanded < flat.expanded);
}

TEST_CASE("the check caps: a group over max_group, or the state budget, gives one group of all", "[clusters]") {
  SceneProblem p(parse_scene(clusters_scene(false)));
  const std::vector<std::vector<int>> all = {{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}};
  const IndependentGroups small = independent_groups(p, 3);  // the 4-stack is too big to check
  CHECK(small.fallback);
  CHECK(small.groups == all);
  const IndependentGroups budget = independent_groups(p, 12, 10);  // runs out inside the second group
  CHECK(budget.fallback);
  CHECK(budget.groups == all);
  CHECK(budget.states == 10);
  CHECK_THROWS_AS(independent_groups(p, 0), crp::UsageError);
}

TEST_CASE("a group that blocks the only way to another is merged with it", "[clusters]") {
  // A wall across the room at y = 500 with one gap, plugged by p0; the stack
  // of a's lies far behind it, but is unreachable until the plug is gone.
  json j = test::room();
  j["name"] = "plugged-gap";
  j["obstacles"] = {box(0, 490, 400, 510), box(600, 490, 1000, 510)};
  j["objects"].push_back(test::rect("p0", 500, 500, 145, 30, 0));
  j["objects"].push_back(test::rect("p1", 330, 430, 145, 30, 0));
  add_stack(j, "a", 500, 760, 3);
  SceneProblem p(parse_scene(j));
  const crp::ObjectSet none(5);
  REQUIRE(offers(p, none, 0));
  CHECK_FALSE(offers(p, none, 2));
  CHECK_FALSE(offers(p, none, 4));
  crp::ObjectSet plug_gone(5);
  plug_gone.add(0);
  CHECK(offers(p, plug_gone, 2));

  const IndependentGroups ig = independent_groups(p);
  CHECK(ig.candidates == 2);  // {p0, p1} and the stack look separate
  CHECK(ig.merges >= 1);
  CHECK_FALSE(ig.fallback);
  CHECK(ig.groups == std::vector<std::vector<int>>{{0, 1, 2, 3, 4}});
  CHECK(components_of(ClusteredProblem(p)).size() == 1);

  const auto dp = run(p, "dp");
  const auto as = run(ClusteredProblem(p), "astar");
  REQUIRE(dp.status == crp::Status::optimal);
  REQUIRE(as.status == crp::Status::optimal);
  CHECK(as.cost == Approx(dp.cost).epsilon(1e-9));
  CHECK(crp::plan_cost(p, as.steps) == Approx(as.cost).epsilon(1e-9));
}

TEST_CASE("a far object that only lengthens the way to a group is merged with it", "[clusters]") {
  // d stands on the straight way from exit S to the row of c's, far from
  // them (no availability changes): only costs tell, and bitwise they do.
  json j = test::room();
  j["name"] = "detour";
  add_row(j, "c", 500, 720, 90, 3);
  j["objects"].push_back(test::rect("d", 500, 330, 190, 30, 0));
  SceneProblem p(parse_scene(j));
  const crp::ObjectSet none(4);
  crp::ObjectSet d_gone(4);
  d_gone.add(3);
  REQUIRE(offers(p, none, 0));
  REQUIRE(offers(p, none, 3));
  auto cost = [&](const crp::ObjectSet& R, int k) {
    std::vector<crp::Move> mv;
    p.available(R, mv);
    double c = crp::kInf;
    for (const auto& m : mv)
      if (m.object == k) c = std::min(c, m.cost);
    return c;
  };
  CHECK(cost(d_gone, 0) < cost(none, 0));  // the way to c0 is straighter without d

  const IndependentGroups ig = independent_groups(p);
  CHECK(ig.candidates == 2);
  CHECK(ig.merges == 1);
  CHECK_FALSE(ig.fallback);
  CHECK(ig.groups == std::vector<std::vector<int>>{{0, 1, 2, 3}});
  const auto dp = run(p, "dp");
  const auto as = run(ClusteredProblem(p), "astar");
  REQUIRE(dp.status == crp::Status::optimal);
  REQUIRE(as.status == crp::Status::optimal);
  CHECK(as.cost == Approx(dp.cost).epsilon(1e-9));
}

TEST_CASE("two exits with travel between them: clustering changes nothing", "[clusters]") {
  SceneProblem p(parse_scene(clusters_scene(true)));
  const ClusteredProblem cp(p);
  REQUIRE(p.num_exits() == 2);
  REQUIRE(p.travel(0, 1) > 0);
  const auto dp = run(p, "dp");
  const auto as = run(cp, "astar");
  const auto flat = run(cp, "astar:clustering=0");
  REQUIRE(dp.status == crp::Status::optimal);
  REQUIRE(as.status == crp::Status::optimal);
  CHECK(as.cost == Approx(dp.cost).epsilon(1e-9));
  CHECK(crp::plan_cost(p, as.steps) == Approx(as.cost).epsilon(1e-9));
  // The robot's exit matters, so astar does not decompose: the same search.
  CHECK(as.expanded == flat.expanded);
  CHECK(as.cost == flat.cost);
}

TEST_CASE("soundness sweep: astar with clustering equals dp on small generated scenes", "[clusters]") {
  const char* settings[] = {"SRN", "SAN", "SRO", "CRN", "SAO"};
  int splits = 0, scenes = 0;
  for (int i = 0; i < 10; ++i) {
    SceneGenSpec g;
    g.setting = settings[i % 5];
    g.objects = 6 + i % 3;
    g.exits = 1;
    g.seed = static_cast<std::uint64_t>(100 + i);
    SceneProblem p(generate_scene(g));
    INFO("setting " << g.setting << " objects " << g.objects << " seed " << g.seed);
    const IndependentGroups ig = independent_groups(p);
    // A partition of every object, each group sorted.
    std::vector<int> seen;
    for (const auto& gr : ig.groups) {
      CHECK(std::is_sorted(gr.begin(), gr.end()));
      seen.insert(seen.end(), gr.begin(), gr.end());
    }
    std::sort(seen.begin(), seen.end());
    std::vector<int> every(p.num_objects());
    std::iota(every.begin(), every.end(), 0);
    REQUIRE(seen == every);
    const ClusteredProblem cp(p);
    CHECK(components_of(cp) == ig.groups);
    if (ig.groups.size() > 1) {
      ++splits;
      require_moves_local(p, ig.groups);
    }
    ++scenes;
    const auto dp = run(p, "dp");
    const auto as = run(cp, "astar");
    REQUIRE(as.status == dp.status);
    if (dp.status == crp::Status::optimal) {
      CHECK(as.cost == Approx(dp.cost).epsilon(1e-9));
      CHECK(crp::plan_cost(p, as.steps) == Approx(as.cost).epsilon(1e-9));
    }
  }
  std::cout << "clusters sweep: " << splits << " of " << scenes << " generated scenes split into groups\n";
  CHECK(scenes == 10);
  CHECK(splits >= 1);  // the sweep does exercise split scenes (3 of 10 when written)
}

// Cost of the group check on the benchmark's kind of scenes (hidden: run
// `test_geometry "[clusters-bench]"`; prints one line per scene).
TEST_CASE("cost of the group check on generated scenes of 20 and 40 objects", "[.][clusters-bench]") {
  for (const char* setting : {"SRN", "SRO", "SAN", "CRN"})
    for (int n : {20, 40})
      for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        SceneGenSpec g;
        g.setting = setting;
        g.objects = n;
        g.exits = 1;
        g.seed = seed;
        SceneProblem p(generate_scene(g));
        p.bounds(0);  // computed by every exact solver anyway; not part of the check's cost
        const auto t0 = std::chrono::steady_clock::now();
        const IndependentGroups ig = independent_groups(p);
        const double ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::size_t largest = 0, total = 0;
        for (const auto& gr : ig.groups) {
          largest = std::max(largest, gr.size());
          total += gr.size();
        }
        std::cout << setting << " n=" << n << " seed=" << seed << ": groups " << ig.groups.size() << " (largest "
                  << largest << "), candidates " << ig.candidates << ", merges " << ig.merges << ", states "
                  << ig.states << ", skipped " << ig.skipped << ", queries " << ig.queries << ", fallback "
                  << ig.fallback << ", " << ms << " ms\n";
        CHECK(ig.states <= 4096);
        CHECK(total == static_cast<std::size_t>(n));
      }
}
