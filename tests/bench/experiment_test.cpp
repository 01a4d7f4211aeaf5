// Tests of the paper's Section 6 experiments as sweeps (bench/src/experiment.cpp,
// docs/experiments.md) on tiny scenes: the paper's defaults, the row format's
// round trip and its errors, the run order, sharding as a partition, the skip
// rule (driven by a counted expansion limit, so no wall clock decides), resume
// from a prefix, and the merge order. Rows are compared without their timing
// and memory fields.
#include <crp/error.hpp>
#include <crp/experiment.hpp>

#include <catch2/catch.hpp>

#include <set>
#include <string>
#include <vector>

using namespace crp::bench;

namespace {

// A row without its measured-by-the-clock fields.
std::string stable(Row r) {
  r.time_s = r.build_s = r.gen_s = 0;
  r.peak_rss_kib = 0;
  r.peak_bytes = 0;
  return row_to_json(r);
}

ExperimentSpec tiny(const std::string& e) {
  ExperimentSpec s = experiment_defaults(e);
  s.settings = {"SRN"};
  s.sizes = {3, 4};
  s.seeds = {1, 2};
  s.solvers = {"greedy", "astar"};
  s.time_limit = 600;  // never reached on these scenes: the rows are deterministic
  return s;
}

std::vector<Row> sweep(const ExperimentSpec& s, const std::vector<Row>& existing = {}) {
  std::vector<Row> out;
  run_sweep(s, existing, [&](const Row& r) { out.push_back(r); }, nullptr);
  return out;
}

}  // namespace

TEST_CASE("experiment defaults are the paper's Section 6 grid") {
  const ExperimentSpec f11 = experiment_defaults("fig11");
  CHECK(f11.settings == std::vector<std::string>{"SRN", "SRO", "SAN", "CRN"});
  CHECK(f11.sizes == std::vector<int>{5, 10, 15, 20, 25, 30, 35, 40});
  CHECK(f11.seeds.size() == 20);
  CHECK(f11.seeds.front() == 1);
  CHECK(f11.time_limit == 400.0);
  CHECK(f11.solvers == std::vector<std::string>{"astar"});
  CHECK(experiment_defaults("fig12").solvers == std::vector<std::string>{"greedy", "lookahead", "mcts", "astar"});
  const ExperimentSpec f13 = experiment_defaults("fig13");
  CHECK(f13.exits == 3);
  CHECK(f13.exit_placement == "random");
  CHECK(f13.solvers == std::vector<std::string>{"astar", "greedy", "voronoi:inner=greedy"});
  CHECK(experiment_defaults("badcase").settings == std::vector<std::string>{"badcase"});
  CHECK_THROWS_AS(experiment_defaults("fig14"), crp::UsageError);
}

TEST_CASE("experiment ranges: LO:HI:STEP and lists, anything else a usage error") {
  CHECK(parse_range("5:40:5", "--objects") == std::vector<std::uint64_t>{5, 10, 15, 20, 25, 30, 35, 40});
  CHECK(parse_range("1:3", "--seeds") == std::vector<std::uint64_t>{1, 2, 3});
  CHECK(parse_range("7,3,9", "--seeds") == std::vector<std::uint64_t>{7, 3, 9});
  for (const char* bad : {"", "a", "5:", "5:1", "1:5:0", "1,,2", "-1", "1:2:3:4", "1.5"})
    CHECK_THROWS_AS(parse_range(bad, "--objects"), crp::UsageError);
}

TEST_CASE("experiment specs are checked before any run") {
  ExperimentSpec s = tiny("fig12");
  s.solvers = {"nosuch"};
  CHECK_THROWS_AS(check_spec(s), crp::UsageError);
  s = tiny("fig12");
  s.settings = {"XYZ"};
  CHECK_THROWS_AS(check_spec(s), crp::UsageError);
  s = tiny("fig12");
  s.sizes = {0};
  CHECK_THROWS_AS(check_spec(s), crp::UsageError);
  s = tiny("fig12");
  s.shard = 2;
  s.shards = 2;
  CHECK_THROWS_AS(check_spec(s), crp::UsageError);
  s = tiny("fig12");
  s.time_limit = 0;
  CHECK_THROWS_AS(check_spec(s), crp::UsageError);
  for (const char* bad : {"SRN+", "SRN+x2", "SRN+o", "SRN+o2x", "SRN+p2"}) {
    s = tiny("fig12");
    s.settings = {bad};
    INFO(bad);
    CHECK_THROWS_AS(check_spec(s), crp::UsageError);
  }
}

TEST_CASE("experiment settings take the paper's two extra factors: +oK obstacles, +pF pieces") {
  ExperimentSpec s = tiny("fig12");
  s.settings = {"SRN+o2+p1"};
  s.sizes = {4};
  s.seeds = {1};
  s.solvers = {"greedy"};
  const auto plain = sweep(tiny("fig12"));
  const auto rows = sweep(s);
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].setting == "SRN+o2+p1");
  CHECK(rows[0].cost > 0);
  CHECK(rows[0].cost != plain[2].cost);  // another scene than plain SRN n=4 seed 1
}

TEST_CASE("experiment rows survive the JSON-lines round trip; a broken line names its place") {
  Row r;
  r.experiment = "fig12";
  r.setting = "SRN";
  r.n = 5;
  r.seed = 17;
  r.solver = "lookahead:k=2";
  r.solver_name = "lookahead";
  r.params = "estimate=1,k=2";
  r.status = "feasible";
  r.cost = 1234.5;
  r.lower_bound = -1;
  r.expanded = 42;
  const std::string line = row_to_json(r);
  CHECK(line.find('\n') == std::string::npos);
  CHECK(row_to_json(row_from_json(line, "x")) == line);
  CHECK(row_from_json(line, "x").lower_bound == -1);
  try {
    row_from_json("{\"experiment\": \"fig12\"}", "f.jsonl:7");
    FAIL("no error");
  } catch (const crp::InputError& e) {
    CHECK(std::string(e.what()).find("f.jsonl:7") == 0);
  }
  CHECK_THROWS_AS(row_from_json(line.substr(0, line.size() / 2), "f:1"), crp::InputError);
  CHECK_THROWS_AS(row_from_json("[1, 2]", "f:1"), crp::InputError);
}

TEST_CASE("experiment failures: a limit hit fails a case unless the result is a proven optimum") {
  Row r;
  r.cost = 10;
  r.status = "optimal";
  r.stop_reason = "expansion-limit";  // astar's clustering probe can leave its own limit here
  CHECK(!row_failed(r));
  r.status = "feasible";
  CHECK(row_failed(r));
  r.stop_reason = "";
  CHECK(!row_failed(r));
  for (const char* st : {"unknown", "infeasible", "skipped", "error"}) {
    r.status = st;
    CHECK(row_failed(r));
  }
  r.status = "feasible";
  r.cost = -1;
  CHECK(row_failed(r));
}

TEST_CASE("experiment sweeps: every case once, in order, each row complete") {
  const ExperimentSpec s = tiny("fig12");
  const std::vector<Row> rows = sweep(s);
  REQUIRE(rows.size() == 2 * 2 * 2);  // solvers x sizes x seeds
  std::set<std::string> keys;
  for (const auto& r : rows) {
    keys.insert(row_key(r));
    CHECK(r.experiment == "fig12");
    CHECK(r.setting == "SRN");
    CHECK(!r.solver_name.empty());
    CHECK((r.status == "feasible" || r.status == "optimal"));
    CHECK(r.cost > 0);
    CHECK(r.steps == r.n);
    CHECK(r.oracle_queries > 0);
    CHECK(r.time_limit == 600);
    CHECK(!row_failed(r));
  }
  CHECK(keys.size() == rows.size());
  CHECK(rows[0].solver == "greedy");
  CHECK(rows[0].n == 3);
  CHECK(rows[0].seed == 1);
  CHECK(rows[1].seed == 2);
  CHECK(rows[4].solver == "astar");
  // astar proves its optimum; greedy never beats it on the same scene.
  for (int i = 0; i < 4; ++i) {
    CHECK(rows[4 + i].status == "optimal");
    CHECK(rows[i].cost >= rows[4 + i].cost - 1e-6);
  }
}

TEST_CASE("experiment shards partition the sweep") {
  ExperimentSpec s = tiny("fig12");
  std::vector<std::string> whole;
  for (const auto& r : sweep(s)) whole.push_back(stable(r));
  std::vector<Row> parts;
  s.shards = 3;
  for (int i = 0; i < 3; ++i) {
    s.shard = i;
    const auto rows = sweep(s);
    parts.insert(parts.end(), rows.begin(), rows.end());
  }
  std::vector<std::string> joined;
  for (const auto& r : merge_rows(parts)) joined.push_back(stable(r));
  std::vector<std::string> sorted_whole;
  for (const auto& r : merge_rows(sweep(tiny("fig12")))) sorted_whole.push_back(stable(r));
  CHECK(joined.size() == whole.size());
  CHECK(joined == sorted_whole);
}

TEST_CASE("experiment skip rule: a failed case fails its point and every larger n") {
  ExperimentSpec s = tiny("fig12");
  // Counted: without the free-removal rule (whose forced chains can finish a
  // one-exit plan within the root's expansion) astar cannot prove an
  // 8-object optimum in one expansion.
  s.solvers = {"astar:free_removal=0"};
  s.sizes = {3, 8};
  s.seeds = {1, 2, 3};
  s.max_expansions = 1;
  const auto rows = sweep(s);
  REQUIRE(rows.size() == 6);
  int first_fail = -1;
  for (int i = 0; i < 6; ++i)
    if (row_failed(rows[i]) && first_fail < 0) first_fail = i;
  REQUIRE(first_fail >= 0);
  CHECK(rows[first_fail].status != "skipped");
  for (int i = first_fail + 1; i < 6; ++i) CHECK(rows[i].status == "skipped");
  s.skip_after_failure = false;
  for (const auto& r : sweep(s)) CHECK(r.status != "skipped");
}

TEST_CASE("experiment resume: a sweep given its first rows emits exactly the rest") {
  const ExperimentSpec s = tiny("fig12");
  const auto full = sweep(s);
  for (std::size_t cut : {std::size_t(0), std::size_t(3), full.size()}) {
    std::vector<Row> prefix(full.begin(), full.begin() + static_cast<long>(cut));
    const auto rest = sweep(s, prefix);
    REQUIRE(rest.size() == full.size() - cut);
    for (std::size_t i = 0; i < rest.size(); ++i) CHECK(stable(rest[i]) == stable(full[cut + i]));
  }
}

TEST_CASE("experiment badcase: greedy falls into every copy of the pattern") {
  ExperimentSpec s = experiment_defaults("badcase");
  s.sizes = {1, 2};
  const auto rows = sweep(s);
  REQUIRE(rows.size() == 4);  // greedy k=1,2 then astar k=1,2
  for (int k = 0; k < 2; ++k) {
    const Row& g = rows[k];
    const Row& o = rows[2 + k];
    CHECK(g.n == 2 * (k + 1));
    CHECK(g.exits == k + 1);
    CHECK(o.status == "optimal");
    CHECK(g.cost > 1.2 * o.cost);
    CHECK(g.execution_time_s > o.execution_time_s);
    CHECK(g.execution_time_s / o.execution_time_s < g.cost / o.cost);  // handling time dilutes the ratio
  }
}

TEST_CASE("experiment merge: duplicates dropped, one fixed order") {
  auto rows = sweep(tiny("fig12"));
  std::vector<Row> doubled(rows.rbegin(), rows.rend());
  doubled.insert(doubled.end(), rows.begin(), rows.end());
  const auto merged = merge_rows(doubled);
  REQUIRE(merged.size() == rows.size());
  const auto again = merge_rows(rows);
  for (std::size_t i = 0; i < merged.size(); ++i) CHECK(row_to_json(merged[i]) == row_to_json(again[i]));
}
