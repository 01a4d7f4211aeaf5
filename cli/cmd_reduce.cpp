// `crp reduce`: MPSAT formula -> the paper's gadget CRP instance (Section 4,
// Theorem 1; --exits 2 for Corollary 1), with the optional picture after
// Fig. 6, the forward certificate of Lemma 1 (--plan-for) and the backward
// map of a plan file to an assignment (--decode). docs/reduction.md.
#include "command.hpp"
#include "output.hpp"

#include <crp/error.hpp>
#include <crp/format.hpp>
#include <crp/mpsat.hpp>
#include <crp/reduction.hpp>
#include <crp/sat.hpp>
#include <crp/solver.hpp>
#include <crp/verify_geometric.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

namespace crp::cli {
namespace {

struct ReduceArgs {
  std::string file;
  int exits = 3;
  double w1 = 0, w2 = 0, eps = 0;
  std::string construction = "normalised";
  std::string gray = "lowest";
  bool no_extras = false;
  std::string abstract_out;
  std::string svg_out, png_out;
  std::string plan_for, plan_out;
  std::string decode_plan;
  std::string scene_out;       // --scene: the gadgets in geometry (crp-scene v1)
  double robot_radius = 30.0;  // --robot-radius: scales the scene's layout
  std::string base_model = "continuous";  // --base-model: the scene's planner.base_model
  std::vector<double> window;  // --window x0,y0,x1,y1: a picture-sized part of the scene
  std::string window_out;
};

reduction::Params params_from(const ReduceArgs& a) {
  reduction::Params p;
  p.exits = a.exits;
  p.w1 = a.w1;
  p.w2 = a.w2;
  p.eps = a.eps;
  if (a.construction == "normalised") p.construction = reduction::Construction::normalised;
  else if (a.construction == "paper") p.construction = reduction::Construction::paper;
  else throw UsageError("--construction must be 'normalised' or 'paper', got '" + a.construction + "'");
  if (a.gray == "lowest") p.gray = reduction::GrayRule::lowest;
  else if (a.gray == "all") p.gray = reduction::GrayRule::all;
  else throw UsageError("--gray must be 'lowest' or 'all', got '" + a.gray + "'");
  p.extras = !a.no_extras;
  return p;
}

// "1 -2 3", "1,-2,3" or "sat" (CryptoMiniSat's model) -> a[v].
std::vector<bool> parse_assignment(const std::string& s, const mpsat::Formula& f) {
  std::vector<bool> a(f.num_vars + 1, false);
  if (s == "sat") {
    const auto ans = sat::solve(f.num_vars, f.clauses);
    if (!ans.satisfiable) throw InputError("--plan-for sat: the formula is unsatisfiable (CryptoMiniSat)");
    return ans.model;
  }
  std::string t = s;
  for (char& ch : t)
    if (ch == ',') ch = ' ';
  std::istringstream is(t);
  std::vector<bool> seen(f.num_vars + 1, false);
  std::string tok;
  while (is >> tok) {
    char* end = nullptr;
    const long lit = std::strtol(tok.c_str(), &end, 10);
    if (*end != '\0' || lit == 0) throw UsageError("--plan-for: '" + tok + "' is not a non-zero literal");
    const long v = std::labs(lit);
    if (v > f.num_vars) throw UsageError("--plan-for: variable " + std::to_string(v) + " is not in 1.." + std::to_string(f.num_vars));
    if (seen[v]) throw UsageError("--plan-for: variable " + std::to_string(v) + " is given twice");
    seen[v] = true;
    a[v] = lit > 0;
  }
  for (int v = 1; v <= f.num_vars; ++v)
    if (!seen[v]) throw UsageError("--plan-for: variable " + std::to_string(v) + " has no value");
  return a;
}

std::vector<Step> read_plan_steps(const std::string& path, const reduction::Reduced& r) {
  std::ifstream is(path);
  if (!is) throw InputError(path + ": cannot open");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(is);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not JSON (" + e.what() + ")");
  }
  if (!doc.is_object() || !doc.contains("steps") || !doc["steps"].is_array())
    throw InputError(path + ": expected a crp-plan with a 'steps' array");
  std::vector<Step> steps;
  const auto& st = doc["steps"];
  for (std::size_t i = 0; i < st.size(); ++i) {
    const std::string where = path + ": steps[" + std::to_string(i) + "]";
    if (!st[i].is_object() || !st[i].contains("object") || !st[i]["object"].is_string())
      throw InputError(where + ".object: expected an object name");
    const int k = object_index(r.instance, st[i]["object"].get<std::string>());
    if (k < 0) throw InputError(where + ".object: unknown object '" + st[i]["object"].get<std::string>() + "'");
    Step s;
    s.object = k;
    s.cost = st[i].contains("cost") && st[i]["cost"].is_number() ? st[i]["cost"].get<double>() : 0.0;
    steps.push_back(s);
  }
  return steps;
}

std::string model_line(const std::vector<bool>& a) {
  std::string s = "v";
  for (std::size_t v = 1; v < a.size(); ++v) s += " " + std::string(a[v] ? "" : "-") + std::to_string(v);
  return s + " 0";
}

int run_reduce(const ReduceArgs& a) {
  const mpsat::Formula f = mpsat::read_file(a.file);
  const reduction::Params p = params_from(a);
  const reduction::Reduced r = reduction::reduce(f, p);
  std::vector<Step> plan;
  if (!a.plan_for.empty()) plan = reduction::forward_plan(r, parse_assignment(a.plan_for, f));
  std::vector<Step> decoded_plan;
  if (!a.decode_plan.empty()) decoded_plan = read_plan_steps(a.decode_plan, r);  // objects by name: abstract or scene plans
  if (a.abstract_out.empty() && a.scene_out.empty()) throw UsageError("reduce: give --abstract OUT.json, --scene OUT.json or both");
  reduction::SceneBuild sb;
  std::string scene_plan_text;
  nlohmann::json window_json;
  if (!a.scene_out.empty()) {
    reduction::SceneParams sp;
    sp.exits = a.exits;
    sp.robot_radius = a.robot_radius;
    sp.continuous_base = a.base_model == "continuous";
    sb = reduction::build_scene(r, sp);
    if (!a.window_out.empty()) {
      if (a.window.size() != 4) throw UsageError("--window needs x0,y0,x1,y1");
      window_json = reduction::scene_window(sb.scene, a.window[0], a.window[1], a.window[2], a.window[3]);
    }
    if (!a.plan_for.empty()) {
      // Lemma 1's plan in the scene: the abstract plan's order and exits,
      // every step evaluated by the scene oracle (grasp, base, paths).
      const reduction::Reduced rg = verify::reduce_like_scene(f, p, sb);
      const geo::SceneProblem prob(geo::parse_scene(sb.scene, a.scene_out));
      const Result fr = verify::scene_forward_plan(prob, rg, parse_assignment(a.plan_for, f));
      auto pj = verify::scene_plan_json(prob, fr, "reduction-forward");
      pj["threshold"] = sb.threshold;
      scene_plan_text = pj.dump(1) + "\n";
    }
  }
  // Everything was computed; now write.
  Instance inst = r.instance;
  inst.name = a.file.substr(a.file.find_last_of('/') == std::string::npos ? 0 : a.file.find_last_of('/') + 1);
  if (!a.abstract_out.empty()) write_output(a.abstract_out, instance_to_json(inst).dump(1) + "\n");
  if (!a.scene_out.empty()) {
    sb.scene["name"] = inst.name;
    write_output(a.scene_out, sb.scene.dump(1) + "\n");
    if (!a.window_out.empty()) write_output(a.window_out, window_json.dump(1) + "\n");
  }
  for (const std::string* out : {&a.svg_out, &a.png_out})
    if (!out->empty()) write_rendered(*out, [&](const std::string& tmp) { reduction::render(r, tmp); });
  for (const auto& w : r.warnings) std::cerr << "crp reduce: warning: " << w << "\n";
  std::cout << "reduced " << a.file << ": " << r.instance.objects.size() << " objects, " << p.exits << " exits, "
            << r.n << " variable gadgets, " << r.m << " clause gadgets (construction " << a.construction << ")\n"
            << "w1=" << fmt::general(r.params.w1) << " w2=" << fmt::general(r.params.w2) << " eps=" << fmt::general(r.params.eps)
            << " bound=" << fmt::general(r.bound)
            << " threshold=" << fmt::general(r.threshold) << " unsat_gap=" << fmt::general(r.unsat_gap) << "\n";
  for (const auto& e : r.instance.meta["eliminated"])
    std::cout << "eliminated x" << e["var"].get<int>() << " (" << e["why"].get<std::string>() << ", set "
              << (e["value"].get<bool>() ? "true" : "false") << ")\n";
  if (!a.abstract_out.empty()) std::cout << "wrote " << a.abstract_out << "\n";
  if (!a.scene_out.empty())
    std::cout << "scene: w1=" << sb.w1 << " w2=" << sb.w2 << " reach=" << sb.reach << " bound=" << sb.bound
              << " T_geo=" << sb.threshold << " (small terms " << sb.small_bound << ") unsat_gap=" << sb.unsat_gap
              << "\nwrote " << a.scene_out << "\n";
  if (!a.plan_for.empty() && !scene_plan_text.empty()) {
    const double cost = nlohmann::json::parse(scene_plan_text)["cost"].get<double>();
    if (a.plan_out.empty()) std::cout << scene_plan_text;
    else {
      write_output(a.plan_out, scene_plan_text);
      std::cout << "forward plan in the scene: cost " << cost << " <= T_geo " << sb.threshold << ", wrote " << a.plan_out
                << "\n";
    }
  } else if (!a.plan_for.empty()) {
    std::string text = reduction::plan_json_text(r, plan, "reduction-forward");
    {
      auto j = nlohmann::json::parse(text);
      j["instance"] = inst.name;
      text = j.dump(1) + "\n";
    }
    double cost = 0;
    for (const Step& s : plan) cost += s.cost;
    write_output(a.plan_out, text);
    if (!a.plan_out.empty()) {
      std::cout << "forward plan: cost " << fmt::general(cost) << " <= threshold " << fmt::general(r.threshold) << ", wrote " << a.plan_out << "\n";
    }
  }
  if (!a.decode_plan.empty()) {
    const auto d = reduction::decode(r, decoded_plan);
    double cost = 0;
    for (const Step& s : decoded_plan) cost += s.cost;
    const bool ok = reduction::satisfies(f, d.assignment);
    const double T = a.scene_out.empty() ? r.threshold : sb.threshold;
    std::cout << "decoded " << a.decode_plan << " (cost " << fmt::general(cost) << (cost <= T ? " <= " : " > ")
              << (a.scene_out.empty() ? "T): " : "T_geo): ") << model_line(d.assignment) << (ok ? " satisfies" : " does NOT satisfy") << " the formula"
              << (d.exactly_one ? "" : " (some variable had both or neither literal object before the cap)") << "\n";
  }
  return kExitOk;
}

}  // namespace

void add_reduce(CLI::App& root, int* exit_code) {
  auto a = std::make_shared<ReduceArgs>();
  CLI::App* c = root.add_subcommand("reduce", "MPSAT formula -> the paper's gadget CRP instance (Theorem 1 / Corollary 1)");
  c->add_option("file", a->file, "MPSAT formula (DIMACS + optional c mpsat-order line)")->required();
  c->add_option("--exits", a->exits, "3 (Theorem 1: M, L, R) or 2 (Corollary 1: M, S)")->check(CLI::IsMember({2, 3}));
  c->add_option("--w1", a->w1, "gadget half-width w1 (default 1)");
  c->add_option("--w2", a->w2, "distance gadgets-clauses w2 (default 4(n+2) w1)");
  c->add_option("--eps", a->eps, "small handle cost eps (default: power of two <= w1 / (4 objects))");
  c->add_option("--construction", a->construction, "normalised (default: pure-literal elimination) or paper (raw reading)");
  c->add_option("--gray", a->gray, "gray objects wait for the 'lowest' clause of their side (default) or 'all'");
  c->add_flag("--no-extras", a->no_extras, "omit the post-cap options the geometry allows beyond the reading");
  c->add_option("--abstract", a->abstract_out, "output crp-abstract instance (JSON)");
  c->add_option("--scene", a->scene_out, "output the gadgets as a crp-scene v1, to scale (docs/reduction.md)");
  c->add_option("--window", a->window, "with --scene and --window-out: x0,y0,x1,y1 of a part of the scene to draw")->delimiter(',');
  c->add_option("--window-out", a->window_out, "where --window writes that part (a crp-scene for crp render)");
  c->add_option("--robot-radius", a->robot_radius, "robot radius of the scene (default 30); the layout scales with it");
  c->add_option("--base-model", a->base_model,
                "with --scene: the robot's base model written into the scene, continuous (default: anywhere on the reach "
                "circle) or discrete (base angles [0])")
      ->check(CLI::IsMember({"continuous", "discrete"}));
  c->add_option("--svg", a->svg_out, "draw the gadget layout (after Fig. 6) as SVG");
  c->add_option("--png", a->png_out, "draw the gadget layout as PNG");
  c->add_option("--plan-for", a->plan_for, "assignment '1 -2 3 ...' or 'sat': write Lemma 1's plan for it (in the scene with --scene)");
  c->add_option("--plan", a->plan_out, "where --plan-for writes the crp-plan (default stdout)");
  c->add_option("--decode", a->decode_plan, "a crp-plan for this instance: print the assignment it encodes");
  c->callback([a, exit_code] { *exit_code = run_reduce(*a); });
}

}  // namespace crp::cli
