// Tests of the solver kit shared by every solver (sequencing/src/budget.hpp,
// bound.hpp, rollout.hpp, params.hpp, configs.hpp): one budget whose every
// limit stops every registered solver with its stop_reason and a sane result
// (counted limits only; the time limit 0 is met at the first clock read),
// one greedy rollout behind `greedy` and the exact solvers' incumbent, the
// word-level ObjectSet helpers the set tables use, and the typed
// configurations whose defaults are the registry's declared defaults. At a
// tiny budget (0, 1 or 3 expansions, time limit 0, one state) every solver
// still returns a complete plan (completed by the rollout) or proves that
// none exists, and an unforeseen std::bad_alloc ends a run at memory-limit
// with the greedy plan.
#include "../../sequencing/src/budget.hpp"  // white-box: the kit
#include "../../sequencing/src/configs.hpp"
#include "../../sequencing/src/rollout.hpp"

#include <crp/solver.hpp>

#include <catch2/catch.hpp>

#include "solve_helpers.hpp"

#include <algorithm>
#include <chrono>
#include <new>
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

// Limits::started in the past stands for time spent before the solver (the
// CLI's reading and oracle build). The margins are tens of seconds, so each
// check is decided whatever the machine's speed.
TEST_CASE("the time limit counts from Limits::started; completions get a bounded allowance") {
  using std::chrono::seconds;
  Limits lim;
  lim.started = std::chrono::steady_clock::now() - seconds(100);
  lim.time_limit_s = 50.0;
  kit::Budget late(lim);
  CHECK(late.elapsed() >= 100.0);
  CHECK_FALSE(late.may_complete());  // 100 s spent: far past 50 s + the allowance
  CHECK_FALSE(late.spend());
  CHECK(late.reason() == "time-limit");

  lim.time_limit_s = 1000.0;
  kit::Budget early(lim);
  CHECK(early.may_complete());
  CHECK(early.can_complete(1'000'000));  // no expansion yet: no rate, nothing to reserve
  // Reserving time for a completion of very many steps counts the limit as
  // reached early (by at most half of it: 100 + 500 >= 1000 is false, so
  // the second spend still passes; a 150 s limit is met).
  CHECK(early.spend());
  early.reserve_steps(1'000'000'000'000ull);
  CHECK(early.spend());
  lim.time_limit_s = 150.0;
  kit::Budget tight(lim);
  CHECK(tight.spend());  // the rate needs one expansion
  CHECK(tight.spend());
  tight.reserve_steps(1'000'000'000'000ull);
  CHECK_FALSE(tight.spend());  // 100 s + 75 s reserved >= 150 s
  CHECK(tight.reason() == "time-limit");
  CHECK(tight.may_complete());  // the allowance itself is not reserved against
  CHECK_FALSE(tight.can_complete(1'000'000'000'000ull));
}

TEST_CASE("a limit already spent before the solve: every solver stops, none runs on") {
  const Instance in = kit_instance();
  const AbstractProblem p(in);
  Limits lim;
  lim.started = std::chrono::steady_clock::now() - std::chrono::seconds(60);
  lim.time_limit_s = 30.0;
  for (const auto& info : solver_registry()) {
    INFO(info.name);
    const Result r = solve_with(p, info.name, lim);
    // Past the limit and its completion allowance before anything ran: no
    // plan can be finished in time, so no solver returns one.
    CHECK(r.status == Status::unknown);
    CHECK(r.steps.empty());
    CHECK(r.stop_reason == "time-limit");
    CHECK(r.time_s >= 60.0);  // time_s counts from Limits::started too
    CHECK(r.expanded == 0);
  }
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
  CHECK(kit::AstarConfig{}.bound == 4);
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

// --------------------------- plans at limits (docs/solvers.md, "Limits and what they return") ---

namespace {

// Forwards to an oracle, but its `throw_at`-th call of available() throws
// std::bad_alloc once: an allocation the budget did not foresee.
class ThrowsOnce final : public Problem {
 public:
  ThrowsOnce(const Problem& p, int throw_at) : p_(p), left_(throw_at) {}
  int num_objects() const override { return p_.num_objects(); }
  int num_exits() const override { return p_.num_exits(); }
  int start() const override { return p_.start(); }
  double travel(int from, int to) const override { return p_.travel(from, to); }
  void available(const ObjectSet& removed, std::vector<Move>& out) const override {
    if (--left_ == 0) throw std::bad_alloc();
    p_.available(removed, out);
  }
  const std::vector<OptionBound>& bounds(int k) const override { return p_.bounds(k); }
  std::vector<std::vector<int>> interactions() const override { return p_.interactions(); }
  std::vector<int> exit_regions() const override { return p_.exit_regions(); }
  std::string object_name(int k) const override { return p_.object_name(k); }
  std::string exit_name(int e) const override { return p_.exit_name(e); }

 private:
  const Problem& p_;
  mutable int left_;
};

}  // namespace

TEST_CASE("at a tiny budget every registered solver returns a complete plan, never unknown") {
  int runs = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    RandomSpec rs;
    rs.objects = 3 + static_cast<int>(seed) * 2;  // 5 .. 15 objects
    rs.exits = 1 + static_cast<int>(seed % 3);
    rs.same_exit_prob = 0.3;
    rs.seed = 7700 + seed;
    const Instance in = random_instance(rs);
    const AbstractProblem p(in);
    const Result ref = solve_with(p, "dp", Limits{});
    REQUIRE(ref.status == Status::optimal);
    std::vector<Limits> tiny(5);
    tiny[0].max_expansions = 0;
    tiny[1].max_expansions = 1;
    tiny[2].max_expansions = 3;
    tiny[3].time_limit_s = 0.0;
    tiny[4].max_states = 1;
    for (const auto& info : solver_registry())
      for (std::size_t c = 0; c < tiny.size(); ++c) {
        INFO(info.name << " seed " << seed << " budget " << c);
        const Result r = solve_with(p, info.name, tiny[c]);
        CHECK((r.status == Status::feasible || r.status == Status::optimal));
        // Met at the first check, unless the optimum was proved without a search.
        if ((c == 0 || c == 3) && r.status != Status::optimal) CHECK_FALSE(r.stop_reason.empty());
        check_sane(p, r, ref.cost);
        ++runs;
      }
  }
  CHECK(runs == 6 * 5 * static_cast<int>(solver_registry().size()));
}

TEST_CASE("beam:width=100000 stopped by a limit completes its best state greedily") {
  RandomSpec rs = random_preset("hard");
  rs.objects = 40;
  rs.seed = 4;
  const Instance in = random_instance(rs);
  const AbstractProblem p(in);
  const Result g = solve_with(p, "greedy", Limits{});
  REQUIRE(g.status == Status::feasible);
  for (std::uint64_t budget : {0, 1, 200, 5000}) {
    INFO("expansions " << budget);
    Limits lim;
    lim.max_expansions = budget;
    const Result r = solve_with(p, "beam:width=100000", lim);
    CHECK(r.status == Status::feasible);
    CHECK(r.stop_reason == "expansion-limit");
    REQUIRE(static_cast<int>(r.steps.size()) == p.num_objects());
    CHECK(close(plan_cost(p, r.steps), r.cost));
    if (budget == 0) CHECK(r.cost == g.cost);  // stopped in layer 0: the greedy plan from the start
  }
  Limits now;
  now.time_limit_s = 0.0;
  const Result t = solve_with(p, "beam:width=100000", now);
  CHECK(t.status == Status::feasible);
  CHECK(t.stop_reason == "time-limit");
  CHECK(t.cost == g.cost);
}

TEST_CASE("at a tiny budget an instance without a plan is proved infeasible by every solver") {
  RandomSpec rs;
  rs.objects = 12;
  rs.exits = 2;
  rs.allow_cycles = true;
  rs.req_prob = 0.6;
  Instance in;
  for (rs.seed = 1;; ++rs.seed) {  // the first seed whose requirements leave no plan
    in = random_instance(rs);
    if (solve_with(AbstractProblem(in), "dp", Limits{}).status == Status::infeasible) break;
    REQUIRE(rs.seed < 200);
  }
  const AbstractProblem p(in);
  for (const auto& info : solver_registry())
    for (std::uint64_t budget : {0, 1}) {
      INFO(info.name << " seed " << rs.seed << " expansions " << budget);
      Limits lim;
      lim.max_expansions = budget;
      const Result r = solve_with(p, info.name, lim);
      CHECK(r.status == Status::infeasible);
      CHECK(r.steps.empty());
    }
}

TEST_CASE("std::bad_alloc inside a solver ends the run at memory-limit with the greedy plan") {
  const Instance in = kit_instance();
  const AbstractProblem p(in);
  const Result g = solve_with(p, "greedy", Limits{});
  for (const auto& info : solver_registry())
    for (int at : {1, 4}) {
      INFO(info.name << " throws at available() call " << at);
      const ThrowsOnce t(p, at);
      Result r;
      REQUIRE_NOTHROW(r = solve_with(t, info.name, Limits{}));
      CHECK(r.status == Status::feasible);
      CHECK(r.stop_reason == "memory-limit");
      REQUIRE(static_cast<int>(r.steps.size()) == p.num_objects());
      CHECK(close(plan_cost(p, r.steps), r.cost));
      // voronoi's inner runs stop this way, and its own tour goes on around them.
      if (!info.scenes_only) CHECK(r.cost == g.cost);
    }
}

TEST_CASE("the same seed gives byte-identical plans from every solver, time_s apart") {
  RandomSpec rs = random_preset("hard");
  rs.objects = 12;
  rs.seed = 31;
  const Instance in = random_instance(rs);
  const AbstractProblem p(in);
  const crp_test::WithRegions pr(p);
  for (const auto& info : solver_registry()) {
    // mcts draws from RunOptions::seed when its own `seed` parameter is 0 (the
    // default), and from the parameter otherwise: both ways.
    std::vector<std::string> specs{info.name};
    if (info.name == "mcts") specs.push_back("mcts:seed=99,iterations=300,epsilon=0.5");
    for (const std::string& spec : specs)
      for (std::uint64_t seed : {1, 7}) {
        INFO(spec << " seed " << seed);
        RunOptions opt;
        opt.seed = seed;
        const SolverChoice c = parse_solver_spec(spec);
        const Problem& q = info.scenes_only ? static_cast<const Problem&>(pr) : p;
        nlohmann::json a = plan_to_json(q, in.name, c, opt, solve(q, c, opt));
        nlohmann::json b = plan_to_json(q, in.name, c, opt, solve(q, c, opt));
        REQUIRE(a.contains("time_s"));
        a.erase("time_s");
        b.erase("time_s");
        CHECK(a.dump() == b.dump());
        CHECK(a["seed"] == (spec == "mcts:seed=99,iterations=300,epsilon=0.5" ? 99 : seed));
      }
  }
}
