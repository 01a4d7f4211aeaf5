// Tests of the solver kit shared by every solver (sequencing/src/budget.hpp,
// bound.hpp, rollout.hpp, params.hpp, configs.hpp): one budget whose every
// limit stops every registered solver with its stop_reason and a sane result
// (counted limits only; the time limit 0 is met at the first clock read),
// one greedy rollout behind `greedy` and the exact solvers' incumbent, the
// word-level ObjectSet helpers the set tables use, and the typed
// configurations whose defaults are the registry's declared defaults.
#include "../../sequencing/src/budget.hpp"  // white-box: the kit
#include "../../sequencing/src/configs.hpp"
#include "../../sequencing/src/rollout.hpp"

#include <crp/solver.hpp>

#include <catch2/catch.hpp>

#include "solve_helpers.hpp"

#include <algorithm>
#include <string>

using namespace crp;
using crp_test::close;

namespace {

Instance kit_instance() {
  RandomSpec rs;
  rs.objects = 14;
  rs.exits = 3;
  rs.seed = 1403;
  return random_instance(rs);
}

Result solve_with(const Problem& p, const std::string& spec, const Limits& lim) {
  RunOptions opt;
  opt.limits = lim;
  const SolverChoice c = parse_solver_spec(spec);
  if (c.info->scenes_only) return solve(crp_test::WithRegions(p), c, opt);  // voronoi needs exit regions
  return solve(p, c, opt);
}

// A stopped run is sane: a complete plan of the stated cost that is never
// below the optimum, or no plan at all; its lower bound never exceeds the
// optimum.
void check_sane(const Problem& p, const Result& r, double optimum) {
  CHECK(r.lower_bound <= optimum * (1 + 1e-12));
  if (r.status == Status::feasible || r.status == Status::optimal) {
    CHECK(static_cast<int>(r.steps.size()) == p.num_objects());
    CHECK(close(plan_cost(p, r.steps), r.cost));
    CHECK(r.cost >= optimum * (1 - 1e-12));
  } else {
    CHECK(r.status == Status::unknown);
    CHECK(r.steps.empty());
    CHECK(r.cost == kInf);
  }
}

}  // namespace

TEST_CASE("the budget checks expansions, states, bytes and time, in that order, and stays spent") {
  Limits lim;
  lim.max_expansions = 3;
  lim.max_states = 10;
  lim.max_bytes = 100;
  kit::Budget b(lim);
  CHECK(b.spend(9, 99));
  CHECK(b.spend(0, 0));
  CHECK(b.hold(9, 99));
  CHECK(b.spend(0, 0));
  CHECK(b.expanded() == 3);
  CHECK_FALSE(b.stopped());
  CHECK(b.hold(9, 99));  // growth inside the last expansion is not an expansion
  CHECK_FALSE(b.spend(10, 100));
  CHECK(b.reason() == "expansion-limit");
  CHECK_FALSE(b.hold(0, 0));  // spent for good
  CHECK(b.expanded() == 3);

  kit::Budget s(lim);
  CHECK_FALSE(s.hold(10, 0));
  CHECK(s.reason() == "state-limit");
  kit::Budget m(lim);
  CHECK_FALSE(m.spend(0, 100));
  CHECK(m.reason() == "memory-limit");
  CHECK(m.expanded() == 0);

  Limits rss;
  rss.max_resident = 1;  // this process holds more than a byte: met at the first read
  kit::Budget r(rss, 256);
  CHECK_FALSE(r.spend());
  CHECK(r.reason() == "memory-limit");
  CHECK(Limits{}.max_resident == default_max_memory());
  CHECK(default_max_memory() >= (256ull << 20));

  Limits now;
  now.time_limit_s = 0.0;  // met at the first clock read, whatever the stride
  kit::Budget t(now, 256);
  CHECK_FALSE(t.spend());
  CHECK(t.reason() == "time-limit");
}

TEST_CASE("every limit stops every registered solver with its stop_reason and a sane result") {
  const Instance in = kit_instance();
  const AbstractProblem p(in);
  const Result ref = solve_with(p, "dp", Limits{});
  REQUIRE(ref.status == Status::optimal);
  for (const auto& info : solver_registry()) {
    const Result full = solve_with(p, info.name, Limits{});
    REQUIRE(full.stop_reason.empty());
    REQUIRE(full.expanded >= 2);
    struct Case {
      const char* reason;
      Limits lim;
    };
    std::vector<Case> cases(4);
    cases[0].reason = "expansion-limit";
    cases[0].lim.max_expansions = full.expanded / 2;
    cases[1].reason = "state-limit";
    cases[1].lim.max_states = std::max<std::uint64_t>(1, full.stored / 2);
    cases[2].reason = "memory-limit";
    cases[2].lim.max_bytes = std::max<std::uint64_t>(1, full.peak_bytes / 2);
    cases[3].reason = "time-limit";
    cases[3].lim.time_limit_s = 0.0;
    for (const auto& c : cases) {
      INFO(info.name << " " << c.reason << " (full run: expanded " << full.expanded << ", stored " << full.stored
                     << ", bytes " << full.peak_bytes << ")");
      const Result r = solve_with(p, info.name, c.lim);
      CHECK(r.stop_reason == c.reason);
      CHECK(r.expanded < full.expanded);
      CHECK(r.expanded <= c.lim.max_expansions);
      check_sane(p, r, ref.cost);
    }
  }
}

TEST_CASE("greedy and the exact solvers' incumbent are the same rollout") {
  const Instance in = kit_instance();
  const AbstractProblem p(in);
  const Result g = solve_with(p, "greedy", Limits{});
  REQUIRE(g.status == Status::feasible);
  std::vector<Step> steps;
  REQUIRE(kit::greedy_rollout(p, ObjectSet(p.num_objects()), p.start(), steps) == kit::RolloutEnd::complete);
  REQUIRE(steps.size() == g.steps.size());
  Limits none;
  none.max_expansions = 0;  // stopped before the first expansion: only the incumbent
  for (const char* exact : {"dp", "astar"}) {
    INFO(exact);
    const Result r = solve_with(p, exact, none);
    CHECK(r.stop_reason == "expansion-limit");
    REQUIRE(r.steps.size() == g.steps.size());
    for (std::size_t i = 0; i < steps.size(); ++i) {
      CHECK(r.steps[i].object == g.steps[i].object);
      CHECK(r.steps[i].option == g.steps[i].option);
      CHECK(steps[i].object == g.steps[i].object);
      CHECK(steps[i].cost == g.steps[i].cost);
    }
    CHECK(r.cost == g.cost);
  }
  // With a budget the rollout spends one expansion per step and stops.
  Limits few;
  few.max_expansions = 5;
  kit::Budget b(few);
  std::vector<Step> cut;
  CHECK(kit::greedy_rollout(p, ObjectSet(p.num_objects()), p.start(), cut, &b) == kit::RolloutEnd::stopped);
  CHECK(cut.size() == 5);
  CHECK(b.reason() == "expansion-limit");
}

TEST_CASE("ObjectSet word helpers round-trip and hash by content") {
  ObjectSet a(130);
  a.add(0);
  a.add(64);
  a.add(129);
  std::vector<std::uint64_t> w(a.words(), 0);
  a.store_words(w.data());
  CHECK(a.equals_words(w.data()));
  ObjectSet b(130);
  CHECK_FALSE(b.equals_words(w.data()));
  CHECK(b.hash() != a.hash());
  b.assign_words(w.data());
  CHECK(b == a);
  CHECK(b.hash() == a.hash());
  CHECK(ObjectSet::hash_words(w.data(), a.words()) == a.hash());
  b.remove(64);
  CHECK(b.hash() != a.hash());
}

namespace {
template <class C>
void check_table(const std::string& name, const kit::ParamTable<C>& table) {
  INFO(name);
  const SolverInfo* info = find_solver(name);
  REQUIRE(info);
  REQUIRE(info->params.size() == table.size());
  const C def{};
  const C parsed = kit::read_config(table, parse_solver_spec(name).params);
  for (std::size_t i = 0; i < table.size(); ++i) {
    INFO(table[i].spec.name);
    CHECK(info->params[i].name == table[i].spec.name);
    CHECK(info->params[i].def == table[i].get(def));
    CHECK(table[i].get(parsed) == table[i].get(def));
    CHECK(info->params[i].lo <= info->params[i].def);
    CHECK(info->params[i].def <= info->params[i].hi);
  }
}
}  // namespace

TEST_CASE("typed config defaults equal the registry's declared defaults") {
  check_table("dp", kit::dp_params());
  check_table("greedy", kit::greedy_params());
  check_table("astar", kit::astar_params());
  check_table("lookahead", kit::lookahead_params());
  check_table("beam", kit::beam_params());
  check_table("mcts", kit::mcts_params());
  // The defaults themselves, as docs/solvers.md and docs/heuristics.md state them.
  CHECK(kit::AstarConfig{}.bound == 3);
  CHECK(kit::AstarConfig{}.free_removal);
  CHECK(kit::AstarConfig{}.dominance);
  CHECK(kit::AstarConfig{}.clustering);
  CHECK(kit::LookaheadConfig{}.k == 3);
  CHECK(kit::LookaheadConfig{}.estimate);
  CHECK(kit::BeamConfig{}.width == 64);
  CHECK(kit::MctsConfig{}.iterations == 1000);
  CHECK(kit::MctsConfig{}.c == 1.0);
  CHECK(kit::MctsConfig{}.seed == 0);
  CHECK(kit::MctsConfig{}.epsilon == 0.1);
  CHECK(find_solver("beam")->params.at(0).def == 64);
  CHECK(find_solver("mcts")->params.at(1).integer == false);
  CHECK(find_solver("mcts")->params.at(0).integer == true);
}

TEST_CASE("a --solver spec reaches the typed config field by field") {
  const auto mc =
      kit::read_config(kit::mcts_params(), parse_solver_spec("mcts:iterations=7,c=2.5,seed=9,epsilon=0").params);
  CHECK(mc.iterations == 7);
  CHECK(mc.c == 2.5);
  CHECK(mc.seed == 9);
  CHECK(mc.epsilon == 0.0);
  const auto ac = kit::read_config(kit::astar_params(), parse_solver_spec("astar:bound=0,dominance=0").params);
  CHECK(ac.bound == 0);
  CHECK_FALSE(ac.dominance);
  CHECK(ac.free_removal);
  CHECK(ac.clustering);
  const auto lc = kit::read_config(kit::lookahead_params(), parse_solver_spec("lookahead:k=6,estimate=0").params);
  CHECK(lc.k == 6);
  CHECK_FALSE(lc.estimate);
  CHECK(kit::read_config(kit::beam_params(), parse_solver_spec("beam:width=5").params).width == 5);
}
