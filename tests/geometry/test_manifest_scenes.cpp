// Replays the "scenes" entries of instances/manifest.json: every shipped
// crp-scene is solved through the whole geometric pipeline (paper Section
// 3.2) by the exact astar (and dp where n <= 12), which must give the
// expected status and optimum; greedy's cost is pinned; scenes made by
// `crp scene gen` are regenerated from their recorded spec and must be
// identical (determinism of the generator, Section 6.1 settings).
#include <crp/geometry.hpp>

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>

using namespace crp;
using nlohmann::json;

namespace {
json load(const std::string& path) {
  std::ifstream f(path);
  REQUIRE(f.good());
  return json::parse(f);
}
}  // namespace

TEST_CASE("manifest: shipped scenes have their expected answers", "[scene][manifest]") {
  const std::string dir = std::string(CRP_SOURCE_DIR) + "/instances/";
  const json man = load(dir + "manifest.json");
  REQUIRE(man.contains("scenes"));
  const auto& entries = man.at("scenes");
  REQUIRE(entries.size() >= 3);
  int regenerated = 0, dp_checked = 0;
  for (const auto& e : entries) {
    const std::string file = e.at("file").get<std::string>();
    INFO(file);
    const geo::Scene s = geo::read_scene(dir + file);
    const geo::SceneProblem p(s);
    const std::string want = e.at("status").get<std::string>();
    std::vector<std::string> exact{"astar"};
    if (p.num_objects() <= 12) exact.push_back("dp");
    for (const auto& name : exact) {
      INFO(name);
      const Result r = solve(p, parse_solver_spec(name), RunOptions{});
      CHECK(std::string(status_name(r.status)) == want);
      if (e.contains("optimum")) {
        const double opt = e.at("optimum").get<double>();
        CHECK(r.cost == Approx(opt).epsilon(1e-9));
        CHECK(plan_cost(p, r.steps) == Approx(r.cost).epsilon(1e-12));
      }
      dp_checked += name == "dp";
    }
    if (e.contains("sat") && e.contains("optimum")) {
      // A gadget scene (docs/reduction.md): its claim, on the shipped answer.
      const json meta = load(dir + file).at("meta");
      const double opt = e.at("optimum").get<double>(), T = meta.at("threshold").get<double>();
      if (e.at("sat").get<bool>()) CHECK(opt <= T);
      else CHECK(opt >= T + meta.at("unsat_gap").get<double>());
    }
    if (e.contains("greedy_cost")) {
      const Result g = solve(p, parse_solver_spec("greedy"), RunOptions{});
      CHECK(g.cost == Approx(e.at("greedy_cost").get<double>()).epsilon(1e-9));
      if (e.contains("optimum")) CHECK(g.cost >= e.at("optimum").get<double>() * (1 - 1e-12));
    }
    if (e.contains("gen")) {
      const json& g = e.at("gen");
      geo::SceneGenSpec spec;
      spec.setting = g.at("setting").get<std::string>();
      spec.objects = g.at("objects").get<int>();
      spec.exits = g.value("exits", 1);
      spec.obstacles = g.value("obstacles", 0);
      spec.pieces = g.value("pieces", 0.0);
      spec.size = g.value("size", 0.0);
      spec.seed = g.at("seed").get<std::uint64_t>();
      CHECK(geo::scene_to_json(geo::generate_scene(spec)) == load(dir + file));
      ++regenerated;
    }
  }
  CHECK(regenerated >= 2);
  CHECK(dp_checked >= 2);
}

TEST_CASE("the example in docs/scene.md is the shipped scene-example.json", "[scene][manifest]") {
  std::ifstream in(std::string(CRP_SOURCE_DIR) + "/docs/scene.md");
  REQUIRE(in);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const auto a = text.find("```json");
  REQUIRE(a != std::string::npos);
  const auto b = text.find("```", a + 7);
  CHECK(json::parse(text.substr(a + 7, b - a - 7)) ==
        load(std::string(CRP_SOURCE_DIR) + "/instances/data/scene-example.json"));
}
