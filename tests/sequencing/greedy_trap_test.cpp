// The greedy failure instance after the paper's Fig. 8 (Section 5;
// instances/data/greedy-trap.json, proof in docs/heuristics.md): greedy pays
// 11 where 8.5 is optimal (ratio 1.29, the paper reports about 1.3), the
// paper's k = 3 multi-step search (no estimate) solves it and k = 2 does not.
#include <crp/solver.hpp>

#include <catch2/catch.hpp>

#include <string>

using namespace crp;

namespace {
Instance trap() { return read_instance(std::string(CRP_SOURCE_DIR) + "/instances/data/greedy-trap.json"); }

Result run(const Problem& p, const std::string& spec) {
  RunOptions opt;
  return solve(p, parse_solver_spec(spec), opt);
}

std::string order(const Problem& p, const Result& r) {
  std::string s;
  for (const auto& st : r.steps) s += (s.empty() ? "" : ",") + p.object_name(st.object);
  return s;
}
}  // namespace

TEST_CASE("greedy follows the trap: long first at 3.0, total 11") {
  Instance in = trap();
  AbstractProblem p(in);
  Result g = run(p, "greedy");
  REQUIRE(g.status == Status::feasible);
  CHECK(order(p, g) == "long,left,right");
  CHECK(g.steps[0].option == 0);
  CHECK(g.cost == Approx(11.0));
  CHECK(plan_cost(p, g.steps) == Approx(11.0));
}

TEST_CASE("the trap's optimum is 8.5, equal to its lower bound") {
  Instance in = trap();
  AbstractProblem p(in);
  // The hand-proved optimal plan: left, right, then long through its near end.
  std::vector<Step> best = {{1, 0, 0, 0, 4.0}, {2, 0, 0, 0, 4.0}, {0, 1, 0, 0, 0.5}};
  CHECK(plan_cost(p, best) == Approx(8.5));
  Result g = run(p, "greedy");
  CHECK(g.lower_bound == Approx(8.5));  // 4 + 4 + 0.5: no plan is cheaper
  CHECK(g.cost / 8.5 == Approx(11.0 / 8.5));
  if (const SolverInfo* dp = find_solver("dp")) {
    Result r = solve(p, SolverChoice{dp, {}}, RunOptions{});
    CHECK(r.status == Status::optimal);
    CHECK(r.cost == Approx(8.5));
  }
}

TEST_CASE("multi-step search with k = 3 solves the trap, k = 2 does not (no estimate)") {
  Instance in = trap();
  AbstractProblem p(in);
  Result k3 = run(p, "lookahead:k=3,estimate=0");
  CHECK(k3.cost == Approx(8.5));
  CHECK(order(p, k3) == "left,right,long");
  Result k2 = run(p, "lookahead:k=2,estimate=0");
  CHECK(k2.cost == Approx(11.0));  // long+left = left+long = 7 < left+right = 8: the tie keeps long
  CHECK(run(p, "lookahead:k=1,estimate=0").cost == Approx(11.0));
}

TEST_CASE("the remaining-bound estimate escapes the trap even at k = 1") {
  Instance in = trap();
  AbstractProblem p(in);
  CHECK(run(p, "lookahead:k=1").cost == Approx(8.5));
  CHECK(run(p, "beam").cost == Approx(8.5));
  CHECK(run(p, "mcts").cost == Approx(8.5));
}
