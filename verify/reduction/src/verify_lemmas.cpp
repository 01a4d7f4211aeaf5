// The lemmas of the geometric reduction (docs/reduction.md, "The geometric
// theorem, as lemmas"; paper Section 4.4, Theorem 1 and Corollary 1 carried
// into the scene), each checked on every scene by `crp verify reduction
// --geometric`, each able to fail (tests/verify/verify_lemmas_test.cpp breaks
// the layout and watches the lemma that must catch it):
//   travel     the scene's exit travel is at least the reading's, every pair;
//   positions  every base pose over the continuum of a long handle is at
//              least the reading's distance from the exits (Euclidean);
//   cap-access while the cap stands, no object but the cap can be removed
//              through a side exit (monotonicity: checked at the largest
//              such state, exactly over the reach circle by the oracle);
//   handles    dominance over every state, with no search: per handle and
//              exit pair, what a removal through it needs and a straight-
//              line floor of its cost, against the reading's cheapest way;
//   dominance  the same on the oracle's own costs, zero slack, at every
//              state sampled (the plans' states and seeded walks of both sides);
//   margin     the floating-point tolerance stays far below the gap.
#include <crp/verify_geometric.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <sstream>
#include <tuple>

namespace crp::verify {
namespace {

using nlohmann::json;
using reduction::Role;

std::string num(double x) {
  std::ostringstream os;
  os.precision(12);
  os << x;
  return os.str();
}

struct Box {
  double x0, y0, x1, y1;
};
double dist_to_box(double x, double y, const Box& b) {
  const double dx = std::max({b.x0 - x, 0.0, x - b.x1}), dy = std::max({b.y0 - y, 0.0, y - b.y1});
  return std::hypot(dx, dy);
}

struct ExitMid {
  std::string name;
  double x, y;
};
std::vector<ExitMid> exit_mids(const json& scene) {
  std::vector<ExitMid> out;
  for (const json& e : scene["exits"])
    out.push_back({e["name"].get<std::string>(), (e["from"][0].get<double>() + e["to"][0].get<double>()) / 2,
                   (e["from"][1].get<double>() + e["to"][1].get<double>()) / 2});
  return out;
}

LemmaResult travel_lemma(const geo::SceneProblem& sp, const AbstractProblem& ap) {
  LemmaResult L{"travel", true, ""};
  double least = kInf;
  for (int a = 0; a < sp.num_exits(); ++a)
    for (int b = 0; b < sp.num_exits(); ++b) {
      if (a == b) continue;
      const double d = sp.travel(a, b) - ap.travel(a, b);
      least = std::min(least, d);
      if (d < 0 && L.ok) {
        L.ok = false;
        L.detail = "travel " + sp.exit_name(a) + "-" + sp.exit_name(b) + " is " + num(sp.travel(a, b)) +
                   " in the scene, below the reading's " + num(ap.travel(a, b));
      }
    }
  if (L.ok) L.detail = "every exit pair; least excess " + num(least);
  return L;
}

// The reading's distance that a handle of object k stands for (0: a local
// handle), and from which exits it is measured.
struct Nominal {
  double dist = 0;
  std::vector<int> from;  // exit indices
};
Nominal nominal(const reduction::Reduced& r, int k, const Box& h, const std::string& base, double w1, double W, int exits) {
  const Role ro = r.pieces[k].role;
  const double u = std::max(std::fabs(h.x0), std::fabs(h.x1));
  if (ro == Role::cap && base != "below") {  // the outer handle: W from the side exits
    Nominal nm{W, {}};
    for (int e = 1; e < exits; ++e) nm.from.push_back(e);
    return nm;
  }
  if ((ro == Role::green || ro == Role::orange) && u >= w1 / 2 && u < W / 2) return {w1, {0}};
  if ((ro == Role::clause || ro == Role::lime || ro == Role::yellow) && u >= W / 2) return {W, {0}};
  return {0, {}};
}

// Every base pose of a handle lies within `reach` of its box; the exits'
// midpoints must be at least the reading's distance + reach away from it.
LemmaResult positions_lemma(const geo::SceneProblem& sp, const reduction::Reduced& r, const json& scene, double w1,
                            double W) {
  LemmaResult L{"positions", true, ""};
  const double R = scene["gripper"]["reach"].get<double>();
  const auto mids = exit_mids(scene);
  int checked = 0;
  double least = kInf;
  for (const json& h : scene["meta"]["handles"]) {
    const int k = object_index(r.instance, h["object"].get<std::string>());
    if (k < 0) continue;
    const Box b{h["x"][0].get<double>(), h["y"][0].get<double>(), h["x"][1].get<double>(), h["y"][1].get<double>()};
    const Nominal nm = nominal(r, k, b, h.value("base", std::string()), w1, W, sp.num_exits());
    for (int e : nm.from) {
      ++checked;
      const double d = dist_to_box(mids[e].x, mids[e].y, b) - R - nm.dist;
      least = std::min(least, d);
      if (d < 0 && L.ok) {
        L.ok = false;
        L.detail = "a base pose of " + h["object"].get<std::string>() + "'s handle at x [" + num(b.x0) + ", " + num(b.x1) +
                   "] may stand " + num(-d) + " closer to " + mids[e].name + " than the reading's " + num(nm.dist);
      }
    }
  }
  if (L.ok) L.detail = std::to_string(checked) + " (handle, exit) pairs; least excess " + num(least);
  return L;
}

LemmaResult cap_access_lemma(const geo::SceneProblem& sp, const reduction::Reduced& r) {
  LemmaResult L{"cap-access", true, ""};
  const int n = sp.num_objects();
  int checked = 0;
  for (int k = 0; k < n && L.ok; ++k) {
    if (k == r.cap) continue;
    ObjectSet R(n);
    for (int j = 0; j < n; ++j)
      if (j != k && j != r.cap) R.add(j);
    std::vector<Move> mv;
    sp.available(R, mv);
    ++checked;
    for (const Move& m : mv)
      if (m.object == k && (m.enter != 0 || m.leave != 0)) {
        L.ok = false;
        L.detail = sp.object_name(k) + " can be removed (" + sp.exit_name(m.enter) + ", " + sp.exit_name(m.leave) +
                   ") at cost " + num(m.cost) + " while the cap stands (every other object gone)";
        break;
      }
  }
  if (L.ok) L.detail = std::to_string(checked) + " objects: only M while the cap stands";
  return L;
}

// The handle of meta.handles that holds point c, or -1.
int handle_of(const std::vector<Box>& hb, double x, double y) {
  for (std::size_t i = 0; i < hb.size(); ++i)
    if (x >= hb[i].x0 - 1e-6 && x <= hb[i].x1 + 1e-6 && y >= hb[i].y0 - 1e-3 && y <= hb[i].y1 + 1e-3) return static_cast<int>(i);
  return -1;
}

// Lemma "handles" (docs/reduction.md): dominance over every state, with no
// search. A removal of k through handle h from exit a to exit b needs every
// object that blocks all of h's base-pose candidates (E_h: fingers, objects
// on top, the base disc) gone, and the cap gone when a or b is a side exit
// (lemma cap-access); it costs at least the straight-line floor
// max(0, |a h| - reach) + max(0, |h b| - reach) (every base pose lies within
// reach of a grasp centre on h). The reading must offer, with those objects
// gone, a way of the same trip no dearer than that floor.
LemmaResult handles_lemma(const geo::SceneProblem& sp, const reduction::Reduced& r, const AbstractProblem& ap,
                          const json& scene) {
  LemmaResult L{"handles", true, ""};
  const double R = scene["gripper"]["reach"].get<double>();
  const auto mids = exit_mids(scene);
  const int n = sp.num_objects(), E = sp.num_exits();
  std::vector<Box> hb;
  std::vector<int> howner;
  for (const json& h : scene["meta"]["handles"]) {
    hb.push_back({h["x"][0].get<double>(), h["y"][0].get<double>(), h["x"][1].get<double>(), h["y"][1].get<double>()});
    howner.push_back(object_index(r.instance, h["object"].get<std::string>()));
  }
  int checked = 0, stray = 0;
  double least = kInf;
  for (int k = 0; k < n && L.ok; ++k) {
    // E_h: the objects every candidate on h waits for.
    std::map<int, std::vector<int>> need;
    for (const auto& bc : sp.base_candidates(k)) {
      const geo::Grasp& g = sp.grasps(k)[bc.grasp];
      const int h = handle_of(hb, g.centre.x, g.centre.y);
      if (h < 0 || howner[h] != k) {
        ++stray;
        continue;
      }
      auto [it, fresh] = need.emplace(h, bc.blockers);
      if (!fresh) {
        std::vector<int> both;
        std::set_intersection(it->second.begin(), it->second.end(), bc.blockers.begin(), bc.blockers.end(),
                              std::back_inserter(both));
        it->second = both;
      }
    }
    for (const auto& [h, eh] : need)
      for (int a = 0; a < E && L.ok; ++a)
        for (int b = 0; b < E && L.ok; ++b) {
          std::vector<int> req = eh;
          if (k != r.cap && (a != 0 || b != 0)) req.push_back(r.cap);
          std::sort(req.begin(), req.end());
          const double floor = std::max(0.0, dist_to_box(mids[a].x, mids[a].y, hb[h]) - R) +
                               std::max(0.0, dist_to_box(mids[b].x, mids[b].y, hb[h]) - R);
          double way = kInf;
          for (const Option& o : r.instance.objects[k].options)
            if (std::all_of(o.requires_.begin(), o.requires_.end(),
                            [&](int j) { return std::binary_search(req.begin(), req.end(), j); }))
              way = std::min(way, ap.travel(a, o.enter) + o.cost + ap.travel(o.leave, b));
          ++checked;
          least = std::min(least, floor - way);
          if (floor < way - 1e-9 * std::max(1.0, way)) {
            L.ok = false;
            std::string rq;
            for (int j : req) rq += (rq.empty() ? "" : ", ") + sp.object_name(j);
            L.detail = sp.object_name(k) + " through its handle at x [" + num(hb[h].x0) + ", " + num(hb[h].x1) + "] (" +
                       sp.exit_name(a) + ", " + sp.exit_name(b) + ") may cost as little as " + num(floor) + " once {" + rq +
                       "} are gone; the reading's cheapest way then is " +
                       (std::isinf(way) ? std::string("none") : num(way));
          }
        }
  }
  if (L.ok && stray > 0) {
    L.ok = false;
    L.detail = std::to_string(stray) + " base-pose candidates grasp off every handle";
  }
  if (L.ok) L.detail = std::to_string(checked) + " (object, handle, enter, leave); least excess " + num(least);
  return L;
}

LemmaResult dominance_lemma(const geo::SceneProblem& sp, const AbstractProblem& ap, const std::vector<ObjectSet>& states,
                            std::uint64_t& moves) {
  LemmaResult L{"dominance", true, ""};
  double least = kInf;
  for (const ObjectSet& R : states) {
    const auto ms = moves_by_trip(sp, R), ma = moves_by_trip(ap, R);
    for (const auto& [key, c] : ms) {
      ++moves;
      const auto [k, a, b] = key;
      double way = kInf;
      for (const auto& [ka, ca] : ma)
        if (std::get<0>(ka) == k) way = std::min(way, ap.travel(a, std::get<1>(ka)) + ca + ap.travel(std::get<2>(ka), b));
      const double d = c - way;
      least = std::min(least, d);
      if (d < -1e-9 * std::max(1.0, way) && L.ok) {
        std::string st;
        for (int j = 0; j < sp.num_objects(); ++j)
          if (R.has(j)) st += (st.empty() ? "" : ", ") + sp.object_name(j);
        L.ok = false;
        L.detail = sp.object_name(k) + " (" + sp.exit_name(a) + ", " + sp.exit_name(b) + ") costs " + num(c) +
                   " in the scene, " + (std::isinf(way) ? std::string("and the reading has no way") : "below the reading's " + num(way)) +
                   ", after {" + st + "}";
      }
    }
  }
  if (L.ok) L.detail = std::to_string(moves) + " moves at " + std::to_string(states.size()) + " states; least excess " + num(least);
  return L;
}

}  // namespace

void add_random_walks(const Problem& p, int walks, std::uint64_t mix, bool every_step, std::vector<ObjectSet>& states) {
  std::mt19937_64 rng(mix);
  const int n = p.num_objects();
  for (int w = 0; w < walks; ++w) {
    ObjectSet R(n);
    const int stop = static_cast<int>(rng() % static_cast<std::uint64_t>(std::max(1, n)));
    for (int t = 0; t < stop; ++t) {
      std::vector<Move> mv;
      p.available(R, mv);
      if (mv.empty()) break;
      R.add(mv[rng() % mv.size()].object);
      if (every_step) states.push_back(R);
    }
    if (!every_step) states.push_back(R);
  }
}

void add_scene_walks(const geo::SceneProblem& sp, int walks, std::uint64_t seed, std::vector<ObjectSet>& states) {
  add_random_walks(sp, walks, seed * 0xD1B54A32D192ED03ull + 29, true, states);
}

std::vector<LemmaResult> check_lemmas(const geo::SceneProblem& sp, const reduction::Reduced& lb,
                                      const reduction::SceneBuild& sb, const std::vector<ObjectSet>& states,
                                      double tolerance) {
  AbstractProblem ap(lb.instance);
  const double w1 = sb.w1, W = sb.w1 + sb.w2;
  std::vector<LemmaResult> out;
  out.push_back(travel_lemma(sp, ap));
  out.push_back(positions_lemma(sp, lb, sb.scene, w1, W));
  out.push_back(cap_access_lemma(sp, lb));
  out.push_back(handles_lemma(sp, lb, ap, sb.scene));
  std::uint64_t moves = 0;
  out.push_back(dominance_lemma(sp, ap, states, moves));
  // margin: every comparison of this check allows `tolerance` x T_geo, and
  // the oracle drops grasp windows narrower than 100 eps (eps = 1e-9 of the
  // room's diagonal, docs/scene.md): both must stay far below what the proof
  // rests on, the gap and the narrowest finger run of a tab (its length less
  // a finger's width).
  LemmaResult m{"margin", true, ""};
  const double tol = tolerance * sb.threshold;
  double x0 = kInf, y0 = kInf, x1 = -kInf, y1 = -kInf;
  for (const json& v : sb.scene["workspace"]) {
    x0 = std::min(x0, v[0].get<double>()), x1 = std::max(x1, v[0].get<double>());
    y0 = std::min(y0, v[1].get<double>()), y1 = std::max(y1, v[1].get<double>());
  }
  const json& dim = sb.scene["meta"]["dimensions"];
  const double run = dim["tab"][0].get<double>() - dim["finger_width"].get<double>();
  const double dropped = 100 * 1e-9 * std::hypot(x1 - x0, y1 - y0);
  m.ok = tol * 100 < sb.unsat_gap && dropped * 2 < run;
  m.detail = "tolerance " + num(tol) + " (" + num(tolerance) + " x T_geo) against unsat_gap " + num(sb.unsat_gap) +
             "; windows dropped below " + num(dropped) + " against a tab's finger run " + num(run) +
             (m.ok ? ": below half the run, and below 1 % of the gap" : ": too close");
  out.push_back(m);
  return out;
}

}  // namespace crp::verify
