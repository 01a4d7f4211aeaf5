// The paper's experiments (Tang & Yu, Section 6) as resumable sweeps:
// Fig. 11 (exact search on the four settings SRN, SRO, SAN, CRN), Fig. 12
// (SRN: greedy, multi-step, MCTS, exact), Fig. 13 (SRN with three random
// exits: exact, greedy, Voronoi + greedy) and the Section 6.1 bad-case family
// (greedy against the optimum in distance and execution time). One solver
// run is one `Row`; a sweep emits rows in a fixed order and skips the cases
// already present, so a killed sweep resumes where it stopped
// (docs/experiments.md). Plain data and free functions; the command line
// (`crp experiment`) parses options and writes the rows.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace crp::bench {

// What to run. `experiment_defaults` fills the paper's values per figure.
struct ExperimentSpec {
  std::string experiment;              // fig11 | fig12 | fig13 | badcase
  // scene settings: SRN, SRO, ... with optional "+oK" (K obstacles) and "+pF"
  // (a fraction F of Tetris-like pieces), e.g. "SRN+o3" (paper Section 6.1's
  // two extra factors); or "badcase"
  std::vector<std::string> settings;
  std::vector<int> sizes;              // object counts n (badcase: repeats k)
  std::vector<std::uint64_t> seeds;    // scene generator seeds, one case each
  std::vector<std::string> solvers;    // registry specs, "name" or "name:k=v,..."
  int exits = 1;
  std::string exit_placement = "first-top";  // crp::geo::SceneGenSpec::exit_placement
  double time_limit = 400.0;           // seconds per solver run (paper: 400 s per case)
  std::uint64_t max_memory = 0;        // bytes; 0 = the solvers' default cap
  std::uint64_t max_expansions = 0;    // 0 = none; a counted limit (deterministic, for tests)
  bool skip_after_failure = true;      // once a point failed: skip its other cases and larger n
  int shard = 0, shards = 1;           // run the cases whose stable index % shards == shard
};

// The paper's defaults for one experiment; UsageError for an unknown name.
ExperimentSpec experiment_defaults(const std::string& experiment);
// UsageError naming the first bad field (unknown solver, n out of range, ...).
void check_spec(const ExperimentSpec& spec);

// One solver run on one generated scene. `status` is the solver's status
// (optimal, feasible, infeasible, unknown), or "skipped" (not run: its point
// or a smaller n failed) or "error" (the generator failed; `stop_reason` says why).
struct Row {
  std::string experiment, setting;
  int n = 0, repeat = 0, exits = 1;
  std::uint64_t seed = 0;               // the scene generator's seed
  std::string exit_placement = "first-top";
  std::string solver;                   // the spec as given
  std::string solver_name, params;      // registry name; every parameter "k=v,..." (defaults filled in)
  std::uint64_t solver_seed = 1;
  double time_limit = 0;
  std::string status, stop_reason;
  double cost = -1, lower_bound = -1;   // -1: none (no plan / not run)
  double execution_time_s = -1;         // the scene's timing model (docs/scene.md), when it has one
  int steps = 0;
  std::uint64_t expanded = 0, oracle_queries = 0, peak_bytes = 0;
  double time_s = 0, build_s = 0, gen_s = 0;  // solver, oracle build, scene generation (wall clock)
  long peak_rss_kib = -1;               // process peak resident set after the run
};

// A case's identity: the fields that fix what is run. Resume, sharding and
// merge dedup all use it.
std::string row_key(const Row& r);
// A failed case: its point gets no data (a limit hit before the result was
// proved optimal, no plan, an error, skipped).
bool row_failed(const Row& r);

// One JSON object on one line (no newline), fields in a fixed order.
std::string row_to_json(const Row& r);
// Throws InputError("WHERE: ...") for a line that is not a complete row.
Row row_from_json(const std::string& line, const std::string& where);

// The stable index of a case (FNV-1a of its key): the shard is index % shards.
std::uint64_t case_index(const Row& r);

// All cases of a sweep in run order (settings, solvers, n ascending, seeds),
// before sharding, as rows with only the identity fields filled.
std::vector<Row> sweep_cases(const ExperimentSpec& spec);

struct SweepProgress {
  std::size_t done = 0, total = 0;  // cases of this shard handled / to handle
  const Row* row = nullptr;         // the row just handled
  bool resumed = false;             // it was already in the output
};

// Runs this shard's cases in order. `existing` are rows already written
// (resume): their cases are not run again but feed the skip rule as if they
// had just run. `emit` gets each new row at once (the caller appends it).
void run_sweep(const ExperimentSpec& spec, const std::vector<Row>& existing,
               const std::function<void(const Row&)>& emit,
               const std::function<void(const SweepProgress&)>& progress);

// Runs one case (generates the scene, builds the oracle, solves).
Row run_case(const ExperimentSpec& spec, const Row& identity);

// Merge of shards: rows deduplicated by key (the first occurrence wins) and
// sorted by (experiment, setting, solver, exits, n, repeat, seed).
std::vector<Row> merge_rows(const std::vector<Row>& rows);

// "LO:HI[:STEP]" or "A,B,C" (decimal integers); UsageError naming `option`.
std::vector<std::uint64_t> parse_range(const std::string& text, const std::string& option);

}  // namespace crp::bench
