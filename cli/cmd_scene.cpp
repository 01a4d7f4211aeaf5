// `crp scene solve|gen|import|info|render`: the geometric pipeline of paper
// Section 3.2 on the command line (docs/scene.md). Thin glue over
// crp_geometry; errors are InputError (exit 3) or UsageError (exit 2).
// `crp scene solve` is the verb of cmd_solve.cpp (add_solve_verb); `crp render`
// is `crp scene render` (add_render_verb below).
#include "command.hpp"
#include "output.hpp"

#include <crp/error.hpp>
#include <crp/input.hpp>
#include <crp/format.hpp>
#include <crp/geometry.hpp>
#include <crp/solver.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace crp::cli {
namespace {

using nlohmann::json;

json read_json(const std::string& path) {
  const std::string text = input::read_file(path);
  try {
    return input::parse_json(text, path);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for e.g. 1e309
    throw InputError(path + ": not valid JSON: " + e.what());
  }
}

int run_info(const std::string& file, bool groups) {
  geo::Scene s = geo::read_scene(file);
  auto t0 = std::chrono::steady_clock::now();
  geo::SceneProblem p(s);
  double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ObjectSet none(p.num_objects());
  std::vector<Move> mv;
  p.available(none, mv);
  std::vector<int> avail(p.num_objects(), 0);
  for (const auto& m : mv) avail[m.object] = 1;
  int now = 0, ever = 0, grasps = 0;
  for (int k = 0; k < p.num_objects(); ++k) {
    now += avail[k];
    ever += !p.bounds(k).empty();
    grasps += static_cast<int>(p.grasps(k).size());
  }
  auto st = p.stats();
  std::cout << "scene " << (s.name.empty() ? file : s.name) << ": " << s.objects.size() << " objects, "
            << s.obstacles.size() << " obstacles, " << s.exits.size() << " exits, start " << s.exits[s.start].name
            << "\n"
            << "robot radius " << fmt::general(s.robot.radius) << " (planning " << fmt::general(s.robot.planning_radius()) << "), disc "
            << s.planner.disc_sides << "-gon\n"
            << "grasps sampled " << grasps << "; removable now " << now << "; removable at all " << ever << "\n"
            << "visibility graph: " << st.nodes << " nodes, " << st.edges << " edges, built in " << fmt::general(build_s) << " s\n";
  if (!groups) return kExitOk;
  t0 = std::chrono::steady_clock::now();
  const geo::IndependentGroups g = geo::independent_groups(p);
  const double group_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t largest = 0;
  for (const auto& grp : g.groups) largest = std::max(largest, grp.size());
  std::cout << "independent groups: " << g.groups.size() << " (largest " << largest << ")"
            << (g.fallback ? ", fallback to one group (a cap was reached)" : "") << "; " << g.states
            << " states compared, " << g.queries << " oracle queries, " << g.merges << " merges, " << fmt::general(group_s)
            << " s\n";
  return kExitOk;
}

int run_render(const std::string& file, const std::string& plan_file, const std::string& out,
               const std::string& frames, int pixels) {
  if (out.empty() && frames.empty()) throw UsageError("give -o OUT.png|OUT.svg and/or --frames DIR");
  geo::Scene s = geo::read_scene(file);
  json plan;
  const json* pp = nullptr;
  if (!plan_file.empty()) {
    plan = read_json(plan_file);
    if (!plan.is_object() || plan.value("format", "") != "crp-plan") throw InputError(plan_file + ": not a crp-plan");
    pp = &plan;
  }
  if (!out.empty()) write_rendered(out, [&](const std::string& tmp) { geo::render(s, pp, tmp, -1, pixels); });
  if (!frames.empty()) {
    if (!pp || !plan.contains("steps")) throw UsageError("--frames needs a plan with steps");
    make_directories(frames);
    const int n = static_cast<int>(plan["steps"].size());
    for (int i = 0; i <= n; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "/step-%03d.png", i);
      write_rendered(frames + name, [&](const std::string& tmp) { geo::render(s, pp, tmp, i, pixels); });
    }
    std::cout << "wrote " << n + 1 << " frames to " << frames << "\n";
  }
  return kExitOk;
}

// `crp scene render` and `crp render`: one verb under two parents.
void add_render_verb(CLI::App& parent, int* exit_code) {
  struct Args {
    std::string file, plan, out, frames;
    int pixels = 900;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = parent.add_subcommand("render", "draw a scene and optionally a plan (PNG or SVG)");
  sub->add_option("FILE", a->file, "crp-scene (JSON)")->required();
  sub->add_option("PLAN", a->plan, "crp-plan from `crp solve` / `crp scene solve`");
  sub->add_option("-o,--output", a->out, "output .png or .svg");
  sub->add_option("--frames", a->frames, "write one PNG per step into this directory");
  sub->add_option("--pixels", a->pixels, "image size")->capture_default_str();
  sub->callback([a, exit_code] { *exit_code = run_render(a->file, a->plan, a->out, a->frames, a->pixels); });
}

void add_scene_gen(CLI::App& scene, int* exit_code) {
  auto sp = std::make_shared<geo::SceneGenSpec>();
  auto out = std::make_shared<std::string>();
  CLI::App* sub = scene.add_subcommand("gen", "generate a seeded scene (paper Section 6.1 settings)");
  sub->add_option("--setting", sp->setting, "S|C, R|A, O|N, e.g. SRN; or badcase")->capture_default_str();
  sub->add_option("--objects", sp->objects, "number of objects, 1..100")->capture_default_str();
  sub->add_option("--exits", sp->exits, "number of exits, 1..4")->capture_default_str();
  sub->add_option("--obstacles", sp->obstacles, "static rectangular obstacles, 0..20")->capture_default_str();
  sub->add_option("--pieces", sp->pieces, "fraction of Tetris-like pieces, 0..1")->capture_default_str();
  sub->add_option("--size", sp->size, "workspace side (0: from the object count)")->capture_default_str();
  sub->add_option("--seed", sp->seed, "random seed (stored in meta.generator)")->capture_default_str();
  sub->add_option("--exit-placement", sp->exit_placement,
                  "first-top (e1 at the top middle) or random (every exit seeded along the boundary)")
      ->capture_default_str();
  sub->add_option("--repeat", sp->repeat, "setting badcase: copies of the Section 6.1 bad-case cell, 1..12")
      ->capture_default_str();
  sub->add_option("-o,--output", *out, "output file (default: stdout)");
  sub->callback([sp, out, exit_code] {
    geo::SceneGenStats st;
    geo::Scene s = geo::generate_scene(*sp, &st);
    write_output(*out, geo::scene_to_json(s).dump(2) + "\n");
    std::cerr << "crp scene gen: setting=" << sp->setting;
    if (sp->setting == "badcase")
      std::cerr << " repeat=" << sp->repeat << " objects=" << s.objects.size() << " exits=" << s.exits.size();
    else
      std::cerr << " objects=" << sp->objects << " exits=" << sp->exits;
    std::cerr << " seed=" << sp->seed << " (draws " << st.draws << ", candidates " << st.candidates
              << ", neighbourhood checks " << st.local_checks << " of which rejected " << st.local_rejections << ")\n";
    *exit_code = kExitOk;
  });
}

void add_scene_import(CLI::App& scene, int* exit_code) {
  struct Args {
    std::string file, out;
    geo::ImportOptions opt;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = scene.add_subcommand("import", "import the paper authors' test-case text format");
  sub->add_option("FILE", a->file, "authors' test case (text)")->required();
  sub->add_option("--exit", a->opt.exits, "top|bottom|left|right|x1,y1,x2,y2 (repeatable; default: top)");
  sub->add_option("--exit-width", a->opt.exit_width, "width of side exits (default 4 x robot radius)");
  sub->add_option("--max-opening", a->opt.gripper.max_opening, "gripper opening")->capture_default_str();
  sub->add_option("-o,--output", a->out, "output crp-scene (default: stdout)");
  sub->callback([a, exit_code] {
    // Regular files only, at most 256 MiB (docs/formats.md, "Input limits").
    const std::string text = input::read_file(a->file);
    geo::Scene s = geo::import_authors(text, a->opt, std::filesystem::path(a->file).filename().string());
    write_output(a->out, geo::scene_to_json(s).dump(2) + "\n");
    *exit_code = kExitOk;
  });
}

void add_scene_info(CLI::App& scene, int* exit_code) {
  auto file = std::make_shared<std::string>();
  auto groups = std::make_shared<bool>(false);
  CLI::App* sub = scene.add_subcommand("info", "validate a scene and print its pipeline statistics");
  sub->add_option("FILE", *file, "crp-scene (JSON)")->required();
  sub->add_flag("--groups", *groups,
                "also prove the independent object groups astar clusters by (oracle queries: can take seconds)");
  sub->callback([file, groups, exit_code] { *exit_code = run_info(*file, *groups); });
}

}  // namespace

void add_render(CLI::App& root, int* exit_code) { add_render_verb(root, exit_code); }

void add_scene(CLI::App& root, int* exit_code) {
  CLI::App* scene = root.add_subcommand("scene", "geometric scenes (crp-scene v1): solve, gen, import, info, render, bench");
  scene->require_subcommand(1);
  add_solve_verb(*scene, true, exit_code);
  add_scene_gen(*scene, exit_code);
  add_scene_import(*scene, exit_code);
  add_scene_info(*scene, exit_code);
  add_render_verb(*scene, exit_code);
  add_scene_bench(*scene, exit_code);
}

}  // namespace crp::cli
