// `crp scene bench`: the geometric benchmark (docs/performance.md,
// "Geometric scenes"). The harness is crp::bench::run_scene (bench/); this
// file declares the options and prints the markdown table (progress lines go
// to stderr).
#include "command.hpp"
#include "output.hpp"

#include <crp/bench.hpp>
#include <crp/error.hpp>

#include <iostream>
#include <memory>

namespace crp::cli {
namespace {

struct Args : bench::SceneSpec {
  std::string out;
};

int run_scene_bench(const Args& a) {
  const std::string md = bench::run_scene(a, std::cerr);
  write_output("-", md);
  if (!a.out.empty()) write_output(a.out, md);
  return kExitOk;
}

}  // namespace

void add_scene_bench(CLI::App& scene, int* exit_code) {
  auto a = std::make_shared<Args>();
  CLI::App* sub = scene.add_subcommand(
      "bench", "how far the exact solver goes on generated scenes, side by side with a heuristic");
  sub->add_option("--settings", a->settings, "paper settings, e.g. SRN SRO SAN CRN")->capture_default_str();
  sub->add_option("--sizes", a->sizes, "object counts, 1..100")->capture_default_str();
  sub->add_option("--seeds", a->seeds, "scenes per (setting, n): generator seeds 1..K")->capture_default_str();
  sub->add_option("--exits", a->exits, "exits per scene, 1..4")->capture_default_str();
  sub->add_option("--time-limit", a->time_limit, "wall-clock limit per solver run, seconds")->capture_default_str();
  sub->add_option("--probes", a->probes, "random removed sets for the per-query oracle time")->capture_default_str();
  sub->add_option("--exact", a->exact, "exact solver spec")->capture_default_str();
  sub->add_option("--heuristic", a->heuristic, "heuristic solver spec")->capture_default_str();
  sub->add_flag("--keep-going", a->keep_going, "run larger n even after every seed hit the limit");
  sub->add_option("-o,--output", a->out, "also write the markdown table here");
  sub->callback([a, exit_code] { *exit_code = run_scene_bench(*a); });
}

}  // namespace crp::cli
