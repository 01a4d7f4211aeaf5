// Exact shortest paths for a disc robot (paper Section 3.2, visibility graph):
// the path around one obstacle against its analytic length.
#include "fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace crp::geo;
using nlohmann::json;

namespace {
// Room with exits S (bottom) and N (top), one square of half-size h at the centre.
Scene square_room(double h, int sides) {
  json j = test::room(true);
  j["objects"].push_back(test::rect("box", 500, 500, 2 * h, 2 * h, 0));
  j["planner"] = {{"disc_sides", sides}};
  return parse_scene(j);
}
// Shortest S -> N path around the square grown by a true disc of radius r:
// tangent, arc, straight side, arc, tangent (symmetric).
double disc_path(double h, double r) {
  const double cx = 500 - h, cy = 500 - h;  // lower-left corner
  const double dx = 500 - cx, dy = 0 - cy;
  const double d = std::hypot(dx, dy);
  const double alpha = std::atan2(dy, dx);  // direction corner -> S (negative)
  const double beta = std::acos(r / d);
  const double arc = std::numbers::pi + alpha - beta;
  return 2 * (std::sqrt(d * d - r * r) + r * arc) + 2 * h;
}
}  // namespace

TEST_CASE("path around one square equals the analytic length (square disc cover: exact)", "[paths]") {
  // With 4 sides the circumscribing polygon is the axis-aligned square of
  // half-size r, so the grown obstacle is the square of half-size h + r.
  const double h = 170, r = 30, c = h + r;
  Scene s = square_room(h, 4);
  SceneProblem p(s);
  crp::ObjectSet none(1);
  std::vector<Point> path;
  double d = p.distance(none, s.exits[0].mid(), s.exits[1].mid(), &path);
  double expect = 2 * std::hypot(c, 500 - c) + 2 * c;
  CHECK(d == Approx(expect).epsilon(1e-9));
  REQUIRE(path.size() == 4);  // exit, two corners, exit
  CHECK(std::abs(path[1].x - 500) == Approx(c));
  // With the box removed the path is the straight line.
  crp::ObjectSet all(1);
  all.add(0);
  CHECK(p.distance(all, s.exits[0].mid(), s.exits[1].mid()) == Approx(1000));
}

TEST_CASE("path around one square with a 16-gon disc cover is within its stated bounds", "[paths]") {
  // Conservative growth: disc(r) <= 16-gon <= disc(r / cos(pi/16)), so the
  // path lies between the two analytic disc paths (a 2% band on the radius).
  const double h = 170, r = 30;
  Scene s = square_room(h, 16);
  SceneProblem p(s);
  crp::ObjectSet none(1);
  double d = p.distance(none, s.exits[0].mid(), s.exits[1].mid());
  double lo = disc_path(h, r), hi = disc_path(h, r / std::cos(std::numbers::pi / 16));
  CHECK(d >= lo - 1e-9);
  CHECK(d <= hi + 1e-9);
  CHECK(hi - lo < 0.01 * lo);
}

TEST_CASE("points in collision or walled off have no path", "[paths]") {
  Scene s = square_room(170, 8);
  SceneProblem p(s);
  crp::ObjectSet none(1);
  CHECK(std::isinf(p.distance(none, {500, 500}, s.exits[1].mid())));  // inside the box
  CHECK(std::isinf(p.distance(none, {10, 10}, s.exits[1].mid())));    // too close to the walls
  CHECK(p.distance(none, {100, 100}, {100, 900}) == Approx(800));
}
