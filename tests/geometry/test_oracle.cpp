// The scene cost oracle (paper Section 3.2) behind crp::Problem: blocking by
// neighbours (reachability and finger clearance), monotonicity and lower
// bounds, and the solver suite on generated scenes (astar == dp, heuristics
// never below the optimum).
#include "fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace crp::geo;
using nlohmann::json;
using test::box;
using test::offers;

namespace {
double cost_of(const crp::Problem& p, const crp::ObjectSet& R, int k, int option) {
  std::vector<crp::Move> mv;
  p.available(R, mv);
  for (const auto& m : mv)
    if (m.object == k && m.option == option) return m.cost;
  return crp::kInf;
}
}  // namespace

TEST_CASE("an object in a pocket is unreachable until the plug is removed", "[oracle]") {
  json j = test::room();
  j["obstacles"] = {box(380, 450, 400, 800), box(600, 450, 620, 800), box(400, 780, 600, 800)};
  j["objects"].push_back(test::rect("a", 500, 600, 145, 30, 0));   // inside the U-shaped pocket
  j["objects"].push_back(test::rect("b", 500, 430, 190, 30, 0));   // plugs the pocket's mouth
  Scene s = parse_scene(j);
  SceneProblem p(s);
  crp::ObjectSet none(2), b_gone(2);
  b_gone.add(1);
  CHECK(offers(p, none, 1));
  CHECK_FALSE(offers(p, none, 0));
  REQUIRE(offers(p, b_gone, 0));
  // The robot has to drive into the pocket: at least exit -> (500, 552) and back.
  double c = cost_of(p, b_gone, 0, 0);
  CHECK(c >= 2 * 552 - 1e-6);
  CHECK_FALSE(p.bounds(0).empty());
  CHECK(p.bounds(0)[0].cost <= c + 1e-9);
  // The pocket's interior is walled off while b is there.
  CHECK(std::isinf(p.distance(none, s.exits[0].mid(), {500, 540})));
  CHECK(std::isfinite(p.distance(b_gone, s.exits[0].mid(), {500, 540})));
  // Plan: b, then a.
  CHECK(crp::plan_cost(p, {{1, 0, 0, 0, 0}, {0, 0, 0, 0, 0}}) < crp::kInf);
  CHECK(std::isinf(crp::plan_cost(p, {{0, 0, 0, 0, 0}, {1, 0, 0, 0, 0}})));
}

TEST_CASE("a grasp is blocked by a neighbour inside its finger clearance", "[oracle]") {
  json j = test::room();
  j["planner"] = {{"grasp_positions", 1}, {"base_angles", {0}}};
  j["objects"].push_back(test::rect("a", 500, 500, 145, 30, 0));
  // c lies 8 above a's top side, along all of it: closer than the 14-deep
  // finger wherever a grasp on that side puts it (an upright c would leave
  // grasp windows beside it, which the exact windows find). c overhangs a's
  // right end, where c itself can be grasped.
  j["objects"].push_back(test::rect("c", 530, 515 + 8 + 15, 200, 30, 0));
  Scene s = parse_scene(j);
  SceneProblem p(s);
  REQUIRE(p.grasps(0).size() == 1);
  crp::ObjectSet none(2), c_gone(2);
  c_gone.add(1);
  // The base pose below a is free and reachable, so only the finger blocks.
  CHECK(std::isfinite(p.distance(none, s.exits[0].mid(), {500, 452})));
  CHECK_FALSE(offers(p, none, 0));
  CHECK(offers(p, none, 1));
  REQUIRE(offers(p, c_gone, 0));
  StepDetail d = p.detail(c_gone, 0, 0);
  REQUIRE(d.ok);
  CHECK(d.base.at.x == Approx(500));
  CHECK(d.base.at.y == Approx(452));
  CHECK(d.cost == Approx(2 * std::hypot(0.0, 452.0)));
  // Moving c 10 further away clears the finger.
  j["objects"][1]["rectangle"]["center"] = {530, 515 + 18 + 15};
  SceneProblem q(parse_scene(j));
  CHECK(offers(q, none, 0));
}

TEST_CASE("stacked objects: the one below waits for the one on top", "[oracle]") {
  json j = test::room();
  j["objects"].push_back(test::rect("low", 500, 500, 145, 30, 0));
  j["objects"].push_back(test::rect("top", 500, 500, 190, 30, 90));  // long enough to grasp beside "low"
  j["objects"][1]["level"] = 1;
  SceneProblem p(parse_scene(j));
  crp::ObjectSet none(2), top_gone(2);
  top_gone.add(1);
  CHECK_FALSE(offers(p, none, 0));
  CHECK(offers(p, none, 1));
  CHECK(offers(p, top_gone, 0));
}

TEST_CASE("costs are monotone and bounds are valid along random removal orders", "[oracle]") {
  SceneGenSpec g;
  g.setting = "CRN";
  g.objects = 8;
  g.exits = 2;
  g.size = 800;
  g.seed = 11;
  SceneProblem p(generate_scene(g));
  const int n = p.num_objects();
  crp::ObjectSet R(n);
  std::vector<crp::Move> prev;
  p.available(R, prev);
  int removed = 0;
  for (int step = 0; step < n && !prev.empty(); ++step) {
    const crp::Move pick = prev[(step * 7) % prev.size()];
    R.add(pick.object);
    ++removed;
    std::vector<crp::Move> now;
    p.available(R, now);
    for (const auto& m : prev) {
      if (R.has(m.object)) continue;
      double c = cost_of(p, R, m.object, m.option);
      CHECK(c <= m.cost + 1e-9);  // still available, never dearer
    }
    for (const auto& m : now) {
      bool bounded = false;
      for (const auto& b : p.bounds(m.object))
        if (b.enter == m.enter && b.leave == m.leave) bounded = b.cost <= m.cost + 1e-9;
      CHECK(bounded);
    }
    prev = now;
  }
  CHECK(removed == n);  // this scene is feasible in any order
}

TEST_CASE("astar equals dp on small generated scenes, heuristics are never below", "[oracle][solvers]") {
  const char* settings[] = {"SRN", "SRO", "SAN", "CRN", "CAO"};
  int seed = 1;
  for (const char* st : settings) {
    SceneGenSpec g;
    g.setting = st;
    g.objects = 7;
    g.exits = (seed % 2) + 1;
    g.size = 700;
    g.seed = static_cast<std::uint64_t>(seed++);
    SceneProblem p(generate_scene(g));
    crp::RunOptions opt;
    opt.seed = 5;
    auto dp = crp::solve(p, crp::parse_solver_spec("dp"), opt);
    auto as = crp::solve(p, crp::parse_solver_spec("astar"), opt);
    INFO("setting " << st << " seed " << g.seed);
    REQUIRE(dp.status == crp::Status::optimal);
    REQUIRE(as.status == crp::Status::optimal);
    CHECK(as.cost == Approx(dp.cost).epsilon(1e-9));
    CHECK(crp::plan_cost(p, as.steps) == Approx(as.cost).epsilon(1e-9));
    for (const char* h : {"greedy", "lookahead", "beam", "mcts"}) {
      auto r = crp::solve(p, crp::parse_solver_spec(h), opt);
      INFO("heuristic " << h);
      REQUIRE(r.status == crp::Status::feasible);
      CHECK(r.cost >= dp.cost - 1e-6);
      CHECK(crp::plan_cost(p, r.steps) == Approx(r.cost).epsilon(1e-9));
    }
  }
}
