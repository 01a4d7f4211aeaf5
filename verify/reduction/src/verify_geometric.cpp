// The geometric checks of `crp verify reduction --geometric` (paper Section
// 4.4: Lemma 1's plan, Theorem 1's "SAT <=> OPT <= T", Corollary 1), on the
// scene that crp::reduction::build_scene makes of the gadgets (Fig. 5-6 to
// scale). Ground truth: CryptoMiniSat. Optimum: the exact solver on the scene
// oracle (geometry/). Certificates: replayed by crp_scene_check, which shares
// no code with the oracle. The abstraction check compiles the scene back into
// moves and lists what differs from the abstract reading. docs/reduction.md.
#include <crp/sat.hpp>
#include <crp/verify_geometric.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <cmath>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <tuple>

namespace crp::verify {
namespace {

using nlohmann::json;
using reduction::Reduced;
using Clock = std::chrono::steady_clock;

double secs(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string num(double x) {
  std::ostringstream os;
  os.precision(12);
  os << x;
  return os.str();
}

std::string assignment_text(const std::vector<bool>& a) {
  std::string s;
  for (std::size_t v = 1; v < a.size(); ++v) s += (s.empty() ? "" : " ") + std::string(a[v] ? "" : "-") + std::to_string(v);
  return s;
}

std::string state_text(const Problem& p, const ObjectSet& R) {
  std::string s;
  for (int k = 0; k < p.num_objects(); ++k)
    if (R.has(k)) s += (s.empty() ? "" : ", ") + p.object_name(k);
  return "{" + s + "}";
}

using Key = TripKey;
std::map<Key, double> moves_of(const Problem& p, const ObjectSet& R) { return moves_by_trip(p, R); }

// Cheapest way to do (a -> k -> b) with the moves of `other`, outside travel included.
double via(const Problem& p, const std::map<Key, double>& other, int k, int a, int b) {
  double best = kInf;
  for (const auto& [key, c] : other)
    if (std::get<0>(key) == k) best = std::min(best, p.travel(a, std::get<1>(key)) + c + p.travel(std::get<2>(key), b));
  return best;
}

}  // namespace

std::map<TripKey, double> moves_by_trip(const Problem& p, const ObjectSet& R) {
  std::vector<Move> mv;
  p.available(R, mv);
  std::map<TripKey, double> out;
  for (const Move& m : mv) {
    auto [it, fresh] = out.emplace(TripKey{m.object, m.enter, m.leave}, m.cost);
    if (!fresh) it->second = std::min(it->second, m.cost);
  }
  return out;
}

reduction::Reduced reduce_like_scene(const mpsat::Formula& f, const reduction::Params& p, const reduction::SceneBuild& sb) {
  reduction::Params q = p;
  q.w1 = sb.w1;
  q.w2 = sb.w2;
  q.eps = 0;
  return reduction::reduce(f, q);
}

Result scene_forward_plan(const geo::SceneProblem& sp, const Reduced& r, const std::vector<bool>& a) {
  const std::vector<Step> abs = reduction::forward_plan(r, a);
  const int E = sp.num_exits();
  Result res;
  res.status = Status::feasible;
  res.cost = 0;
  ObjectSet R(sp.num_objects());
  int at = sp.start();
  for (const Step& s : abs) {
    const auto mv = moves_of(sp, R);
    auto it = mv.find(Key{s.object, s.enter, s.leave});
    if (it == mv.end())
      throw InputError("the scene offers no (" + sp.exit_name(s.enter) + ", " + sp.exit_name(s.leave) + ") removal of " +
                       sp.object_name(s.object) + " after " + state_text(sp, R) + " (Lemma 1's plan, step " +
                       std::to_string(res.steps.size() + 1) + ")");
    Step t;
    t.object = s.object;
    t.enter = s.enter;
    t.leave = s.leave;
    t.option = s.enter * E + s.leave;
    t.cost = sp.travel(at, s.enter) + it->second;
    res.cost += t.cost;
    res.steps.push_back(t);
    R.add(s.object);
    at = s.leave;
  }
  return res;
}

nlohmann::json scene_plan_json(const geo::SceneProblem& sp, const Result& res, const std::string& solver) {
  json j = geo::scene_plan_to_json(sp, SolverChoice{}, RunOptions{}, res);
  j["solver"] = solver;
  return j;
}

AbstractionReport compare_abstraction(const geo::SceneProblem& sp, const Reduced& r, const std::vector<ObjectSet>& states) {
  AbstractionReport rep;
  AbstractProblem ap(r.instance);
  // A one-sided move is "dominated" when the other side does the same
  // (enter, leave) trip no dearer, up to the small terms of one removal.
  const double slack = r.instance.meta.value("w1", 1.0) / 4;
  std::map<std::pair<std::string, Key>, int> seen;
  for (const ObjectSet& R : states) {
    ++rep.states;
    const auto ms = moves_of(sp, R), ma = moves_of(ap, R);
    auto note = [&](const std::string& side, const Key& key, double cost, bool dominated) {
      (side == "scene" ? rep.scene_only : rep.abstract_only)++;
      if (!dominated) (side == "scene" ? rep.scene_only_undominated : rep.abstract_only_undominated)++;
      if (seen[{side, key}]++ > 0 || rep.examples.size() >= 40) return;
      rep.examples.push_back({side, sp.object_name(std::get<0>(key)), sp.exit_name(std::get<1>(key)),
                              sp.exit_name(std::get<2>(key)), cost, state_text(sp, R), dominated});
    };
    for (const auto& [key, c] : ms) {
      auto it = ma.find(key);
      if (it == ma.end()) {
        note("scene", key, c, via(ap, ma, std::get<0>(key), std::get<1>(key), std::get<2>(key)) <= c + slack);
        continue;
      }
      ++rep.moves;
      const double d = std::fabs(c - it->second);
      if (d > rep.max_deviation) {
        rep.max_deviation = d;
        rep.max_deviation_move = sp.object_name(std::get<0>(key)) + " (" + sp.exit_name(std::get<1>(key)) + ", " +
                                 sp.exit_name(std::get<2>(key)) + "): scene " + num(c) + ", abstract " +
                                 num(it->second) + " after " + state_text(sp, R);
      }
    }
    for (const auto& [key, c] : ma)
      if (!ms.count(key)) note("abstract", key, c, via(sp, ms, std::get<0>(key), std::get<1>(key), std::get<2>(key)) <= c + slack);
  }
  return rep;
}

reduction::Decoded decode_scene_plan(const Reduced& r, const nlohmann::json& plan, const std::string& where) {
  if (!plan.is_object() || !plan.contains("steps") || !plan["steps"].is_array())
    throw InputError(where + ": expected a crp-plan with a 'steps' array");
  std::vector<Step> steps;
  for (std::size_t i = 0; i < plan["steps"].size(); ++i) {
    const json& st = plan["steps"][i];
    if (!st.is_object() || !st.contains("object") || !st["object"].is_string())
      throw InputError(where + ": steps[" + std::to_string(i) + "].object: expected an object name");
    const int k = object_index(r.instance, st["object"].get<std::string>());
    if (k < 0) throw InputError(where + ": steps[" + std::to_string(i) + "].object: unknown object '" + st["object"].get<std::string>() + "'");
    Step s;
    s.object = k;
    steps.push_back(s);
  }
  return reduction::decode(r, steps);
}

namespace {

// Where a stage of check_geometric stops the check (as check_formula's Stop).
struct GeoStop {
  Outcome outcome = Outcome::fail;
  std::string claim, message;
};
using GeoVerdict = std::optional<GeoStop>;

GeoVerdict geo_failed(const std::string& claim, const std::string& msg) { return GeoStop{Outcome::fail, claim, msg}; }

// Claim "valid": the scene obeys the rules of `crp scene info`.
GeoVerdict valid_scene(const reduction::SceneBuild& sb, geo::Scene& scene) {
  try {
    scene = geo::parse_scene(sb.scene, "gadget scene");
  } catch (const InputError& e) {
    return geo_failed("valid", e.what());
  }
  return std::nullopt;
}

// Grasp audit: the pipeline may grasp a piece only at its handles (§4.4).
void audit_grasps(const geo::SceneProblem& sp, const json& scene, GeoCheck& c) {
  for (int k = 0; k < sp.num_objects(); ++k)
    for (const geo::Grasp& g : sp.grasps(k)) {
      ++c.grasps;
      bool on = false;
      for (const json& h : scene["meta"]["handles"])
        if (h["object"] == sp.object_name(k) && g.centre.x >= h["x"][0].get<double>() - 1e-6 &&
            g.centre.x <= h["x"][1].get<double>() + 1e-6 && g.centre.y >= h["y"][0].get<double>() - 1e-3 &&
            g.centre.y <= h["y"][1].get<double>() + 1e-3)
          on = true;
      if (!on && c.stray_grasps++ == 0)
        c.stray_example = sp.object_name(k) + " at (" + num(g.centre.x) + ", " + num(g.centre.y) + ")";
    }
}

// The states before each step of `steps`, appended to `states`.
void add_prefixes(int objects, const std::vector<Step>& steps, std::vector<ObjectSet>& states) {
  ObjectSet R(objects);
  for (const Step& s : steps) {
    states.push_back(R);
    R.add(s.object);
  }
}

// Claim "forward" (Lemma 1 in geometry): every model's plan is offered by
// the scene, replayed by the independent checker, and costs at most T_geo.
GeoVerdict forward_plans(const mpsat::Formula& f, const GeoOptions& opt, const geo::SceneProblem& sp, const Reduced& r,
                         double T, double tol, GeoCheck& c, std::vector<ObjectSet>& states) {
  const auto models = sat::all_models(f.num_vars, f.clauses, static_cast<std::size_t>(std::max(1, opt.forward_max_models)));
  for (const auto& a : models) {
    Result fr;
    try {
      fr = scene_forward_plan(sp, r, a);
    } catch (const InputError& e) {
      return geo_failed("forward", "model [" + assignment_text(a) + "]: " + e.what());
    }
    const json pj = scene_plan_json(sp, fr, "reduction-forward");
    const auto rep = scene_check::check(c.scene_json, pj.dump(), opt.replay);
    ++c.models_checked;
    add_prefixes(sp.num_objects(), fr.steps, states);
    c.forward_max_cost = std::max(c.forward_max_cost, fr.cost);
    c.forward_max_replay = std::max(c.forward_max_replay, rep.replay_total);
    if (rep.verdict == scene_check::Verdict::invalid) {
      c.bad_plan_json = pj.dump(1);
      return geo_failed("forward", "the scene checker rejects Lemma 1's plan of [" + assignment_text(a) + "]: " + rep.message);
    }
    // Exact replay passed, only RRT* disagrees: the claim stands, counted apart (docs/replay-checker.md).
    if (rep.verdict == scene_check::Verdict::unconfirmed && c.unconfirmed++ == 0) c.unconfirmed_message = rep.message;
    if (fr.cost > T + tol || rep.replay_total > T + tol) {
      c.bad_plan_json = pj.dump(1);
      return geo_failed("forward", "Lemma 1's plan of [" + assignment_text(a) + "] costs " + num(fr.cost) + " (replayed " +
                                       num(rep.replay_total) + ") > T_geo = " + num(T));
    }
  }
  return std::nullopt;
}

// Random reachable states of the abstract instance (seeded), appended to `states`.
void add_random_states(const GeoOptions& opt, const Reduced& r, std::vector<ObjectSet>& states) {
  add_random_walks(AbstractProblem(r.instance), opt.random_states, opt.seed * 0x9E3779B97F4A7C15ull + 17, false, states);
}

// The exact optimum on the scene oracle into `res`; stops "unknown" when the solver stops early.
GeoVerdict exact_optimum(const GeoOptions& opt, const geo::SceneProblem& sp, GeoCheck& c, Result& res) {
  const SolverChoice ch = parse_solver_spec(opt.solver);
  if (!ch.info->exact) throw UsageError("verify reduction --geometric: solver '" + opt.solver + "' is not exact");
  RunOptions ro;
  ro.seed = opt.seed;
  ro.limits = opt.limits;
  const auto ts = Clock::now();
  res = solve(geo::ClusteredProblem(sp), ch, ro);  // astar proves groups through the wrap
  c.solve_s = secs(ts);
  c.expanded = res.expanded;
  if (res.status != Status::optimal)
    return GeoStop{Outcome::unknown, "",
                   opt.solver + " on the scene stopped (" +
                       (res.stop_reason.empty() ? std::string(status_name(res.status)) : res.stop_reason) + ") at " +
                       std::to_string(res.expanded) + " expansions"};
  return std::nullopt;
}

// Adds the abstraction check `more` (on the optimal plan's states) to `a`.
void merge_abstraction(AbstractionReport& a, const AbstractionReport& more) {
  a.states += more.states;
  a.moves += more.moves;
  if (more.max_deviation > a.max_deviation) a.max_deviation = more.max_deviation, a.max_deviation_move = more.max_deviation_move;
  a.scene_only += more.scene_only;
  a.abstract_only += more.abstract_only;
  a.scene_only_undominated += more.scene_only_undominated;
  a.abstract_only_undominated += more.abstract_only_undominated;
  for (const auto& e : more.examples)
    if (a.examples.size() < 60) a.examples.push_back(e);
}

// Claims "threshold", "gap" and "backward": Theorem 1 in geometry (§4.4),
// and the optimal plan decodes to a model.
GeoVerdict theorem1(const mpsat::Formula& f, const GeoOptions& opt, const geo::SceneProblem& sp, const Reduced& r,
                    const reduction::SceneBuild& sb, const Result& res, double tol, GeoCheck& c) {
  const double T = sb.threshold;
  const bool within = c.opt <= T + tol;
  auto bad_plan = [&] { c.bad_plan_json = scene_plan_json(sp, res, opt.solver).dump(1); };
  if (within != c.sat) {
    bad_plan();
    return geo_failed("threshold", std::string("CryptoMiniSat says ") + (c.sat ? "SAT" : "UNSAT") + " but the scene's OPT = " +
                                       num(c.opt) + (within ? " <= " : " > ") + "T_geo = " + num(T));
  }
  if (!c.sat && c.opt < T + sb.unsat_gap - tol) {
    bad_plan();
    return geo_failed("gap", "UNSAT and the scene's OPT = " + num(c.opt) + " < T_geo + unsat_gap = " + num(T + sb.unsat_gap));
  }
  if (within) {
    const auto d = reduction::decode(r, res.steps);
    c.decoded = assignment_text(d.assignment);
    if (!reduction::satisfies(f, d.assignment)) {
      bad_plan();
      return geo_failed("backward", "the optimal scene plan (cost " + num(c.opt) + " <= T_geo) decodes to [" + c.decoded +
                                        "], which does not satisfy the formula");
    }
  }
  return std::nullopt;
}

}  // namespace

GeoCheck check_geometric(const mpsat::Formula& f, const GeoOptions& opt) {
  const auto t0 = Clock::now();
  GeoCheck c;
  c.exits = opt.params.exits;
  c.vars = f.num_vars;
  c.clauses = static_cast<int>(f.clauses.size());
  auto stop = [&](const GeoVerdict& v) -> GeoCheck& {
    if (v) c.outcome = v->outcome, c.claim = v->claim, c.message = v->message;
    c.time_s = secs(t0);
    return c;
  };
  const Reduced r0 = reduction::reduce(f, opt.params);
  reduction::SceneParams spp = opt.scene;
  spp.exits = opt.params.exits;
  const reduction::SceneBuild sb = reduction::build_scene(r0, spp);
  const Reduced r = reduce_like_scene(f, opt.params, sb);  // same objects, the scene's w1 and w2
  c.objects = static_cast<int>(r.instance.objects.size());
  c.gadget_vars = r.n;
  c.gadget_clauses = r.m;
  c.threshold = sb.threshold;
  c.bound = sb.bound;
  c.unsat_gap = sb.unsat_gap;
  c.w1 = sb.w1;
  const double T = sb.threshold, tol = opt.lemma_tolerance * T;
  c.scene_json = sb.scene.dump();

  // 1. Valid scene (the rules of `crp scene info`), then the oracle.
  const auto tb = Clock::now();
  geo::Scene scene;
  if (auto v = valid_scene(sb, scene)) return stop(v);
  geo::SceneProblem sp(scene);
  c.build_s = secs(tb);
  audit_grasps(sp, sb.scene, c);

  // 2. Ground truth; Lemma 1's plans, replayed by the independent checker.
  const sat::Answer ans = sat::solve(f.num_vars, f.clauses);
  c.sat = ans.satisfiable;
  std::vector<ObjectSet> states;
  if (c.sat)
    if (auto v = forward_plans(f, opt, sp, r, T, tol, c, states)) return stop(v);

  // 3. The abstraction check on the forward plans' states and random
  // reachable states of the abstract instance (seeded), before the search;
  // the lemmas (docs/reduction.md) on those and on walks of the scene's own moves.
  add_random_states(opt, r, states);
  c.abstraction = compare_abstraction(sp, r, states);
  add_scene_walks(sp, opt.scene_walks, opt.seed, states);
  reduction::Params lbp = opt.params;
  lbp.w1 = sb.w1;
  lbp.w2 = sb.w2;
  lbp.eps = std::ldexp(1.0, -40);
  const Reduced lb = reduction::reduce(f, lbp);
  c.lemmas = check_lemmas(sp, lb, sb, states, opt.lemma_tolerance);
  for (const LemmaResult& L : c.lemmas)
    if (!L.ok) return stop(geo_failed("lemma:" + L.name, L.detail));
  c.certificate = c.sat ? "lemma1-plan" : "lemmas";

  // 4. Exact optimum on the scene oracle.
  Result res;
  if (auto v = exact_optimum(opt, sp, c, res)) return stop(v);
  c.opt = res.cost;
  std::vector<ObjectSet> along;
  add_prefixes(sp.num_objects(), res.steps, along);
  merge_abstraction(c.abstraction, compare_abstraction(sp, r, along));
  for (const LemmaResult& L : check_lemmas(sp, lb, sb, along, opt.lemma_tolerance))
    if (L.name == "dominance") {
      c.lemmas.push_back({"dominance (optimal plan's states)", L.ok, L.detail});
      if (!L.ok) return stop(geo_failed("lemma:dominance", L.detail));
    }

  // 5. Theorem 1 in geometry, and the backward map.
  return stop(theorem1(f, opt, sp, r, sb, res, tol, c));
}

// ------------------------------------------------------------- shrink ---

GeoShrunk shrink_geometric(const mpsat::Formula& f, const GeoOptions& opt, const std::string& claim, int max_tests) {
  GeoShrunk s;
  s.formula = f;
  s.formula.comments.clear();
  s.check = check_geometric(s.formula, opt);
  s.formula = shrink_formula(
      f,
      [&](const mpsat::Formula& g) {
        GeoCheck c = check_geometric(g, opt);
        if (c.outcome != Outcome::fail || c.claim != claim) return false;
        s.check = std::move(c);
        return true;
      },
      max_tests, &s.tests);
  return s;
}

std::string geo_check_json(const GeoCheck& c) {
  json j;
  j["outcome"] = outcome_name(c.outcome);
  if (!c.claim.empty()) j["claim"] = c.claim;
  if (!c.message.empty()) j["message"] = c.message;
  j["exits"] = c.exits;
  j["sat"] = c.sat;
  j["opt"] = std::isfinite(c.opt) ? json(c.opt) : json(nullptr);
  j["threshold"] = c.threshold;
  j["bound"] = c.bound;
  j["unsat_gap"] = c.unsat_gap;
  j["w1"] = c.w1;
  if (std::isfinite(c.opt)) j["margin"] = c.sat ? c.threshold - c.opt : c.opt - c.threshold;
  j["vars"] = c.vars;
  j["clauses"] = c.clauses;
  j["objects"] = c.objects;
  j["gadget_vars"] = c.gadget_vars;
  j["gadget_clauses"] = c.gadget_clauses;
  j["models_checked"] = c.models_checked;
  j["unconfirmed"] = c.unconfirmed;
  if (!c.unconfirmed_message.empty()) j["unconfirmed_message"] = c.unconfirmed_message;
  j["forward_max_cost"] = c.forward_max_cost;
  j["forward_max_replay"] = c.forward_max_replay;
  j["expanded"] = c.expanded;
  j["build_s"] = c.build_s;
  j["solve_s"] = c.solve_s;
  j["time_s"] = c.time_s;
  if (!c.decoded.empty()) j["decoded"] = c.decoded;
  j["grasps"] = c.grasps;
  j["stray_grasps"] = c.stray_grasps;
  if (!c.stray_example.empty()) j["stray_example"] = c.stray_example;
  const AbstractionReport& a = c.abstraction;
  json ab{{"states", a.states},
          {"moves_compared", a.moves},
          {"max_deviation", a.max_deviation},
          {"max_deviation_move", a.max_deviation_move},
          {"scene_only", a.scene_only},
          {"scene_only_undominated", a.scene_only_undominated},
          {"abstract_only", a.abstract_only},
          {"abstract_only_undominated", a.abstract_only_undominated}};
  json ex = json::array();
  for (const auto& m : a.examples)
    ex.push_back({{"side", m.side}, {"object", m.object}, {"enter", m.enter}, {"leave", m.leave}, {"cost", m.cost},
                  {"state", m.state}, {"dominated", m.dominated}});
  ab["examples"] = ex;
  j["abstraction"] = ab;
  json lem = json::array();
  for (const LemmaResult& L : c.lemmas) lem.push_back({{"lemma", L.name}, {"ok", L.ok}, {"detail", L.detail}});
  j["lemmas"] = lem;
  if (!c.certificate.empty()) j["certificate"] = c.certificate;
  return j.dump();
}

}  // namespace crp::verify

namespace crp::verify {
namespace {

// A failing check: shrunk (if asked), written to cex_dir as counterexample
// number `index`; returns its entry in the report's failures.
json record_failure(const GeoItem& it, int ex, const GeoOptions& opt, const GeoCheck& c, bool shrink,
                    const std::string& cex_dir, std::size_t index, std::ostream* log) {
  GeoShrunk s{it.f, c, 0};
  if (shrink) s = shrink_geometric(it.f, opt, c.claim);
  std::filesystem::create_directories(cex_dir);
  const std::string stem = cex_dir + "/geo-cex-" + std::to_string(index) + "-e" + std::to_string(ex);
  mpsat::Formula out = s.formula;
  out.comments = {"crp verify reduction --geometric counterexample (" + std::to_string(ex) + " exits)",
                  "claim " + s.check.claim + ": " + s.check.message, "from " + it.source};
  std::ofstream(stem + ".cnf") << mpsat::to_dimacs(out);
  std::ofstream(stem + ".scene.json") << s.check.scene_json << "\n";
  if (!s.check.bad_plan_json.empty()) std::ofstream(stem + ".plan.json") << s.check.bad_plan_json << "\n";
  if (log) *log << "  FAIL " << c.claim << ": shrunk after " << s.tests << " tests -> " << stem << ".cnf\n";
  return {{"source", it.source}, {"exits", ex}, {"claim", c.claim}, {"message", c.message},
          {"shrunk", {{"dimacs", mpsat::to_dimacs(s.formula)}, {"message", s.check.message},
                      {"tests", s.tests}, {"files", stem + ".{cnf,scene.json,plan.json}"}}}};
}

}  // namespace

GeoRun run_geometric(const std::vector<GeoItem>& items, const std::vector<int>& exits, const GeoOptions& base,
                     bool shrink, const std::string& cex_dir, std::ostream* log) {
  const auto t0 = Clock::now();
  GeoRun run;
  json rows = json::array(), failures = json::array();
  double max_dev = 0, min_sat_margin = kInf, min_unsat_margin = kInf, slowest = 0;
  std::uint64_t scene_only = 0, abstract_only = 0, undominated = 0;
  std::string slowest_src;
  std::map<std::string, std::pair<int, int>> lemma_counts;  // name -> (checked, passed)
  std::map<std::string, int> certificates;
  for (int ex : exits) {
    GeoOptions opt = base;
    opt.params.exits = ex;
    for (const GeoItem& it : items) {
      GeoCheck c = check_geometric(it.f, opt);
      json row = json::parse(geo_check_json(c));
      row["source"] = it.source;
      row["dimacs"] = mpsat::to_dimacs(it.f);
      rows.push_back(row);
      if (c.outcome == Outcome::pass) ++run.pass;
      for (const LemmaResult& L : c.lemmas) {
        auto& lc = lemma_counts[L.name];
        ++lc.first;
        lc.second += L.ok;
      }
      if (c.outcome == Outcome::pass && !c.certificate.empty()) ++certificates[c.certificate];
      run.unconfirmed += c.unconfirmed;
      if (c.outcome == Outcome::unknown) ++run.unknown;
      if (c.outcome != Outcome::unknown) (c.sat ? run.sat : run.unsat)++;
      max_dev = std::max(max_dev, c.abstraction.max_deviation);
      scene_only += c.abstraction.scene_only;
      abstract_only += c.abstraction.abstract_only;
      undominated += c.abstraction.scene_only_undominated + c.abstraction.abstract_only_undominated;
      if (std::isfinite(c.opt)) {
        if (c.sat) min_sat_margin = std::min(min_sat_margin, c.threshold - c.opt);
        else min_unsat_margin = std::min(min_unsat_margin, c.opt - c.threshold);
      }
      if (c.time_s > slowest) slowest = c.time_s, slowest_src = it.source + " (" + std::to_string(ex) + " exits)";
      if (log)
        *log << outcome_name(c.outcome) << " (" << ex << " exits) " << it.source << ": " << (c.sat ? "SAT" : "UNSAT")
             << " OPT " << num(c.opt) << " T_geo " << num(c.threshold) << ", " << c.expanded << " expansions, "
             << c.time_s << " s" << (c.message.empty() ? "" : " - " + c.message) << "\n";
      if (c.outcome != Outcome::fail) continue;
      ++run.fail;
      failures.push_back(record_failure(it, ex, opt, c, shrink, cex_dir, failures.size(), log));
    }
  }
  const double secs_all = secs(t0);
  std::ostringstream os;
  os << "verify reduction --geometric: " << items.size() << " formulas x " << exits.size() << " exit counts: " << run.pass
     << " pass, " << run.fail << " fail, " << run.unknown << " unknown; " << run.sat << " SAT, " << run.unsat
     << " UNSAT; " << run.unconfirmed << " scene checks unconfirmed (RRT* only, not failures); " << secs_all << " s\n"
     << "  smallest margin: SAT T_geo - OPT = " << (std::isfinite(min_sat_margin) ? num(min_sat_margin) : "-")
     << ", UNSAT OPT - T_geo = " << (std::isfinite(min_unsat_margin) ? num(min_unsat_margin) : "-") << "\n"
     << "  abstraction check: largest cost deviation " << num(max_dev) << "; one-sided moves: " << scene_only
     << " scene-only, " << abstract_only << " abstract-only (" << undominated << " not dominated)\n"
     << "  slowest: " << slowest_src << ", " << slowest << " s\n";
  os << "  lemmas (checked / passed):";
  json lemmas = json::object(), certs = json::object();
  for (const auto& [name, cnt] : lemma_counts) {
    os << " " << name << " " << cnt.first << "/" << cnt.second << ";";
    lemmas[name] = {{"checked", cnt.first}, {"passed", cnt.second}};
  }
  os << "\n  certificates:";
  for (const auto& [name, cnt] : certificates) {
    os << " " << name << " " << cnt << ";";
    certs[name] = cnt;
  }
  os << " (SAT: Lemma 1's plan confirmed by the scene checker; UNSAT: the lemmas, astar's optimum a cross-check)\n";
  run.summary = os.str();
  json rep;
  rep["format"] = "crp-verify-report";
  rep["version"] = 1;
  rep["mode"] = "geometric";
  rep["seed"] = base.seed;
  rep["settings"] = {{"solver", base.solver}, {"models", base.forward_max_models},
                     {"rrt_iterations", base.replay.rrt_iterations}, {"replay_seed", base.replay.seed},
                     {"robot_radius", base.scene.robot_radius}, {"random_states", base.random_states},
                     {"base_model", base.scene.continuous_base ? "continuous" : "discrete"},
                     {"scene_walks", base.scene_walks}, {"lemma_tolerance", base.lemma_tolerance},
                     {"max_states", base.limits.max_states}};
  rep["counts"] = {{"pass", run.pass}, {"fail", run.fail},   {"unknown", run.unknown},
                   {"sat", run.sat},   {"unsat", run.unsat}, {"unconfirmed", run.unconfirmed}};
  rep["abstraction"] = {{"max_deviation", max_dev}, {"scene_only", scene_only}, {"abstract_only", abstract_only},
                        {"undominated", undominated}};
  rep["margins"] = {{"sat_min", std::isfinite(min_sat_margin) ? json(min_sat_margin) : json(nullptr)},
                    {"unsat_min", std::isfinite(min_unsat_margin) ? json(min_unsat_margin) : json(nullptr)}};
  rep["lemmas"] = lemmas;
  rep["certificates"] = certs;
  rep["checks"] = rows;
  rep["failures"] = failures;
  rep["time_s"] = secs_all;
  run.report = rep.dump(1) + "\n";
  return run;
}

}  // namespace crp::verify
