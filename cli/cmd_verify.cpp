// `crp verify reduction`: the checker of the NP-hardness construction
// (paper Section 4.4, Lemma 1, Theorem 1, Corollary 1) over files, random
// formulas or every small formula (MPSAT enumerator), with 3 and/or 2 exits.
// Failures are shrunk by delta debugging and written as DIMACS + the plan
// that breaks the claim. Exit 0 only if every check passed. docs/reduction.md.
// The campaign itself is crp::verify::run_campaign (crp_verify); this file
// declares the options and prints.
#include "command.hpp"
#include "output.hpp"

#include <crp/error.hpp>
#include <crp/verify.hpp>

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>

namespace crp::cli {
namespace {

// The campaign's settings plus what only the command line decides.
struct VerifyArgs : verify::CampaignSpec {
  std::string report;
  bool no_progress = false;
  std::string base_model_text = "continuous";  // --base-model
};

int run_verify(VerifyArgs a) {
  a.discrete_base = a.base_model_text == "discrete";
  verify::CampaignIO io;
  io.log = &std::cerr;
  io.progress = !a.no_progress && isatty(2);
  io.write_file = [](const std::string& path, const std::string& text) {
    make_directories(std::filesystem::path(path).parent_path().string());
    write_output(path, text);
  };
  const verify::CampaignResult r = verify::run_campaign(a, io);
  std::cout << r.summary;
  if (!a.report.empty()) write_output(a.report, r.report_json);
  return r.passed ? kExitOk : kExitInvalid;
}

}  // namespace

void add_verify(CLI::App& root, int* exit_code) {
  CLI::App* v = root.add_subcommand("verify", "cross-validation harnesses");
  v->require_subcommand(1);
  auto a = std::make_shared<VerifyArgs>();
  CLI::App* c = v->add_subcommand("reduction", "check Lemma 1 / Theorem 1 / Corollary 1 of the reduction against CryptoMiniSat");
  c->add_option("files", a->files, "MPSAT formulas to check");
  c->add_option("--random", a->random, "check N random formulas");
  c->add_option("--vars-min", a->vars_min, "random: fewest variables (default 1)");
  c->add_option("--vars-max", a->vars_max, "random: most variables (default 5)");
  c->add_option("--clauses-min", a->clauses_min, "random: fewest clauses (default 1)");
  c->add_option("--clauses-max", a->clauses_max, "random: most clauses (default 6)");
  c->add_option("--seed", a->seed, "seed of the random formulas and the shuffles (default 1)");
  c->add_flag("--exhaustive", a->exhaustive, "check every valid formula up to --max-vars / --max-clauses");
  c->add_option("--max-vars", a->max_vars, "exhaustive: most variables (default 3)");
  c->add_option("--max-clauses", a->max_clauses, "exhaustive: most clauses (default 4)");
  c->add_option("--exits", a->exits, "3, 2 or both (default 3)");
  c->add_option("--report", a->report, "write a JSON report");
  c->add_option("--counterexample-dir", a->cex_dir, "where shrunk counterexamples go (default ./counterexamples)");
  c->add_flag("--no-progress", a->no_progress, "no progress bar on stderr");
  c->add_flag("--no-shrink", a->no_shrink, "write failing formulas as found");
  c->add_option("--construction", a->construction, "normalised (default) or paper (the raw reading)");
  c->add_option("--gray", a->gray, "lowest (default) or all");
  c->add_flag("--no-extras", a->no_extras, "omit the post-cap options beyond the reading");
  c->add_option("--solver", a->solver, "exact solver for the optimum (default astar)");
  c->add_option("--dp-max", a->dp_max, "also solve with dp up to this many objects (default 0: never)");
  c->add_option("--allplans-max", a->allplans_max, "exhaustive plan-space check up to this many objects (default 16, at most 22)")
      ->check(CLI::Range(0, 22));
  c->add_option("--permutations", a->permutations, "extra exact solves on shuffled copies (default 1)");
  c->add_option("--models", a->models, "forward certificates for at most this many models (default 64)");
  c->add_option("--max-states", a->max_states, "exact solver's stored-state cap (default 5e6)");
  c->add_option("--max-expansions", a->max_expansions, "exact solver's expansion budget (default none)");
  c->add_flag("--geometric", a->geometric, "check the gadgets built as a scene with the motion/grasp pipeline");
  c->add_option("--base-model", a->base_model_text,
                "--geometric: the scenes' base model, continuous (default: anywhere on the reach circle) or discrete ([0])")
      ->check(CLI::IsMember({"continuous", "discrete"}));
  c->add_option("--rrt-iterations", a->rrt_iterations,
                "--geometric: RRT* iterations per leg of the replay checker (default 3000; 0: exact replay only)");
  c->callback([a, exit_code] { *exit_code = run_verify(*a); });
}

}  // namespace crp::cli
