// Replays the "mpsat" part of instances/manifest.json: every shipped MPSAT
// file validates (or is rejected with the recorded message) and has the
// recorded satisfiability according to CryptoMiniSat; valid files also
// embed and round-trip through the writer.
#include <catch2/catch.hpp>

#include <crp/mpsat.hpp>
#include <crp/sat.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

TEST_CASE("manifest: mpsat entries", "[mpsat][manifest]") {
  const std::string root = std::string(CRP_SOURCE_DIR) + "/instances/";
  std::ifstream in(root + "manifest.json");
  REQUIRE(in);
  const auto j = nlohmann::json::parse(in);
  const auto& list = j.at("mpsat");
  REQUIRE(list.size() >= 5);
  bool fig4 = false;
  std::size_t shipped = 0;
  for (const auto& entry : std::filesystem::directory_iterator(root + "data"))
    shipped += entry.path().extension() == ".cnf";
  CHECK(list.size() == shipped);  // one entry per shipped .cnf
  for (const auto& e : list) {
    const std::string file = e.at("file");
    INFO(file);
    fig4 = fig4 || file == "data/fig4.cnf";
    if (e.at("valid").get<bool>()) {
      const auto f = crp::mpsat::read_file(root + file);
      CHECK(crp::sat::solve(f.num_vars, f.clauses).satisfiable == e.at("sat").get<bool>());
      CHECK_NOTHROW(crp::mpsat::embed(f));
      CHECK(crp::mpsat::parse(crp::mpsat::to_dimacs(f)).clauses == f.clauses);
    } else {
      const std::string want = e.at("error_contains");
      CHECK_THROWS_WITH(crp::mpsat::read_file(root + file), Catch::Matchers::Contains(want));
    }
  }
  CHECK(fig4);
}
