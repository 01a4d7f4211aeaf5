// Large generated scenes (paper Section 6.1 settings at 100 objects; the
// generator of docs/scene.md, "crp scene gen"): every setting generates
// within a counted budget (draws, candidates, neighbourhood checks reported
// by generate_scene), and the scene is valid by a check of this file's own:
// every object inside the room's margin, objects on one level pairwise
// disjoint, a stacked object lying on one a level below. A room too full for
// the objects is a UsageError within the budget, not a hang. Small scenes
// are whole draws (counted: doomed draws build no oracle).
#include <crp/geometry.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

using namespace crp::geo;

namespace {

// Separating-axis test for convex polygons: do the interiors overlap by more
// than `eps` along every edge normal of both?
bool convex_overlap(const Polygon& a, const Polygon& b, double eps) {
  for (const Polygon* p : {&a, &b}) {
    for (std::size_t i = 0; i < p->size(); ++i) {
      const Point u = (*p)[i], v = (*p)[(i + 1) % p->size()];
      const double nx = -(v.y - u.y), ny = v.x - u.x;
      double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
      for (const Point& q : a) a0 = std::min(a0, nx * q.x + ny * q.y), a1 = std::max(a1, nx * q.x + ny * q.y);
      for (const Point& q : b) b0 = std::min(b0, nx * q.x + ny * q.y), b1 = std::max(b1, nx * q.x + ny * q.y);
      const double len = std::hypot(nx, ny);
      if (std::min(a1, b1) - std::max(a0, b0) <= eps * len) return false;  // a separating axis
    }
  }
  return true;
}

void check_valid(const Scene& s, double side) {
  const double margin = 2.5 * s.robot.radius;
  for (const auto& o : s.objects) {
    INFO(o.name);
    REQUIRE(o.source.contains("rectangle"));  // convex: the test above applies
    for (const Point& q : o.shape) {
      CHECK(q.x >= margin);
      CHECK(q.y >= margin);
      CHECK(q.x <= side - margin);
      CHECK(q.y <= side - margin);
    }
  }
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const auto& a = s.objects[i];
    bool rests = a.level == 0;
    for (std::size_t j = 0; j < s.objects.size(); ++j) {
      if (i == j) continue;
      const auto& b = s.objects[j];
      const bool overlap = convex_overlap(a.shape, b.shape, 1e-3);
      if (a.level == b.level && overlap) FAIL_CHECK(a.name << " overlaps " << b.name << " on level " << a.level);
      rests = rests || (overlap && b.level == a.level - 1);
    }
    CHECK(rests);
  }
}

void generate_and_check(const std::string& setting) {
  INFO(setting);
  SceneGenSpec g;
  g.setting = setting;
  g.objects = 100;
  g.seed = 1;
  SceneGenStats st;
  const Scene s = generate_scene(g, &st);
  REQUIRE(s.objects.size() == 100);
  // The counted budget: the seed-1 scenes take one draw and at most 128
  // neighbourhood checks (26 rejected) and 270 candidates; the caps leave room.
  CHECK(st.draws <= 2);
  CHECK(st.full_checks == st.draws);
  CHECK(s.meta["generator"]["attempt"] == st.draws - 1);
  CHECK(st.candidates <= 600);
  CHECK(st.local_checks <= 300);
  CHECK(st.local_rejections <= 60);
  CHECK(st.local_checks >= 100 * st.draws);  // every placed object was checked
  check_valid(s, s.meta["generator"]["size"].get<double>());
  int stacked = 0;
  for (const auto& o : s.objects) stacked += o.level > 0;
  if (setting[2] == 'O') CHECK(stacked > 0);
  else CHECK(stacked == 0);
}

}  // namespace

TEST_CASE("100-object scenes of the scattered settings within the counted budget", "[generate][large]") {
  for (const char* st : {"SRN", "SRO", "SAN", "SAO"}) generate_and_check(st);
}

TEST_CASE("100-object scenes of the centred settings within the counted budget", "[generate][large]") {
  for (const char* st : {"CRN", "CRO", "CAN", "CAO"}) generate_and_check(st);
}

TEST_CASE("a room too full for the objects is a usage error within the budget", "[generate]") {
  // 100 SRN objects do not fit a 500 room. (SRO with 100 does fit
  // geometrically since the exact grasp windows: its draws are then rejected
  // by the whole-scene test, at the cost of one full check per draw, 3 draws.)
  for (const char* setting : {"SRN"}) {
    INFO(setting);
    SceneGenSpec g;
    g.setting = setting;
    g.objects = 100;
    g.size = 500;
    SceneGenStats st;
    try {
      generate_scene(g, &st);
      FAIL("no error");
    } catch (const crp::UsageError& e) {
      const std::string msg = e.what();
      CHECK(msg.find("could not place object") != std::string::npos);
      CHECK(msg.find("use a larger --size or fewer --objects") != std::string::npos);
    }
    CHECK(st.draws == 1);
    CHECK(st.local_rejections <= 2 * 100 + 20 + 1);  // the per-draw budget
    CHECK(st.candidates <= 100 * 20002L);
  }
}

TEST_CASE("small scenes keep their whole-draw seeds, and doomed draws cost no oracle build", "[generate]") {
  // Small scenes are whole draws: each is either doomed by a neighbourhood
  // check (no oracle build) or tested as a whole scene once, and the kept
  // draw's index is meta.generator.attempt. Some seed must show a doomed draw.
  int doomed = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    SceneGenSpec g;
    g.setting = "SAO";
    g.objects = 20;
    g.seed = seed;
    SceneGenStats st;
    const Scene s = generate_scene(g, &st);
    INFO("seed " << seed);
    CHECK(s.meta["generator"]["attempt"] == st.draws - 1);
    CHECK(st.full_checks + st.local_rejections == st.draws);
    doomed += static_cast<int>(st.local_rejections);
    check_valid(s, s.meta["generator"]["size"].get<double>());
  }
  CHECK(doomed >= 1);
}
