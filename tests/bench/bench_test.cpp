// Tests of the benchmark harnesses (bench/, docs/performance.md) on tiny
// workloads: the exact solvers come from the registry (or the caller), every
// table row has as many cells as the header, the exact solvers agree, and bad
// settings are usage errors before any run. Assertions are on the counted
// content of the tables, never on times.
#include <crp/bench.hpp>
#include <crp/error.hpp>
#include <crp/solver.hpp>

#include "markdown.hpp"

#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

namespace {

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

using crp::test::table_lines;

int cells(const std::string& line) {
  int n = 0;
  for (char c : line) n += c == '|';
  return n - 1;
}

}  // namespace

TEST_CASE("crp bench: the registry's exact solvers side by side and every row as wide as the header") {
  crp::bench::AbstractSpec spec;
  spec.sizes = {6};
  spec.seeds = 2;
  spec.time_limit = 30;
  std::ostringstream log;
  const std::string md = crp::bench::run_abstract(spec, log);
  std::vector<std::string> exact, others;
  for (const auto& s : crp::solver_registry())
    if (!s.scenes_only) (s.exact ? exact : others).push_back(s.name);
  REQUIRE(exact.size() >= 2);
  CHECK(has(md, "| n | exits | " + exact[0] + " solved |"));
  CHECK(has(md, exact[0] + " bytes/state"));
  CHECK(has(md, "expansions " + exact[0] + "/" + exact[1]));
  for (const auto& o : others) CHECK(has(md, " " + o + " gap |"));
  const auto rows = table_lines(md);
  REQUIRE(rows.size() == 4);  // header, separator, exits 1, exits 3
  for (const auto& r : rows) CHECK(cells(r) == cells(rows[0]));
  CHECK(has(rows[2], "| 6 | 1 | 2/2 |"));
  CHECK(has(rows[3], "| 6 | 3 | 2/2 |"));
  // One progress line per exact solver and instance; seed = 1000 n + 100 |E| + i.
  CHECK(has(log.str(), "crp bench: sizes 6, exits 1 and 3, 2 seeds each"));
  CHECK(has(log.str(), "n=6 exits=1 seed=6101 " + exact[0]));
  CHECK(has(log.str(), "n=6 exits=3 seed=6302 " + exact[1]));
}

TEST_CASE("crp bench: exact solvers from the caller and a heuristic refused") {
  crp::bench::AbstractSpec spec;
  spec.sizes = {5};
  spec.seeds = 1;
  spec.exact = {"astar"};
  spec.gadgets = true;
  spec.quick = true;  // at most 5 s per run on the larger gadget instances (no assertion on them)
  std::ostringstream log;
  const std::string md = crp::bench::run_abstract(spec, log);
  CHECK(has(md, "| n | exits | astar solved |"));
  CHECK_FALSE(has(md, "dp solved"));
  CHECK_FALSE(has(md, "expansions"));
  CHECK(has(md, " dp gap |"));  // dp is now one of the others
  const auto rows = table_lines(md);
  REQUIRE(rows.size() == 4 + 2 + 4);  // random table; gadget header, separator and 4 shapes
  for (std::size_t i = 0; i < 4; ++i) CHECK(cells(rows[i]) == cells(rows[0]));
  for (std::size_t i = 4; i < rows.size(); ++i) CHECK(cells(rows[i]) == cells(rows[4]));
  CHECK(has(rows[4], "| vars | clauses | objects (median) | astar solved |"));
  CHECK(has(log.str(), "gadget vars=4 clauses=4"));
  spec.exact = {"greedy"};
  CHECK_THROWS_AS(crp::bench::run_abstract(spec, log), crp::UsageError);
  spec.exact = {"astar:balance=0"};  // parameters would be dropped: refused
  CHECK_THROWS_AS(crp::bench::run_abstract(spec, log), crp::UsageError);
  spec.exact = {};
  spec.seeds = 0;
  CHECK_THROWS_AS(crp::bench::run_abstract(spec, log), crp::UsageError);
}

TEST_CASE("crp scene bench: one row per setting and n and bad settings refused before any run") {
  crp::bench::SceneSpec spec;
  spec.settings = {"SRN"};
  spec.sizes = {3};
  spec.seeds = 1;
  spec.probes = 2;
  spec.time_limit = 30;
  std::ostringstream log;
  const std::string md = crp::bench::run_scene(spec, log);
  const auto rows = table_lines(md);
  REQUIRE(rows.size() == 3);
  CHECK(has(rows[0], "| setting | n | astar proved |"));
  CHECK(has(rows[2], "| SRN | 3 | 1/1 |"));
  CHECK(cells(rows[2]) == cells(rows[0]));
  CHECK(has(log.str(), "scene bench: SRN n=3 seed=1"));
  spec.exact = "greedy";
  CHECK_THROWS_AS(crp::bench::run_scene(spec, log), crp::UsageError);
  spec.exact = "astar";
  spec.settings = {"QQQ"};
  log.str("");
  CHECK_THROWS(crp::bench::run_scene(spec, log));
  CHECK(log.str().empty());
}

TEST_CASE("bench::median: the middle value or the mean of the two middle ones and NaN when empty") {
  CHECK(crp::bench::median({3, 1, 2}) == 2);
  CHECK(crp::bench::median({4, 1, 2, 3}) == 2.5);
  CHECK(std::isnan(crp::bench::median({})));
}
