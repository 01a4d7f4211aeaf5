// Tests of the gadget scene generator (paper Section 4.2-4.4, Fig. 5-6 built
// to scale; reduction/src/scene.cpp): the pieces are the abstract instance's
// objects with the same names and order, every piece is a simple rectilinear
// polygon with its handles listed, the numbers in meta are consistent, and
// impossible parameters are rejected. Geometry-free: the pipeline's view of
// the scene is tested in tests/verify/verify_geometric_test.cpp.
#include <catch2/catch.hpp>

#include <crp/mpsat.hpp>
#include <crp/reduction.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <string>

namespace red = crp::reduction;

namespace {

const char* kFig4 = "c paper Fig. 4\np cnf 5 5\n1 2 0\n1 3 4 0\n1 4 5 0\n-1 -2 -3 0\n-3 -4 -5 0\n";

red::SceneBuild fig4_scene(int exits = 3) {
  const auto f = crp::mpsat::parse(kFig4, "fig4");
  red::Params p;
  p.exits = exits;
  return red::build_scene(red::reduce(f, p));
}

}  // namespace

TEST_CASE("scene: Fig. 4 pieces carry the abstract instance's names, order and roles", "[reduction][scene]") {
  const auto f = crp::mpsat::parse(kFig4, "fig4");
  const red::Reduced r = red::reduce(f);
  const red::SceneBuild sb = red::build_scene(r);
  const auto& s = sb.scene;
  REQUIRE(s["format"] == "crp-scene");
  REQUIRE(s["objects"].size() == r.instance.objects.size());
  REQUIRE(s["objects"].size() == 37u);
  for (std::size_t k = 0; k < r.instance.objects.size(); ++k) {
    const auto& o = s["objects"][k];
    CHECK(o["name"] == r.instance.objects[k].name);
    // Only the cap lies under others (level 0); every other piece is level 1.
    CHECK(o.value("level", 0) == (static_cast<int>(k) == r.cap ? 0 : 1));
    CHECK(s["meta"]["objects"][r.instance.objects[k].name]["role"] == red::role_name(r.pieces[k].role));
  }
  CHECK(s["exits"].size() == 3u);
  CHECK(s["exits"][0]["name"] == "M");
  CHECK(s["start"] == "M");
  CHECK(s["meta"]["vars"] == 5);
  CHECK(s["meta"]["clauses"] == 5);
}

TEST_CASE("scene: every piece is a rectilinear polygon; handles per role as in the reading", "[reduction][scene]") {
  const auto f = crp::mpsat::parse(kFig4, "fig4");
  const red::Reduced r = red::reduce(f);
  const red::SceneBuild sb = red::build_scene(r);
  for (const auto& o : sb.scene["objects"]) {
    const auto& P = o["polygon"];
    REQUIRE(P.size() >= 4u);
    for (std::size_t i = 0; i < P.size(); ++i) {
      const auto& a = P[i];
      const auto& b = P[(i + 1) % P.size()];
      const bool axis = a[0].get<double>() == b[0].get<double>() || a[1].get<double>() == b[1].get<double>();
      CHECK(axis);
    }
  }
  std::map<std::string, int> handles;
  for (const auto& h : sb.scene["meta"]["handles"]) handles[h["object"].get<std::string>()]++;
  for (std::size_t k = 0; k < r.instance.objects.size(); ++k) {
    const std::string& name = r.instance.objects[k].name;
    switch (r.pieces[k].role) {
      case red::Role::green:
      case red::Role::orange:
      case red::Role::purple:
      case red::Role::lime:
      case red::Role::yellow:
      case red::Role::cap: CHECK(handles[name] == 2); break;  // outer end + lowest part, inner + outer, ...
      case red::Role::gray_left:
      case red::Role::gray_right: CHECK(handles[name] == 1); break;
      case red::Role::clause: CHECK(handles[name] == static_cast<int>(r.instance.objects[k].options.size() / 4)); break;
    }
  }
}

TEST_CASE("scene: the threshold separates with a positive proven gap", "[reduction][scene]") {
  const red::SceneBuild sb = fig4_scene();
  CHECK(sb.threshold > sb.bound);
  CHECK(sb.small_bound == Approx(sb.threshold - sb.bound));
  CHECK(sb.small_bound < sb.w1);       // the default w1 keeps the small terms below w1 ...
  CHECK(sb.unsat_gap > 0);             // ... so the UNSAT gap 2 w1 - small terms is positive
  CHECK(sb.w2 == Approx(28 * sb.w1));  // w2 / w1 = 4 (n + 2) as in the abstract instance
  CHECK(sb.scene["meta"]["threshold"].get<double>() == sb.threshold);
  CHECK(sb.scene["meta"]["unsat_gap"].get<double>() == sb.unsat_gap);
  // Deterministic.
  CHECK(fig4_scene().scene.dump() == sb.scene.dump());
}

TEST_CASE("scene: the layout scales with the robot radius", "[reduction][scene]") {
  const auto f = crp::mpsat::parse(kFig4, "fig4");
  const red::Reduced r = red::reduce(f);
  red::SceneParams p;
  p.robot_radius = 60;
  const red::SceneBuild a = red::build_scene(r), b = red::build_scene(r, p);
  CHECK(b.scene["robot"]["radius"] == 60.0);
  CHECK(b.threshold == Approx(2 * a.threshold));
  CHECK(b.reach == Approx(2 * a.reach));
}

TEST_CASE("scene: impossible parameters are usage errors", "[reduction][scene]") {
  const auto f = crp::mpsat::parse(kFig4, "fig4");
  const red::Reduced r = red::reduce(f);
  red::SceneParams p;
  p.robot_radius = -1;
  CHECK_THROWS_AS(red::build_scene(r, p), crp::UsageError);
  p.robot_radius = 30;
  p.w1 = 10;  // far below the small terms: the threshold would not separate
  CHECK_THROWS_AS(red::build_scene(r, p), crp::UsageError);
  p.w1 = 0;
  p.exits = 4;
  CHECK_THROWS_AS(red::build_scene(r, p), crp::UsageError);
}

TEST_CASE("scene: an empty normalised formula gives the cap and the two grays", "[reduction][scene]") {
  // (x1) and (x2 v x3): every variable is pure, so nothing is left to encode.
  const auto f = crp::mpsat::parse("p cnf 3 2\n1 0\n2 3 0\n", "pure");
  const red::Reduced r = red::reduce(f);
  const red::SceneBuild sb = red::build_scene(r);
  CHECK(sb.scene["objects"].size() == 3u);
  CHECK(sb.scene["meta"]["vars"] == 0);
  CHECK(sb.unsat_gap > 0);
}

TEST_CASE("scene: two exits fold the right half over the left; one exit S", "[reduction][scene]") {
  const red::SceneBuild sb = fig4_scene(2);
  const auto& s = sb.scene;
  REQUIRE(s["exits"].size() == 2u);
  CHECK(s["exits"][0]["name"] == "M");
  CHECK(s["exits"][1]["name"] == "S");
  CHECK(s["objects"].size() == 37u);
  CHECK(s["meta"]["exits"] == 2);
  // Folded: every piece lies left of the bends (x < a few hundred units).
  for (const auto& o : s["objects"])
    for (const auto& v : o["polygon"]) CHECK(v[0].get<double>() < 1000);
  CHECK(sb.bound == Approx(12 * sb.w1 + 2 * sb.w2));  // (2n + 2) w1 + 2 w2, n = 5
  CHECK(sb.threshold > sb.bound);
  CHECK(sb.unsat_gap > 0);
}

TEST_CASE("scene: the shipped gadget scenes are what crp reduce --scene produces today", "[reduction][scene]") {
  const std::string dir = std::string(CRP_SOURCE_DIR) + "/instances/data/";
  struct Case {
    std::string file;
    int exits;
  };
  for (const Case& c : {Case{"scene-gadget-unsat_units.json", 3}, Case{"scene-gadget-xor2-2exits.json", 2}}) {
    INFO(c.file);
    std::ifstream in(dir + c.file);
    REQUIRE(in);
    const nlohmann::json shipped = nlohmann::json::parse(in);
    red::Params p;
    p.exits = c.exits;
    const auto f = crp::mpsat::parse(shipped.at("meta").at("formula").get<std::string>(), "shipped");
    nlohmann::json fresh = red::build_scene(red::reduce(f, p)).scene, old = shipped;
    fresh.erase("name");  // the command names the scene after its input file
    old.erase("name");
    CHECK(fresh == old);
  }
}
