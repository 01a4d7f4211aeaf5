// Tests of `crp verify reduction --geometric` (verify/reduction/src/verify_geometric.cpp;
// paper Section 4.4, Lemma 1 and Theorem 1 on the gadgets built to scale):
// on small formulas the whole chain runs (scene valid, Lemma 1's plans
// replayed by the independent scene checker, exact optimum on the scene
// oracle against the threshold, backward decoding), and on the paper's Fig. 4
// formula the scene-side certificates and the abstraction check run within a
// counted budget. Counted budgets only, no wall-clock thresholds.
#include <catch2/catch.hpp>

#include <crp/geometry.hpp>
#include <crp/mpsat.hpp>
#include <crp/reduction.hpp>
#include <crp/scene_check.hpp>
#include <crp/verify_geometric.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace v = crp::verify;
namespace red = crp::reduction;

namespace {

const char* kFig4 = "c paper Fig. 4\np cnf 5 5\n1 2 0\n1 3 4 0\n1 4 5 0\n-1 -2 -3 0\n-3 -4 -5 0\n";

v::GeoOptions options(int exits) {
  v::GeoOptions o;
  o.params.exits = exits;
  o.forward_max_models = 2;
  o.replay.rrt_iterations = 1500;
  o.random_states = 4;
  o.limits.max_expansions = 400'000;
  return o;
}

}  // namespace

TEST_CASE("geometric: xor2 is SAT, OPT <= T_geo, decodes to a model", "[verify][geometric]") {
  const auto f = crp::mpsat::parse("p cnf 2 2\n1 2 0\n-1 -2 0\n", "xor2");
  const v::GeoCheck c = v::check_geometric(f, options(3));
  INFO(c.message);
  REQUIRE(c.outcome == v::Outcome::pass);
  CHECK(c.sat);
  CHECK(c.opt <= c.threshold);
  CHECK(c.opt >= c.bound);            // Lemma 1's bound holds in geometry too
  CHECK(c.models_checked == 2);
  CHECK(c.forward_max_replay <= c.threshold);
  CHECK(c.stray_grasps == 0);         // only handles can be grasped
  CHECK(c.grasps > 0);
  CHECK(!c.decoded.empty());
  CHECK(c.abstraction.scene_only_undominated == 0);
  // The only abstract moves the scene lacks: the cap's outer handle while a
  // purple still lies on it (the cap is under the purples).
  for (const auto& e : c.abstraction.examples)
    if (e.side == "abstract") CHECK(e.object == "cap");
}

TEST_CASE("geometric: unsat_units and unsat_pairs have OPT > T_geo + gap", "[verify][geometric]") {
  for (const char* text : {"p cnf 1 2\n1 0\n-1 0\n", "p cnf 3 6\n1 2 0\n2 3 0\n-1 -2 0\n-2 -3 0\n1 3 0\n-1 -3 0\n"}) {
    const auto f = crp::mpsat::parse(text, "unsat");
    const v::GeoCheck c = v::check_geometric(f, options(3));
    INFO(text << c.message);
    REQUIRE(c.outcome == v::Outcome::pass);
    CHECK(!c.sat);
    CHECK(c.opt > c.threshold + c.unsat_gap);
    CHECK(c.stray_grasps == 0);
  }
}

TEST_CASE("geometric: Fig. 4, Lemma 1's plan in the scene passes the independent checker", "[verify][geometric]") {
  const auto f = crp::mpsat::parse(kFig4, "fig4");
  const red::Reduced r0 = red::reduce(f);
  const red::SceneBuild sb = red::build_scene(r0);
  const red::Reduced r = v::reduce_like_scene(f, r0.params, sb);
  const crp::geo::SceneProblem sp(crp::geo::parse_scene(sb.scene, "fig4 scene"));
  // x1 = x4 = true, x2 = x3 = x5 = false satisfies Fig. 4's five clauses.
  const std::vector<bool> a{false, true, false, false, true, false};
  REQUIRE(red::satisfies(f, a));
  const crp::Result fr = v::scene_forward_plan(sp, r, a);
  CHECK(fr.steps.size() == 37u);
  CHECK(fr.cost <= sb.threshold);
  CHECK(fr.cost >= sb.bound);
  const auto plan = v::scene_plan_json(sp, fr, "reduction-forward");
  crp::scene_check::Options co;
  co.rrt_iterations = 1500;
  const auto rep = crp::scene_check::check(sb.scene.dump(), plan.dump(), co);
  INFO(rep.message);
  CHECK(rep.ok);
  CHECK(rep.replay_total == Approx(fr.cost).epsilon(1e-9));
  const auto d = v::decode_scene_plan(r, plan, "forward plan");
  CHECK(d.assignment == a);
  CHECK(d.exactly_one);
  // The abstraction check along the plan: no move the reading lacks that
  // would be cheaper than the reading's way of doing the same trip.
  std::vector<crp::ObjectSet> states;
  crp::ObjectSet R(sp.num_objects());
  for (const auto& s : fr.steps) {
    states.push_back(R);
    R.add(s.object);
  }
  const auto ab = v::compare_abstraction(sp, r, states);
  CHECK(ab.states == 37u);
  CHECK(ab.moves > 0);
  CHECK(ab.scene_only_undominated == 0);
  CHECK(ab.max_deviation < sb.small_bound);
}

TEST_CASE("geometric: Fig. 4 exact optimum in the scene (slow)", "[.slow][verify][geometric]") {
  const auto f = crp::mpsat::parse(kFig4, "fig4");
  auto o = options(3);
  o.limits.max_expansions = 5'000'000;
  const v::GeoCheck c = v::check_geometric(f, o);
  INFO(c.message);
  REQUIRE(c.outcome == v::Outcome::pass);
  CHECK(c.sat);
  CHECK(c.opt <= c.threshold);
}

TEST_CASE("geometric: two exits (the fold of Corollary 1), exact replay", "[verify][geometric]") {
  // The scene checker replays every claimed path with its own geometry;
  // RRT* re-planning is off here, see the next test.
  for (const char* text : {"p cnf 2 2\n1 2 0\n-1 -2 0\n", "p cnf 1 2\n1 0\n-1 0\n"}) {
    const auto f = crp::mpsat::parse(text, "two exits");
    auto o = options(2);
    o.replay.replan = false;
    const v::GeoCheck c = v::check_geometric(f, o);
    INFO(text << c.message);
    REQUIRE(c.outcome == v::Outcome::pass);
    CHECK(c.exits == 2);
    CHECK(c.stray_grasps == 0);
    CHECK(c.abstraction.scene_only_undominated == 0);
    if (c.sat) {
      CHECK(c.opt <= c.threshold);
      CHECK(c.models_checked == 2);
      CHECK(c.forward_max_replay <= c.threshold);
    } else {
      CHECK(c.opt > c.threshold + c.unsat_gap);
    }
  }
}

TEST_CASE("geometric: two exits, RRT* finds no path round the bent wall (a finding)", "[verify][geometric]") {
  // Legs from M run down a side column and round the corner of the bent
  // wall into a hall w1 long; the checker's RRT* samples the whole room and
  // does not find them (docs/reduction.md). Kept as a test of what happens.
  const auto f = crp::mpsat::parse("p cnf 2 2\n1 2 0\n-1 -2 0\n", "xor2");
  red::Params p;
  p.exits = 2;
  const red::Reduced r0 = red::reduce(f, p);
  const red::SceneBuild sb = red::build_scene(r0);
  const red::Reduced r = v::reduce_like_scene(f, r0.params, sb);
  const crp::geo::SceneProblem sp(crp::geo::parse_scene(sb.scene, "xor2 two exits"));
  const crp::Result fr = v::scene_forward_plan(sp, r, {false, false, true});
  CHECK(fr.cost <= sb.threshold);
  const auto plan = v::scene_plan_json(sp, fr, "reduction-forward").dump();
  crp::scene_check::Options co;
  co.replan = false;
  CHECK(crp::scene_check::check(sb.scene.dump(), plan, co).ok);
  co.replan = true;
  co.exact = false;  // RRT* alone: the checker's exact planner confirms these legs (docs/replay-checker.md)
  co.rrt_iterations = 1500;
  co.rrt_max_iterations = 1500;  // one attempt: the doubling would not find them either (docs/reduction.md)
  const auto rep = crp::scene_check::check(sb.scene.dump(), plan, co);
  CHECK_FALSE(rep.ok);
  // The exact replay passed: a sampling planner's failure leaves it unconfirmed, not invalid.
  CHECK(rep.verdict == crp::scene_check::Verdict::unconfirmed);
  CHECK(rep.message.find("RRT* found no path") != std::string::npos);
}

TEST_CASE("gadget scenes: a local piece's cheapest way is its own round trip from M", "[verify][geometric]") {
  // docs/reduction.md ("Side columns", "the free-removal rule had stopped
  // firing"): for a piece whose round trip from M is local (below w1), no
  // jump through the hall may be cheaper once the travel outside is paid,
  // and with three exits no round trip from a side exit either. Otherwise
  // astar's free-removal rule never fires on it and the exact search
  // branches on every local piece (278 522 expansions instead of 6 974 on
  // unsat_pairs with two exits).
  const auto f = crp::mpsat::parse("p cnf 3 6\n1 2 0\n2 3 0\n-1 -2 0\n-2 -3 0\n1 3 0\n-1 -3 0\n", "unsat_pairs");
  for (int exits : {3, 2}) {
    INFO("exits=" << exits);
    red::Params rp;
    rp.exits = exits;
    const red::SceneBuild sb = red::build_scene(red::reduce(f, rp));
    const crp::geo::SceneProblem p(crp::geo::parse_scene(sb.scene));
    int local = 0;
    for (int k = 0; k < p.num_objects(); ++k) {
      double home = crp::kInf, jump = crp::kInf, side = crp::kInf;
      for (const auto& b : p.bounds(k)) {
        if (b.enter == 0 && b.leave == 0) home = std::min(home, b.cost);
        else if (b.enter != b.leave) jump = std::min(jump, b.cost - p.travel(b.enter, b.leave));
        else side = std::min(side, b.cost);
      }
      if (!(home < sb.w1)) continue;
      ++local;
      INFO(p.object_name(k) << ": round trip from M " << home << ", best jump " << jump << ", from a side " << side);
      CHECK(home <= jump);
      // Three exits: the side columns make every side trip dearer too. Two
      // exits leave S's column as it is (a measured trade-off, scene.cpp).
      if (exits == 3) CHECK(home <= side);
    }
    CHECK(local >= 15);  // G/O lowest parts, purples, connections' inner ends, grays, the cap
  }
}

// ---------------------------------------------------------------- lemmas ---
// docs/reduction.md, "The geometric theorem, as lemmas": every lemma holds
// on the construction in the continuous base model, and each is caught by
// the lemma it breaks when the layout (or the tolerance) is broken.

namespace {

const v::LemmaResult* lemma(const v::GeoCheck& c, const std::string& name) {
  for (const auto& L : c.lemmas)
    if (L.name == name) return &L;
  return nullptr;
}

// One lemma on the 3-exit scene of f built with `mutation`, on its own
// (the scene's own walks as the states of "dominance").
bool lemma_ok(const crp::mpsat::Formula& f, const std::string& mutation, const std::string& name) {
  const red::Reduced r0 = red::reduce(f, red::Params{});
  red::SceneParams sp;
  sp.mutation = mutation;
  const red::SceneBuild sb = red::build_scene(r0, sp);
  crp::geo::SceneProblem scene(crp::geo::parse_scene(sb.scene));
  red::Params lbp;
  lbp.w1 = sb.w1;
  lbp.w2 = sb.w2;
  lbp.eps = std::ldexp(1.0, -40);
  std::vector<crp::ObjectSet> states;
  v::add_scene_walks(scene, 2, 1, states);
  for (const auto& L : v::check_lemmas(scene, red::reduce(f, lbp), sb, states, 1e-9))
    if (L.name == name) return L.ok;
  FAIL("no lemma " << name);
  return false;
}

v::GeoOptions lemma_options(int exits, const std::string& mutation = "") {
  v::GeoOptions o = options(exits);
  o.replay.replan = false;  // the exact replay decides the forward plans; RRT* is not what is tested here
  o.scene.mutation = mutation;
  o.forward_max_models = 1;  // counted: one model's plan, two walks of each side for "dominance"
  o.random_states = 2;
  o.scene_walks = 2;
  return o;
}

}  // namespace

TEST_CASE("geometric lemmas: all hold in the continuous model, both exit counts", "[verify][geometric][lemmas]") {
  for (const char* text : {"p cnf 2 2\n1 2 0\n-1 -2 0\n", "p cnf 3 4\n1 0\n1 2 3 0\n-1 0\n-1 -2 -3 0\n"})
    for (int exits : {3, 2}) {
      const auto f = crp::mpsat::parse(text, "lemma");
      const v::GeoCheck c = v::check_geometric(f, lemma_options(exits));
      INFO(exits << " exits: " << c.message);
      REQUIRE(c.outcome == v::Outcome::pass);
      CHECK(nlohmann::json::parse(c.scene_json)["planner"]["base_model"] == "continuous");
      for (const char* name : {"travel", "positions", "cap-access", "handles", "dominance", "margin"}) {
        const v::LemmaResult* L = lemma(c, name);
        REQUIRE(L != nullptr);
        INFO(name << ": " << L->detail);
        CHECK(L->ok);
      }
      CHECK(c.certificate == (c.sat ? "lemma1-plan" : "lemmas"));
      if (!c.sat) CHECK(c.opt >= c.threshold + c.unsat_gap);
    }
}

TEST_CASE("geometric lemmas: a broken layout is caught by the lemma it breaks", "[verify][geometric][lemmas]") {
  const auto f = crp::mpsat::parse("p cnf 3 4\n1 0\n1 2 3 0\n-1 0\n-1 -2 -3 0\n", "F1");
  // Doors (and so the side columns) within reach of the clause tabs: a base
  // pose in L's or S's column grasps a clause while the cap stands.
  for (int exits : {3, 2}) {
    const v::GeoCheck c = v::check_geometric(f, lemma_options(exits, "no-door-shift"));
    INFO(exits << " exits: " << c.message);
    CHECK(c.outcome == v::Outcome::fail);
    CHECK(c.claim == "lemma:cap-access");
  }
  // Tabs at their nominal positions: a tilted base pose stands closer to M
  // than the reading's w1 (or W).
  {
    const v::GeoCheck c = v::check_geometric(f, lemma_options(3, "no-reach-shift"));
    INFO(c.message);
    CHECK(c.outcome == v::Outcome::fail);
    CHECK(c.claim.rfind("lemma:", 0) == 0);
    const v::LemmaResult* L = lemma(c, "positions");
    REQUIRE(L != nullptr);
    CHECK_FALSE(L->ok);
  }
  // The handles lemma on its own (check_geometric stops at the first failed
  // lemma): with the tabs at their nominal positions, a far end's
  // straight-line floor drops below the reading's 2 w1.
  CHECK_FALSE(lemma_ok(f, "no-reach-shift", "handles"));
  // A wall removed: without the static filler over the block, a base pose in
  // the outer hall (reached from L and R) grasps a top row's tab while the
  // cap stands.
  {
    const v::GeoCheck c = v::check_geometric(f, lemma_options(3, "no-filler"));
    INFO(c.message);
    CHECK(c.outcome == v::Outcome::fail);
    CHECK(c.claim == "lemma:cap-access");
  }
  // The chicanes dropped: they lengthen the way inside for astar's
  // free-removal rule; the proof does not rest on them (the reading's W is
  // below the straight line from a side exit to the middle), so every lemma
  // still holds (checked here without the exact solve, which the missing
  // chicanes make slow: astar's free-removal rule stops firing).
  for (const char* name : {"travel", "positions", "cap-access", "handles", "dominance", "margin"})
    CHECK(lemma_ok(f, "no-chicanes", name));
  // The tolerance raised past the margin.
  {
    v::GeoOptions o = lemma_options(3);
    o.lemma_tolerance = 1e-3;
    const v::GeoCheck c = v::check_geometric(f, o);
    CHECK(c.outcome == v::Outcome::fail);
    CHECK(c.claim == "lemma:margin");
  }
}

TEST_CASE("geometric lemmas: the discrete [0] model is stated in the file when asked", "[verify][geometric][lemmas]") {
  const auto f = crp::mpsat::parse("p cnf 2 2\n1 2 0\n-1 -2 0\n", "xor2");
  v::GeoOptions o = lemma_options(3);
  o.scene.continuous_base = false;
  const v::GeoCheck c = v::check_geometric(f, o);
  INFO(c.message);
  CHECK(c.outcome == v::Outcome::pass);
  const auto planner = nlohmann::json::parse(c.scene_json)["planner"];
  CHECK(planner["base_model"] == "discrete");
  CHECK(planner["base_angles"] == nlohmann::json({0}));
}
