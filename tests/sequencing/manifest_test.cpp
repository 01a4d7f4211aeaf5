// Replays the "abstract" entries of instances/manifest.json (the shipped
// instances and their expected answers): each file is solved by the exact
// solvers dp and astar, which must report the expected status and optimum;
// entries with "greedy_cost" also pin greedy's cost (Section 5.2 heuristic).
#include <crp/solver.hpp>

#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

using namespace crp;

TEST_CASE("manifest: abstract instances have their expected answers") {
  const std::string dir = std::string(CRP_SOURCE_DIR) + "/instances/";
  std::ifstream f(dir + "manifest.json");
  REQUIRE(f.good());
  const auto man = nlohmann::json::parse(f);
  REQUIRE(man.at("format") == "crp-manifest");
  const auto& entries = man.at("abstract");
  REQUIRE(entries.size() >= 1);
  int greedy_checked = 0;
  for (const auto& e : entries) {
    const std::string file = e.at("file").get<std::string>();
    INFO(file);
    Instance in = read_instance(dir + file);
    AbstractProblem p(in);
    const std::string want = e.at("status").get<std::string>();
    for (const char* name : {"dp", "astar"}) {
      INFO(name);
      const SolverInfo* s = find_solver(name);
      REQUIRE(s != nullptr);
      Result r = solve(p, parse_solver_spec(name), RunOptions{});
      CHECK(std::string(status_name(r.status)) == want);
      if (e.contains("optimum")) {
        CHECK(r.cost == Approx(e.at("optimum").get<double>()).margin(1e-9));
        CHECK(plan_cost(p, r.steps) == Approx(r.cost).margin(1e-9));
      }
    }
    if (e.contains("greedy_cost")) {
      Result g = solve(p, parse_solver_spec("greedy"), RunOptions{});
      CHECK(g.status == Status::feasible);
      CHECK(g.cost == Approx(e.at("greedy_cost").get<double>()).margin(1e-9));
      if (e.contains("optimum")) CHECK(g.cost >= e.at("optimum").get<double>() - 1e-9);
      ++greedy_checked;
    }
  }
  CHECK(greedy_checked >= 1);
}
