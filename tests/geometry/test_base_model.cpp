// The robot's base model (docs/scene.md, "Base models"; paper Section 3.2,
// robot-base planning): planner.base_model "discrete" (the listed angles
// only) or "continuous" (anywhere on the reach circle, exact free arcs),
// read, written and honoured by the oracle.
#include "fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace crp::geo;
using nlohmann::json;
using test::box;
using test::offers;

namespace {

// A tab (60 x 18) whose base poses straight below and above it (reach 100)
// are walled off by two static blocks; beside it the circle is free.
json tilted_only() {
  json j = test::room();
  j["gripper"]["reach"] = 100;
  j["objects"].push_back(test::rect("tab", 500, 500, 60, 18, 0));
  j["obstacles"] = {box(420, 370, 580, 430), box(420, 570, 580, 630)};
  return j;
}

}  // namespace

TEST_CASE("planner.base_model is read, checked and written back", "[base-model]") {
  json j = tilted_only();
  CHECK_FALSE(parse_scene(j).planner.continuous_base);
  j["planner"] = {{"base_model", "continuous"}};
  Scene s = parse_scene(j);
  CHECK(s.planner.continuous_base);
  const json w = scene_to_json(s);
  CHECK(w["planner"]["base_model"] == "continuous");
  CHECK_FALSE(w["planner"].contains("base_angles"));
  CHECK(parse_scene(w).planner.continuous_base);
  // The discrete model writes its angles: the whole model is in the file.
  j["planner"] = {{"base_model", "discrete"}, {"base_angles", {0, 15}}};
  const json d = scene_to_json(parse_scene(j));
  CHECK(d["planner"]["base_model"] == "discrete");
  CHECK(d["planner"]["base_angles"] == json({0, 15}));
  CHECK(scene_to_json(parse_scene(test::room()))["planner"]["base_model"] == "discrete");

  j["planner"] = {{"base_model", "circle"}};
  CHECK_THROWS_WITH(parse_scene(j), Catch::Contains("planner.base_model") && Catch::Contains("\"discrete\" or \"continuous\""));
  j["planner"] = {{"base_model", "continuous"}, {"base_angles", {0}}};
  CHECK_THROWS_WITH(parse_scene(j), Catch::Contains("planner.base_angles") && Catch::Contains("not allowed"));
}

TEST_CASE("a tab reachable only with a tilted base: the model decides", "[base-model]") {
  json j = tilted_only();
  crp::ObjectSet none(1);
  // Discrete [0]: both axis poses stand in a static block, so no move.
  CHECK_FALSE(offers(SceneProblem(parse_scene(j)), none, 0));
  // Discrete [0, 90]: the sideways pose is listed.
  j["planner"] = {{"base_angles", {0, 90}}};
  CHECK(offers(SceneProblem(parse_scene(j)), none, 0));
  // Continuous: the free arcs beside the tab hold a pose.
  j["planner"] = {{"base_model", "continuous"}};
  SceneProblem p(parse_scene(j));
  REQUIRE(offers(p, none, 0));
  const StepDetail d = p.detail(none, 0, 0);
  REQUIRE(d.ok);
  const Point c{(d.grasp.contact[0].x + d.grasp.contact[1].x) / 2, (d.grasp.contact[0].y + d.grasp.contact[1].y) / 2};
  CHECK(std::hypot(d.base.at.x - c.x, d.base.at.y - c.y) == Approx(100).epsilon(1e-9));
  // Neither straight below nor straight above: tilted off the grasp axis.
  CHECK(std::fabs(d.base.at.x - c.x) > 30);
  // Close the sideways arcs too: nothing is left.
  j["obstacles"].push_back(box(300, 430, 420, 570));
  j["obstacles"].push_back(box(580, 430, 700, 570));
  CHECK_FALSE(offers(SceneProblem(parse_scene(j)), none, 0));
}

TEST_CASE("a base pose in a walled-off pocket is never a candidate", "[base-model]") {
  // The only free arc lies in a pocket closed by static walls: unreachable
  // in every state, so the object is never offered.
  json j = tilted_only();
  j["planner"] = {{"base_model", "continuous"}};
  j["obstacles"].push_back(box(300, 430, 420, 570));                      // closes the left arc
  j["obstacles"].push_back(box(580, 430, 700, 440));                      // pocket floor
  j["obstacles"].push_back(box(580, 560, 700, 570));                      // pocket roof
  j["obstacles"].push_back(box(690, 440, 700, 560));                      // pocket back wall
  j["obstacles"].push_back(box(570, 440, 582, 560));                      // pocket front wall, by the tab
  SceneProblem p(parse_scene(j));
  crp::ObjectSet none(1);
  CHECK_FALSE(offers(p, none, 0));
  CHECK(p.bounds(0).empty());
}

TEST_CASE("continuous poses include the discrete [0] ones: never dearer, never fewer", "[base-model]") {
  for (const char* setting : {"SRN", "CRN", "SAN"})
    for (int seed : {1, 2, 3}) {
      SceneGenSpec g;
      g.setting = setting;
      g.objects = 8;
      g.exits = 2;
      g.seed = static_cast<std::uint64_t>(seed);
      const Scene disc = generate_scene(g);
      Scene cont = disc;
      cont.planner.continuous_base = true;
      SceneProblem pd(disc), pc(cont);
      const int n = pd.num_objects();
      crp::ObjectSet R(n);
      int compared = 0, cheaper = 0;
      for (int step = 0; step <= n; ++step) {
        std::vector<crp::Move> md, mc;
        pd.available(R, md);
        pc.available(R, mc);
        for (const auto& a : md) {
          bool found = false;
          for (const auto& b : mc)
            if (b.object == a.object && b.option == a.option) {
              found = true;
              CHECK(b.cost <= a.cost * (1 + 1e-12));
              cheaper += b.cost < a.cost * (1 - 1e-9);
            }
          CHECK(found);
          ++compared;
        }
        if (md.empty()) break;
        R.add(md[(step * 5) % md.size()].object);
      }
      INFO(setting << " seed " << seed << ": " << compared << " moves, " << cheaper << " cheaper");
      CHECK(compared > 0);
    }
}

TEST_CASE("continuous model: a pose met only by grasps between the sampled ones is found", "[base-model]") {
  // The free C-space is a corridor tip from exit E on the right edge, whose
  // left end only the reach circles of the last 1.5 units of the grasp span
  // meet (sideways, 90 degrees off the axis): no uniform grasp sample, no
  // finger run's middle and no axis pose reaches it. The circles between the
  // events of the span (docs/scene.md, "Base models") do.
  json j = test::room();
  j["exits"] = {{{"name", "E"}, {"from", {1000, 469.25}}, {"to", {1000, 530.75}}}};
  j["start"] = "E";
  j["gripper"]["reach"] = 100;
  j["objects"].push_back(test::rect("bar", 500, 500, 145, 30, 0));
  j["obstacles"] = {box(0, 0, 1000, 469.25), box(0, 530.75, 1000, 1000), box(0, 469.25, 413, 530.75),
                    box(587, 469.25, 641, 530.75)};
  crp::ObjectSet none(1);
  CHECK_FALSE(offers(SceneProblem(parse_scene(j)), none, 0));  // discrete [0]
  j["planner"] = {{"base_model", "continuous"}};
  SceneProblem p(parse_scene(j));
  REQUIRE(offers(p, none, 0));
  const StepDetail d = p.detail(none, 0, 0);
  REQUIRE(d.ok);
  CHECK(d.base.at.x > 670);
  CHECK(std::fabs(d.base.at.y - 500) < 1);
  const Point c{(d.grasp.contact[0].x + d.grasp.contact[1].x) / 2, (d.grasp.contact[0].y + d.grasp.contact[1].y) / 2};
  CHECK(std::hypot(d.base.at.x - c.x, d.base.at.y - c.y) == Approx(100).epsilon(1e-9));
  CHECK(c.x > 570);  // a grasp near the span's end, not a sampled one
}
