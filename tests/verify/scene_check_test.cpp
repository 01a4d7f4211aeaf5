// Tests of the scene replay checker (verify/scene_check/src/scene_*.cpp;
// docs/replay-checker.md): its own scene reading agrees
// with geometry's, the exact motion checks reject what discrete stepping
// would miss, RRT* converges around one square obstacle to the analytic
// length, every kind of corrupted scene plan is rejected with the right
// message, visibility cost <= RRT* cost on generated scenes, and the SE(2)
// rectangle passes a gap the circumscribing disc cannot. Its readers refuse
// what docs/formats.md "Input limits" refuses (not a regular file, 1e309,
// deep nesting, over 1024 exits) and quote long values by a short prefix.
#include <crp/scene_check.hpp>

#include "../../verify/scene_check/src/scene_exact.hpp"
#include "../../verify/scene_check/src/scene_geom.hpp"
#include "../../verify/scene_check/src/scene_model.hpp"
#include "../../verify/scene_check/src/scene_rrt.hpp"

#include <crp/error.hpp>
#include <crp/geometry.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using nlohmann::json;
namespace sc = crp::scene_check;
using sc::gm::P;

namespace {

json room(double side = 1000) {
  return {{"format", "crp-scene"},
          {"version", 1},
          {"name", "room"},
          {"workspace", {{0, 0}, {side, 0}, {side, side}, {0, side}}},
          {"exits", {{{"name", "S"}, {"from", {side / 2 - 100, 0}}, {"to", {side / 2 + 100, 0}}}}},
          {"start", "S"},
          {"robot", {{"radius", 30}}},
          {"gripper", {{"max_opening", 40}, {"finger", {{"width", 26}, {"depth", 14}}}, {"reach", 48}}},
          {"objects", json::array()}};
}

json rect(const std::string& name, double cx, double cy, double l, double w, double angle) {
  return {{"name", name}, {"rectangle", {{"center", {cx, cy}}, {"size", {l, w}}, {"angle", angle}}}};
}

json square_obstacle(double x0, double y0, double x1, double y1) {
  return {{"polygon", {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}};
}

}  // namespace

TEST_CASE("scene_check primitives: distances, containment, overlap, hull", "[scene_check]") {
  using namespace sc::gm;
  Poly sq{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  CHECK(point_in_polygon({5, 5}, sq));
  CHECK_FALSE(point_in_polygon({15, 5}, sq));
  CHECK(dist_point_segment({5, 3}, {0, 0}, {10, 0}) == Approx(3));
  CHECK(dist_segment_segment({0, 0}, {10, 10}, {0, 10}, {10, 0}) == 0.0);           // crossing
  CHECK(dist_segment_segment({0, 0}, {10, 0}, {0, 4}, {10, 4}) == Approx(4));       // parallel
  CHECK(dist_segment_polygon({-5, 5}, {-1, 5}, sq) == Approx(1));
  CHECK(dist_segment_polygon({2, 2}, {3, 3}, sq) == 0.0);                             // inside
  Poly touching{{10, 0}, {20, 0}, {20, 10}, {10, 10}};
  CHECK(overlap_area(sq, touching) == Approx(0).margin(1e-12));
  Poly shifted{{5, 5}, {15, 5}, {15, 15}, {5, 15}};
  CHECK(overlap_area(sq, shifted) == Approx(25));
  // Non-convex: an L of area 3 against a unit square in its notch (no overlap) and on its foot.
  Poly L{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  CHECK(overlap_area(L, Poly{{1, 1}, {2, 1}, {2, 2}, {1, 2}}) == Approx(0).margin(1e-12));
  CHECK(overlap_area(L, Poly{{0, 0}, {2, 0}, {2, 1}, {0, 1}}) == Approx(2));
  CHECK(overlap_area(L, L) == Approx(3));
  CHECK(polygon_inside(Poly{{1, 1}, {2, 1}, {2, 2}}, sq, 1e-9));
  CHECK_FALSE(polygon_inside(shifted, sq, 1e-9));
  Poly h = convex_hull({{0, 0}, {4, 0}, {2, 1}, {4, 4}, {0, 4}, {2, 2}});
  CHECK(h.size() == 4);
  CHECK(signed_area(h) == Approx(16));
}

TEST_CASE("scene_check reads rectangles, Tetris pieces and exit travel as geometry does", "[scene_check]") {
  json j = room();
  j["exits"].push_back({{"name", "W"}, {"from", {0, 600}}, {"to", {0, 760}}});
  j["exits"].push_back({{"name", "E"}, {"from", {1000, 100}}, {"to", {1000, 300}}});
  j["objects"].push_back(rect("r0", 500, 300, 145, 30, 0));
  j["objects"].push_back(rect("r1", 300, 500, 120, 30, 33));
  const char* kinds[] = {"I", "O", "T", "S", "Z", "L", "J"};
  for (int i = 0; i < 7; ++i)
    j["objects"].push_back({{"name", std::string("p") + kinds[i]},
                            {"piece", {{"kind", kinds[i]}, {"cell", 25}, {"center", {120.0 + 120 * i, 800}}, {"angle", 17.0 * i}}}});
  j["objects"].push_back({{"name", "poly"}, {"polygon", {{700, 500}, {640, 520}, {660, 480}}}});  // clockwise on purpose
  const crp::geo::Scene g = crp::geo::parse_scene(j);
  const sc::SScene s = sc::read_scene_json(j);
  REQUIRE(s.objects.size() == g.objects.size());
  for (std::size_t k = 0; k < s.objects.size(); ++k) {
    INFO("object " << s.objects[k].name);
    sc::gm::Poly theirs;
    for (auto p : g.objects[k].shape) theirs.push_back({p.x, p.y});
    const double a = sc::gm::signed_area(s.objects[k].shape);
    CHECK(a > 0);  // counter-clockwise
    CHECK(a == Approx(sc::gm::signed_area(theirs)).epsilon(1e-12));
    CHECK(s.objects[k].shape.size() == theirs.size());
    // The same set: the overlap is the whole area.
    CHECK(sc::gm::overlap_area(s.objects[k].shape, theirs) == Approx(a).epsilon(1e-9));
  }
  auto theirs = crp::geo::boundary_travel(g.workspace, g.exits);
  for (std::size_t a = 0; a < 3; ++a)
    for (std::size_t b = 0; b < 3; ++b) CHECK(s.travel[a][b] == Approx(theirs[a][b]).epsilon(1e-12));
  CHECK(s.travel[0][1] == Approx(1180));  // docs/scene.md: S (500, 0) to W (0, 680)
  CHECK(s.walls.size() == 4 + 3);         // three edges split once by an opening
}

TEST_CASE("scene_check exit travel: a given matrix is closed under shortest paths", "[scene_check]") {
  json j = room();
  j["exits"].push_back({{"name", "N"}, {"from", {400, 1000}}, {"to", {600, 1000}}});
  j["exits"].push_back({{"name", "W"}, {"from", {0, 400}}, {"to", {0, 600}}});
  j["exit_travel"] = {{0, 100, 10}, {100, 0, 20}, {10, 20, 0}};
  sc::SScene s = sc::read_scene_json(j);
  CHECK(s.travel[0][1] == 30);  // S -> W -> N
  CHECK(s.travel[1][0] == 30);
  CHECK(s.travel[0][2] == 10);
}

TEST_CASE("scene_check motion checks reject a thin obstacle between two valid states", "[scene_check]") {
  json j = room();
  j["obstacles"] = {square_obstacle(499.995, 300, 500.005, 700)};  // 0.01 thick
  const sc::SScene s = sc::read_scene_json(j);
  const sc::World w = sc::make_world(s, {});
  const P a{400, 500}, b{600, 500};
  const double r = 1.0;
  REQUIRE(sc::disc_ok(w, a, r));
  REQUIRE(sc::disc_ok(w, b, r));
  // OMPL's DiscreteMotionValidator checks states every 1% of the space's
  // extent (here the room's diagonal, 14.1): every one of them is valid...
  const double step = 0.01 * std::hypot(1000, 1000);
  const int n = static_cast<int>(std::ceil(sc::gm::dist(a, b) / step));
  for (int i = 0; i <= n; ++i) CHECK(sc::disc_ok(w, a + (double(i) / n) * (b - a), r));
  // ... but the exact segment test rejects the motion, and names the blocker.
  CHECK_FALSE(sc::disc_segment_ok(w, a, b, r));
  CHECK(sc::disc_segment_problem(w, a, b, r).find("obstacles[0]") != std::string::npos);
  CHECK(sc::disc_segment_ok(w, a, {480, 800}, r));

  // The rectangle: a pure quarter turn in place is one discrete step for
  // OMPL (rotation weighs 0.5 in SE(2)), so only its two ends would be
  // checked. A thin pole is swept by a corner half-way through the turn.
  json k = room();
  k["obstacles"] = {square_obstacle(506.6, 532.0, 507.1, 532.5)};
  const sc::SScene s2 = sc::read_scene_json(k);
  const sc::World w2 = sc::make_world(s2, {});
  const P c{500, 500};
  REQUIRE(sc::rect_ok(w2, c, 0.0, 58, 38));
  REQUIRE(sc::rect_ok(w2, c, std::numbers::pi / 2, 58, 38));
  CHECK_FALSE(sc::rect_ok(w2, c, std::numbers::pi / 4, 58, 38));
  CHECK_FALSE(sc::rect_motion_ok(w2, c, 0.0, c, std::numbers::pi / 2, 58, 38));
  // A smaller turn the other way (the pole never swept) is accepted.
  CHECK(sc::rect_motion_ok(w2, c, 0.0, c, -std::numbers::pi / 8, 58, 38));
  // The swept hull of a turn contains every intermediate placement.
  sc::gm::Poly hull = sc::swept_hull({100, 100}, 0.1, {130, 90}, 0.1 + std::numbers::pi / 8, 58, 38);
  for (int i = 0; i <= 20; ++i) {
    double t = i / 20.0;
    for (P q : sc::rect_at({100 + 30 * t, 100 - 10 * t}, 0.1 + t * std::numbers::pi / 8, 58, 38))
      CHECK((sc::gm::point_in_polygon(q, hull) || sc::gm::dist_point_boundary(q, hull) < 1e-9));
  }
}

TEST_CASE("scene_check RRT* around one square obstacle converges to the analytic length", "[scene_check]") {
  // Disc of radius 30 from (500, 100) to (500, 900) around the square
  // [400, 600]^2: tangent, arc round the corner, 200 along the side, arc, tangent.
  json j = room();
  j["obstacles"] = {square_obstacle(400, 400, 600, 600)};
  const sc::SScene s = sc::read_scene_json(j);
  const sc::World w = sc::make_world(s, {});
  const double rho = 30;
  const double d = std::hypot(100, 300);
  const double theta = std::atan2(300, -100) + std::asin(rho / d) - std::numbers::pi / 2;
  const double analytic = 2 * (std::sqrt(d * d - rho * rho) + rho * theta) + 200;
  sc::seed_ompl(7);
  sc::LegResult r = sc::plan_disc(w, {500, 100}, {500, 900}, rho, 3000);  // budget: 3000 iterations
  REQUIRE(r.found);
  INFO("analytic " << analytic << " rrt " << r.length);
  CHECK(r.length >= analytic * (1 - 1e-9));  // exact validator: nothing shorter than the optimum
  CHECK(r.length <= analytic * 1.02);
  CHECK(r.length == Approx(sc::polyline_length(r.path)));
  for (std::size_t i = 1; i < r.path.size(); ++i) CHECK(sc::disc_segment_ok(w, r.path[i - 1], r.path[i], rho));
  // Same seed, same answer (every OMPL object is created after the seeding).
  sc::seed_ompl(7);
  sc::LegResult again = sc::plan_disc(w, {500, 100}, {500, 900}, rho, 3000);
  CHECK(again.length == r.length);
  // The straight line, when free, is returned directly.
  sc::LegResult straight = sc::plan_disc(w, {100, 100}, {100, 900}, rho, 3000);
  CHECK(straight.length == Approx(800));
}

TEST_CASE("scene_check SE(2): the rectangle passes a gap the circumscribing disc cannot", "[scene_check]") {
  // Wall across the room at y in [290, 310] with a 50 wide gap; footprint
  // 58 x 38: narrower than the gap, its circumscribing disc (diameter 69.4) is not.
  json j = room(600);
  j["robot"]["footprint"] = {{"length", 58}, {"width", 38}};
  j["obstacles"] = {square_obstacle(0, 290, 275, 310), square_obstacle(325, 290, 600, 310)};
  const sc::SScene s = sc::read_scene_json(j);
  const sc::World w = sc::make_world(s, {});
  const double r = s.disc_radius();
  CHECK(r == Approx(0.5 * std::hypot(58, 38)));
  // Diagonal ends: no straight drive fits the gap, RRT* in SE(2) must bend.
  const P from{100, 100}, to{500, 500};
  sc::seed_ompl(3);
  sc::LegResult disc = sc::plan_disc(w, from, to, r, 2000);
  CHECK_FALSE(disc.found);
  sc::seed_ompl(3);
  sc::LegResult box = sc::plan_rect(w, from, to, 58, 38, 4000);  // budget: 4000 iterations
  REQUIRE(box.found);
  CHECK(box.iterations == 4000);  // planned, not the straight-drive shortcut
  CHECK(box.path.size() > 2);
  const double straight = sc::gm::dist(from, to);
  CHECK(box.length > straight * (1 + 1e-9));
  CHECK(box.length <= straight * 1.15);
  REQUIRE(box.angles.size() == box.path.size());
  for (std::size_t i = 1; i < box.path.size(); ++i)
    CHECK(sc::rect_motion_ok(w, box.path[i - 1], box.angles[i - 1], box.path[i], box.angles[i], 58, 38));
}

namespace {

// A scene solved by the geometry pipeline (astar) and written as a scene plan.
json solve_scene(const json& scene) {
  crp::geo::Scene g = crp::geo::parse_scene(scene);
  crp::geo::SceneProblem prob(g);
  crp::SolverChoice ch = crp::parse_solver_spec("astar");
  crp::RunOptions opt;
  crp::Result r = crp::solve(prob, ch, opt);
  return crp::geo::scene_plan_to_json(prob, ch, opt, r);
}

json small_scene() {
  json j = room();
  j["objects"].push_back(rect("a", 500, 300, 145, 30, 0));
  j["objects"].push_back(rect("b", 500, 420, 145, 30, 0));
  j["objects"].push_back(rect("c", 250, 600, 130, 30, 40));
  j["objects"].push_back({{"name", "d"}, {"piece", {{"kind", "T"}, {"cell", 30}, {"center", {750, 650}}, {"angle", 10}}}});
  j["obstacles"] = {square_obstacle(620, 250, 700, 330)};
  return j;
}

sc::Options quick() {
  sc::Options o;
  o.rrt_iterations = 1500;
  return o;
}

// The outline (as geometry reads it) of the object a plan step removes.
crp::geo::Polygon step_object_shape(const json& scene, const json& step) {
  const crp::geo::Scene g = crp::geo::parse_scene(scene);
  for (const auto& o : g.objects)
    if (o.name == step["object"]) return o.shape;
  FAIL("step object not in the scene");
  return {};
}

}  // namespace

TEST_CASE("scene_check accepts the pipeline's plan and rejects each kind of corruption", "[scene_check]") {
  const json scene = small_scene();
  const json plan = solve_scene(scene);
  REQUIRE(plan["steps"].size() == 4);
  const std::string st = scene.dump();
  sc::Report ok = sc::check(st, plan.dump(), quick());
  INFO(sc::report_table(ok));
  REQUIRE(ok.readable);
  CHECK(ok.ok);
  CHECK(ok.verdict == sc::Verdict::valid);
  CHECK(ok.claimed_total == Approx(ok.replay_total).epsilon(1e-9));
  for (const auto& row : ok.steps) CHECK(row.rrt_cost >= 0);

  auto rejected = [&](const json& bad, const std::string& scene_text = "") {
    sc::Report r = sc::check(scene_text.empty() ? st : scene_text, bad.dump(), quick());
    CHECK(r.readable);
    CHECK_FALSE(r.ok);
    CHECK(r.verdict == sc::Verdict::invalid);  // exact geometry decides: never merely unconfirmed
    return r.message;
  };
  SECTION("path through an object") {
    json bad = plan;
    // Step 0 drives through the centre of an object still in the room.
    json& s0 = bad["steps"][0];
    std::string other = s0["object"] == "c" ? "d" : "c";
    P via = other == "c" ? P{250, 600} : P{750, 650};
    json in = json::array({s0["path_in"][0], {via.x, via.y}, s0["base"]});
    double old_len = 0, new_len = 0;
    for (std::size_t i = 1; i < s0["path_in"].size(); ++i)
      old_len += std::hypot(s0["path_in"][i][0].get<double>() - s0["path_in"][i - 1][0].get<double>(),
                            s0["path_in"][i][1].get<double>() - s0["path_in"][i - 1][1].get<double>());
    for (std::size_t i = 1; i < in.size(); ++i)
      new_len += std::hypot(in[i][0].get<double>() - in[i - 1][0].get<double>(), in[i][1].get<double>() - in[i - 1][1].get<double>());
    s0["path_in"] = in;
    s0["cost"] = s0["cost"].get<double>() + new_len - old_len;  // consistent cost: only the collision is wrong
    bad["cost"] = bad["cost"].get<double>() + new_len - old_len;
    std::string m = rejected(bad);
    CHECK(m.find("steps[0]") != std::string::npos);
    CHECK(m.find("path_in") != std::string::npos);
    CHECK(m.find("object '" + other + "'") != std::string::npos);
  }
  SECTION("wrong step cost") {
    json bad = plan;
    bad["steps"][1]["cost"] = bad["steps"][1]["cost"].get<double>() + 10;
    bad["cost"] = bad["cost"].get<double>() + 10;
    std::string m = rejected(bad);
    CHECK(m.find("steps[1]") != std::string::npos);
    CHECK(m.find("is not travel") != std::string::npos);
  }
  SECTION("wrong plan total") {
    json bad = plan;
    bad["cost"] = bad["cost"].get<double>() - 1;
    CHECK(rejected(bad).find("not the sum of its step costs") != std::string::npos);
  }
  SECTION("grasp span above max_opening") {
    json bad = plan;
    json& c = bad["steps"][0]["grasp"]["contacts"];
    // Slide contact 1 along its edge, away from contact 0: still on the boundary.
    const crp::geo::Polygon shape = step_object_shape(scene, bad["steps"][0]);
    // The boundary vertex farthest from contact 0.
    P c0{c[0][0].get<double>(), c[0][1].get<double>()};
    P far = c0;
    for (auto v : shape)
      if (std::hypot(v.x - c0.x, v.y - c0.y) > sc::gm::dist(far, c0)) far = {v.x, v.y};
    REQUIRE(sc::gm::dist(far, c0) > 40);
    c[1] = {far.x, far.y};
    std::string m = rejected(bad);
    CHECK(m.find("span") != std::string::npos);
    CHECK(m.find("max_opening") != std::string::npos);
  }
  SECTION("finger overlapping a neighbour") {
    // A small object put under finger 0 of step 0: the plan ignores it.
    json s2 = scene;
    const json& f0 = plan["steps"][0]["grasp"]["fingers"][0];
    double cx = 0, cy = 0;
    for (const auto& v : f0) cx += v[0].get<double>() / f0.size(), cy += v[1].get<double>() / f0.size();
    s2["objects"].push_back(rect("z", cx, cy, 6, 6, 0));
    std::string m = rejected(plan, s2.dump());
    CHECK(m.find("steps[0]") != std::string::npos);
    CHECK(m.find("finger 0 overlaps object 'z'") != std::string::npos);
  }
  SECTION("contacts offset along their edges (closing direction off the normals)") {
    json bad = plan;
    json& c = bad["steps"][0]["grasp"]["contacts"];
    const crp::geo::Polygon shape = step_object_shape(scene, bad["steps"][0]);
    // Slide contact 1 by 8 along the edge that holds it (still on the outline, span < 40).
    P c1{c[1][0].get<double>(), c[1][1].get<double>()};
    const auto& sh = shape;
    P dir{0, 0};
    for (std::size_t i = 0; i < sh.size(); ++i) {
      P a{sh[i].x, sh[i].y}, b{sh[(i + 1) % sh.size()].x, sh[(i + 1) % sh.size()].y};
      if (sc::gm::dist_point_segment(c1, a, b) < 1e-6 && sc::gm::dist(a, b) > 30) dir = (1.0 / sc::gm::dist(a, b)) * (b - a);
    }
    REQUIRE(sc::gm::norm(dir) > 0.5);
    c[1] = {c1.x + 8 * dir.x, c1.y + 8 * dir.y};
    CHECK(rejected(bad).find("closing direction") != std::string::npos);
  }
  SECTION("finger of the wrong shape") {
    json bad = plan;
    json& f = bad["steps"][0]["grasp"]["fingers"][1];
    // Same area (26 x 14 = 364 = 13 x 28), other shape: stretched across, squeezed along.
    P a{f[0][0].get<double>(), f[0][1].get<double>()}, b{f[1][0].get<double>(), f[1][1].get<double>()};
    P d{f[3][0].get<double>(), f[3][1].get<double>()};
    P u = (1.0 / sc::gm::dist(a, b)) * (b - a), v = (1.0 / sc::gm::dist(a, d)) * (d - a);
    const double lu = sc::gm::dist(a, b) / 2, lv = sc::gm::dist(a, d) * 2;
    P q[4] = {a, a + lu * u, a + lu * u + lv * v, a + lv * v};
    for (int i = 0; i < 4; ++i) f[i] = {q[i].x, q[i].y};
    CHECK(rejected(bad).find("finger 1 is not a gripper.finger rectangle") != std::string::npos);
  }
  SECTION("object removed twice") {
    json bad = plan;
    bad["steps"].insert(bad["steps"].begin() + 1, plan["steps"][0]);
    std::string m = rejected(bad);
    CHECK(m.find("steps[1]") != std::string::npos);
    CHECK(m.find("already removed") != std::string::npos);
  }
  SECTION("base too far from the grasp") {
    json bad = plan;
    json& s0 = bad["steps"][0];
    s0["base"][0] = s0["base"][0].get<double>() + 5;
    std::string m = rejected(bad);
    CHECK(m.find("base") != std::string::npos);
    CHECK(m.find("gripper.reach") != std::string::npos);
  }
  SECTION("execution time") {
    json timed = scene;
    timed["timing"] = {{"speed", 100}, {"grasp_s", 3}, {"release_s", 2}};
    json good = solve_scene(timed);
    REQUIRE(good.contains("execution_time_s"));
    CHECK(sc::check(timed.dump(), good.dump(), quick()).ok);
    good["execution_time_s"] = good["execution_time_s"].get<double>() + 1;
    CHECK(rejected(good, timed.dump()).find("execution_time_s") != std::string::npos);
  }
  SECTION("an object never removed") {
    json bad = plan;
    bad["cost"] = bad["cost"].get<double>() - bad["steps"][3]["cost"].get<double>();
    bad["steps"].erase(3);
    CHECK(rejected(bad).find("never removed") != std::string::npos);
  }
  SECTION("a claimed path that is not a shortest path") {
    // Detour: exit -> a point off to the side -> base, cost made consistent.
    json bad = plan;
    json& s = bad["steps"][0];
    P e{s["path_in"][0][0].get<double>(), s["path_in"][0][1].get<double>()};
    P b{s["base"][0].get<double>(), s["base"][1].get<double>()};
    P mid = 0.5 * (e + b);
    P off{mid.x - 60, mid.y};
    const sc::SScene ss = sc::read_scene_json(scene);
    std::vector<bool> removed(ss.objects.size(), false);
    const sc::World w = sc::make_world(ss, removed);
    if (!sc::disc_segment_ok(w, e, off, 30) || !sc::disc_segment_ok(w, off, b, 30)) off = {mid.x + 60, mid.y};
    REQUIRE(sc::disc_segment_ok(w, e, off, 30));
    REQUIRE(sc::disc_segment_ok(w, off, b, 30));
    double old_len = 0;
    for (std::size_t q = 1; q < s["path_in"].size(); ++q)
      old_len += std::hypot(s["path_in"][q][0].get<double>() - s["path_in"][q - 1][0].get<double>(),
                            s["path_in"][q][1].get<double>() - s["path_in"][q - 1][1].get<double>());
    double new_len = sc::gm::dist(e, off) + sc::gm::dist(off, b);
    s["path_in"] = json::array({{e.x, e.y}, {off.x, off.y}, {b.x, b.y}});
    s["cost"] = s["cost"].get<double>() + new_len - old_len;
    bad["cost"] = bad["cost"].get<double>() + new_len - old_len;
    // RRT*'s shorter leg keeps clearance r' (an exact witness): invalid, not unconfirmed.
    std::string m = rejected(bad);
    CHECK(m.find("shorter path_in") != std::string::npos);
    CHECK(m.find("not a shortest path") != std::string::npos);
    // The exact planner alone finds the witness (clear by r'); the replay alone cannot.
    sc::Options ex = quick();
    ex.replan = false;
    const sc::Report byexact = sc::check(st, bad.dump(), ex);
    CHECK(byexact.verdict == sc::Verdict::invalid);
    CHECK(byexact.message.find("steps[0]") != std::string::npos);
    CHECK(byexact.message.find("the exact planner found a shorter path_in") != std::string::npos);
    ex.exact = false;
    CHECK(sc::check(st, bad.dump(), ex).verdict == sc::Verdict::valid);
  }
}

TEST_CASE("scene_check cross-check: RRT* within a few percent of the visibility cost", "[scene_check]") {
  // Generated SRN scenes with an obstacle, two exits and Tetris pieces,
  // solved exactly; RRT* budget 3000 iterations per leg, within 2% asserted.
  // RRT* plans the disc r (1 - 1e-6), so it may cut a corner closer than the
  // visibility planner's circumscribing 16-gon: at most 1.3% of the arc.
  double worst = 0;
  int legs_replanned = 0;
  for (std::uint64_t seed : {2, 5, 6}) {  // seeds where the generator places the obstacle
    crp::geo::SceneGenSpec spec;
    spec.setting = "SRN";
    spec.objects = 8;
    spec.exits = 2;
    spec.obstacles = 1;
    spec.pieces = 0.25;
    spec.seed = seed;
    crp::geo::Scene g = crp::geo::generate_scene(spec);
    json scene = crp::geo::scene_to_json(g);
    json plan = solve_scene(scene);
    sc::Options o;
    o.seed = 11;
    sc::Report rep = sc::check(scene.dump(), plan.dump(), o);
    INFO("seed " << seed << "\n" << sc::report_table(rep));
    REQUIRE(rep.readable);
    CHECK(rep.ok);
    for (const auto& row : rep.steps) {
      REQUIRE(row.rrt_cost >= 0);
      CHECK_FALSE(row.radius_reduced);  // the replay passed: both ends are clear by r
      CHECK(row.rel_diff >= -0.013);
      CHECK(row.rel_diff <= 0.02);  // measured worst here: 0.17%
      // The exact planner's disc optimum is a lower bound on RRT*'s legs (RRT*
      // plans r (1 - 1e-6): up to that much shorter) and on the claim.
      REQUIRE(row.exact_in > 0);
      CHECK(row.rrt_in >= row.exact_in * (1 - 1e-5));
      CHECK(row.rrt_out >= row.exact_out * (1 - 1e-5));
      CHECK(row.exact_in + row.exact_out <= row.replay_length * (1 + 1e-9));
      worst = std::max(worst, row.rel_diff);
      if (row.rrt_iterations > 0) ++legs_replanned;
    }
  }
  CHECK(legs_replanned > 0);  // not only straight lines
  WARN("worst RRT* excess over the visibility cost: " << 100 * worst << "%");
}

TEST_CASE("scene_check accepts astar plans of the authors' test cases (skips without ../shared)", "[scene_check]") {
  const std::string dir = std::string(CRP_SHARED_DIR) + "/external/authors-testcases/";
  for (const char* name : {"20_0.txt", "small_env_15_20_0.txt"}) {
    std::ifstream in(dir + name);
    if (!in) {
      WARN(dir << name << " absent: skipped");
      continue;
    }
    std::stringstream text;
    text << in.rdbuf();
    json scene = crp::geo::scene_to_json(crp::geo::import_authors(text.str(), crp::geo::ImportOptions{}, name));
    json plan = solve_scene(scene);
    sc::Report rep = sc::check(scene.dump(), plan.dump(), sc::Options{});
    INFO(name << "\n" << sc::report_table(rep));
    CHECK(rep.ok);
    CHECK(rep.steps.size() == scene["objects"].size());
    for (const auto& row : rep.steps) CHECK(row.rrt_cost >= row.replay_length * (1 - 0.013));
  }
}

TEST_CASE("scene_check: a step whose RRT* excess is above --tolerance is unconfirmed, not invalid", "[scene_check]") {
  crp::geo::SceneGenSpec spec;
  spec.setting = "SRN";
  spec.objects = 8;
  spec.exits = 2;
  spec.obstacles = 1;
  spec.pieces = 0.25;
  spec.seed = 6;
  json scene = crp::geo::scene_to_json(crp::geo::generate_scene(spec));
  json plan = solve_scene(scene);
  sc::Options o;
  o.rrt_iterations = 300;  // a short budget: RRT* stays above the optimum
  o.tolerance = 1e-9;
  o.exact = false;         // RRT* alone
  sc::Report rep = sc::check(scene.dump(), plan.dump(), o);
  INFO(sc::report_table(rep));
  CHECK_FALSE(rep.ok);
  CHECK(rep.verdict == sc::Verdict::unconfirmed);
  CHECK(rep.unconfirmed_steps > 0);
  CHECK(rep.message.find("raise --rrt-iterations") != std::string::npos);
  for (const auto& row : rep.steps) CHECK(row.confirmed_by == (row.status == "ok" ? "rrt" : "none"));
  o.tolerance = 0.5;  // the same run passes with a loose tolerance
  CHECK(sc::check(scene.dump(), plan.dump(), o).ok);
}

TEST_CASE("scene_check --footprint: the SE(2) rectangle is planned and reported per step", "[scene_check]") {
  json scene = small_scene();
  scene["robot"]["footprint"] = {{"length", 58}, {"width", 38}};
  scene["gripper"]["reach"] = 60;  // the circumscribing disc (34.7) must fit beside the object
  json plan = solve_scene(scene);
  sc::Options o = quick();
  o.footprint = true;
  sc::Report rep = sc::check(scene.dump(), plan.dump(), o);
  INFO(sc::report_table(rep));
  REQUIRE(rep.readable);
  CHECK(rep.ok);
  CHECK(rep.radius == Approx(0.5 * std::hypot(58, 38)));
  for (const auto& row : rep.steps) {
    CHECK(row.rect_cost >= 0);
    // The rectangle fits wherever its circumscribing disc does: it is never
    // longer than the disc's RRT* path by more than RRT*'s own slack.
    CHECK(row.rect_cost <= row.rrt_cost * 1.05);
  }
}

TEST_CASE("scene_check report: seed and options stored, same seed same numbers", "[scene_check]") {
  const json scene = small_scene();
  const json plan = solve_scene(scene);
  sc::Options o = quick();
  o.seed = 42;
  sc::Report a = sc::check(scene.dump(), plan.dump(), o);
  sc::Report b = sc::check(scene.dump(), plan.dump(), o);
  REQUIRE(a.steps.size() == b.steps.size());
  for (std::size_t i = 0; i < a.steps.size(); ++i) CHECK(a.steps[i].rrt_cost == b.steps[i].rrt_cost);
  json r = json::parse(sc::report_json(a));
  CHECK(r["seed"] == 42);
  CHECK(r["verdict"] == "valid");
  CHECK(r["options"]["rrt_iterations"] == 1500);
  CHECK(r["options"]["rrt_max_iterations"] == 32 * 1500);
  CHECK(r["steps"].size() == plan["steps"].size());
  CHECK(r["steps"][0].contains("rel_diff"));
  // Malformed inputs: unreadable, with the place named.
  sc::Report bad = sc::check("{", plan.dump(), o);
  CHECK_FALSE(bad.readable);
  CHECK(bad.message.find("scene: not valid JSON") != std::string::npos);
  json p2 = plan;
  p2["steps"][0]["base"] = "here";
  sc::Report bad2 = sc::check(scene.dump(), p2.dump(), o);
  CHECK_FALSE(bad2.readable);
  CHECK(bad2.message.find("steps[0].base") != std::string::npos);
  json s2 = scene;
  s2["objects"][0]["rectangle"]["size"] = {145};
  sc::Report bad3 = sc::check(s2.dump(), plan.dump(), o);
  CHECK_FALSE(bad3.readable);
  CHECK(bad3.message.find("objects[0].rectangle.size") != std::string::npos);
}

TEST_CASE("scene_check: any field of a plan step deleted or retyped is rejected, never a crash", "[scene_check]") {
  const json scene = small_scene();
  const json plan = solve_scene(scene);
  sc::Options o;
  o.replan = false;  // replay and geometry only: the corruptions are caught before RRT*
  REQUIRE(sc::check(scene.dump(), plan.dump(), o).ok);
  const json wrong[] = {json(), json("x"), json(7), json::array(), json::object(), json::array({1, 2, 3})};
  int cases = 0;
  for (std::size_t i = 0; i < plan["steps"].size(); ++i)
    for (auto it = plan["steps"][i].begin(); it != plan["steps"][i].end(); ++it) {
      const std::string key = it.key();
      sc::Report r;
      if (key != "option") {  // optional: enter and leave determine it
        json del = plan;
        del["steps"][i].erase(key);
        REQUIRE_NOTHROW(r = sc::check(scene.dump(), del.dump(), o));
        INFO("steps[" << i << "] without " << key << ": " << r.message);
        CHECK_FALSE(r.ok);
        CHECK_FALSE(r.message.empty());
      }
      for (const json& w : wrong) {
        json bad = plan;
        bad["steps"][i][key] = w;
        REQUIRE_NOTHROW(r = sc::check(scene.dump(), bad.dump(), o));
        INFO("steps[" << i << "]." << key << " = " << w.dump() << ": " << r.message);
        CHECK_FALSE(r.ok);
        ++cases;
      }
    }
  CHECK(cases > 100);
  // Top-level fields of both files.
  for (const char* key : {"format", "cost", "steps", "status"}) {
    json bad = plan;
    bad[key] = json::array({1});
    REQUIRE_NOTHROW(sc::check(scene.dump(), bad.dump(), o));
    CHECK_FALSE(sc::check(scene.dump(), bad.dump(), o).ok);
  }
  for (const char* key : {"workspace", "exits", "start", "robot", "gripper", "objects", "format"}) {
    json bad = scene;
    bad[key] = 3;
    sc::Report r;
    REQUIRE_NOTHROW(r = sc::check(bad.dump(), plan.dump(), o));
    CHECK_FALSE(r.readable);
    CHECK(r.message.find(key) != std::string::npos);
  }
}

TEST_CASE("scene_check CLI: crp check on a scene, exit codes 0 / 1 / 3 / 2, JSON report", "[scene_check]") {
  const std::string dir = std::string(CRP_TEST_TMP) + "/scene_check_cli_" + std::to_string(::getpid());
  std::system(("mkdir -p '" + dir + "'").c_str());
  const json scene = small_scene();
  const json plan = solve_scene(scene);
  auto write = [&](const std::string& name, const json& j) {
    std::ofstream(dir + "/" + name) << j.dump(2);
    return dir + "/" + name;
  };
  const std::string s = write("scene.json", scene), p = write("plan.json", plan);
  json bad = plan;
  bad["steps"][0]["base"][0] = bad["steps"][0]["base"][0].get<double>() + 5;
  const std::string pb = write("bad.json", bad);
  json broken = scene;
  broken.erase("workspace");
  const std::string sb = write("broken.json", broken);
  auto run = [&](const std::string& args) {
    int rc = std::system((std::string(CRP_BIN) + " check " + args + " >'" + dir + "/out.txt' 2>&1").c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  };
  const std::string rep = dir + "/report.json";
  CHECK(run(s + " " + p + " --rrt-iterations 1500 --seed 5 --report " + rep) == 0);
  json r = json::parse(std::ifstream(rep));
  CHECK(r["ok"] == true);
  CHECK(r["verdict"] == "valid");
  CHECK(r["seed"] == 5);
  CHECK(r["steps"].size() == 4);
  CHECK(run(s + " " + pb + " --rrt-iterations 1500") == 1);
  CHECK(run(sb + " " + p) == 3);
  CHECK(run(s + " " + p + " --seed 0") == 2);
  CHECK(run(s + " " + p + " --footprint") == 3);  // the scene has no robot.footprint
  CHECK(run(s + " " + p + " --tolerance -1") == 2);
  CHECK(run(s + " " + p + " --rrt-iterations 10 --rrt-max-iterations 9") == 2);
}

namespace {

double polyline(const json& pts) {
  double s = 0;
  for (std::size_t i = 1; i < pts.size(); ++i)
    s += std::hypot(pts[i][0].get<double>() - pts[i - 1][0].get<double>(), pts[i][1].get<double>() - pts[i - 1][1].get<double>());
  return s;
}

// A 1000 x 1000 room cut by a bar (y 495..505) from x = 61 to the right wall:
// the only way up is the 61-wide corridor along the left wall, narrower than
// 2 r' = 61.18 and 1 wider than 2 r = 60. Object 'b' lies below the bar,
// 'a' above it; exit S on the bottom wall. The hand plan's bases stand
// beside the grasps, at 90 degrees to the grasp axis: the file says so.
json wall_scene() {
  json j = room();
  j["name"] = "wall-corridor";
  j["planner"] = {{"base_angles", {90}}};
  j["exits"] = {{{"name", "S"}, {"from", {10, 0}}, {"to", {210, 0}}}};
  j["obstacles"] = {square_obstacle(61, 495, 1000, 505)};
  j["objects"] = {rect("a", 220, 800, 145, 30, 0), rect("b", 600, 250, 145, 30, 0)};
  return j;
}

json finger_at(double cx, double y0, double y1) { return {{cx - 13, y0}, {cx + 13, y0}, {cx + 13, y1}, {cx - 13, y1}}; }

// A plan written by hand: 'b' straight from the exit, then 'a', whose legs
// run up (and back down) the left wall at exactly the robot radius, x = 30,
// from y = 150 to y = 560, through the corridor.
json wall_plan() {
  const json e = {110, 0};
  json b{{"object", "b"}, {"option", 0}, {"enter", "S"}, {"leave", "S"}, {"base", {487, 250}},
         {"grasp", {{"contacts", {{535, 235}, {535, 265}}}, {"fingers", {finger_at(535, 221, 235), finger_at(535, 265, 279)}}}}};
  b["path_in"] = {e, b["base"]};
  b["path_out"] = {b["base"], e};
  json a{{"object", "a"}, {"option", 0}, {"enter", "S"}, {"leave", "S"}, {"base", {107, 800}},
         {"grasp", {{"contacts", {{155, 785}, {155, 815}}}, {"fingers", {finger_at(155, 771, 785), finger_at(155, 815, 829)}}}}};
  a["path_in"] = {e, {30, 150}, {30, 560}, a["base"]};
  a["path_out"] = {a["base"], {30, 560}, {30, 150}, e};
  json plan{{"format", "crp-plan"}, {"version", 1}, {"instance", "wall-corridor"}, {"solver", "hand"}, {"status", "feasible"}};
  for (json* s : {&b, &a}) (*s)["cost"] = polyline((*s)["path_in"]) + polyline((*s)["path_out"]);
  plan["steps"] = {b, a};
  plan["cost"] = b["cost"].get<double>() + a["cost"].get<double>();
  return plan;
}

int run_cli(const std::string& args, const std::string& out) {
  int rc = std::system((std::string(CRP_BIN) + " check " + args + " >'" + out + "' 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("scene_check: a leg along a wall at exactly the robot radius is valid (RRT* plans r, not r')", "[scene_check]") {
  const json scene = wall_scene();
  const json plan = wall_plan();
  const sc::SScene ss = sc::read_scene_json(scene);
  const sc::World w = sc::make_world(ss, {false, false});
  const double r = 30, r_prime = r / std::cos(std::numbers::pi / 16);
  // The claimed leg touches the wall's r-offset exactly, and no disc of radius
  // r' fits anywhere across the corridor at the bar (the old RRT* radius).
  CHECK(sc::clearance(w, {30, 500}) == Approx(r));
  CHECK(sc::disc_segment_ok(w, {30, 150}, {30, 560}, r));
  bool r_prime_fits = false;
  for (double x = 0; x <= 61; x += 0.05) r_prime_fits = r_prime_fits || sc::disc_ok(w, {x, 500}, r_prime);
  CHECK_FALSE(r_prime_fits);
  const sc::Report rep = sc::check(scene.dump(), plan.dump(), sc::Options{});  // default seed and settings
  INFO(sc::report_table(rep));
  REQUIRE(rep.readable);
  CHECK(rep.verdict == sc::Verdict::valid);
  CHECK(rep.ok);
  CHECK(rep.rrt_radius == Approx(r * (1 - sc::kRrtSlack)));
  REQUIRE(rep.steps.size() == 2);
  const sc::StepRow& a = rep.steps[1];
  CHECK(a.status == "ok");
  CHECK(a.rrt_cost > 0);
  CHECK(a.rrt_iterations > 0);  // planned (no straight line passes the bar)
  CHECK_FALSE(a.rrt_budget_exhausted);
  CHECK(a.rrt_leg_in.seeds.size() == a.rrt_leg_in.attempts.size());
  // RRT* went through the corridor: its path is no longer than the claim's (within tolerance).
  CHECK(std::abs(a.rel_diff) <= 0.05);
}

TEST_CASE("scene_check: an RRT* budget too small for a detour is unconfirmed (exit 5), never invalid", "[scene_check]") {
  const json scene = wall_scene();
  const json plan = wall_plan();
  sc::Options o;
  o.rrt_iterations = 1;
  o.rrt_max_iterations = 1;
  o.exact = false;  // RRT* alone (with the exact planner the leg is confirmed: next test)
  const sc::Report rep = sc::check(scene.dump(), plan.dump(), o);
  INFO(sc::report_table(rep));
  REQUIRE(rep.readable);
  CHECK(rep.verdict == sc::Verdict::unconfirmed);
  CHECK_FALSE(rep.ok);
  CHECK(rep.unconfirmed_steps == 1);
  CHECK(rep.message.find("steps[1] (object 'a')") != std::string::npos);
  CHECK(rep.message.find("found no path_in") != std::string::npos);
  REQUIRE(rep.steps.size() == 2);
  CHECK(rep.steps[0].status == "ok");  // 'b': a straight leg, RRT* not needed
  CHECK(rep.steps[1].status == "unconfirmed");
  CHECK(rep.steps[1].rrt_budget_exhausted);
  CHECK(rep.steps[1].rrt_leg_in.attempts == std::vector<unsigned>{1});
  const json rj = json::parse(sc::report_json(rep));
  CHECK(rj["verdict"] == "unconfirmed");
  CHECK(rj["ok"] == false);
  CHECK(rj["steps"][1]["status"] == "unconfirmed");
  CHECK(rj["steps"][1]["rrt_budget_exhausted"] == true);
  // A corrupted cost on the same plan is still invalid: exact geometry comes first.
  json bad = plan;
  bad["steps"][1]["cost"] = bad["steps"][1]["cost"].get<double>() + 1;
  bad["cost"] = bad["cost"].get<double>() + 1;
  const sc::Report worse = sc::check(scene.dump(), bad.dump(), o);
  CHECK(worse.verdict == sc::Verdict::invalid);
  CHECK(worse.message.find("is not travel") != std::string::npos);
}

TEST_CASE("scene_check: the exact planner confirms the corridor leg RRT* cannot find with one iteration", "[scene_check]") {
  const json scene = wall_scene();
  const json plan = wall_plan();
  sc::Options o;
  o.rrt_iterations = 1;
  o.rrt_max_iterations = 1;
  const sc::Report rep = sc::check(scene.dump(), plan.dump(), o);
  INFO(sc::report_table(rep));
  REQUIRE(rep.readable);
  CHECK(rep.verdict == sc::Verdict::valid);
  REQUIRE(rep.steps.size() == 2);
  CHECK(rep.steps[1].status == "ok");
  CHECK(rep.steps[1].rrt_budget_exhausted);  // RRT* still found nothing
  CHECK(rep.steps[1].confirmed_by == "exact");
  CHECK(rep.steps[0].confirmed_by == "both");  // straight legs: both planners take the segment
  // The claimed legs run at exactly r along the wall: the exact shortest path
  // is at most the claim and within the tolerance of it.
  const double in = polyline(plan["steps"][1]["path_in"]), out = polyline(plan["steps"][1]["path_out"]);
  CHECK(rep.steps[1].exact_in <= in * (1 + 1e-9));
  CHECK(rep.steps[1].exact_in >= in * 0.95);
  CHECK(rep.steps[1].exact_out == Approx(rep.steps[1].exact_in).epsilon(1e-9));  // the same leg reversed
  CHECK(rep.steps[1].exact_out <= out * (1 + 1e-9));
  const json rj = json::parse(sc::report_json(rep));
  CHECK(rj["steps"][1]["confirmed_by"] == "exact");
  CHECK(rj["steps"][1]["exact_in"].get<double>() == rep.steps[1].exact_in);
  CHECK(rj["options"]["exact"] == true);
  o.exact = false;
  const sc::Report off = sc::check(scene.dump(), plan.dump(), o);
  CHECK(off.verdict == sc::Verdict::unconfirmed);
  CHECK(off.steps[1].confirmed_by == "none");
  CHECK(off.steps[1].exact_in == -1);
  // The exact planner alone (no RRT*) confirms it too.
  o.exact = true;
  o.replan = false;
  const sc::Report alone = sc::check(scene.dump(), plan.dump(), o);
  CHECK(alone.verdict == sc::Verdict::valid);
  CHECK(alone.steps[1].confirmed_by == "exact");
}

TEST_CASE("scene_check exact planner: the square obstacle's analytic length, and the corridor between 2 r and 2 r'",
          "[scene_check]") {
  // The same square as the RRT* test: tangent, arc, 200 along the side, arc, tangent.
  json j = room();
  j["obstacles"] = {square_obstacle(400, 400, 600, 600)};
  const sc::SScene s = sc::read_scene_json(j);
  const sc::World w = sc::make_world(s, {});
  const double rho = 30, d = std::hypot(100, 300);
  const double theta = std::atan2(300, -100) + std::asin(rho / d) - std::numbers::pi / 2;
  const double analytic = 2 * (std::sqrt(d * d - rho * rho) + rho * theta) + 200;
  const auto corners = sc::convex_corners(w);
  CHECK(corners.size() == 6);  // the square's 4 and the walls' 2 tips at exit S; the room's corners are convex
  sc::ExactLeg e = sc::exact_shortest(w, corners, {500, 100}, {500, 900}, rho, 1000, 100000, true);
  REQUIRE(e.found);
  CHECK(std::abs(e.length - analytic) <= 1e-9 * analytic);
  CHECK_FALSE(e.exhausted);
  INFO("expansions " << e.expansions << " validations " << e.validations);
  // Its polyline (arcs circumscribed) is clear by the exact disc test and a hair longer.
  const double pl = sc::polyline_length(e.path);
  CHECK(pl >= analytic);
  CHECK(pl <= analytic * (1 + 1e-6));
  for (std::size_t i = 1; i < e.path.size(); ++i) CHECK(sc::disc_segment_ok(w, e.path[i - 1], e.path[i], rho));
  // Below the analytic length nothing is found, and the bound says so.
  sc::ExactLeg shorter = sc::exact_shortest(w, corners, {500, 100}, {500, 900}, rho, analytic * (1 - 1e-6), 100000);
  CHECK_FALSE(shorter.found);
  CHECK(shorter.lower_bound == analytic * (1 - 1e-6));
  // A budget of 1 expansion: exhausted, and the bound is still a lower bound.
  sc::ExactLeg tiny = sc::exact_shortest(w, corners, {500, 100}, {500, 900}, rho, 1000, 1);
  CHECK(tiny.exhausted);
  CHECK_FALSE(tiny.found);
  CHECK(tiny.lower_bound <= analytic);
  CHECK(tiny.lower_bound >= 800);

  // The corridor of wall_scene: 61 wide, 2 r = 60 < 61 < 2 r' = 61.18.
  const sc::SScene ws = sc::read_scene_json(wall_scene());
  const sc::World ww = sc::make_world(ws, {true, true});
  const auto wc = sc::convex_corners(ww);
  const double r_prime = 30 / std::cos(std::numbers::pi / 16);
  sc::ExactLeg through = sc::exact_shortest(ww, wc, {110, 0}, {107, 800}, 30, 1e5, 100000, true);
  REQUIRE(through.found);
  for (std::size_t i = 1; i < through.path.size(); ++i) CHECK(sc::disc_segment_ok(ww, through.path[i - 1], through.path[i], 30));
  bool in_corridor = false;
  for (P q : through.path) in_corridor = in_corridor || (q.y > 490 && q.y < 510 && q.x <= 31);
  CHECK(in_corridor);
  sc::ExactLeg blocked = sc::exact_shortest(ww, wc, {110, 0}, {107, 800}, r_prime, 1e5, 100000);
  CHECK_FALSE(blocked.found);
  CHECK_FALSE(blocked.exhausted);
}

TEST_CASE("scene_check growing budget: doubling from --rrt-iterations to the cap, fresh recorded seeds", "[scene_check]") {
  std::vector<unsigned> asked;
  auto never = [&](unsigned n) {
    asked.push_back(n);
    sc::LegResult r;
    r.iterations = n;
    return r;
  };
  const sc::LegResult none = sc::plan_growing(sc::Budget{3000, 20000, 7}, never);
  CHECK(asked == std::vector<unsigned>{3000, 6000, 12000, 20000});
  CHECK(none.attempts == asked);
  CHECK(none.iterations == 41000);
  CHECK(none.exhausted);
  REQUIRE(none.seeds.size() == 4);
  CHECK(none.seeds[0] == 7);  // attempt 0 keeps the leg's seed
  for (std::size_t k = 1; k < 4; ++k) CHECK(none.seeds[k] == sc::attempt_seed(7, static_cast<unsigned>(k)));
  CHECK(none.seeds[1] != none.seeds[2]);
  asked.clear();
  auto third = [&](unsigned n) {
    asked.push_back(n);
    sc::LegResult r;
    r.iterations = n;
    r.found = asked.size() == 3;
    return r;
  };
  const sc::LegResult found = sc::plan_growing(sc::Budget{100, 1600, 7}, third);
  CHECK(found.found);
  CHECK_FALSE(found.exhausted);
  CHECK(found.attempts == std::vector<unsigned>{100, 200, 400});
  // Deterministic in the seed: the same check twice gives the same attempts, seeds and costs.
  sc::Options o;
  o.rrt_iterations = 200;
  o.rrt_max_iterations = 3200;
  const sc::Report x = sc::check(wall_scene().dump(), wall_plan().dump(), o);
  const sc::Report y = sc::check(wall_scene().dump(), wall_plan().dump(), o);
  REQUIRE(x.steps.size() == 2);
  REQUIRE(y.steps.size() == 2);
  CHECK(x.steps[1].rrt_leg_in.seeds == y.steps[1].rrt_leg_in.seeds);
  CHECK(x.steps[1].rrt_leg_out.attempts == y.steps[1].rrt_leg_out.attempts);
  CHECK(x.steps[1].rrt_cost == y.steps[1].rrt_cost);
  CHECK(x.steps[1].rrt_leg_in.attempts.front() == 200);
}

TEST_CASE("scene_check: a plan claiming infeasible is unconfirmed; unknown claims nothing", "[scene_check]") {
  const std::string scene = wall_scene().dump();
  json inf{{"format", "crp-plan"}, {"version", 1}, {"instance", "wall-corridor"}, {"status", "infeasible"}};
  const sc::Report r = sc::check(scene, inf.dump(), sc::Options{});
  REQUIRE(r.readable);
  CHECK(r.verdict == sc::Verdict::unconfirmed);
  CHECK(r.message.find("cannot prove infeasibility") != std::string::npos);
  CHECK(r.steps.empty());
  json unk = inf;
  unk["status"] = "unknown";
  CHECK(sc::check(scene, unk.dump(), sc::Options{}).verdict == sc::Verdict::valid);
  // What can be checked still is: the scene's name, and no cost or steps with the claim.
  json other = inf;
  other["instance"] = "another-scene";
  const sc::Report ro = sc::check(scene, other.dump(), sc::Options{});
  CHECK(ro.verdict == sc::Verdict::invalid);
  CHECK(ro.message.find("another-scene") != std::string::npos);
  json costed = inf;
  costed["cost"] = 3;
  CHECK(sc::check(scene, costed.dump(), sc::Options{}).verdict == sc::Verdict::invalid);
  json stepped = wall_plan();
  stepped["status"] = "infeasible";
  CHECK(sc::check(scene, stepped.dump(), sc::Options{}).verdict == sc::Verdict::invalid);
  json solved = inf;
  solved["status"] = "optimal";
  CHECK(sc::check(scene, solved.dump(), sc::Options{}).verdict == sc::Verdict::invalid);
}

TEST_CASE("scene_check CLI: valid 0 (a tiny RRT* budget too, by the exact planner), unconfirmed 5 (infeasible claim), invalid 1",
          "[scene_check]") {
  const std::string dir = std::string(CRP_TEST_TMP) + "/scene_check_cli5_" + std::to_string(::getpid());
  std::system(("mkdir -p '" + dir + "'").c_str());
  auto write = [&](const std::string& name, const json& j) {
    std::ofstream(dir + "/" + name) << j.dump(2);
    return dir + "/" + name;
  };
  const std::string s = write("wall.json", wall_scene()), p = write("wall-plan.json", wall_plan());
  json inf{{"format", "crp-plan"}, {"version", 1}, {"instance", "wall-corridor"}, {"status", "infeasible"}};
  const std::string pi = write("inf.json", inf);
  json bad = wall_plan();
  bad["steps"][1]["path_in"][1] = {20, 150};  // closer than r to the left wall
  const std::string pb = write("bad.json", bad);
  const std::string out = dir + "/out.txt", rep = dir + "/report.json";
  CHECK(run_cli(s + " " + p, out) == crp::kExitOk);
  CHECK(slurp(out).find("\nvalid status=feasible") != std::string::npos);
  // RRT* with one iteration finds no way through the corridor; the exact
  // planner confirms the leg (docs/replay-checker.md, "Verdicts").
  CHECK(run_cli(s + " " + p + " --rrt-iterations 1 --rrt-max-iterations 1 --report " + rep, out) == crp::kExitOk);
  CHECK(slurp(out).find("\nvalid status=feasible") != std::string::npos);
  const json r = json::parse(std::ifstream(rep));
  CHECK(r["verdict"] == "valid");
  CHECK(r["options"]["rrt_max_iterations"] == 1);
  CHECK(r["steps"][1]["confirmed_by"] == "exact");
  CHECK(r["steps"][1]["rrt_budget_exhausted"] == true);
  CHECK(run_cli(s + " " + pi, out) == crp::kExitUnconfirmed);
  CHECK(slurp(out).find("unconfirmed: the plan claims infeasible") != std::string::npos);
  CHECK(run_cli(s + " " + pb + " --rrt-iterations 1 --rrt-max-iterations 1", out) == crp::kExitInvalid);
  CHECK(slurp(out).find("invalid: steps[1] (object 'a'): path_in segment 0") != std::string::npos);
}

// ------------------------------------------- input limits (docs/formats.md, "Input limits") ---

TEST_CASE("scene_check: a directory, a FIFO and a device are unreadable with one message", "[scene_check]") {
  const std::string dir = std::string(CRP_TEST_TMP) + "/scene_check_limits_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string scene = dir + "/scene.json", plan = dir + "/plan.json", fifo = dir + "/fifo";
  std::ofstream(scene) << room().dump();
  std::ofstream(plan) << R"({"format": "crp-plan", "version": 1, "status": "unknown"})";
  sc::Options o;
  o.replan = false;
  REQUIRE(sc::check_files(scene, plan, o).readable);
  std::remove(fifo.c_str());
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);  // never opened: reading it would block without a writer
  for (const auto& [path, why] : {std::pair<std::string, std::string>{dir, "is a directory, not a file"},
                                  {fifo, "not a regular file (a FIFO, socket or device)"},
                                  {"/dev/null", "not a regular file (a FIFO, socket or device)"}}) {
    INFO(path);
    sc::Report r = sc::check_files(path, plan, o);
    CHECK_FALSE(r.readable);
    CHECK(r.message == path + ": " + why);
    r = sc::check_files(scene, path, o);
    CHECK_FALSE(r.readable);
    CHECK(r.message == path + ": " + why);
  }
  std::remove(fifo.c_str());
}

TEST_CASE("scene_check: 1e309, deep nesting, too many exits and long names are unreadable, quoted short",
          "[scene_check]") {
  sc::Options o;
  o.replan = false;
  const std::string plan = R"({"format": "crp-plan", "version": 1, "status": "unknown"})";
  auto unreadable = [&](const std::string& scene_text, const std::string& plan_text, const std::string& part) {
    sc::Report r;
    REQUIRE_NOTHROW(r = sc::check(scene_text, plan_text, o));
    INFO(r.message.substr(0, 300));
    CHECK_FALSE(r.readable);
    CHECK(r.message.find(part) != std::string::npos);
    CHECK(r.message.size() < 400);
  };
  std::string text = room().dump();
  unreadable(std::string(text).replace(text.find("\"radius\":30"), 11, "\"radius\":1e309"), plan,
             "scene: not valid JSON");
  const std::string deep = std::string(300000, '[') + std::string(300000, ']');
  unreadable(text.substr(0, text.size() - 1) + ",\"meta\":" + deep + "}", plan,
             "scene: (document): nesting deeper than 256 levels");
  unreadable(text, "{\"meta\":" + deep + "}", "plan: (document): nesting deeper than 256 levels");

  json s = room();
  s["exits"] = json::array();
  for (int i = 0; i < 1025; ++i)  // tiny slots along the bottom edge
    s["exits"].push_back({{"name", "x" + std::to_string(i)}, {"from", {i * 0.5, 0}}, {"to", {i * 0.5 + 0.25, 0}}});
  unreadable(s.dump(), plan, "exits: 1025 exits; at most 1024 are read");

  s = room();
  s["planner"] = {{"disc_sides", 100000}};  // docs/scene.md: 4..256
  unreadable(s.dump(), plan, "planner.disc_sides: must be an integer in [4, 256]");

  const std::string huge(1000000, 'q');
  s = room();
  s["start"] = huge;
  unreadable(s.dump(), plan, "start: unknown exit '" + huge.substr(0, 60) + "... (1000000 characters)'");
  s = room();
  s["objects"] = {rect(huge, 500, 500, 40, 20, 0), rect(huge, 300, 300, 40, 20, 0)};
  unreadable(s.dump(), plan, "duplicate object name '" + huge.substr(0, 60) + "...");
}

// ------------------------------ base model (docs/scene.md, planner.base_model) ---

namespace {

// One object 'x' (145 x 30 at the room's centre) grasped across its width,
// contact 0 on the top edge and contact 1 on the bottom one, so the grasp
// axis a points down and the base at centre + reach * rot(a, turn) stands
// below the object (turn in degrees). Both legs are straight from exit S.
json base_plan(double turn_deg) {
  const double t = turn_deg * std::numbers::pi / 180.0;
  const P centre{500, 500}, a{0, -1};
  const P base = centre + 48.0 * sc::gm::rotate(a, t);
  json x{{"object", "x"}, {"option", 0}, {"enter", "S"}, {"leave", "S"}, {"base", {base.x, base.y}},
         {"grasp", {{"contacts", {{500, 515}, {500, 485}}}, {"fingers", {finger_at(500, 515, 529), finger_at(500, 471, 485)}}}}};
  x["path_in"] = {{500, 0}, x["base"]};
  x["path_out"] = {x["base"], {500, 0}};
  x["cost"] = polyline(x["path_in"]) + polyline(x["path_out"]);
  json plan{{"format", "crp-plan"}, {"version", 1}, {"instance", "room"}, {"solver", "hand"}, {"status", "feasible"}};
  plan["steps"] = {x};
  plan["cost"] = x["cost"];
  return plan;
}

json base_scene(const json& planner) {
  json j = room();
  j["objects"] = {rect("x", 500, 500, 145, 30, 0)};
  if (!planner.is_null()) j["planner"] = planner;
  return j;
}

}  // namespace

TEST_CASE("scene_check enforces the file's base model: a base turned by 16 degrees is not in [0]", "[scene_check]") {
  sc::Options o;
  o.replan = false;
  const json turned = base_plan(16), straight = base_plan(0);
  // The turned base's disc is clear (clearance 31.1 from the object's bottom edge):
  // only the direction is wrong.
  const sc::SScene s0 = sc::read_scene_json(base_scene(nullptr));
  const P b{turned["steps"][0]["base"][0].get<double>(), turned["steps"][0]["base"][1].get<double>()};
  CHECK(sc::clearance(sc::make_world(s0, {false}), b) > 31);
  auto verdict = [&](const json& planner, const json& plan) {
    return sc::check(base_scene(planner).dump(), plan.dump(), o);
  };
  CHECK(verdict(nullptr, straight).verdict == sc::Verdict::valid);
  const sc::Report bad = verdict(nullptr, turned);
  INFO(bad.message);
  REQUIRE(bad.readable);
  CHECK(bad.verdict == sc::Verdict::invalid);
  CHECK(bad.message.find("steps[0] (object 'x'): base (") == 0);
  CHECK(bad.message.find("is at 16.0000 degrees from the grasp axis; planner.base_angles allows \u00b1[0] "
                         "(planner.base_model \"discrete\")") != std::string::npos);
  CHECK(verdict({{"base_angles", {0}}, {"base_model", "discrete"}}, turned).verdict == sc::Verdict::invalid);
  CHECK(verdict({{"base_angles", {0, -16}}}, turned).verdict == sc::Verdict::invalid);  // the sign matters
  // Listed, on this side or (as 16 - 180 = -164 from -a) on the other: valid.
  CHECK(verdict({{"base_angles", {0, 16}}}, turned).verdict == sc::Verdict::valid);
  CHECK(verdict({{"base_angles", {-164}}}, turned).verdict == sc::Verdict::valid);
  const sc::Report cont = verdict({{"base_model", "continuous"}}, turned);
  CHECK(cont.verdict == sc::Verdict::valid);
  const json rj = json::parse(sc::report_json(cont));
  CHECK(rj["base_model"] == "continuous");
  CHECK_FALSE(rj.contains("base_angles"));
  const json dj = json::parse(sc::report_json(verdict({{"base_angles", {0, 16}}}, turned)));
  CHECK(dj["base_model"] == "discrete");
  CHECK(dj["base_angles"] == json::array({0, 16}));
  // Reach still holds in the continuous model.
  json far = turned;
  far["steps"][0]["base"][1] = far["steps"][0]["base"][1].get<double>() - 3;
  far["steps"][0]["path_in"][1] = far["steps"][0]["base"];
  far["steps"][0]["path_out"][0] = far["steps"][0]["base"];
  far["steps"][0]["cost"] = polyline(far["steps"][0]["path_in"]) + polyline(far["steps"][0]["path_out"]);
  far["cost"] = far["steps"][0]["cost"];
  CHECK(verdict({{"base_model", "continuous"}}, far).message.find("gripper.reach") != std::string::npos);
}

TEST_CASE("scene_check: a bad planner.base_model or base_angles is unreadable, naming the path", "[scene_check]") {
  sc::Options o;
  o.replan = false;
  auto message = [&](const json& planner) {
    const sc::Report r = sc::check(base_scene(planner).dump(), base_plan(0).dump(), o);
    CHECK_FALSE(r.readable);
    return r.message;
  };
  const std::string model = "planner.base_model: must be \"discrete\" or \"continuous\"";
  CHECK(message({{"base_model", "both"}}).find(model) != std::string::npos);
  CHECK(message({{"base_model", 1}}).find(model) != std::string::npos);
  CHECK(message({{"base_model", "continuous"}, {"base_angles", {0}}})
            .find("planner.base_angles: not allowed with planner.base_model \"continuous\"") != std::string::npos);
  CHECK(message({{"base_angles", json::array()}}).find("planner.base_angles: must be a non-empty array") != std::string::npos);
  CHECK(message({{"base_angles", {0, 200}}}).find("planner.base_angles[1]: must be in [-180, 180]") != std::string::npos);
}

TEST_CASE("scene_check exact planner confirms the shipped gadget scenes' astar plans within a counted budget",
          "[scene_check]") {
  // The reduction's scenes (rooms millions of units wide, a hall a few
  // thousand high, chicanes): the exact planner alone (no RRT*) confirms
  // every step. Timings are in docs/replay-checker.md, never asserted.
  for (const char* name : {"scene-gadget-xor2-2exits.json", "scene-gadget-unsat_units.json"}) {
    std::ifstream in(std::string(CRP_SOURCE_DIR) + "/instances/data/" + name);
    REQUIRE(in);
    const json scene = json::parse(in);
    const json plan = solve_scene(scene);
    sc::Options o;
    o.replan = false;
    o.exact_max_expansions = 5000;  // each search; the measured maximum is 44 per step
    const sc::Report rep = sc::check(scene.dump(), plan.dump(), o);
    INFO(name << "\n" << sc::report_table(rep));
    REQUIRE(rep.readable);
    CHECK(rep.verdict == sc::Verdict::valid);
    REQUIRE(rep.steps.size() == scene["objects"].size());
    int searched = 0;
    for (const auto& row : rep.steps) {
      CHECK(row.confirmed_by == "exact");
      CHECK(row.exact_in > 0);
      CHECK(row.exact_out > 0);
      // The claim is the visibility optimum among grown 16-gons: no shorter
      // than the disc's exact optimum, and above it by at most the 16-gon's rounding.
      CHECK(row.exact_in + row.exact_out <= row.replay_length * (1 + 1e-9));
      CHECK(row.exact_in + row.exact_out >= row.replay_length * (1 - 0.013));
      searched += row.exact_expansions > 0;
    }
    CHECK(searched > 0);  // some legs are not straight lines
  }
}

TEST_CASE("scene_check: a plan solved on a copy with base_angles [0, 90] is invalid on the [0] file", "[scene_check]") {
  // The report from outside (docs/replay-checker.md, "What is checked", 4):
  // before, any base direction at distance reach passed.
  crp::geo::SceneGenSpec spec;
  spec.setting = "SRN";
  spec.objects = 8;
  spec.exits = 2;
  spec.seed = 1;
  const json scene = crp::geo::scene_to_json(crp::geo::generate_scene(spec));
  json copy = scene;
  copy["planner"]["base_angles"] = {0, 90};
  const json plan = solve_scene(copy);
  sc::Options o;
  o.replan = false;
  const sc::Report on_copy = sc::check(copy.dump(), plan.dump(), o);
  INFO(sc::report_table(on_copy));
  CHECK(on_copy.verdict == sc::Verdict::valid);
  const sc::Report on_file = sc::check(scene.dump(), plan.dump(), o);
  INFO(on_file.message);
  CHECK(on_file.verdict == sc::Verdict::invalid);
  CHECK(on_file.message.find("90.0000 degrees from the") != std::string::npos);
  CHECK(on_file.message.find("planner.base_angles allows \u00b1[0]") != std::string::npos);
}

TEST_CASE("scene_check: a long detour to the corridor only r passes is unconfirmed by both planners, never valid",
          "[scene_check]") {
  // wall_plan's leg 'a' in: a detour of 60 % before the corridor. The exact
  // optimum L(r) is far shorter (no confirmation), and no disc r' passes the
  // corridor, so no path keeps clearance r': no witness, no failure.
  const json scene = wall_scene();
  json plan = wall_plan();
  json& in = plan["steps"][1]["path_in"];
  const double old_len = polyline(in);
  in.insert(in.begin() + 1, json{300, 400});
  const double delta = polyline(in) - old_len;
  REQUIRE(delta > 0.5 * old_len);
  plan["steps"][1]["cost"] = plan["steps"][1]["cost"].get<double>() + delta;
  plan["cost"] = plan["cost"].get<double>() + delta;
  sc::Options o;
  o.replan = false;
  const sc::Report alone = sc::check(scene.dump(), plan.dump(), o);
  INFO(sc::report_table(alone));
  REQUIRE(alone.readable);
  CHECK(alone.verdict == sc::Verdict::unconfirmed);
  CHECK(alone.steps[1].confirmed_by == "none");
  CHECK(alone.message.find("lower bound") != std::string::npos);
  CHECK(alone.steps[1].exact_in < old_len * (1 + 1e-9));  // the corridor leg itself, or shorter
  o.replan = true;
  o.rrt_iterations = 3000;
  const sc::Report both = sc::check(scene.dump(), plan.dump(), o);
  INFO(sc::report_table(both));
  CHECK(both.verdict == sc::Verdict::unconfirmed);
  CHECK(both.steps[1].confirmed_by == "none");
}

namespace {

// Dijkstra over a dense visibility graph whose nodes are the corners of a
// k-gon circumscribing the circle of radius rho round every vertex of every
// polygon and wall piece (convex or not), with edges wherever the exact disc
// test passes: every path it finds is a valid disc path, so the exact
// planner's shortest path can be no longer (docs/replay-checker.md, "The
// exact planner"). An independent reference: it does not use the corner
// set, the normal cones, the tangents or the arcs.
double dense_reference(const sc::World& w, P from, P to, double rho, int k) {
  std::vector<P> nodes{from, to};
  std::vector<P> centres;
  for (const auto* poly : w.obstacles) centres.insert(centres.end(), poly->begin(), poly->end());
  for (const auto& wl : w.scene->walls) centres.insert(centres.end(), {wl.a, wl.b});
  const double R = rho / std::cos(std::numbers::pi / k);
  for (P c : centres)
    for (int i = 0; i < k; ++i) {
      const P q = c + R * sc::gm::rotate({1, 0}, (2 * i + 1) * std::numbers::pi / k);
      if (sc::disc_ok(w, q, rho)) nodes.push_back(q);
    }
  const std::size_t n = nodes.size();
  std::vector<double> d(n, INFINITY);
  std::vector<bool> done(n, false);
  d[0] = 0;
  for (std::size_t it = 0; it < n; ++it) {
    std::size_t u = n;
    for (std::size_t v = 0; v < n; ++v)
      if (!done[v] && (u == n || d[v] < d[u])) u = v;
    if (u == n || !std::isfinite(d[u])) break;
    done[u] = true;
    if (u == 1) break;
    for (std::size_t v = 0; v < n; ++v) {
      const double nd = d[u] + sc::gm::dist(nodes[u], nodes[v]);
      if (!done[v] && nd < d[v] && sc::disc_segment_ok(w, nodes[u], nodes[v], rho)) d[v] = nd;
    }
  }
  return d[1];
}

}  // namespace

TEST_CASE("scene_check exact planner: never longer than a dense visibility graph's valid path (random, seeded)",
          "[scene_check]") {
  // 200 rooms, seed 5 (every other one L-shaped, with two exits), each with
  // 8 random convex polygons (3 to 6 corners, overlaps allowed) and two
  // random free points; 16-gons round every vertex.
  // Measured: the reference is at most 0.26 % longer than the exact path
  // here; over 6000 rooms (seeds 1-30) up to 21 %, where a gap between 2 r
  // and 2 r / cos(pi / 16) lets only the exact path through, and never shorter.
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> U(0, 1);
  int compared = 0, bent = 0;
  double worst = 0;
  for (int t = 0; t < 200; ++t) {
    json j = room();
    if (t % 2) {  // an L-shaped room (a reflex corner at (500, 500)) with a second exit on the left
      j["workspace"] = {{0, 0}, {1000, 0}, {1000, 500}, {500, 500}, {500, 1000}, {0, 1000}};
      j["exits"].push_back({{"name", "W"}, {"from", {0, 600}}, {"to", {0, 800}}});
    }
    j["obstacles"] = json::array();
    for (int o = 0; o < 8; ++o) {
      const double cx = 150 + 700 * U(g), cy = 150 + 700 * U(g), rad = 30 + 90 * U(g), phase = 6.3 * U(g);
      const int m = 3 + static_cast<int>(4 * U(g));
      json poly = json::array();
      for (int i = 0; i < m; ++i) {
        const double a = phase + 2 * std::numbers::pi * (i + 0.6 * U(g)) / m;
        poly.push_back({cx + rad * std::cos(a), cy + rad * std::sin(a)});
      }
      j["obstacles"].push_back({{"polygon", poly}});
    }
    const sc::SScene s = sc::read_scene_json(j);
    const sc::World w = sc::make_world(s, {});
    P a, b;
    do a = {40 + 920 * U(g), 40 + 920 * U(g)};
    while (!sc::disc_ok(w, a, 30));
    do b = {40 + 920 * U(g), 40 + 920 * U(g)};
    while (!sc::disc_ok(w, b, 30));
    const double ref = dense_reference(w, a, b, 30, 16);
    const sc::ExactLeg e = sc::exact_shortest(w, sc::convex_corners(w), a, b, 30, 1e5, 200000, true);
    INFO("room " << t << ": exact " << e.length << " (found " << e.found << "), dense reference " << ref);
    CHECK_FALSE(e.exhausted);
    if (!std::isfinite(ref)) continue;  // no path the reference can see (the exact one may still find one)
    ++compared;
    REQUIRE(e.found);
    CHECK(e.length <= ref * (1 + 1e-9));
    // Not too short either: the path itself (arcs circumscribed) passes the
    // exact disc test and is at most 3e-7 longer. (This caught arcs tested
    // only against obstacles within rho of the corner, not 2 rho: room 113's
    // path cut 3.8 % through a polygon's margin.)
    for (std::size_t i = 1; i < e.path.size(); ++i) CHECK(sc::disc_segment_ok(w, e.path[i - 1], e.path[i], 30));
    CHECK(sc::polyline_length(e.path) <= e.length * (1 + 1e-6));
    CHECK(sc::polyline_length(e.path) >= e.length);
    worst = std::max(worst, (ref - e.length) / ref);
    bent += e.expansions > 0;
  }
  CHECK(compared >= 150);
  CHECK(bent >= 50);  // not only straight lines
  WARN("exact vs dense reference: " << compared << " rooms compared, " << bent << " bent, reference at most "
                                    << 100 * worst << "% longer");
}

TEST_CASE("scene_check exact planner: the arc-segment distance against a dense sampling (random, seeded)", "[scene_check]") {
  // 2000 random arcs (both orientations, sweeps up to 2 pi) and segments,
  // seed 9; the arc sampled at 4000 points: the exact distance is never above
  // the sampled minimum, and below it by at most the sampling's chord error.
  std::mt19937_64 g(9);
  std::uniform_real_distribution<double> U(0, 1);
  int crossing = 0;
  for (int t = 0; t < 2000; ++t) {
    const P c{100 * U(g), 100 * U(g)}, a{200 * U(g) - 50, 200 * U(g) - 50}, b{200 * U(g) - 50, 200 * U(g) - 50};
    const double rho = 5 + 40 * U(g), sweep = 2 * std::numbers::pi * U(g), phase = 2 * std::numbers::pi * U(g);
    const int s = U(g) < 0.5 ? 1 : -1;
    const P n0{std::cos(phase), std::sin(phase)};
    const double exact = sc::dist_arc_segment(c, rho, n0, sweep, s, a, b);
    double sampled = INFINITY;
    const int m = 4000;
    for (int i = 0; i <= m; ++i)
      sampled = std::min(sampled, sc::gm::dist_point_segment(c + rho * sc::gm::rotate(n0, s * sweep * i / m), a, b));
    INFO("arc " << t << ": exact " << exact << " sampled " << sampled);
    CHECK(exact <= sampled + 1e-9);
    CHECK(exact >= sampled - rho * sweep / m);
    crossing += exact == 0;
  }
  CHECK(crossing > 100);  // segments through the arc are among them
}

namespace {

// Every point of a scene (workspace, exits, obstacles, objects) or of a plan
// (contacts, fingers, base, paths) moved by d.
void shift_points(json& v, P d) {
  if (v.is_array() && v.size() == 2 && v[0].is_number() && v[1].is_number()) {
    v = {v[0].get<double>() + d.x, v[1].get<double>() + d.y};
    return;
  }
  if (v.is_array())
    for (auto& x : v) shift_points(x, d);
  if (v.is_object())
    for (auto it = v.begin(); it != v.end(); ++it)
      if (it.key() != "size" && it.key() != "meta") shift_points(it.value(), d);
}

}  // namespace

TEST_CASE("scene_check: a plan far from the origin (coordinates 2e8, as in large gadget scenes) stays valid",
          "[scene_check]") {
  // A reduced 8-variable formula's scene puts fingers at x = -2.1e8, where
  // the shoelace area of a 26 x 14 finger in absolute coordinates is off by
  // 2e-3 (5e-6 relative) and the finger was "not a gripper.finger
  // rectangle". Areas are now taken in coordinates local to the polygon.
  const json scene = small_scene();
  const json plan = solve_scene(scene);
  sc::Options o;
  o.replan = false;
  REQUIRE(sc::check(scene.dump(), plan.dump(), o).verdict == sc::Verdict::valid);
  for (P d : {P{-213651839.1754695, 52618.052816954994}, P{3.3e8, -1.7e8}}) {
    json s2 = scene, p2 = plan;
    shift_points(s2, d);
    shift_points(p2, d);
    const sc::Report rep = sc::check(s2.dump(), p2.dump(), o);
    INFO("offset " << d.x << ", " << d.y << "\n" << sc::report_table(rep));
    CHECK(rep.verdict == sc::Verdict::valid);
    // Still exact: a finger mirrored into its object is still caught there.
    json bad = p2;
    json& f = bad["steps"][0]["grasp"]["fingers"][0];
    const P c0{bad["steps"][0]["grasp"]["contacts"][0][0].get<double>(), bad["steps"][0]["grasp"]["contacts"][0][1].get<double>()};
    const P c1{bad["steps"][0]["grasp"]["contacts"][1][0].get<double>(), bad["steps"][0]["grasp"]["contacts"][1][1].get<double>()};
    const P a = (1.0 / sc::gm::dist(c0, c1)) * (c1 - c0);
    for (auto& v : f) {
      const P q{v[0].get<double>(), v[1].get<double>()};
      const P m = q + (2 * sc::gm::dot(c0 - q, a)) * a;
      v = {m.x, m.y};
    }
    CHECK(sc::check(s2.dump(), bad.dump(), o).message.find("finger 0 overlaps the grasped object") != std::string::npos);
  }
}

TEST_CASE("scene_check: point tolerances are local, not 1e-6 of the room (a grasp 4 off its object in a 1e8 room)",
          "[scene_check]") {
  // The gadget scenes' rooms are 1e8 and more wide. Tolerances of 1e-6 x
  // the room's diagonal (141 here) let a contact, its finger and the base
  // stand 4 units off the object, or a path start 100 off its exit.
  json scene = small_scene();
  scene["workspace"] = {{0, 0}, {1e8, 0}, {1e8, 1e8}, {0, 1e8}};
  const json plan = solve_scene(scene);
  sc::Options o;
  o.replan = false;
  REQUIRE(sc::check(scene.dump(), plan.dump(), o).verdict == sc::Verdict::valid);
  auto reprice = [](json& p) {
    double total = 0;
    for (auto& st : p["steps"]) {
      st["cost"] = polyline(st["path_in"]) + polyline(st["path_out"]);  // one exit: no travel
      total += st["cost"].get<double>();
    }
    p["cost"] = total;
  };
  json air = plan;
  json& st = air["steps"][0];
  const P c0{st["grasp"]["contacts"][0][0].get<double>(), st["grasp"]["contacts"][0][1].get<double>()};
  const P c1{st["grasp"]["contacts"][1][0].get<double>(), st["grasp"]["contacts"][1][1].get<double>()};
  const P a = (1.0 / sc::gm::dist(c0, c1)) * (c1 - c0);
  const P off = -4.0 * a;  // contact 0 and its finger 4 outward; the base follows the centre (2)
  st["grasp"]["contacts"][0] = {c0.x + off.x, c0.y + off.y};
  for (auto& v : st["grasp"]["fingers"][0]) v = {v[0].get<double>() + off.x, v[1].get<double>() + off.y};
  const P base{st["base"][0].get<double>() + 0.5 * off.x, st["base"][1].get<double>() + 0.5 * off.y};
  for (json* q : {&st["base"], &st["path_in"].back(), &st["path_out"].front()}) *q = {base.x, base.y};
  reprice(air);
  const sc::Report r1 = sc::check(scene.dump(), air.dump(), o);
  INFO(r1.message);
  CHECK(r1.verdict == sc::Verdict::invalid);
  CHECK(r1.message.find("grasp contact 0") != std::string::npos);
  CHECK(r1.message.find("is not on the object's boundary") != std::string::npos);
  // A path_in starting 100 beside the exit's midpoint (still inside the opening).
  json slid = plan;
  json& in = slid["steps"][0]["path_in"];
  in[0] = {in[0][0].get<double>() + 100 * 0.5, in[0][1].get<double>()};
  reprice(slid);
  const sc::Report r2 = sc::check(scene.dump(), slid.dump(), o);
  INFO(r2.message);
  CHECK(r2.verdict == sc::Verdict::invalid);
  CHECK(r2.message.find("path_in starts at") != std::string::npos);
}

TEST_CASE("scene_check: an exact search out of its counted budget still gives a lower bound; short of it, unconfirmed",
          "[scene_check]") {
  const json scene = wall_scene();
  const json plan = wall_plan();
  sc::Options o;
  o.replan = false;
  o.exact_max_expansions = 1;  // the corridor leg needs more
  // After one expansion the smallest f still queued is a lower bound on
  // every path, already within the default 5 % of the claim: confirmed.
  const sc::Report loose = sc::check(scene.dump(), plan.dump(), o);
  INFO(sc::report_table(loose));
  CHECK(loose.verdict == sc::Verdict::valid);
  REQUIRE(loose.steps.size() == 2);
  CHECK(loose.steps[1].confirmed_by == "exact");
  CHECK(loose.steps[1].exact_in == -1);  // no path found within the budget
  CHECK(loose.steps[1].exact_lower < loose.steps[1].replay_length);
  CHECK(loose.steps[1].exact_lower * 1.05 >= loose.steps[1].replay_length);
  // With a tolerance of 1e-9 that bound is not enough: unconfirmed, naming the budget.
  o.tolerance = 1e-9;
  const sc::Report tight = sc::check(scene.dump(), plan.dump(), o);
  INFO(sc::report_table(tight));
  CHECK(tight.verdict == sc::Verdict::unconfirmed);
  CHECK(tight.steps[0].confirmed_by == "exact");  // straight legs need no search
  CHECK(tight.steps[1].confirmed_by == "none");
  CHECK(tight.message.find("used its whole budget of 1 expansions") != std::string::npos);
}
