// Exact grasp windows (docs/scene.md, "Exact grasp windows"; paper Section
// 3.2, grasp planning): whether an object can be grasped in a state does not
// depend on the grasp sampling resolution, a window narrower than the sample
// spacing is found, an empty window is reported infeasible, and the paper's
// Fig. 8 trap (Section 5) shows greedy's 1.3x once its narrow windows exist.
#include "fixtures.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <random>
#include <set>

using namespace crp::geo;
using nlohmann::json;

namespace {

json box(double x0, double y0, double x1, double y1) {
  return {{"polygon", {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}};
}

// A 600 x 30 bar (x in [200, 800], y in [485, 515]) between static strips
// 2 above and below it, which cover every finger position except those whose
// 26-wide finger fits between x = 770 and x = right: grasp centres with x in
// [783, right - 13] (4 wide for right = 800). Reach 100 keeps the base poses
// clear of the strips.
json bar_scene(double right) {
  json j = test::room();
  j["gripper"]["reach"] = 100;
  j["obstacles"] = json::array({box(150, 517, 770, 527), box(right, 517, 850, 527), box(150, 473, 770, 483),
                                box(right, 473, 850, 483)});
  j["objects"].push_back(test::rect("bar", 500, 500, 600, 30, 0));
  return j;
}

crp::RunOptions counted() {
  crp::RunOptions o;
  o.limits.max_expansions = 1000;
  return o;
}

// Objects with at least one move in state R.
std::set<int> movable(const SceneProblem& p, const crp::ObjectSet& R) {
  std::vector<crp::Move> mv;
  p.available(R, mv);
  std::set<int> out;
  for (const auto& m : mv) out.insert(m.object);
  return out;
}

}  // namespace

TEST_CASE("a 4-wide grasp window at a bar's end is found for every grasp_positions", "[oracle][windows]") {
  // The premise: with 50 samples per edge (the most a scene may ask for),
  // none falls in the window, so sampling alone reports the bar infeasible.
  for (int j = 1; j <= 50; ++j) {
    const double x = 200 + 600.0 * j / 51.0;
    REQUIRE((x < 783 || x > 787));
  }
  json j = bar_scene(800);
  for (int positions = 0; positions <= 50; ++positions) {
    INFO("grasp_positions " << positions << " (0: the default)");
    if (positions > 0) j["planner"] = {{"grasp_positions", positions}};
    SceneProblem p(parse_scene(j));
    for (const char* solver : {"astar", "greedy"}) {
      const crp::Result r = crp::solve(p, crp::parse_solver_spec(solver), counted());
      REQUIRE(r.steps.size() == 1);
      CHECK(std::isfinite(r.cost));
      const StepDetail d = p.detail(crp::ObjectSet(1), 0, r.steps[0].option);
      REQUIRE(d.ok);
      CHECK(d.grasp.centre.x >= 783 - 1e-6);
      CHECK(d.grasp.centre.x <= 787 + 1e-6);
      CHECK(d.cost == Approx(r.cost));
    }
    REQUIRE_FALSE(p.bounds(0).empty());
  }
}

TEST_CASE("an empty grasp window is infeasible for every grasp_positions", "[oracle][windows]") {
  // The right strips 5 further left: a finger fits nowhere (x in [783, 782]).
  json j = bar_scene(795);
  for (int positions : {1, 3, 17, 50}) {
    INFO("grasp_positions " << positions);
    j["planner"] = {{"grasp_positions", positions}};
    SceneProblem p(parse_scene(j));
    CHECK(p.bounds(0).empty());
    const crp::Result r = crp::solve(p, crp::parse_solver_spec("astar"), counted());
    CHECK(std::string(crp::status_name(r.status)) == "infeasible");
  }
}

TEST_CASE("which objects can be grasped never depends on grasp_positions", "[oracle][windows]") {
  int differs_from_empty = 0;
  for (const char* setting : {"CRN", "SRO"})
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      SceneGenSpec spec;
      spec.setting = setting;
      spec.objects = 12;
      spec.seed = seed;
      Scene base = generate_scene(spec);
      INFO(setting << " seed " << seed);
      std::mt19937_64 rng(seed);  // the same states for every resolution
      std::vector<crp::ObjectSet> states;
      for (int i = 0; i < 40; ++i) {
        crp::ObjectSet R(12);
        for (int k = 0; k < 12; ++k)
          if (rng() % 3 == 0) R.add(k);
        states.push_back(R);
      }
      std::vector<std::set<int>> want;
      for (int positions : {3, 1, 2, 7, 50}) {
        INFO("grasp_positions " << positions);
        Scene s = base;
        s.planner.grasp_positions = positions;
        SceneProblem p(s);
        for (std::size_t i = 0; i < states.size(); ++i) {
          const std::set<int> got = movable(p, states[i]);
          if (want.size() < states.size()) {
            want.push_back(got);
            differs_from_empty += got.size() != 12 - static_cast<std::size_t>(states[i].count());
          } else {
            CHECK(got == want[i]);
          }
        }
      }
    }
  // Some states have blocked objects: the comparison is not vacuous.
  CHECK(differs_from_empty > 0);
}

TEST_CASE("the Fig. 8 trap scene: greedy pays about 1.3x the optimum", "[oracle][windows][manifest]") {
  std::ifstream f(std::string(CRP_SOURCE_DIR) + "/instances/data/scene-fig8-trap.json");
  REQUIRE(f.good());
  const json j = json::parse(f);
  SceneProblem p(parse_scene(j));
  const crp::Result g = crp::solve(p, crp::parse_solver_spec("greedy"), counted());
  const crp::Result a = crp::solve(p, crp::parse_solver_spec("astar"), counted());
  REQUIRE(std::string(crp::status_name(a.status)) == "optimal");
  REQUIRE(g.steps.size() == 2);
  CHECK(p.object_name(g.steps[0].object) == "bar");  // the cheap-looking far-end grasp first
  CHECK(p.object_name(a.steps[0].object) == "blocker");
  CHECK(g.cost / a.cost == Approx(1.307).margin(0.005));
  // The optimum's last step is the bar's grasp under the exit: 2 x reach.
  CHECK(a.steps[1].cost == Approx(2 * 50.0));
}
