// `crp bench`: the benchmark of docs/performance.md on random abstract
// instances (and, with --gadgets, the reduction's gadget instances), and
// `crp bench lmcut FILE...`, astar's root bound against the LM-cut value of
// the whole planning task (docs/performance.md, "The root bound against
// LM-cut"). The harnesses are crp::bench::run_abstract and run_lmcut
// (bench/); this file declares the options and prints the progress lines and
// the markdown tables.
#include "command.hpp"
#include "output.hpp"

#include <crp/bench.hpp>
#include <crp/error.hpp>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace crp::cli {
namespace {

struct BenchArgs : bench::AbstractSpec {
  std::string out;
};

int run_bench(const BenchArgs& a) {
  const std::string md = bench::run_abstract(a, std::cout);
  std::cout << "\n" << md;
  if (!a.out.empty()) write_output(a.out, md);
  return kExitOk;
}

struct LmcutArgs {
  std::vector<std::string> files;
  double time_limit = 30.0;
  std::string out = "-";
};

void add_bench_lmcut(CLI::App& bench, int* exit_code) {
  auto a = std::make_shared<LmcutArgs>();
  CLI::App* sub = bench.add_subcommand(
      "lmcut", "astar's root bound against the LM-cut value of the instance's planning task (crp export pddl)");
  sub->add_option("FILE", a->files, "crp-abstract instances")->required();
  sub->add_option("--time-limit", a->time_limit, "seconds for astar to prove the optimum, per instance")
      ->capture_default_str();
  sub->add_option("-o,--output", a->out, "where the markdown table goes (progress lines go to stderr)")
      ->capture_default_str();
  sub->callback([a, exit_code] {
    write_output(a->out, bench::run_lmcut(a->files, a->time_limit, std::cerr));
    *exit_code = kExitOk;
  });
}

}  // namespace

void add_bench(CLI::App& root, int* exit_code) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* sub = root.add_subcommand("bench", "benchmark the exact solvers (dp, astar) against each other and the heuristics' gaps on random instances");
  sub->add_flag("--quick", a->quick, "n = 10, 20 only, at most 2 seeds and 5 s per run");
  sub->add_option("--seeds", a->seeds, "instances per (n, exits)")->capture_default_str();
  sub->add_option("--time-limit", a->time_limit, "wall-clock limit per solver run, seconds")->capture_default_str();
  sub->add_option("--max-gib", a->max_gib, "memory cap of each solver's tables, GiB")->capture_default_str();
  sub->add_option("--sizes", a->sizes, "object counts (default 10 20 30 40 60)");
  sub->add_option("--exact", a->exact, "exact solvers to compare by name (no parameters), the first as reference (default: every exact solver of `crp solvers`)");
  sub->add_option("-o,--output", a->out, "also write the markdown table here");
  sub->add_flag("--gadgets", a->gadgets, "also run the exact solvers on the reduction's gadget instances");
  add_bench_lmcut(*sub, exit_code);
  sub->callback([a, sub, exit_code] {
    if (sub->get_subcommands().empty()) *exit_code = run_bench(*a);
  });
}

}  // namespace crp::cli
