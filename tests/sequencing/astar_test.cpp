// Tests of the `astar` solver (sequencing/src/astar.cpp, docs/solvers.md):
// counted budgets give a plan with a valid lower bound, infeasibility is
// proved, 256-object instances run, its bound is admissible at the root, the
// pruning rules (free removal, dominance, clustering, exit bound) never lose
// optimality against dp, and the weaker free-removal rule without the travel
// term would be unsound on a concrete instance.
#include "../../sequencing/src/exact_common.hpp"  // white-box: the free-removal predicate
#include "brute_force.hpp"

#include <crp/solver.hpp>

#include <catch2/catch.hpp>

#include "solve_helpers.hpp"

#include <cmath>

namespace {

using crp_test::run;
using crp_test::close;

using crp::Instance;
using crp::Option;



Instance make(int n, std::vector<std::string> exits, std::vector<std::vector<double>> travel) {
  Instance in;
  in.name = "hand";
  in.exits = std::move(exits);
  in.exit_travel = std::move(travel);
  in.objects.resize(n);
  for (int k = 0; k < n; ++k) in.objects[k].name = "o" + std::to_string(k);
  return in;
}

}  // namespace

TEST_CASE("astar under counted budgets returns a plan with a valid lower bound") {
  crp::RandomSpec s;
  s.objects = 18;
  s.exits = 3;
  s.seed = 5;
  const auto in = crp::random_instance(s);
  const crp::AbstractProblem p(in);
  const auto ref = run(p, "dp");
  REQUIRE(ref.status == crp::Status::optimal);
  const auto full = run(p, "astar");
  REQUIRE(full.status == crp::Status::optimal);
  CHECK(close(full.cost, ref.cost));
  REQUIRE(full.expanded > 10);
  for (std::uint64_t budget : std::vector<std::uint64_t>{0, 1, 5, full.expanded / 2}) {
    crp::Limits lim;
    lim.max_expansions = budget;
    const auto r = run(p, "astar", lim);
    INFO("budget=" << budget << " lb=" << r.lower_bound << " cost=" << r.cost << " opt=" << ref.cost);
    REQUIRE((r.status == crp::Status::feasible || r.status == crp::Status::optimal));
    CHECK(r.expanded <= budget);
    CHECK(r.lower_bound <= ref.cost * (1 + 1e-12));
    CHECK(r.cost >= ref.cost * (1 - 1e-12));
    CHECK(crp::plan_cost(p, r.steps) == r.cost);
    if (r.status == crp::Status::feasible) CHECK(r.stop_reason == "expansion-limit");
    if (r.status == crp::Status::optimal) CHECK(r.stop_reason.empty());  // proved: no limit stopped it
  }
  crp::Limits st;
  st.max_states = 10;
  const auto rs = run(p, "astar", st);
  CHECK(rs.stop_reason == "state-limit");
  CHECK(rs.lower_bound <= ref.cost * (1 + 1e-12));
}

TEST_CASE("astar at its memory cap: tables never above the cap, a plan and a proven bound") {
  crp::RandomSpec s;
  s.objects = 30;
  s.exits = 3;
  s.same_exit_prob = 0.0;
  s.seed = 7;
  const auto in = crp::random_instance(s);
  const crp::AbstractProblem p(in);
  // Without the balance bound, which closes this instance in a few hundred
  // states: the test needs a search that fills a table.
  const auto full = run(p, "astar:balance=0");
  REQUIRE(full.status == crp::Status::optimal);
  REQUIRE(full.peak_bytes > (1u << 18));
  for (std::uint64_t cap : {full.peak_bytes / 2, full.peak_bytes / 8, std::uint64_t{1} << 16}) {
    crp::Limits lim;
    lim.max_bytes = cap;
    const auto r = run(p, "astar:balance=0", lim);
    INFO("cap=" << cap << " peak=" << r.peak_bytes << " lb=" << r.lower_bound << " opt=" << full.cost);
    CHECK(r.status == crp::Status::feasible);
    CHECK(r.stop_reason == "memory-limit");
    CHECK(r.peak_bytes <= cap);
    CHECK(r.lower_bound <= full.cost * (1 + 1e-12));
    CHECK(crp::plan_cost(p, r.steps) == r.cost);
  }
}

TEST_CASE("astar stores under 100 bytes per state, open list included") {
  crp::RandomSpec s;
  s.objects = 40;
  s.exits = 3;
  s.same_exit_prob = 0.0;
  s.seed = 2;
  const auto in = crp::random_instance(s);
  const crp::AbstractProblem p(in);
  crp::Limits lim;
  lim.max_expansions = 200000;
  const auto r = run(p, "astar:bound=1,balance=0", lim);
  REQUIRE(r.stored > 100000);
  CHECK(static_cast<double>(r.peak_bytes) / static_cast<double>(r.stored) < 100.0);
}

TEST_CASE("astar proves infeasibility") {
  Instance in = make(4, {"M", "L"}, {{0, 2}, {2, 0}});
  in.objects[0].options = {Option{0, 0, 1, {}}};
  in.objects[1].options = {Option{0, 0, 1, {2}}, Option{1, 1, 1, {0, 2}}};
  in.objects[2].options = {Option{1, 0, 1, {3}}};
  in.objects[3].options = {Option{0, 1, 1, {1}}};
  const crp::AbstractProblem p(in);
  for (const char* spec : {"astar", "astar:clustering=0,dominance=0,free_removal=0,bound=0"}) {
    const auto r = run(p, spec);
    CHECK(r.status == crp::Status::infeasible);
    CHECK(r.steps.empty());
  }
  CHECK_FALSE(crp::test::brute_force(in).feasible);
}

TEST_CASE("astar handles 256-object instances") {
  crp::RandomSpec s;
  s.objects = 256;
  s.exits = 3;
  s.seed = 9;
  const Instance in = crp::parse_instance(crp::instance_to_json(crp::random_instance(s)), "random256");
  const crp::AbstractProblem p(in);
  crp::Limits lim;
  lim.max_expansions = 3000;
  const auto r = run(p, "astar", lim);
  REQUIRE((r.status == crp::Status::feasible || r.status == crp::Status::optimal));
  CHECK(r.steps.size() == 256);
  CHECK(crp::plan_cost(p, r.steps) == r.cost);
  CHECK(r.lower_bound <= r.cost);
  CHECK(r.lower_bound > 0);

  // One exit, 256 objects in piles: clustering and free removal solve it exactly.
  s.exits = 1;
  s.seed = 10;
  const auto one = crp::random_instance(s);
  const crp::AbstractProblem p1(one);
  const auto r1 = run(p1, "astar");
  REQUIRE(r1.status == crp::Status::optimal);
  CHECK(crp::plan_cost(p1, r1.steps) == r1.cost);
}

TEST_CASE("the root bound is admissible and the exit bound is at least as tight") {
  int strictly_tighter = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    crp::RandomSpec s;
    s.objects = 1 + static_cast<int>(seed % 8);
    s.exits = 2 + static_cast<int>(seed % 2);
    s.seed = seed;
    const auto in = crp::random_instance(s);
    const auto ref = crp::test::brute_force(in);
    REQUIRE(ref.feasible);
    const crp::AbstractProblem p(in);
    crp::Limits none;
    none.max_expansions = 0;
    const auto simple = run(p, "astar:bound=0,clustering=0", none);
    const auto exits = run(p, "astar:bound=1,clustering=0", none);
    INFO("seed=" << seed << " simple=" << simple.lower_bound << " exits=" << exits.lower_bound
                 << " opt=" << ref.cost);
    CHECK(simple.lower_bound <= ref.cost * (1 + 1e-12));
    CHECK(exits.lower_bound <= ref.cost * (1 + 1e-12));
    CHECK(exits.lower_bound >= simple.lower_bound);
    if (exits.lower_bound > simple.lower_bound + 1e-9) ++strictly_tighter;
  }
  CHECK(strictly_tighter >= 20);
}

TEST_CASE("free removal, dominance, clustering and the exit bound never lose optimality") {
  int rule_saved = 0;
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    crp::RandomSpec s;
    s.objects = 4 + static_cast<int>(seed % 9);  // 4..12
    s.exits = 1 + static_cast<int>(seed % 3);
    s.max_options = 1 + static_cast<int>((seed / 3) % 3);
    s.req_prob = 0.1 + 0.1 * static_cast<double>(seed % 4);
    s.allow_cycles = seed % 7 == 0;
    s.seed = seed;
    const auto in = crp::random_instance(s);
    const crp::AbstractProblem p(in);
    const auto ref = run(p, "dp");
    std::uint64_t with_rules = 0, without_rules = 0;
    for (int mask = 0; mask < 16; ++mask) {
      const std::string spec = "astar:bound=" + std::to_string(mask & 1) +
                               ",free_removal=" + std::to_string((mask >> 1) & 1) +
                               ",dominance=" + std::to_string((mask >> 2) & 1) +
                               ",clustering=" + std::to_string((mask >> 3) & 1);
      INFO("seed=" << seed << " " << spec);
      const auto r = run(p, spec);
      REQUIRE(r.status == ref.status);
      if (ref.status != crp::Status::optimal) continue;
      CHECK(close(r.cost, ref.cost));
      CHECK(crp::plan_cost(p, r.steps) == r.cost);
      if (mask == 15) with_rules = r.expanded;
      if (mask == 9) without_rules = r.expanded;  // exit bound + clustering only
    }
    if (with_rules < without_rules) ++rule_saved;
  }
  CHECK(rule_saved >= 30);  // the rules do prune on this sample
}

TEST_CASE("free removal collapses interchangeable cheap removals of gadget-like instances") {
  // Exits M, L, R with long travel. Four "literal" objects at 2*w1 from M;
  // under each, three cheap M->M pieces (2 eps) that need it; each clause-like
  // object goes L->L cheaply once a piece under some literal is gone, or M->M
  // at a high price.
  const double w = 10, eps = 0.01;
  Instance in = make(0, {"M", "L", "R"}, {{0, 50, 50}, {50, 0, 100}, {50, 100, 0}});
  auto add = [&](std::vector<Option> opts) {
    crp::Object o;
    o.name = "o" + std::to_string(in.objects.size());
    o.options = std::move(opts);
    in.objects.push_back(o);
    return static_cast<int>(in.objects.size()) - 1;
  };
  std::vector<int> pieces;
  for (int i = 0; i < 4; ++i) {
    const int lit = add({Option{0, 0, 2 * w, {}}});
    for (int j = 0; j < 3; ++j) pieces.push_back(add({Option{0, 0, 2 * eps, {lit}}}));
  }
  add({Option{1, 1, 2 * eps, {pieces[0]}}, Option{1, 1, 2 * eps, {pieces[4]}}, Option{0, 0, 100, {}}});
  add({Option{2, 2, 2 * eps, {pieces[7]}}, Option{0, 0, 100, {}}});
  const crp::AbstractProblem p(in);
  const auto ref = run(p, "dp");
  const auto on = run(p, "astar");
  const auto off = run(p, "astar:free_removal=0");
  REQUIRE(ref.status == crp::Status::optimal);
  REQUIRE(on.status == crp::Status::optimal);
  REQUIRE(off.status == crp::Status::optimal);
  CHECK(close(on.cost, ref.cost));
  CHECK(close(off.cost, ref.cost));
  INFO("expanded: dp=" << ref.expanded << " astar=" << on.expanded << " astar without rule=" << off.expanded);
  CHECK(on.expanded * 3 < off.expanded);
  CHECK(on.expanded * 10 < ref.expanded);
}

TEST_CASE("the free-removal rule without the travel term would be unsound") {
  // k has o* = M->M at cost 1 and o = M->L at cost 1; j is only removable at L.
  // The weak rule (cost(o*) <= c(o) for every option o) would force o* first.
  Instance in = make(2, {"M", "L"}, {{0, 10}, {10, 0}});
  in.objects[0].name = "k";
  in.objects[0].options = {Option{0, 0, 1.0, {}}, Option{0, 1, 1.0, {}}};
  in.objects[1].name = "j";
  in.objects[1].options = {Option{1, 1, 1.0, {}}};
  const auto ref = crp::test::brute_force(in);
  REQUIRE(ref.feasible);
  CHECK(ref.cost == Approx(2.0));  // k via M->L, then j at L

  // Every plan that starts with k via o* costs 1 + (best completion from M).
  Instance rest = make(1, {"M", "L"}, {{0, 10}, {10, 0}});
  rest.objects[0] = in.objects[1];
  const auto after = crp::test::brute_force(rest);
  REQUIRE(after.feasible);
  const double forced = 1.0 + after.cost;
  CHECK(forced == Approx(12.0));
  CHECK(forced > ref.cost);  // the weak rule loses optimality here

  // The weak condition holds, the rule we use does not fire.
  const crp::AbstractProblem p(in);
  bool weak = true;
  for (const auto& b : p.bounds(0)) weak = weak && (1.0 <= b.cost);
  CHECK(weak);
  const crp::exact::BoundModel bm(p, crp::exact::kBoundExits);
  const crp::Move ostar{0, 0, 0, 0, 1.0};
  CHECK_FALSE(crp::exact::is_free_removal(bm, ostar, 0));
  CHECK(bm.free_threshold(0) == Approx(-9.0));
  const auto r = run(p, "astar");
  CHECK(r.status == crp::Status::optimal);
  CHECK(r.cost == Approx(2.0));

  // And where the travel term is paid for, the rule fires.
  in.objects[0].options[1].cost = 12.0;
  const crp::AbstractProblem p2(in);
  const crp::exact::BoundModel bm2(p2, crp::exact::kBoundExits);
  CHECK(crp::exact::is_free_removal(bm2, ostar, 0));
}

TEST_CASE("a forced chain of free removals is followed within one expansion") {
  // Exits M and L. Eight objects, each M->M at cost 1 or L->L at cost 1:
  // every removal at M is free (docs/solvers.md "The free-removal rule"),
  // so the root's expansion follows the chain of them. A ninth object that
  // only goes at L ends the chain: that state is opened and expanded
  // normally, and completes the plan (OPT = 8 + 5 + 1). Clustering is off
  // (the objects are independent) and the bound is the simple one, so the
  // root is not already proved by its bound.
  Instance in = make(0, {"M", "L"}, {{0, 5}, {5, 0}});
  for (int i = 0; i < 8; ++i) {
    crp::Object o;
    o.name = "o" + std::to_string(i);
    o.options = {Option{0, 0, 1.0, {}}, Option{1, 1, 1.0, {}}};
    in.objects.push_back(o);
  }
  crp::Object far;
  far.name = "far";
  far.options = {Option{1, 1, 1.0, {}}};
  in.objects.push_back(far);
  const crp::AbstractProblem p(in);
  const auto r = run(p, "astar:clustering=0,bound=0");
  REQUIRE(r.status == crp::Status::optimal);
  CHECK(close(r.cost, 14.0));
  REQUIRE(r.steps.size() == in.objects.size());
  double sum = 0.0;
  for (const auto& s : r.steps) sum += s.cost;
  CHECK(close(sum, r.cost));
  CHECK(r.steps.back().object == 8);  // the plan is rebuilt through the chain's inner states
  CHECK(r.expanded == 2u);
  CHECK(run(p, "astar:clustering=0,bound=0,free_removal=0").expanded > 8u);
}

// Canonical runs (docs/solvers.md "Canonical runs"): with static costs, a
// run of loop removals at one exit is searched in one order only. The rule
// prunes moves and splits states by their restriction F, so it is checked
// against dp where loops are common (same-exit options 80 %), with and
// without the other rules and bounds. The search must also see the rule
// fire: the expansions differ on part of the sample.
TEST_CASE("canonical runs never lose the optimum (against dp)") {
  int changed_root = 0, changed_every = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    crp::RandomSpec s;
    s.objects = 4 + static_cast<int>(seed % 8);  // 4..11
    s.exits = 1 + static_cast<int>(seed % 3);
    s.min_options = 1 + static_cast<int>((seed / 3) % 2);
    s.max_options = 3;
    s.same_exit_prob = 0.8;
    s.req_prob = 0.1 + 0.1 * static_cast<double>(seed % 4);
    s.allow_cycles = seed % 5 == 0;
    s.seed = seed;
    const auto in = crp::random_instance(s);
    const crp::AbstractProblem p(in);
    const auto ref = run(p, "dp");
    for (const char* spec : {"astar:clustering=0", "astar:clustering=0,bound=0,dominance=0,balance=0",
                             "astar:canonical=2,clustering=0", "astar:canonical=2,clustering=0,bound=0,dominance=0,balance=0",
                             "astar:canonical=2,clustering=0,bound=1,balance=0", "astar:canonical=0,clustering=0"}) {
      INFO("seed=" << seed << " " << spec);
      const auto r = run(p, spec);
      REQUIRE(r.status == ref.status);
      if (ref.status != crp::Status::optimal) continue;
      CHECK(close(r.cost, ref.cost));
      CHECK(crp::plan_cost(p, r.steps) == r.cost);
    }
    const auto off = run(p, "astar:canonical=0,clustering=0,bound=0,balance=0");
    if (run(p, "astar:clustering=0,bound=0,balance=0").expanded != off.expanded) ++changed_root;
    if (run(p, "astar:canonical=2,clustering=0,bound=0,balance=0").expanded != off.expanded) ++changed_every;
  }
  CHECK(changed_root >= 5);
  CHECK(changed_every >= 15);
}

TEST_CASE("canonical runs need static costs, and prune on a reduced formula") {
  // An oracle that does not promise static costs (a scene's does not) is
  // searched exactly as without the rule, also where the rule changes the
  // search of the same instance.
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    crp::RandomSpec s;
    s.objects = 10;
    s.exits = 2;
    s.same_exit_prob = 0.8;
    s.seed = seed;
    const auto in = crp::random_instance(s);
    const crp::AbstractProblem p(in);
    const crp_test::WithRegions dynamic(p);
    REQUIRE(p.static_costs());
    REQUIRE_FALSE(dynamic.static_costs());
    const auto b = run(dynamic, "astar:canonical=0,clustering=0,bound=0");
    if (run(p, "astar:canonical=2,clustering=0,bound=0").expanded == b.expanded) continue;
    ++compared;
    for (const char* spec : {"astar:clustering=0,bound=0", "astar:canonical=2,clustering=0,bound=0"}) {
      const auto a = run(dynamic, spec);
      CHECK(a.expanded == b.expanded);
      CHECK(a.stored == b.stored);
    }
  }
  CHECK(compared >= 3);
  // The shipped two-exit reduced formula: the same optimum, fewer expansions.
  const auto xor2 = crp::read_instance(std::string(CRP_SOURCE_DIR) + "/instances/data/reduced-xor2-2exits.json");
  const crp::AbstractProblem px(xor2);
  const auto on = run(px, "astar");
  const auto off = run(px, "astar:canonical=0");
  REQUIRE(on.status == crp::Status::optimal);
  REQUIRE(off.status == crp::Status::optimal);
  CHECK(on.cost == off.cost);
  CHECK(on.expanded < off.expanded);
}

TEST_CASE("a canonical run's restriction ends when the robot leaves its exit") {
  // Exits M, L, R. a: M->M 5, L->L 3 after c, R->R 0.5 (both loops at M
  // and L are dear, so a is orderable at each); b: M->M 2, R->R 1; c: only
  // L->L 0.5. The optimum takes b at M while a's loop at M is available (so
  // the run at M may no longer take a), then c and a at L: 2 + 1.5 + 3 =
  // 6.5. Were the restriction kept across the travel to L, a could not be
  // taken there, and the search would keep the greedy plan (c first: 7.5).
  Instance in = make(3, {"M", "L", "R"}, {{0, 1, 10}, {1, 0, 10}, {10, 10, 0}});
  in.objects[0].options = {Option{0, 0, 5, {}}, Option{1, 1, 3, {2}}, Option{2, 2, 0.5, {}}};
  in.objects[1].options = {Option{0, 0, 2, {}}, Option{2, 2, 1, {}}};
  in.objects[2].options = {Option{1, 1, 0.5, {}}};
  const crp::AbstractProblem p(in);
  REQUIRE(run(p, "greedy").cost == 7.5);
  for (const char* spec : {"astar", "astar:bound=0,balance=0,dominance=0", "astar:canonical=2"}) {
    INFO(spec);
    const auto r = run(p, spec);
    REQUIRE(r.status == crp::Status::optimal);
    CHECK(r.cost == 6.5);
    CHECK(crp::plan_cost(p, r.steps) == 6.5);
  }
  CHECK(run(p, "dp").cost == 6.5);
}
