// Scene generators (paper Section 6.1 settings S/C, R/A, O/N, its bad-case family,
// and the random exits of Section 6.2) and the importer of the authors'
// published test cases (../shared/external), and its rejection of
// non-finite numbers with short quotes.
#include "fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

using namespace crp::geo;
using nlohmann::json;

TEST_CASE("all eight settings generate valid, reproducible scenes", "[generate]") {
  for (std::string st : {"SRN", "SRO", "SAN", "SAO", "CRN", "CRO", "CAN", "CAO"}) {
    SceneGenSpec g;
    g.setting = st;
    g.objects = 20;
    g.exits = 3;
    g.seed = 7;
    Scene a = generate_scene(g), b = generate_scene(g);
    INFO(st);
    CHECK(scene_to_json(a) == scene_to_json(b));
    CHECK(a.objects.size() == 20);
    CHECK(a.exits.size() == 3);
    CHECK(a.meta["generator"]["seed"] == 7);
    // Round trip through the strict reader.
    CHECK(scene_to_json(parse_scene(scene_to_json(a))) == scene_to_json(a));
    int stacked = 0;
    bool axis = true;
    for (const auto& o : a.objects) {
      stacked += o.level > 0;
      if (o.source.contains("rectangle")) {
        double ang = o.source["rectangle"]["angle"].get<double>();
        axis = axis && (ang == 0 || ang == 90);
      }
    }
    if (st[2] == 'N') CHECK(stacked == 0);
    else CHECK(stacked > 0);
    if (st[1] == 'A') CHECK(axis);
    else CHECK_FALSE(axis);
    g.seed = 8;
    CHECK(scene_to_json(generate_scene(g)) != scene_to_json(a));
  }
}

TEST_CASE("generator options: obstacles, pieces, bad specs", "[generate]") {
  SceneGenSpec g;
  g.objects = 15;
  g.obstacles = 3;
  g.pieces = 0.5;
  g.seed = 3;
  Scene s = generate_scene(g);
  CHECK(s.obstacles.size() == 3);
  int pieces = 0;
  for (const auto& o : s.objects) pieces += o.source.contains("piece");
  CHECK(pieces > 0);
  CHECK(pieces < 15);
  SceneProblem p(s);  // pieces get grasps and grown outlines
  CHECK(p.num_objects() == 15);
  g.setting = "XRN";
  CHECK_THROWS_AS(generate_scene(g), crp::UsageError);
  g.setting = "SRN";
  g.exits = 5;
  CHECK_THROWS_AS(generate_scene(g), crp::UsageError);
}

TEST_CASE("the importer reads a hand-written authors' file and rejects bad ones", "[import]") {
  const std::string text =
      "30\n2\n4\n100 100\n100 130\n245 130\n245 100\n"
      "4\n400 400\n545 400\n545 430\n400 430\n"
      "4\n0 0\n0 1000\n1000 1000\n1000 0\n";
  ImportOptions opt;
  Scene s = import_authors(text, opt, "mini.txt");
  CHECK(s.objects.size() == 2);
  CHECK(s.robot.radius == 30);
  REQUIRE(s.exits.size() == 1);
  CHECK(s.exits[0].name == "top");
  CHECK(s.exits[0].mid().y == 1000);
  CHECK(polygon_area(s.objects[0].shape) == Approx(145 * 30));
  opt.exits = {"bottom", "left"};
  CHECK(import_authors(text, opt, "mini.txt").exits.size() == 2);
  try {
    import_authors("30\n2\n4\n100 100\n", ImportOptions{}, "bad.txt");
    FAIL("no error");
  } catch (const crp::InputError& e) {
    CHECK(std::string(e.what()).find("bad.txt:4: unexpected end of file") != std::string::npos);
  }
  CHECK_THROWS_AS(import_authors("30\n1\n4\n0 0\n1 1\n1 0\n0 1\n4\n0 0\n0 10\n10 10\n10 0\n", ImportOptions{}, "x"),
                  crp::InputError);  // bow-tie object
}

TEST_CASE("the importer rejects NaN, infinities and 1e309 and quotes a bad token by a short prefix", "[import]") {
  const std::string tail = "4\n0 0\n0 1000\n1000 1000\n1000 0\n";
  auto message = [](const std::string& text) {
    try {
      import_authors(text, ImportOptions{}, "t.txt");
    } catch (const crp::InputError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  for (const std::string& bad : {"nan", "NaN", "inf", "-infinity", "1e309", "-1e309"}) {
    INFO(bad);
    CHECK(message(bad + "\n0\n" + tail) == "t.txt:1: expected the robot radius, got '" + bad + "'");
    CHECK(message("30\n0\n4\n0 0\n0 " + bad + "\n1000 1000\n1000 0\n") ==
          "t.txt:5: expected a y coordinate, got '" + bad + "'");
  }
  const std::string huge(1000000, '7');
  std::string m = message("30\n0\n" + tail + "1\n3\n0 0\n1 1\n" + huge + "x 5\n");
  CHECK(m == "t.txt:12: expected an x coordinate, got '" + huge.substr(0, 60) + "... (1000001 characters)'");
  m = message("30\n0\n" + tail + "0\n" + huge + "\n");
  CHECK(m == "t.txt:9: unexpected trailing data '" + huge.substr(0, 60) + "... (1000000 characters)'");
  // A declared count far above what the file holds stops at the end of the file.
  CHECK(message("30\n100000\n" + tail) == "t.txt:7: unexpected end of file, expected a vertex count");
}

TEST_CASE("the authors' published test cases import and solve", "[import][shared]") {
  const std::filesystem::path dir = std::filesystem::path(CRP_SHARED_DIR) / "external" / "authors-testcases";
  if (!std::filesystem::exists(dir)) {
    WARN("skipped: " << dir << " is absent");
    return;
  }
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".txt") continue;
    std::ifstream in(entry.path());
    std::stringstream ss;
    ss << in.rdbuf();
    std::istringstream head(ss.str());
    double radius;
    int K;
    head >> radius >> K;
    INFO(entry.path().filename());
    Scene s = import_authors(ss.str(), ImportOptions{}, entry.path().filename().string());
    CHECK(static_cast<int>(s.objects.size()) == K);
    CHECK(s.robot.radius == radius);
    ++files;
    if (K > 12) continue;  // keep the test quick: solve the small ones
    SceneProblem p(s);
    auto r = crp::solve(p, crp::parse_solver_spec("greedy"), crp::RunOptions{});
    CHECK(r.status == crp::Status::feasible);
    CHECK(crp::plan_cost(p, r.steps) == Approx(r.cost));
  }
  CHECK(files >= 5);
}

TEST_CASE("exit placement random: every exit seeded along the boundary, first-top unchanged", "[generate]") {
  SceneGenSpec g;
  g.objects = 8;
  g.exits = 3;
  const Scene top = generate_scene(g);
  CHECK(top.exits[0].mid().x == Approx(top.workspace[2].x / 2));  // the top side's middle
  CHECK(!top.meta["generator"].contains("exit_placement"));
  g.exit_placement = "random";
  std::set<int> edges;
  bool moved = false;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    g.seed = seed;
    const Scene s = generate_scene(g);
    CHECK(scene_to_json(s) == scene_to_json(generate_scene(g)));
    CHECK(s.exits.size() == 3);
    CHECK(s.meta["generator"]["exit_placement"] == "random");
    edges.insert(s.exits[0].edge);
    const Point m = s.exits[0].mid();
    moved = moved || std::abs(m.x - top.exits[0].mid().x) > 1 || std::abs(m.y - top.exits[0].mid().y) > 1;
  }
  CHECK(moved);
  CHECK(edges.size() >= 2);  // e1 is not tied to one side
  g.exit_placement = "middle";
  CHECK_THROWS_AS(generate_scene(g), crp::UsageError);
}

TEST_CASE("badcase: K copies of the Section 6.1 pattern, greedy pays more than the optimum in each", "[generate]") {
  SceneGenSpec g;
  g.setting = "badcase";
  for (int k : {1, 3}) {
    g.repeat = k;
    const Scene s = generate_scene(g);
    CHECK(s.objects.size() == static_cast<std::size_t>(2 * k));
    CHECK(s.exits.size() == static_cast<std::size_t>(k));
    CHECK(s.timing.given);
    SceneProblem p(s);
    crp::RunOptions ro;
    const crp::Result gr = crp::solve(p, crp::parse_solver_spec("greedy"), ro);
    const crp::Result op = crp::solve(p, crp::parse_solver_spec("astar"), ro);
    REQUIRE(op.status == crp::Status::optimal);
    CHECK(gr.cost > 1.3 * op.cost);
    CHECK(p.object_name(gr.steps[0].object).rfind("bar", 0) == 0);      // greedy: a bar at its far end first
    CHECK(p.object_name(op.steps[0].object) == "blocker1");             // the optimum: the blocker first
  }
  g.repeat = 0;
  CHECK_THROWS_AS(generate_scene(g), crp::UsageError);
  g.setting = "SRN";
  g.repeat = 2;
  CHECK_THROWS_AS(generate_scene(g), crp::UsageError);
}
