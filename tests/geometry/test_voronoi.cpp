// The Voronoi multi-exit method (paper Section 5.4; docs/heuristics.md#voronoi)
// on hand-made scenes: the geodesic exit regions are the expected ones, each
// region is cleared through its own exit, an object that waits for an object
// of another region is deferred to the final all-exit pass (and counted), and
// with one exit the method is exactly its inner method.
#include "fixtures.hpp"

#include <crp/solver.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace crp;
using namespace crp::geo;
using namespace crp::geo::test;

namespace {

Result run(const Problem& p, const std::string& spec) {
  RunOptions opt;
  opt.seed = 3;
  return solve(p, parse_solver_spec(spec), opt);
}

// Objects a (region N) under b (region S), c (region S) under d (region N):
// whatever the order of the regions, one object must wait for the other
// region.
nlohmann::json entangled() {
  nlohmann::json j = room(true);
  j["objects"].push_back(rect("a", 500, 520, 145, 30, 0));
  auto b = rect("b", 500, 470, 145, 30, 90);
  b["level"] = 1;
  j["objects"].push_back(b);
  j["objects"].push_back(rect("c", 200, 480, 145, 30, 0));
  auto d = rect("d", 200, 530, 145, 30, 90);
  d["level"] = 1;
  j["objects"].push_back(d);
  return j;
}

}  // namespace

TEST_CASE("voronoi: geodesic regions, each cleared through its own exit", "[voronoi]") {
  nlohmann::json j = room(true);
  j["objects"].push_back(rect("s1", 300, 200, 145, 30, 0));
  j["objects"].push_back(rect("s2", 700, 250, 145, 30, 30));
  j["objects"].push_back(rect("n1", 350, 800, 145, 30, 0));
  j["objects"].push_back(rect("n2", 650, 760, 145, 30, 60));
  const Scene s = parse_scene(j, "two-regions");
  const SceneProblem p(s);
  CHECK(p.exit_regions() == std::vector<int>{0, 0, 1, 1});
  const Result r = run(p, "voronoi");
  REQUIRE(r.status == Status::feasible);
  CHECK(r.deferred == 0);
  REQUIRE(r.steps.size() == 4);
  for (const Step& st : r.steps) {
    CHECK(st.enter == p.exit_regions()[st.object]);
    CHECK(st.leave == st.enter);
  }
  CHECK(plan_cost(p, r.steps) == Approx(r.cost).epsilon(1e-12));
  // Never below the exact optimum, and the plan file records the deferral.
  const Result opt = run(p, "astar");
  REQUIRE(opt.status == Status::optimal);
  CHECK(r.cost >= opt.cost * (1 - 1e-12));
  const auto plan = scene_plan_to_json(p, parse_solver_spec("voronoi"), RunOptions{}, r);
  CHECK(plan["deferred"] == 0);
  CHECK(plan["params"]["inner"] == "greedy");
}

// The regions come from one search per exit (geometry/src/oracle.cpp); the
// definition is the least geodesic distance() from each exit's midpoint to
// the object's centroid with every object removed, Euclidean where the disc
// cannot reach it, ties to the lower exit.
TEST_CASE("voronoi: the regions are the argmin of distance() on generated scenes", "[voronoi]") {
  int objects = 0, far = 0;
  for (const char* setting : {"SRN", "CAO"})
    for (int exits = 2; exits <= 4; ++exits) {
      SceneGenSpec g;
      g.setting = setting;
      g.objects = 18;
      g.exits = exits;
      g.seed = 40 + static_cast<std::uint64_t>(exits);
      g.obstacles = 4;  // walls between centroids and exits
      const SceneProblem p(generate_scene(g));
      const Scene& s = p.scene();
      ObjectSet all(p.num_objects());
      for (int k = 0; k < p.num_objects(); ++k) all.add(k);
      const std::vector<int> regions = p.exit_regions();
      REQUIRE(static_cast<int>(regions.size()) == p.num_objects());
      for (int k = 0; k < p.num_objects(); ++k) {
        Point c{0, 0};
        for (const Point& v : s.objects[k].shape) c = {c.x + v.x, c.y + v.y};
        const double nv = static_cast<double>(s.objects[k].shape.size());
        c = {c.x / nv, c.y / nv};
        int best = 0;
        double bd = kInf;
        for (int e = 0; e < p.num_exits(); ++e) {
          const Point m = s.exits[e].mid();
          double d = p.distance(all, m, c);
          if (!std::isfinite(d)) d = std::hypot(c.x - m.x, c.y - m.y);
          if (d < bd) bd = d, best = e;
        }
        INFO(setting << " exits " << exits << " object " << k);
        CHECK(regions[k] == best);
        far += best != 0;
        ++objects;
      }
    }
  CHECK(objects == 2 * 3 * 18);
  CHECK(far > objects / 4);  // the regions are not all the first exit
}

TEST_CASE("voronoi: an object waiting for another region is deferred and counted", "[voronoi]") {
  const Scene s = parse_scene(entangled(), "entangled");
  const SceneProblem p(s);
  REQUIRE(p.exit_regions() == std::vector<int>{1, 0, 0, 1});
  for (const char* spec : {"voronoi", "voronoi:inner=astar"}) {
    INFO(spec);
    const Result r = run(p, spec);
    REQUIRE(r.status == Status::feasible);
    CHECK(r.deferred >= 1);
    REQUIRE(r.steps.size() == 4);
    CHECK(plan_cost(p, r.steps) == Approx(r.cost).epsilon(1e-12));
  }
}

TEST_CASE("voronoi: with one exit it is its inner method", "[voronoi]") {
  nlohmann::json j = room(false);
  j["objects"].push_back(rect("a", 500, 300, 145, 30, 0));
  j["objects"].push_back(rect("b", 500, 390, 145, 30, 0));
  j["objects"].push_back(rect("c", 300, 600, 145, 30, 45));
  j["objects"].push_back(rect("d", 700, 500, 145, 30, 90));
  const Scene s = parse_scene(j, "one-exit");
  const SceneProblem p(s);
  for (const char* inner : {"greedy", "lookahead", "astar"}) {
    INFO(inner);
    const Result v = run(p, std::string("voronoi:inner=") + inner);
    const Result i = run(p, inner);
    REQUIRE(v.status == Status::feasible);
    CHECK(v.deferred == 0);
    CHECK(v.cost == Approx(i.cost).epsilon(1e-12));
    REQUIRE(v.steps.size() == i.steps.size());
    for (std::size_t k = 0; k < v.steps.size(); ++k) CHECK(v.steps[k].object == i.steps[k].object);
  }
}

TEST_CASE("voronoi refuses an abstract instance with a usage error", "[voronoi]") {
  const Instance inst = random_instance(RandomSpec{});
  const AbstractProblem p(inst);
  CHECK_THROWS_AS(run(p, "voronoi"), UsageError);
}
