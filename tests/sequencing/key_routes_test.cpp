// Tests of the key routes, bound level 4 (sequencing/src/key_routes.cpp,
// docs/solvers.md "Key routes"). With keys imposed on small random instances
// (all of a small instance's objects, or two or three of them, with and
// without a split key), the bound, from scratch and from the parent's frame,
// is never above the exact cost to go at any reachable state, which the test
// computes itself (cost_to_go.hpp). On a three-exit miniature of the paper's
// Lemma 1 the keys are chosen without help and the root's bound is the
// optimum, where level 3 is not.
#include "../../sequencing/src/exact_common.hpp"  // white-box: BoundModel, KeyRoutes

#include "bound_check.hpp"
#include "cost_to_go.hpp"

#include <catch2/catch.hpp>

#include <stdexcept>
#include <vector>

using crp_test::check_frame;
using crp_test::CostToGo;
using crp_test::instance;
using crp_test::kInfD;
using crp_test::object;
using crp_test::set_of;

namespace {

// Every reachable state: the bound from scratch, from its own frame and for
// each successor from the frame, against the exact cost to go. Returns the
// number of states where b is above `than` by more than 1e-9.
int check_everywhere(const crp::Instance& in, const crp::AbstractProblem& p, const crp::exact::BoundModel& b,
                     const crp::exact::BoundModel& than, CostToGo& opt, long long& checked) {
  const int n = p.num_objects(), E = p.num_exits();
  int tighter = 0;
  for (unsigned mask = 0; mask < (1u << n); ++mask) {
    const crp::ObjectSet s = set_of(mask, n);
    for (int e = 0; e < E; ++e) {
      const double v = opt(mask, e);
      if (v == kInfD) continue;
      INFO(in.name << " mask=" << mask << " exit=" << e << " opt=" << v);
      const double h = b.lower_bound(s, e);
      CHECK(h <= v + 1e-9);
      if (h > than.lower_bound(s, e) + 1e-9) ++tighter;
      checked += check_frame(p, b, s, mask, e, opt);
    }
  }
  return tighter;
}

}  // namespace

TEST_CASE("key routes with imposed keys and split keys stay below the exact cost to go") {
  long long checked = 0;
  int tighter = 0, runs = 0;
  for (std::uint64_t seed = 1; seed <= 180; ++seed) {
    const crp::Instance in = instance(seed);
    const crp::AbstractProblem p(in);
    if (p.num_exits() < 2) continue;
    CostToGo opt(in);
    const int n = p.num_objects();
    const crp::exact::BoundModel b3(p, crp::exact::kBoundLandmarks);
    // Key sets: every object (up to KeyRoutes::kMaxAllKeys), and two or three objects picked by the seed.
    std::vector<std::vector<int>> sets;
    std::vector<int> all;
    for (int k = 0; k < n && k < crp::exact::KeyRoutes::kMaxAllKeys; ++k) all.push_back(k);
    sets.push_back(all);
    sets.push_back({static_cast<int>(seed % n), static_cast<int>((seed / 7 + 1) % n)});
    if (n >= 3) sets.push_back({static_cast<int>((seed + 1) % n), static_cast<int>((seed + 2) % n), static_cast<int>(seed % n)});
    for (auto keys : sets) {
      std::sort(keys.begin(), keys.end());
      keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
      for (int split : {-1, keys.front(), keys.back()}) {
        crp::exact::BoundModel b4(p, crp::exact::kBoundKeys);
        b4.set_keys(keys, split);
        if (!b4.key_routes().active()) continue;  // an instance without requirements has no level 3 or 4
        CHECK(b4.key_routes().split_object() == split);
        ++runs;
        tighter += check_everywhere(in, p, b4, b3, opt, checked);
      }
    }
  }
  CHECK(runs > 300);
  CHECK(checked > 20000);
  CHECK(tighter > 100);  // the imposed keys do raise the bound somewhere
}

TEST_CASE("Lemma 1 in miniature with three exits: the chosen keys make the root's bound the optimum") {
  // Exits M (start), L, R; travel M-L = M-R = 10, L-R = 20. The grays wait
  // at M for a clause that is cheap only at its side (so the robot comes
  // back to M after L and after R), and the clause needs the cap: from M
  // after P, which needs G (4 the dear way: its cheap way needs the lime,
  // which needs G, or the cap at L), or by the outer handle L -> R
  // (20), after which L must be visited again. OPT = 44: G dear, then
  // M -> L -> M -> R -> M.
  crp::Instance in;
  in.name = "lemma1-three-exits";
  in.exits = {"M", "L", "R"};
  in.exit_travel = {{0, 10, 10}, {10, 0, 20}, {10, 20, 0}};
  // 0 cap, 1 P, 2 G, 3 lime, 4 cL, 5 grayL, 6 cR, 7 grayR
  in.objects.push_back(object("cap", {crp::Option{0, 0, 0.0, {1}}, crp::Option{1, 2, 20.0, {}}, crp::Option{2, 1, 20.0, {}}}));
  in.objects.push_back(object("P", {crp::Option{0, 0, 0.0, {2}}}));
  in.objects.push_back(object("G", {crp::Option{0, 0, 4.0, {}}, crp::Option{0, 0, 0.0, {3}}}));
  in.objects.push_back(object("lime", {crp::Option{0, 0, 0.0, {2}}, crp::Option{1, 1, 0.0, {0}}}));
  in.objects.push_back(object("cL", {crp::Option{0, 0, 20.0, {3}}, crp::Option{1, 1, 0.0, {3, 0}}}));
  in.objects.push_back(object("grayL", {crp::Option{0, 0, 0.0, {4}}}));
  in.objects.push_back(object("cR", {crp::Option{0, 0, 20.0, {}}, crp::Option{2, 2, 0.0, {0}}}));
  in.objects.push_back(object("grayR", {crp::Option{0, 0, 0.0, {6}}}));
  const crp::AbstractProblem p(in);
  CostToGo opt(in);
  REQUIRE(opt(0u, 0) == Approx(44.0));
  const crp::ObjectSet none(8);
  const crp::exact::BoundModel b3(p, crp::exact::kBoundLandmarks), b4(p, crp::exact::kBoundKeys);
  // Level 3: the walk M -> L -> R (30); the cap's outer handle breaks the
  // G-lime cycle at no excess, so its landmarks add nothing.
  CHECK(b3.lower_bound(none, 0) == Approx(30.0));
  CHECK(b4.lower_bound(none, 0) == Approx(44.0));
  // The choice: both gray pairs, and the cap as the split key.
  const auto& keys = b4.key_routes().keys();
  for (int k : {0, 4, 5, 6, 7}) CHECK(std::find(keys.begin(), keys.end(), k) != keys.end());
  CHECK(b4.key_routes().split_object() == 0);
  long long checked = 0;
  check_everywhere(in, p, b4, b3, opt, checked);
  CHECK(checked > 100);
  // Without the split key the class landmarks cannot tell the handles
  // apart: the cap's outer handle breaks the cycle for free.
  crp::exact::BoundModel nosplit(p, crp::exact::kBoundKeys);
  nosplit.set_keys({0, 4, 5, 6, 7}, -1);
  CHECK(nosplit.lower_bound(none, 0) == Approx(40.0));
}

TEST_CASE("a lock group joins the keys when it raises a successor of the root: a unit clause in miniature") {
  // Exits M (start), L, R; travel M-L = M-R = 10, L-R = 20. One variable
  // and the unit clause (not x) on the right: cR waits for its only
  // connection yel, which waits for O (at M) or for cR (at R); O's cheap
  // part waits for yel, and after the cap O can also go on the way
  // M -> R or R -> M. OPT = 44: O the dear way (4), then P, the cap, yel,
  // and M -> L -> M -> R -> M. Taking G first (4) costs 48: O must still go,
  // dearly, or by a route that visits R, M and R again in that order.
  crp::Instance in;
  in.name = "unit-clause-lock";
  in.exits = {"M", "L", "R"};
  in.exit_travel = {{0, 10, 10}, {10, 0, 20}, {10, 20, 0}};
  // 0 cap, 1 P, 2 G, 3 O, 4 yel, 5 cR, 6 grayR, 7 cL, 8 grayL
  in.objects.push_back(object("cap", {crp::Option{0, 0, 0.0, {1}}, crp::Option{1, 2, 20.0, {}}, crp::Option{2, 1, 20.0, {}}}));
  in.objects.push_back(object("P", {crp::Option{0, 0, 0.0, {2}}, crp::Option{0, 0, 0.0, {3}}}));
  in.objects.push_back(object("G", {crp::Option{0, 0, 4.0, {}}, crp::Option{0, 0, 0.0, {0}}}));
  in.objects.push_back(object("O", {crp::Option{0, 0, 4.0, {}}, crp::Option{0, 0, 0.0, {4}}, crp::Option{0, 2, 10.0, {0}},
                                    crp::Option{2, 0, 10.0, {0}}}));
  in.objects.push_back(object("yel", {crp::Option{0, 0, 0.0, {3}}, crp::Option{2, 2, 0.0, {5, 0}}}));
  in.objects.push_back(object("cR", {crp::Option{0, 0, 20.0, {4}}, crp::Option{2, 2, 0.0, {4, 0}}}));
  in.objects.push_back(object("grayR", {crp::Option{0, 0, 0.0, {5}}}));
  in.objects.push_back(object("cL", {crp::Option{1, 1, 0.0, {0}}, crp::Option{0, 0, 20.0, {}}}));
  in.objects.push_back(object("grayL", {crp::Option{0, 0, 0.0, {7}}}));
  const crp::AbstractProblem p(in);
  CostToGo opt(in);
  REQUIRE(opt(0u, 0) == Approx(44.0));
  REQUIRE(opt(1u << 2, 0) == Approx(44.0));  // after G: 4 + 44 in all
  const crp::ObjectSet none(9);
  const crp::ObjectSet after_g = set_of(1u << 2, 9);
  const crp::exact::BoundModel b3(p, crp::exact::kBoundLandmarks), b4(p, crp::exact::kBoundKeys);
  const auto& keys = b4.key_routes().keys();
  INFO("keys: " << keys.size());
  for (int k : {3, 4}) CHECK(std::find(keys.begin(), keys.end(), k) != keys.end());
  CHECK(b4.lower_bound(none, 0) == Approx(44.0));
  CHECK(b4.lower_bound(after_g, 0) == Approx(44.0));
  // The same keys without the group: the successor's bound stays lower.
  std::vector<int> base;
  for (int k : keys)
    if (k != 3 && k != 4) base.push_back(k);
  crp::exact::BoundModel without(p, crp::exact::kBoundKeys);
  without.set_keys(base, b4.key_routes().split_object());
  CHECK(without.lower_bound(after_g, 0) < 44.0 - 1.0);
  long long checked = 0;
  check_everywhere(in, p, b4, b3, opt, checked);
  CHECK(checked > 500);
  // Keys are distinct objects, with the split key among them.
  crp::exact::BoundModel bad(p, crp::exact::kBoundKeys);
  CHECK_THROWS_AS(bad.set_keys({0, 5, 5}, -1), std::invalid_argument);
  CHECK_THROWS_AS(bad.set_keys({0, 5}, 6), std::invalid_argument);
}
