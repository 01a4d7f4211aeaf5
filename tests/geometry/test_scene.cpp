// Tests of the crp-scene v1 reader (docs/scene.md): strict validation with
// one message naming the JSON path, round trips, derived exit travel.
#include "fixtures.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <string>

using namespace crp::geo;
using nlohmann::json;

namespace {
std::string error_of(const json& j) {
  try {
    parse_scene(j, "t.json");
  } catch (const crp::InputError& e) {
    return e.what();
  }
  return "";
}
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST_CASE("a valid scene parses, orients polygons CCW and round-trips", "[scene]") {
  json j = test::room(true);
  j["objects"].push_back(test::rect("a", 500, 500, 145, 30, 30));
  j["objects"].push_back({{"name", "b"}, {"polygon", {{100, 100}, {100, 200}, {200, 200}, {200, 100}}}});  // clockwise
  j["objects"].push_back({{"name", "c"}, {"piece", {{"kind", "L"}, {"cell", 30}, {"center", {800, 800}}, {"angle", 90}}}});
  j["obstacles"] = {{{"name", "pillar"}, {"polygon", {{300, 700}, {350, 700}, {350, 750}, {300, 750}}}}};
  Scene s = parse_scene(j);
  REQUIRE(s.objects.size() == 3);
  for (const auto& o : s.objects) CHECK(polygon_area(o.shape) > 0);
  CHECK(polygon_area(s.objects[0].shape) == Approx(145 * 30));
  CHECK(polygon_area(s.objects[2].shape) == Approx(4 * 30 * 30));
  CHECK(s.objects[2].shape.size() == 6);
  CHECK(s.exits[1].name == "N");
  // Derived travel: around the boundary, 1000 (half-way) + 2 x 500 = 2000.
  CHECK(s.travel_derived);
  CHECK(s.exit_travel[0][1] == Approx(2000));
  Scene t = parse_scene(scene_to_json(s));
  REQUIRE(t.objects.size() == 3);
  CHECK(t.objects[1].shape.size() == 4);
  CHECK(polygon_area(t.objects[1].shape) == Approx(1e4));
  CHECK(t.obstacle_names[0] == "pillar");
  CHECK(scene_to_json(t) == scene_to_json(s));
}

TEST_CASE("bad scenes are rejected with the JSON path", "[scene]") {
  SECTION("self-intersecting polygon") {
    json j = test::room();
    j["objects"].push_back({{"name", "bow"}, {"polygon", {{100, 100}, {200, 200}, {200, 100}, {100, 200}}}});
    auto m = error_of(j);
    CHECK(has(m, "t.json: objects[0].polygon"));
    CHECK(has(m, "not simple"));
  }
  SECTION("object outside the workspace") {
    json j = test::room();
    j["objects"].push_back(test::rect("a", 500, 500, 145, 30, 0));
    j["objects"].push_back(test::rect("b", 990, 500, 145, 30, 0));
    auto m = error_of(j);
    CHECK(has(m, "objects[1]"));
    CHECK(has(m, "not inside the workspace"));
  }
  SECTION("more than 1024 exits (docs/formats.md, \"Input limits\")") {
    json j = test::room();
    j["exits"] = json::array();
    for (int i = 0; i < 1025; ++i)
      j["exits"].push_back({{"name", "x" + std::to_string(i)}, {"from", {i * 0.5, 0}}, {"to", {i * 0.5 + 0.25, 0}}});
    CHECK(has(error_of(j), "t.json: exits: 1025 exits; at most 1024 are read"));
  }
  SECTION("exit off the boundary") {
    json j = test::room();
    j["exits"][0]["from"] = {400, 5};
    auto m = error_of(j);
    CHECK(has(m, "exits[0]"));
    CHECK(has(m, "not a segment on one edge"));
  }
  SECTION("exit too narrow for the robot") {
    json j = test::room();
    j["exits"][0]["to"] = {450, 0};
    CHECK(has(error_of(j), "too narrow"));
  }
  SECTION("unknown field where required fields live") {
    json j = test::room();
    j["robot"]["speed"] = 3;
    auto m = error_of(j);
    CHECK(has(m, "robot.speed: unknown field"));
    json k = test::room();
    k["objects"].push_back(test::rect("a", 500, 500, 145, 30, 0));
    k["objects"][0]["rectangle"]["centre"] = {1, 2};
    CHECK(has(error_of(k), "objects[0].rectangle.centre: unknown field"));
    json t = test::room();
    t["robots"] = 1;
    CHECK(has(error_of(t), "robots: unknown field"));
  }
  SECTION("overlapping objects need distinct levels") {
    json j = test::room();
    j["objects"].push_back(test::rect("a", 500, 500, 145, 30, 0));
    j["objects"].push_back(test::rect("b", 500, 500, 145, 30, 90));
    CHECK(has(error_of(j), "same level"));
    j["objects"][1]["level"] = 1;
    CHECK(error_of(j).empty());
  }
  SECTION("missing fields, wrong types, unknown start") {
    json j = test::room();
    j.erase("gripper");
    CHECK(has(error_of(j), "missing required field 'gripper'"));
    json k = test::room();
    k["start"] = "Q";
    CHECK(has(error_of(k), "start: unknown exit 'Q'"));
    json l = test::room();
    l["objects"].push_back({{"name", "p"}, {"piece", {{"kind", "X"}, {"cell", 30}, {"center", {500, 500}}}}});
    CHECK(has(error_of(l), "objects[0].piece.kind"));
  }
}

TEST_CASE("the shipped example scene in docs/scene.md parses", "[scene]") {
  std::ifstream in(std::string(CRP_SOURCE_DIR) + "/docs/scene.md");
  REQUIRE(in);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto a = text.find("```json");
  REQUIRE(a != std::string::npos);
  auto b = text.find("```", a + 7);
  Scene s = parse_scene(json::parse(text.substr(a + 7, b - a - 7)), "docs/scene.md");
  CHECK(s.objects.size() >= 3);
  CHECK(s.exits.size() == 2);
}
