// Seeded scene generators for the paper's Section 6.1 settings: S/C
// (scattered or centred), R/A (random or axis-aligned orientation), O/N
// (overlapping or not), all eight combinations, with optional static
// obstacles and Tetris-like pieces, 1-4 exits. Deterministic in the seed:
// a splitmix64 stream and our own uniform/normal draws (no std distributions,
// whose output differs between standard libraries).
#include "plane.hpp"

#include <crp/geometry.hpp>

#include <cmath>
#include <numbers>

namespace crp::geo {

using namespace pl;
using nlohmann::json;

namespace {

struct Rng {
  std::uint64_t x;
  std::uint64_t next() {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  int below(int n) { return static_cast<int>(uniform() * n); }
  double normal() {
    double u = uniform(), v = uniform();
    if (u < 1e-300) u = 1e-300;
    return std::sqrt(-2 * std::log(u)) * std::cos(2 * std::numbers::pi * v);
  }
};

}  // namespace

Scene generate_scene(const SceneGenSpec& sp) {
  const std::string& st = sp.setting;
  if (st.size() != 3 || (st[0] != 'S' && st[0] != 'C') || (st[1] != 'R' && st[1] != 'A') ||
      (st[2] != 'O' && st[2] != 'N'))
    throw UsageError("setting '" + st + "' must be three letters: S|C, R|A, O|N (e.g. SRN)");
  if (sp.objects < 1 || sp.objects > 100) throw UsageError("objects must be in [1, 100]");
  if (sp.exits < 1 || sp.exits > 4) throw UsageError("exits must be in [1, 4]");
  if (sp.obstacles < 0 || sp.obstacles > 20) throw UsageError("obstacles must be in [0, 20]");
  if (!(sp.pieces >= 0 && sp.pieces <= 1)) throw UsageError("pieces must be a fraction in [0, 1]");
  if (sp.size != 0 && !(sp.size >= 500 && sp.size <= 20000)) throw UsageError("size must be 0 (auto) or in [500, 20000]");
  const bool centred = st[0] == 'C', axis = st[1] == 'A', overlap = st[2] == 'O';
  // Default room: about 200 x sqrt(N) on a side (at least 800), dense enough
  // that objects block each other as in the paper's Fig. 10.
  const double L = sp.size > 0 ? sp.size : std::max(800.0, std::round(2.5 * std::sqrt(sp.objects)) * 100.0);
  Rng rng{sp.seed};

  const double radius = 30, exit_w = 120;
  // Draws until the scene is feasible. By the paper's Proposition 1 one
  // greedy pass (remove anything removable, repeat) decides feasibility.
  for (int attempt = 0;; ++attempt) {
  json j;
  j["format"] = "crp-scene";
  j["version"] = 1;
  j["name"] = st + "-" + std::to_string(sp.objects) + "-k" + std::to_string(sp.exits) + "-s" + std::to_string(sp.seed);
  j["workspace"] = {{0, 0}, {L, 0}, {L, L}, {0, L}};
  j["robot"] = {{"radius", radius}};
  j["gripper"] = {{"max_opening", 40}, {"finger", {{"width", 26}, {"depth", 14}}}, {"reach", 48}};

  // Exits: the first at the midpoint of the top side (the authors' default),
  // the others at random places along the boundary, apart from each other.
  std::vector<Point> mids;
  json exits = json::array();
  auto edge_point = [&](int edge, double t) -> Point {
    switch (edge) {
      case 0: return {t, 0};
      case 1: return {L, t};
      case 2: return {L - t, L};
      default: return {0, L - t};
    }
  };
  for (int e = 0; e < sp.exits; ++e) {
    int edge = 2;
    double t = L / 2;
    for (int tries = 0; e > 0; ++tries) {
      edge = rng.below(4);
      t = rng.uniform(exit_w, L - exit_w);
      bool ok = true;
      for (auto m : mids) ok = ok && dist(m, edge_point(edge, t)) > 3 * exit_w;
      if (ok || tries > 1000) break;
    }
    Point a = edge_point(edge, t - exit_w / 2), b = edge_point(edge, t + exit_w / 2);
    mids.push_back(edge_point(edge, t));
    exits.push_back({{"name", "e" + std::to_string(e + 1)}, {"from", {a.x, a.y}}, {"to", {b.x, b.y}}});
  }
  j["exits"] = exits;
  j["start"] = "e1";

  auto near_exit = [&](const Polygon& p, double d) {
    for (auto m : mids)
      for (auto q : p)
        if (dist(m, q) < d) return true;
    return false;
  };
  const double margin = 2.5 * radius;
  auto inside_margin = [&](const Polygon& p) {
    for (auto q : p)
      if (q.x < margin || q.y < margin || q.x > L - margin || q.y > L - margin) return false;
    return true;
  };

  std::vector<Polygon> obstacles;
  json obs = json::array();
  for (int i = 0; i < sp.obstacles; ++i) {
    for (int tries = 0;; ++tries) {
      if (tries > 10000) throw UsageError("could not place " + std::to_string(sp.obstacles) + " obstacles; use a larger --size");
      double w = rng.uniform(80, 250), h = rng.uniform(80, 250);
      Point c{rng.uniform(0, L), rng.uniform(0, L)};
      Polygon p = rectangle(c, w, h, 0);
      if (!inside_margin(p) || near_exit(p, 4 * exit_w)) continue;
      bool ok = true;
      for (const auto& o : obstacles) ok = ok && !interiors_overlap(o, p, 0);
      if (!ok) continue;
      obstacles.push_back(p);
      json poly = json::array();
      for (auto q : p) poly.push_back({q.x, q.y});
      obs.push_back({{"name", "obstacle" + std::to_string(i + 1)}, {"polygon", poly}});
      break;
    }
  }
  if (!obs.empty()) j["obstacles"] = obs;

  static const char* kinds[] = {"I", "O", "T", "S", "Z", "L", "J"};
  std::vector<Polygon> shapes;
  std::vector<int> levels;
  std::vector<Point> centres;
  json objs = json::array();
  for (int i = 0; i < sp.objects; ++i) {
    for (int tries = 0;; ++tries) {
      if (tries > 20000)
        throw UsageError("could not place " + std::to_string(sp.objects) + " objects in setting " + st + "; use a larger --size");
      Point c;
      if (overlap && !centres.empty() && rng.uniform() < 0.35) {
        Point o = centres[rng.below(static_cast<int>(centres.size()))];
        c = {o.x + rng.uniform(-80, 80), o.y + rng.uniform(-80, 80)};
      } else if (centred) {
        c = {L / 2 + rng.normal() * L / 7, L / 2 + rng.normal() * L / 7};
      } else {
        c = {rng.uniform(0, L), rng.uniform(0, L)};
      }
      double ang = axis ? 90.0 * rng.below(2) : std::round(rng.uniform(0, 180) * 100) / 100;
      json src;
      Polygon p;
      c = {std::round(c.x * 100) / 100, std::round(c.y * 100) / 100};
      if (rng.uniform() < sp.pieces) {
        const char* kind = kinds[rng.below(7)];
        p = tetris_piece(kind, c, 30, ang);
        src = {{"kind", kind}, {"cell", 30}, {"center", {c.x, c.y}}, {"angle", ang}};
      } else {
        double len = std::round(rng.uniform(100, 190));
        p = rectangle(c, len, 30, ang);
        src = {{"center", {c.x, c.y}}, {"size", {len, 30}}, {"angle", ang}};
      }
      if (!inside_margin(p) || near_exit(p, 2 * exit_w)) continue;
      bool ok = true;
      for (const auto& o : obstacles) ok = ok && !interiors_overlap(o, p, 1e-6);
      int level = 0;
      for (std::size_t q = 0; q < shapes.size() && ok; ++q)
        if (interiors_overlap(shapes[q], p, 1e-6)) {
          if (!overlap) ok = false;
          level = std::max(level, levels[q] + 1);
        }
      if (!ok) continue;
      shapes.push_back(p);
      levels.push_back(level);
      centres.push_back(c);
      json o = {{"name", "o" + std::to_string(i + 1)}};
      o[src.contains("kind") ? "piece" : "rectangle"] = src;
      if (level) o["level"] = level;
      objs.push_back(o);
      break;
    }
  }
  j["objects"] = objs;
  j["meta"] = {{"generator",
                {{"setting", st}, {"objects", sp.objects}, {"exits", sp.exits}, {"obstacles", sp.obstacles},
                 {"pieces", sp.pieces}, {"size", L}, {"seed", sp.seed}, {"attempt", attempt}}}};
  Scene s = parse_scene(j, "generated scene");
  SceneProblem p(s);
  ObjectSet R(p.num_objects());
  std::vector<Move> mv;
  for (;;) {
    mv.clear();
    p.available(R, mv);
    if (mv.empty()) break;
    R.add(mv.front().object);
  }
  if (R.count() == p.num_objects()) return s;
  if (attempt >= 200) throw UsageError("no feasible scene in 200 draws for setting " + st + "; use a larger --size");
  }
}

}  // namespace crp::geo
