// `crp bench`: the benchmark of docs/performance.md on random abstract
// instances (and, with --gadgets, the reduction's gadget instances). The
// harness is crp::bench::run_abstract (bench/); this file declares the
// options and prints the progress lines and the markdown table.
#include "command.hpp"
#include "output.hpp"

#include <crp/bench.hpp>
#include <crp/error.hpp>

#include <iostream>
#include <memory>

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

}  // namespace

void add_bench(CLI::App& root, int* exit_code) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* sub = root.add_subcommand("bench", "benchmark the exact solvers (dp, astar) against each other and the heuristics' gaps on random instances");
  sub->add_flag("--quick", a->quick, "n = 10, 20 only, at most 2 seeds and 5 s per run");
  sub->add_option("--seeds", a->seeds, "instances per (n, exits)")->capture_default_str();
  sub->add_option("--time-limit", a->time_limit, "wall-clock limit per solver run, seconds")->capture_default_str();
  sub->add_option("--max-gib", a->max_gib, "memory cap of each solver's tables, GiB")->capture_default_str();
  sub->add_option("--sizes", a->sizes, "object counts (default 10 20 30 40 60)");
  sub->add_option("--exact", a->exact, "exact solvers to compare, the first as reference (default: every exact solver of `crp solvers`)");
  sub->add_option("-o,--output", a->out, "also write the markdown table here");
  sub->add_flag("--gadgets", a->gadgets, "also run the exact solvers on the reduction's gadget instances");
  sub->callback([a, exit_code] { *exit_code = run_bench(*a); });
}

}  // namespace crp::cli
