// Heuristic-specific tests for the Section 5.2 solvers (greedy, lookahead,
// beam, mcts; docs/heuristics.md): never below an independent optimum, exact
// where the docs argue they are (full-horizon lookahead, a beam wide enough to
// hold every state, mcts whose iterations enumerate the whole tree),
// deterministic in the seed, infeasibility found by the dead-end rule
// (paper Prop. 1), counted budgets honoured (a stopped run still returns a
// plan, completed by the greedy rollout), and 300-object instances solved.
#include <crp/solver.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <set>
#include <string>

using namespace crp;

namespace {

// Independent reference optimum for tiny instances: memoised search over
// (removed mask, exit), written from the crp-abstract semantics alone.
struct Reference {
  const Instance& in;
  std::vector<std::vector<double>> d;
  std::map<std::pair<unsigned, int>, double> memo;
  explicit Reference(const Instance& i) : in(i), d(i.exit_travel) {
    const int e = static_cast<int>(d.size());
    for (int k = 0; k < e; ++k)
      for (int a = 0; a < e; ++a)
        for (int b = 0; b < e; ++b) d[a][b] = std::min(d[a][b], d[a][k] + d[k][b]);
  }
  double go(unsigned mask, int at) {
    const int n = static_cast<int>(in.objects.size());
    if (mask == (1u << n) - 1) return 0.0;
    auto key = std::make_pair(mask, at);
    if (auto it = memo.find(key); it != memo.end()) return it->second;
    double best = kInf;
    for (int k = 0; k < n; ++k) {
      if (mask >> k & 1u) continue;
      for (const auto& o : in.objects[k].options) {
        bool ok = true;
        for (int q : o.requires_) ok = ok && (mask >> q & 1u);
        if (!ok) continue;
        best = std::min(best, d[at][o.enter] + o.cost + go(mask | 1u << k, o.leave));
      }
    }
    return memo[key] = best;
  }
  double optimum() { return go(0u, in.start); }
};

Result run(const Problem& p, const std::string& spec, std::uint64_t seed = 1,
           std::uint64_t max_expansions = UINT64_MAX) {
  RunOptions opt;
  opt.seed = seed;
  opt.limits.max_expansions = max_expansions;
  return solve(p, parse_solver_spec(spec), opt);
}

Instance random_small(int n, int exits, std::uint64_t seed) {
  RandomSpec rs;
  rs.objects = n;
  rs.exits = exits;
  rs.req_prob = 0.3;
  rs.seed = seed;
  return random_instance(rs);
}

// A plan a heuristic returns must replay to its reported cost.
void check_plan(const Problem& p, const Result& r) {
  REQUIRE(r.status == Status::feasible);
  REQUIRE(static_cast<int>(r.steps.size()) == p.num_objects());
  CHECK(plan_cost(p, r.steps) == Approx(r.cost).margin(1e-9));
  CHECK(r.lower_bound <= r.cost + 1e-9);
}

const std::vector<std::string> kDefaults = {"greedy", "lookahead", "beam", "mcts"};

}  // namespace

TEST_CASE("heuristics are never below the optimum and never claim optimality") {
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    const int n = 1 + static_cast<int>(seed % 7);
    const int exits = 1 + static_cast<int>(seed % 3);
    Instance in = random_small(n, exits, seed);
    AbstractProblem p(in);
    const double opt = Reference(in).optimum();
    REQUIRE(opt < kInf);
    for (const auto& spec : kDefaults) {
      INFO("seed " << seed << " solver " << spec);
      Result r = run(p, spec);
      check_plan(p, r);
      CHECK(r.cost >= opt - 1e-9);
      CHECK(r.lower_bound <= opt + 1e-9);
      ++checked;
    }
  }
  CHECK(checked == 600);
}

TEST_CASE("lower bound is the sum of each object's cheapest option") {
  Instance in = random_small(7, 3, 42);
  AbstractProblem p(in);
  double sum = 0.0;
  for (const auto& o : in.objects) {
    double m = kInf;
    for (const auto& op : o.options) m = std::min(m, op.cost);
    sum += m;
  }
  for (const auto& spec : kDefaults) CHECK(run(p, spec).lower_bound == Approx(sum));
}

TEST_CASE("lookahead whose horizon covers the whole plan finds the optimum") {
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    const int n = 1 + static_cast<int>(seed % 6);
    Instance in = random_small(n, 1 + static_cast<int>(seed % 3), 1000 + seed);
    AbstractProblem p(in);
    const double opt = Reference(in).optimum();
    INFO("seed " << seed);
    for (const char* spec : {"lookahead:k=6,estimate=0", "lookahead:k=6,estimate=1"}) {
      Result r = run(p, spec);
      check_plan(p, r);
      CHECK(r.cost == Approx(opt).margin(1e-9));
    }
  }
}

TEST_CASE("lookahead with k=1 and no estimate is exactly greedy") {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Instance in = random_small(25, 3, 500 + seed);
    AbstractProblem p(in);
    Result g = run(p, "greedy");
    Result l = run(p, "lookahead:k=1,estimate=0");
    REQUIRE(g.steps.size() == l.steps.size());
    for (std::size_t i = 0; i < g.steps.size(); ++i) {
      CHECK(g.steps[i].object == l.steps[i].object);
      CHECK(g.steps[i].option == l.steps[i].option);
    }
  }
}

TEST_CASE("greedy picks the cheapest step, ties to the lower object index") {
  Instance in;
  in.exits = {"A", "B"};
  in.exit_travel = {{0, 2}, {2, 0}};
  in.objects.resize(3);
  in.objects[0].name = "x";  // 2 + 1 = 3 via exit B
  in.objects[0].options = {Option{1, 1, 1.0, {}}};
  in.objects[1].name = "y";  // 3 at the start exit: ties with x, loses on index
  in.objects[1].options = {Option{0, 0, 3.0, {}}};
  in.objects[2].name = "z";  // 3.5
  in.objects[2].options = {Option{0, 0, 3.5, {}}};
  AbstractProblem p(in);
  Result r = run(p, "greedy");
  REQUIRE(r.status == Status::feasible);
  // Step 1: x (3, tie with y, lower index). Robot at B: y costs 2+3, z 2+3.5.
  CHECK(r.steps[0].object == 0);
  CHECK(r.steps[1].object == 1);
  CHECK(r.steps[2].object == 2);
  CHECK(r.cost == Approx(3.0 + 5.0 + 3.5));
}

TEST_CASE("a beam wide enough to hold every state is exact") {
  // n <= 7 and 3 exits: at most C(7,3) * 3 = 105 states per layer < width.
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    const int n = 1 + static_cast<int>(seed % 7);
    Instance in = random_small(n, 1 + static_cast<int>(seed % 3), 2000 + seed);
    AbstractProblem p(in);
    const double opt = Reference(in).optimum();
    INFO("seed " << seed);
    Result r = run(p, "beam:width=200");
    check_plan(p, r);
    CHECK(r.cost == Approx(opt).margin(1e-9));
  }
}

TEST_CASE("beam width 1 can be worse than a wide beam, never better than the optimum") {
  bool strictly_worse = false;
  for (std::uint64_t seed = 1; seed <= 40 && !strictly_worse; ++seed) {
    Instance in = random_small(7, 3, 3000 + seed);
    AbstractProblem p(in);
    Result narrow = run(p, "beam:width=1");
    Result wide = run(p, "beam:width=1000");
    CHECK(narrow.cost >= wide.cost - 1e-9);
    strictly_worse = narrow.cost > wide.cost + 1e-9;
  }
  CHECK(strictly_worse);  // the width matters: pruning is real
}

TEST_CASE("mcts whose iterations exceed the tree size enumerates it and finds the optimum") {
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const int n = 1 + static_cast<int>(seed % 4);
    Instance in = random_small(n, 1 + static_cast<int>(seed % 3), 4000 + seed);
    AbstractProblem p(in);
    const double opt = Reference(in).optimum();
    INFO("seed " << seed);
    // n <= 4 with <= 3 options: fewer than 4! * 3^4 * 2 tree nodes.
    Result r = run(p, "mcts:iterations=100000");
    check_plan(p, r);
    CHECK(r.cost == Approx(opt).margin(1e-9));
    CHECK(r.expanded < 20000);  // stopped early once the tree was enumerated
  }
}

TEST_CASE("mcts is never worse than greedy") {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Instance in = random_small(30, 3, 5000 + seed);
    AbstractProblem p(in);
    Result g = run(p, "greedy");
    Result m = run(p, "mcts:iterations=50", seed);
    check_plan(p, m);
    CHECK(m.cost <= g.cost + 1e-9);
  }
}

TEST_CASE("every heuristic is deterministic for a given seed") {
  Instance in = random_small(40, 3, 77);
  AbstractProblem p(in);
  for (const auto& spec : std::vector<std::string>{"greedy", "lookahead", "beam", "mcts:iterations=200"}) {
    Result a = run(p, spec, 9), b = run(p, spec, 9);
    INFO(spec);
    REQUIRE(a.steps.size() == b.steps.size());
    CHECK(a.cost == b.cost);
    CHECK(a.expanded == b.expanded);
    for (std::size_t i = 0; i < a.steps.size(); ++i) {
      CHECK(a.steps[i].object == b.steps[i].object);
      CHECK(a.steps[i].option == b.steps[i].option);
    }
  }
}

TEST_CASE("mcts depends on its seed, and the seed parameter overrides the run seed") {
  Instance in = random_small(40, 3, 78);
  AbstractProblem p(in);
  std::set<std::pair<double, std::uint64_t>> outcomes;
  for (std::uint64_t s = 1; s <= 8; ++s) {
    Result r = run(p, "mcts:iterations=100", s);
    outcomes.insert({r.cost, r.expanded});
  }
  CHECK(outcomes.size() >= 2);
  Result by_param = run(p, "mcts:iterations=100,seed=5", 1);
  Result by_run = run(p, "mcts:iterations=100", 5);
  CHECK(by_param.cost == by_run.cost);
  CHECK(by_param.expanded == by_run.expanded);
}

TEST_CASE("heuristics report infeasible at a dead end (Prop. 1)") {
  // a and b are free; c and d require each other.
  Instance in;
  in.exits = {"M"};
  in.exit_travel = {{0}};
  in.objects.resize(4);
  const char* names[] = {"a", "b", "c", "d"};
  for (int k = 0; k < 4; ++k) in.objects[k].name = names[k];
  in.objects[0].options = {Option{0, 0, 1.0, {}}};
  in.objects[1].options = {Option{0, 0, 2.0, {}}};
  in.objects[2].options = {Option{0, 0, 1.0, {3}}};
  in.objects[3].options = {Option{0, 0, 1.0, {2}}, Option{0, 0, 5.0, {1, 2}}};
  AbstractProblem p(in);
  for (const auto& spec : std::vector<std::string>{"greedy", "lookahead", "lookahead:k=6", "beam",
                                                   "beam:width=1", "mcts", "mcts:iterations=1"}) {
    INFO(spec);
    Result r = run(p, spec);
    CHECK(r.status == Status::infeasible);
    CHECK(r.steps.empty());
  }
}

TEST_CASE("counted expansion budgets are honoured") {
  Instance in = random_small(30, 3, 91);
  AbstractProblem p(in);
  SECTION("too small for a plan of their own: completed by the greedy rollout, outside the budget") {
    const Result g = run(p, "greedy");
    for (const auto& spec : kDefaults) {
      INFO(spec);
      Result r = run(p, spec, 1, 10);
      check_plan(p, r);
      CHECK(r.expanded <= 10);
      CHECK(r.stop_reason == "expansion-limit");
      if (spec == "greedy") CHECK(r.cost == g.cost);  // its 10 steps, then the same rollout
    }
  }
  SECTION("greedy needs exactly n expansions") {
    const Result cut = run(p, "greedy", 1, 29);
    check_plan(p, cut);
    CHECK(cut.stop_reason == "expansion-limit");
    CHECK(cut.expanded == 29);
    Result r = run(p, "greedy", 1, 30);
    check_plan(p, r);
    CHECK(r.expanded == 30);
    CHECK(r.stop_reason.empty());
  }
  SECTION("mcts stopped after its seed plans keeps the best plan found") {
    Result cut = run(p, "mcts:iterations=1000000", 1, 500);
    check_plan(p, cut);
    CHECK(cut.expanded == 500);
    CHECK(cut.stop_reason == "expansion-limit");
    CHECK(cut.cost <= run(p, "greedy").cost + 1e-9);
  }
}

TEST_CASE("beam honours the stored-state cap") {
  Instance in = random_small(30, 3, 92);
  AbstractProblem p(in);
  RunOptions opt;
  opt.limits.max_states = 100;
  Result r = solve(p, parse_solver_spec("beam:width=1000"), opt);
  check_plan(p, r);  // the best state of the last full layer, completed greedily
  CHECK(r.stop_reason == "state-limit");
  Result ok = solve(p, parse_solver_spec("beam:width=2"), opt);
  check_plan(p, ok);
}

TEST_CASE("heuristics solve 300-object instances") {
  RandomSpec rs;
  rs.objects = 300;
  rs.exits = 3;
  rs.seed = 300;
  Instance in = random_instance(rs);
  AbstractProblem p(in);
  const double g = run(p, "greedy").cost;
  for (const auto& spec : std::vector<std::string>{"greedy", "lookahead:k=2", "beam:width=4",
                                                   "mcts:iterations=5"}) {
    INFO(spec);
    Result r = run(p, spec);
    check_plan(p, r);
    if (spec.rfind("mcts", 0) == 0) CHECK(r.cost <= g + 1e-9);
  }
}

TEST_CASE("parameter tables bound the heuristics' parameters") {
  CHECK_THROWS_AS(parse_solver_spec("lookahead:k=0"), UsageError);
  CHECK_THROWS_AS(parse_solver_spec("lookahead:k=7"), UsageError);
  CHECK_THROWS_AS(parse_solver_spec("lookahead:k=2.5"), UsageError);
  CHECK_THROWS_AS(parse_solver_spec("beam:width=0"), UsageError);
  CHECK_THROWS_AS(parse_solver_spec("beam:width=100001"), UsageError);
  CHECK_THROWS_AS(parse_solver_spec("mcts:c=-1"), UsageError);
  CHECK_THROWS_AS(parse_solver_spec("greedy:k=1"), UsageError);
  auto c = parse_solver_spec("mcts");
  CHECK(c.params.at("iterations") == 1000);
  CHECK(c.params.at("c") == 1.0);
  CHECK(c.params.at("seed") == 0);
  CHECK(parse_solver_spec("beam").params.at("width") == 64);
  for (const char* s : {"greedy", "lookahead", "beam", "mcts"}) CHECK_FALSE(find_solver(s)->exact);
}

TEST_CASE("an mcts plan records the seed it actually used") {
  Instance in = random_small(6, 2, 79);
  AbstractProblem p(in);
  RunOptions opt;
  opt.seed = 17;
  auto dflt = parse_solver_spec("mcts:iterations=10");
  CHECK(plan_to_json(p, "x", dflt, opt, solve(p, dflt, opt)).at("seed") == 17);
  auto own = parse_solver_spec("mcts:iterations=10,seed=5");
  CHECK(plan_to_json(p, "x", own, opt, solve(p, own, opt)).at("seed") == 5);
}
