// Tests of the sequencing foundation: removed-set bitsets beyond 64 objects,
// the exit-travel closure (spec: travel follows the cheapest route), the
// AbstractProblem oracle (availability iff R_o is removed), the solver-spec
// parser driven by the registry's parameter tables, and the generator's
// determinism in its seed.
#include <crp/solver.hpp>

#include <catch2/catch.hpp>

using namespace crp;

TEST_CASE("ObjectSet handles more than 64 objects") {
  ObjectSet s(300);
  CHECK(s.words() == 5);
  s.add(0);
  s.add(63);
  s.add(64);
  s.add(299);
  CHECK(s.count() == 4);
  CHECK(s.has(64));
  CHECK_FALSE(s.has(65));
  ObjectSet t(300);
  t.add(299);
  t.add(64);
  CHECK(s.contains_all(t));
  t.add(100);
  CHECK_FALSE(s.contains_all(t));
  s.remove(64);
  CHECK_FALSE(s.has(64));
  CHECK(s.count() == 3);
}

TEST_CASE("travel closure takes the cheapest route, not the matrix entry") {
  std::vector<std::vector<double>> m = {{0, 10, 1}, {10, 0, 1}, {1, 1, 0}};
  auto d = travel_closure(m);
  CHECK(d[0][1] == 2.0);
  CHECK(d[1][0] == 2.0);
  CHECK(d[0][2] == 1.0);
  CHECK(d[2][2] == 0.0);
}

namespace {
Instance small_instance() {
  Instance in;
  in.name = "t";
  in.exits = {"M", "L"};
  in.exit_travel = {{0, 5}, {5, 0}};
  in.objects.resize(3);
  in.objects[0].name = "a";
  in.objects[0].options = {Option{0, 0, 2.0, {}}};
  in.objects[1].name = "b";
  in.objects[1].options = {Option{0, 0, 9.0, {}}, Option{1, 0, 1.5, {0}}};
  in.objects[2].name = "c";
  in.objects[2].options = {Option{1, 1, 1.0, {0, 1}}};
  return in;
}
}  // namespace

TEST_CASE("AbstractProblem lists exactly the options whose requirements are removed") {
  Instance in = small_instance();
  AbstractProblem p(in);
  std::vector<Move> mv;
  ObjectSet none(3);
  p.available(none, mv);
  REQUIRE(mv.size() == 2);  // a:0, b:0
  CHECK(mv[0].object == 0);
  CHECK(mv[1].object == 1);
  CHECK(mv[1].option == 0);
  ObjectSet a(3);
  a.add(0);
  mv.clear();
  p.available(a, mv);
  REQUIRE(mv.size() == 2);  // b:0, b:1 (c needs b)
  CHECK(mv[1].option == 1);
  CHECK(mv[1].enter == 1);
  CHECK(p.travel(0, 1) == 5.0);
  auto inter = p.interactions();
  CHECK(inter[0] == std::vector<int>{1, 2});
  CHECK(inter[2] == std::vector<int>{0, 1});
}

TEST_CASE("plan_cost replays the oracle semantics and rejects unavailable steps") {
  Instance in = small_instance();
  AbstractProblem p(in);
  // a (2), b via L (5 + 1.5, ends at M), c via L (5 + 1) = 14.5
  std::vector<Step> ok = {{0, 0, 0, 0, 0}, {1, 1, 1, 0, 0}, {2, 0, 1, 1, 0}};
  CHECK(plan_cost(p, ok) == Approx(14.5));
  std::vector<Step> bad = {{2, 0, 1, 1, 0}, {0, 0, 0, 0, 0}, {1, 0, 0, 0, 0}};
  CHECK(plan_cost(p, bad) == kInf);
  std::vector<Step> partial = {{0, 0, 0, 0, 0}};
  CHECK(plan_cost(p, partial) == kInf);
}

TEST_CASE("solver specs are parsed and range-checked from the registry table") {
  for (const auto& s : solver_registry()) {
    auto c = parse_solver_spec(s.name);
    CHECK(c.info == &s);
    CHECK(c.params.size() == s.params.size());
    for (const auto& ps : s.params) {
      CHECK(c.params.at(ps.name) == ps.def);
      CHECK(ps.lo <= ps.def);
      CHECK(ps.def <= ps.hi);
      if (!ps.choices.empty()) {  // a named choice: every name, and nothing else
        CHECK(ps.hi == static_cast<double>(ps.choices.size()) - 1);
        for (std::size_t i = 0; i < ps.choices.size(); ++i)
          CHECK(parse_solver_spec(s.name + ":" + ps.name + "=" + ps.choices[i]).params.at(ps.name) == i);
        CHECK_THROWS_AS(parse_solver_spec(s.name + ":" + ps.name + "=0"), UsageError);
        CHECK_THROWS_AS(parse_solver_spec(s.name + ":" + ps.name + "=nosuchname"), UsageError);
        continue;
      }
      // one above the range is rejected, the bounds themselves are accepted
      CHECK_THROWS_AS(parse_solver_spec(s.name + ":" + ps.name + "=" + std::to_string(ps.hi + 1)), UsageError);
      CHECK_NOTHROW(parse_solver_spec(s.name + ":" + ps.name + "=" + std::to_string(ps.lo)));
    }
    CHECK_THROWS_AS(parse_solver_spec(s.name + ":nosuchkey=1"), UsageError);
  }
  CHECK_THROWS_AS(parse_solver_spec("nosuchsolver"), UsageError);
  CHECK_THROWS_AS(parse_solver_spec("greedy:=3"), UsageError);
  REQUIRE(find_solver("lookahead"));
  CHECK_THROWS_AS(parse_solver_spec("lookahead:k=abc"), UsageError);
  CHECK_THROWS_AS(parse_solver_spec("lookahead:k=2.5"), UsageError);
  CHECK(find_solver("dp")->exact);
  CHECK(find_solver("astar")->exact);
  CHECK_FALSE(find_solver("greedy")->exact);
  CHECK_FALSE(find_solver("mcts")->exact);
}

TEST_CASE("random instances are a pure function of the spec and valid") {
  RandomSpec s;
  s.objects = 30;
  s.exits = 3;
  s.seed = 77;
  Instance a = random_instance(s);
  Instance b = random_instance(s);
  CHECK(instance_to_json(a) == instance_to_json(b));
  s.seed = 78;
  CHECK(instance_to_json(random_instance(s)) != instance_to_json(a));
  // round trip through the reader: valid by the file rules
  Instance c = parse_instance(instance_to_json(a));
  CHECK(instance_to_json(c) == instance_to_json(a));
  CHECK(a.meta["generator"]["seed"] == 77);
  // acyclic by construction: the greedy closure removes everything (Prop. 1)
  AbstractProblem p(a);
  ObjectSet removed(p.num_objects());
  std::vector<Move> mv;
  for (bool progress = true; progress;) {
    progress = false;
    mv.clear();
    p.available(removed, mv);
    for (const auto& m : mv)
      if (!removed.has(m.object)) removed.add(m.object), progress = true;
  }
  CHECK(removed.count() == 30);
}
