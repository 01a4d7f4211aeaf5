// Seeded scene generators for the paper's Section 6.1 settings: S/C
// (scattered or centred), R/A (random or axis-aligned orientation), O/N
// (overlapping or not), all eight combinations, with optional static
// obstacles and Tetris-like pieces, 1-4 exits. Deterministic in the seed:
// a splitmix64 stream and our own uniform/normal draws (no std distributions,
// whose output differs between standard libraries). Only feasible scenes are
// returned; neighbourhood sub-scenes reject infeasible draws or candidates
// early, within counted budgets (docs/scene.md, "crp scene gen").
#include "plane.hpp"

#include <crp/geometry.hpp>

#include <algorithm>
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

// Draw budgets of generate_scene: whole draws (the generator's first 200
// draws were always whole ones) and the sub-scene objects their
// neighbourhood checks may spend; then draws that drop failing candidates,
// each with a full oracle build.
constexpr int kWholeDraws = 200;
constexpr long kWholeBudget = 1000;
constexpr int kWholeObjects = 40;  // larger scenes start with dropping draws
constexpr int kMaxDraws = 3;
// The bad-case cell's blocker length (badcase_scene).
constexpr double kBadcaseBlocker = 300;

void check_spec(const SceneGenSpec& sp) {
  const std::string& st = sp.setting;
  if (sp.exit_placement != "first-top" && sp.exit_placement != "random")
    throw UsageError("exit placement '" + sp.exit_placement + "' must be first-top or random");
  if (st == "badcase") {
    if (sp.repeat < 1 || sp.repeat > 12) throw UsageError("repeat must be in [1, 12]");
    return;
  }
  if (sp.repeat != 1) throw UsageError("repeat is for setting badcase only");
  if (st.size() != 3 || (st[0] != 'S' && st[0] != 'C') || (st[1] != 'R' && st[1] != 'A') ||
      (st[2] != 'O' && st[2] != 'N'))
    throw UsageError("setting '" + st + "' must be three letters: S|C, R|A, O|N (e.g. SRN)");
  if (sp.objects < 1 || sp.objects > 100) throw UsageError("objects must be in [1, 100]");
  if (sp.exits < 1 || sp.exits > 4) throw UsageError("exits must be in [1, 4]");
  if (sp.obstacles < 0 || sp.obstacles > 20) throw UsageError("obstacles must be in [0, 20]");
  if (!(sp.pieces >= 0 && sp.pieces <= 1)) throw UsageError("pieces must be a fraction in [0, 1]");
  if (sp.size != 0 && !(sp.size >= 500 && sp.size <= 20000)) throw UsageError("size must be 0 (auto) or in [500, 20000]");
}

// By the paper's Proposition 1 one greedy pass decides feasibility: moves
// only appear as objects go, so removing every removable object at once, round
// after round, reaches the same set as removing them one by one.
bool feasible(const Scene& s) {
  SceneProblem p(s, OracleOptions{.projection_memo = false});
  ObjectSet R(p.num_objects());
  std::vector<Move> mv;
  for (bool grew = true; grew;) {
    mv.clear();
    p.available(R, mv);
    grew = false;
    for (const Move& m : mv)
      if (!R.has(m.object)) R.add(m.object), grew = true;
  }
  return R.count() == p.num_objects();
}

// One draw of a scene document; the stages draw from the shared stream in
// a fixed order (exits, obstacles, objects), so a seed fixes the scene.
class Draw {
 public:
  static constexpr double kRadius = 30, kExitWidth = 120;
  // Interaction range of two objects: twice the reach plus finger depth plus
  // the robot's diameter (48 + 14 + 60), rounded up.
  static constexpr double kNear = 250;
  static constexpr std::size_t kNeighbours = 10;
  // Budgets (docs/scene.md, generator): geometric candidates per object, and
  // candidates rejected by the neighbourhood check per object and per draw.
  static constexpr int kTries = 20000, kLocalRejects = 50;
  int draw_rejects() const { return 2 * sp_.objects + 20; }

  // `whole_budget` set: a whole-draw (compatibility) draw that spends that
  // budget of sub-scene objects on neighbourhood checks (see generate_scene).
  Draw(const SceneGenSpec& sp, double L, Rng& rng, SceneGenStats& stats, long* whole_budget)
      : sp_(sp), L_(L), rng_(rng), stats_(stats), whole_budget_(whole_budget) {}

  // A whole-draw draw one of whose neighbourhoods has no removal order.
  bool doomed() const { return doomed_; }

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
    header_ = j;
    j["objects"] = objects();
    j["meta"] = {{"generator",
                  {{"setting", st}, {"objects", sp_.objects}, {"exits", sp_.exits}, {"obstacles", sp_.obstacles},
                   {"pieces", sp_.pieces}, {"size", L_}, {"seed", sp_.seed}, {"attempt", attempt}}}};
    if (sp_.exit_placement != "first-top") j["meta"]["generator"]["exit_placement"] = sp_.exit_placement;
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
  // the others at random places along the boundary, apart from each other;
  // with placement "random" the first one too (paper Section 6.2: "three
  // exits selected randomly along the boundary").
  json exits() {
    json out = json::array();
    for (int e = 0; e < sp_.exits; ++e) {
      int edge = 2;
      double t = L_ / 2;
      const bool draw = e > 0 || sp_.exit_placement == "random";
      for (int tries = 0; draw; ++tries) {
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

  // The objects nearest to `p` (at most kNeighbours, bounding boxes within
  // kNear): those that can block its grasps, base poses and nearby paths, or
  // be blocked by it. Ties go to the earlier object (deterministic).
  std::vector<int> neighbours(const Polygon& p) const {
    const Box b = box_of(p);
    std::vector<std::pair<double, int>> near;
    for (std::size_t q = 0; q < shapes_.size(); ++q) {
      const Box& o = boxes_[q];
      const double gap = std::max({0.0, o.x0 - b.x1, b.x0 - o.x1, o.y0 - b.y1, b.y0 - o.y1});
      if (gap <= kNear) near.emplace_back(gap, static_cast<int>(q));
    }
    std::sort(near.begin(), near.end());
    if (near.size() > kNeighbours) near.resize(kNeighbours);
    std::vector<int> out;
    for (const auto& [gap, q] : near) out.push_back(q);
    return out;
  }

  // Does the candidate `o` (shape `p`) leave its neighbourhood removable?
  // The neighbourhood is a sub-scene of every scene this draw can become, so
  // if it has no removal order neither has the whole (docs/scene.md).
  bool locally_feasible(const Polygon& p, const json& o, const json& placed) {
    if (doomed_ || (whole_budget_ && *whole_budget_ <= 0)) return true;  // no more checks in this draw
    json sub = header_;
    sub["objects"] = json::array();
    for (int q : neighbours(p)) sub["objects"].push_back(placed[q]);
    sub["objects"].push_back(o);
    if (whole_budget_) *whole_budget_ -= static_cast<long>(sub["objects"].size());
    ++stats_.local_checks;
    if (feasible(parse_scene(sub, "generated scene"))) return true;
    ++stats_.local_rejections;
    return false;
  }

  // The geometric tests of a candidate: inside the margin, away from the
  // exits and obstacles, and (setting N) apart from the objects; `level`
  // is one above the highest object it overlaps (setting O).
  bool fits(const Polygon& p, int& level) const {
    if (!inside_margin(p) || near_exit(p, 2 * kExitWidth)) return false;
    for (const auto& o : obstacles_)
      if (interiors_overlap(o, p, 1e-6)) return false;
    level = 0;
    for (std::size_t q = 0; q < shapes_.size(); ++q)
      if (interiors_overlap(shapes_[q], p, 1e-6)) {
        if (sp_.setting[2] != 'O') return false;
        level = std::max(level, levels_[q] + 1);
      }
    return true;
  }

  [[noreturn]] void too_full(int i, const std::string& why) const {
    throw UsageError("could not place object " + std::to_string(i + 1) + " of " + std::to_string(sp_.objects) +
                     " in setting " + sp_.setting + " (room side " + fmt_side() + "): " + why +
                     "; use a larger --size or fewer --objects");
  }
  std::string fmt_side() const { return std::to_string(static_cast<long>(std::lround(L_))); }

  json objects() {
    json out = json::array();
    for (int i = 0; i < sp_.objects; ++i) {
      int local = 0;
      for (int tries = 0;; ++tries) {
        if (tries > kTries) too_full(i, "no free place in " + std::to_string(kTries) + " candidates");
        ++stats_.candidates;
        Point c;
        json src;
        Polygon p = candidate(c, src);
        int level = 0;
        if (!fits(p, level)) continue;
        json o = {{"name", "o" + std::to_string(i + 1)}};
        o[src.contains("kind") ? "piece" : "rectangle"] = src;
        if (level) o["level"] = level;
        if (!locally_feasible(p, o, out)) {
          if (whole_budget_) {
            doomed_ = true;  // a whole draw goes on as it always did: the candidate stays
          } else {
            if (++local > kLocalRejects || rejects_ + local > draw_rejects())
              too_full(i, std::to_string(local) + " candidates for it (" + std::to_string(rejects_ + local) +
                              " in this draw) left their neighbourhood without a removal order");
            continue;
          }
        }
        rejects_ += local;
        shapes_.push_back(p);
        boxes_.push_back(box_of(p));
        levels_.push_back(level);
        centres_.push_back(c);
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
  SceneGenStats& stats_;
  long* whole_budget_;
  bool doomed_ = false;
  int rejects_ = 0;  // neighbourhood rejections of this draw's placed objects
  json header_;  // the document without objects (for the neighbourhood sub-scenes)
  std::vector<Polygon> obstacles_, shapes_;
  std::vector<Box> boxes_;
  std::vector<int> levels_;
  std::vector<Point> centres_;
};

// The bad-case family of paper Section 6.1 ("a family of bad cases by
// stacking the same pattern over and over"), in real geometry: `repeat`
// copies of one cell side by side along the bottom wall, one exit per cell
// (docs/scene.md, "badcase"). A cell is the Fig. 8 idea with the numbers
// chosen so that greedy's mistake is as dear as this pattern allows: a long
// bar above the exit can be grasped only at a narrow window at its far end
// (cheap-looking) or right above the exit, where a short upright blocker
// covers the upper finger; the blocker can be grasped only at its top end,
// reached round the bar's near end. Static strips pin every other grasp.
// Greedy takes the bar at its far end (the cheapest first move), then the
// blocker; the optimum takes the blocker, then the bar above the exit.
Scene badcase_scene(const SceneGenSpec& sp) {
  constexpr double kCell = 700, kHeight = 600;
  constexpr double kBar0 = 40, kBar1 = 560;   // the bar's far and near ends (x in the cell)
  constexpr double kBlockTop = 167 + kBadcaseBlocker;
  auto rect = [](double x0, double y0, double x1, double y1) {
    return json::array({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
  };
  const double W = kCell * sp.repeat;
  json j;
  j["format"] = "crp-scene";
  j["version"] = 1;
  j["name"] = "badcase-k" + std::to_string(sp.repeat);
  j["workspace"] = rect(0, 0, W, kHeight);
  j["robot"] = {{"radius", 30}};
  j["gripper"] = {{"max_opening", 40}, {"finger", {{"width", 26}, {"depth", 14}}}, {"reach", 100}};
  // 1 unit = 1 cm (the robot's radius 30 is about a youBot's half width);
  // 0.5 m/s and 15 s per object for grasping and releasing (docs/scene.md).
  j["timing"] = {{"speed", 50}, {"grasp_s", 10}, {"release_s", 5}};
  json exits = json::array(), obstacles = json::array(), objects = json::array();
  for (int c = 0; c < sp.repeat; ++c) {
    const double X = kCell * c;
    const std::string id = std::to_string(c + 1);
    exits.push_back({{"name", "e" + id}, {"from", {X + 400, 0}}, {"to", {X + 600, 0}}});
    auto strip = [&](const std::string& name, double x0, double y0, double x1, double y1) {
      obstacles.push_back({{"name", name + id}, {"polygon", rect(X + x0, y0, X + x1, y1)}});
    };
    strip("above-far", kBar0 + 20, 167, 484, 177);
    strip("above-near", 516, 167, kBar1, 177);
    strip("below-far", kBar0 + 20, 123, 485, 133);
    strip("below-near", 515, 123, kBar1, 133);
    strip("blocker-left", 473, 181, 483, kBlockTop - 27);
    strip("blocker-right", 517, 181, 527, kBlockTop - 27);
    objects.push_back({{"name", "bar" + id}, {"polygon", rect(X + kBar0, 135, X + kBar1, 165)}});
    objects.push_back({{"name", "blocker" + id}, {"polygon", rect(X + 485, 167, X + 515, kBlockTop)}});
  }
  j["exits"] = exits;
  j["start"] = "e1";
  j["obstacles"] = obstacles;
  j["objects"] = objects;
  j["meta"] = {{"generator", {{"setting", "badcase"}, {"repeat", sp.repeat}, {"objects", 2 * sp.repeat},
                              {"exits", sp.repeat}, {"seed", sp.seed}}}};
  return parse_scene(j, "generated scene");
}

}  // namespace

Scene generate_scene(const SceneGenSpec& sp, SceneGenStats* stats) {
  check_spec(sp);
  if (sp.setting == "badcase") {
    if (stats) *stats = SceneGenStats{};
    return badcase_scene(sp);
  }
  SceneGenStats local;
  SceneGenStats& st = stats ? *stats : local;
  st = SceneGenStats{};
  // Default room: about 200 x sqrt(N) on a side (at least 800), dense enough
  // that objects block each other as in the paper's Fig. 10.
  const double L = sp.size > 0 ? sp.size : std::max(800.0, std::round(2.5 * std::sqrt(sp.objects)) * 100.0);
  Rng rng{sp.seed};
  // Whole draws first, as the generator always drew: a draw is kept only if
  // the whole scene is feasible. A neighbourhood without a removal order
  // dooms the draw early (exact: the whole cannot be feasible either), so it
  // costs no oracle build, and the rest of it is still drawn, keeping the
  // stream where whole draws put it. Until a budget of kWholeBudget
  // sub-scene objects is spent, seeds give the scenes they always gave
  // (for up to kWholeObjects objects; beyond, a whole draw that fails is
  // dear, and the first draw is kept whenever it always was).
  // Then draws drop a failing candidate instead (another is drawn in its
  // place), which leaves only longer-range blocking to the whole-scene test.
  long whole_budget = sp.objects <= kWholeObjects ? kWholeBudget : 0;
  int later = 0;
  for (int attempt = 0;; ++attempt) {
    const bool whole = whole_budget > 0 && attempt < kWholeDraws;
    Draw draw(sp, L, rng, st, whole ? &whole_budget : nullptr);
    ++st.draws;
    json doc = draw.document(attempt);
    if (draw.doomed()) continue;
    Scene s = parse_scene(doc, "generated scene");
    ++st.full_checks;
    if (feasible(s)) return s;
    if (!whole && ++later >= kMaxDraws)
      throw UsageError("no feasible scene in " + std::to_string(attempt + 1) + " draws for setting " + sp.setting +
                       " with " + std::to_string(sp.objects) + " objects; use a larger --size");
  }
}

}  // namespace crp::geo
