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

void check_spec(const SceneGenSpec& sp) {
  const std::string& st = sp.setting;
  if (st.size() != 3 || (st[0] != 'S' && st[0] != 'C') || (st[1] != 'R' && st[1] != 'A') ||
      (st[2] != 'O' && st[2] != 'N'))
    throw UsageError("setting '" + st + "' must be three letters: S|C, R|A, O|N (e.g. SRN)");
  if (sp.objects < 1 || sp.objects > 100) throw UsageError("objects must be in [1, 100]");
  if (sp.exits < 1 || sp.exits > 4) throw UsageError("exits must be in [1, 4]");
  if (sp.obstacles < 0 || sp.obstacles > 20) throw UsageError("obstacles must be in [0, 20]");
  if (!(sp.pieces >= 0 && sp.pieces <= 1)) throw UsageError("pieces must be a fraction in [0, 1]");
  if (sp.size != 0 && !(sp.size >= 500 && sp.size <= 20000)) throw UsageError("size must be 0 (auto) or in [500, 20000]");
}

// One draw of a scene document; the stages draw from the shared stream in
// a fixed order (exits, obstacles, objects), so a seed fixes the scene.
class Draw {
 public:
  static constexpr double kRadius = 30, kExitWidth = 120;

  Draw(const SceneGenSpec& sp, double L, Rng& rng) : sp_(sp), L_(L), rng_(rng) {}

  json document(int attempt) {
    const std::string& st = sp_.setting;
    json j;
    j["format"] = "crp-scene";
    j["version"] = 1;
    j["name"] = st + "-" + std::to_string(sp_.objects) + "-k" + std::to_string(sp_.exits) + "-s" + std::to_string(sp_.seed);
    j["workspace"] = {{0, 0}, {L_, 0}, {L_, L_}, {0, L_}};
    j["robot"] = {{"radius", kRadius}};
    j["gripper"] = {{"max_opening", 40}, {"finger", {{"width", 26}, {"depth", 14}}}, {"reach", 48}};
    j["exits"] = exits();
    j["start"] = "e1";
    json obs = obstacles();
    if (!obs.empty()) j["obstacles"] = obs;
    j["objects"] = objects();
    j["meta"] = {{"generator",
                  {{"setting", st}, {"objects", sp_.objects}, {"exits", sp_.exits}, {"obstacles", sp_.obstacles},
                   {"pieces", sp_.pieces}, {"size", L_}, {"seed", sp_.seed}, {"attempt", attempt}}}};
    return j;
  }

 private:
  Point edge_point(int edge, double t) const {
    switch (edge) {
      case 0: return {t, 0};
      case 1: return {L_, t};
      case 2: return {L_ - t, L_};
      default: return {0, L_ - t};
    }
  }
  bool near_exit(const Polygon& p, double d) const {
    for (auto m : mids_)
      for (auto q : p)
        if (dist(m, q) < d) return true;
    return false;
  }
  bool inside_margin(const Polygon& p) const {
    const double margin = 2.5 * kRadius;
    for (auto q : p)
      if (q.x < margin || q.y < margin || q.x > L_ - margin || q.y > L_ - margin) return false;
    return true;
  }

  // The first exit at the midpoint of the top side (the authors' default),
  // the others at random places along the boundary, apart from each other.
  json exits() {
    json out = json::array();
    for (int e = 0; e < sp_.exits; ++e) {
      int edge = 2;
      double t = L_ / 2;
      for (int tries = 0; e > 0; ++tries) {
        edge = rng_.below(4);
        t = rng_.uniform(kExitWidth, L_ - kExitWidth);
        bool ok = true;
        for (auto m : mids_) ok = ok && dist(m, edge_point(edge, t)) > 3 * kExitWidth;
        if (ok || tries > 1000) break;
      }
      Point a = edge_point(edge, t - kExitWidth / 2), b = edge_point(edge, t + kExitWidth / 2);
      mids_.push_back(edge_point(edge, t));
      out.push_back({{"name", "e" + std::to_string(e + 1)}, {"from", {a.x, a.y}}, {"to", {b.x, b.y}}});
    }
    return out;
  }

  json obstacles() {
    json out = json::array();
    for (int i = 0; i < sp_.obstacles; ++i) {
      for (int tries = 0;; ++tries) {
        if (tries > 10000) throw UsageError("could not place " + std::to_string(sp_.obstacles) + " obstacles; use a larger --size");
        double w = rng_.uniform(80, 250), h = rng_.uniform(80, 250);
        Point c{rng_.uniform(0, L_), rng_.uniform(0, L_)};
        Polygon p = rectangle(c, w, h, 0);
        if (!inside_margin(p) || near_exit(p, 4 * kExitWidth)) continue;
        bool ok = true;
        for (const auto& o : obstacles_) ok = ok && !interiors_overlap(o, p, 0);
        if (!ok) continue;
        obstacles_.push_back(p);
        json poly = json::array();
        for (auto q : p) poly.push_back({q.x, q.y});
        out.push_back({{"name", "obstacle" + std::to_string(i + 1)}, {"polygon", poly}});
        break;
      }
    }
    return out;
  }

  // A candidate object: its centre (setting S/C, with O clustering near
  // earlier ones), orientation (R/A), and shape (piece or rectangle).
  Polygon candidate(Point& c, json& src) {
    const bool centred = sp_.setting[0] == 'C', axis = sp_.setting[1] == 'A', overlap = sp_.setting[2] == 'O';
    static const char* kinds[] = {"I", "O", "T", "S", "Z", "L", "J"};
    if (overlap && !centres_.empty() && rng_.uniform() < 0.35) {
      Point o = centres_[rng_.below(static_cast<int>(centres_.size()))];
      c = {o.x + rng_.uniform(-80, 80), o.y + rng_.uniform(-80, 80)};
    } else if (centred) {
      c = {L_ / 2 + rng_.normal() * L_ / 7, L_ / 2 + rng_.normal() * L_ / 7};
    } else {
      c = {rng_.uniform(0, L_), rng_.uniform(0, L_)};
    }
    double ang = axis ? 90.0 * rng_.below(2) : std::round(rng_.uniform(0, 180) * 100) / 100;
    c = {std::round(c.x * 100) / 100, std::round(c.y * 100) / 100};
    if (rng_.uniform() < sp_.pieces) {
      const char* kind = kinds[rng_.below(7)];
      src = {{"kind", kind}, {"cell", 30}, {"center", {c.x, c.y}}, {"angle", ang}};
      return tetris_piece(kind, c, 30, ang);
    }
    double len = std::round(rng_.uniform(100, 190));
    src = {{"center", {c.x, c.y}}, {"size", {len, 30}}, {"angle", ang}};
    return rectangle(c, len, 30, ang);
  }

  json objects() {
    const bool overlap = sp_.setting[2] == 'O';
    json out = json::array();
    for (int i = 0; i < sp_.objects; ++i) {
      for (int tries = 0;; ++tries) {
        if (tries > 20000)
          throw UsageError("could not place " + std::to_string(sp_.objects) + " objects in setting " + sp_.setting +
                           "; use a larger --size");
        Point c;
        json src;
        Polygon p = candidate(c, src);
        if (!inside_margin(p) || near_exit(p, 2 * kExitWidth)) continue;
        bool ok = true;
        for (const auto& o : obstacles_) ok = ok && !interiors_overlap(o, p, 1e-6);
        int level = 0;
        for (std::size_t q = 0; q < shapes_.size() && ok; ++q)
          if (interiors_overlap(shapes_[q], p, 1e-6)) {
            if (!overlap) ok = false;
            level = std::max(level, levels_[q] + 1);
          }
        if (!ok) continue;
        shapes_.push_back(p);
        levels_.push_back(level);
        centres_.push_back(c);
        json o = {{"name", "o" + std::to_string(i + 1)}};
        o[src.contains("kind") ? "piece" : "rectangle"] = src;
        if (level) o["level"] = level;
        out.push_back(o);
        break;
      }
    }
    return out;
  }

  const SceneGenSpec& sp_;
  double L_;
  Rng& rng_;
  std::vector<Point> mids_;  // exit midpoints
  std::vector<Polygon> obstacles_, shapes_;
  std::vector<int> levels_;
  std::vector<Point> centres_;
};

// By the paper's Proposition 1 one greedy pass (remove anything removable,
// repeat) decides feasibility.
bool feasible(const Scene& s) {
  SceneProblem p(s, OracleOptions{.projection_memo = false});
  ObjectSet R(p.num_objects());
  std::vector<Move> mv;
  for (;;) {
    mv.clear();
    p.available(R, mv);
    if (mv.empty()) break;
    R.add(mv.front().object);
  }
  return R.count() == p.num_objects();
}

}  // namespace

Scene generate_scene(const SceneGenSpec& sp) {
  check_spec(sp);
  // Default room: about 200 x sqrt(N) on a side (at least 800), dense enough
  // that objects block each other as in the paper's Fig. 10.
  const double L = sp.size > 0 ? sp.size : std::max(800.0, std::round(2.5 * std::sqrt(sp.objects)) * 100.0);
  Rng rng{sp.seed};
  // Draws until the scene is feasible.
  for (int attempt = 0;; ++attempt) {
    Draw draw(sp, L, rng);
    Scene s = parse_scene(draw.document(attempt), "generated scene");
    if (feasible(s)) return s;
    if (attempt >= 200)
      throw UsageError("no feasible scene in 200 draws for setting " + sp.setting + "; use a larger --size");
  }
}

}  // namespace crp::geo
