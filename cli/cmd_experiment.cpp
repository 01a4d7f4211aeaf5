// `crp experiment fig11|fig12|fig13|badcase|merge`: the paper's Section 6
// experiments (docs/experiments.md). The sweeps live in crp_bench
// (crp/experiment.hpp); this file parses the options, reads the rows already
// in the output (resume), appends each new row through cli/output.hpp as soon
// as it exists, shows progress on stderr, and merges shard files.
#include "command.hpp"
#include "output.hpp"

#include <crp/error.hpp>
#include <crp/experiment.hpp>
#include <crp/format.hpp>
#include <crp/input.hpp>

#include <iostream>
#include <memory>
#include <sys/stat.h>
#include <unistd.h>

namespace crp::cli {
namespace {

struct Args {
  std::vector<std::string> settings, solvers;
  std::string objects, seeds, shard, max_memory, exit_placement, out;
  int exits = 0;
  double time_limit = 0;
  std::uint64_t max_expansions = 0;
  bool no_skip = false, progress = false;
};

// The rows of one JSON-lines file. `tolerate_tail`: a last line without its
// newline is a write cut short by a kill; it is dropped (and *cut set).
std::vector<bench::Row> read_rows(const std::string& path, bool tolerate_tail, bool* cut) {
  const std::string text = input::read_file(path);
  std::vector<bench::Row> rows;
  std::size_t p0 = 0, line = 0;
  while (p0 < text.size()) {
    ++line;
    std::size_t p = text.find('\n', p0);
    if (p == std::string::npos && tolerate_tail) {
      *cut = true;
      break;
    }
    if (p == std::string::npos) p = text.size();
    rows.push_back(bench::row_from_json(text.substr(p0, p - p0), path + ":" + std::to_string(line)));
    p0 = p + 1;
  }
  return rows;
}

bench::ExperimentSpec make_spec(const std::string& name, const Args& a, CLI::App* sub) {
  bench::ExperimentSpec s = bench::experiment_defaults(name);
  if (sub->count("--settings")) s.settings = a.settings;
  if (sub->count("--solvers")) s.solvers = a.solvers;
  if (sub->count("--objects")) {
    s.sizes.clear();
    for (auto v : bench::parse_range(a.objects, "--objects")) s.sizes.push_back(static_cast<int>(v));
  }
  if (sub->count("--seeds")) s.seeds = bench::parse_range(a.seeds, "--seeds");
  if (sub->count("--exits")) s.exits = a.exits;
  if (sub->count("--exit-placement")) s.exit_placement = a.exit_placement;
  if (sub->count("--time-limit")) s.time_limit = a.time_limit;
  if (sub->count("--max-memory")) s.max_memory = parse_memory_size(a.max_memory);
  if (sub->count("--max-expansions")) {
    if (a.max_expansions == 0) throw UsageError("--max-expansions must be at least 1");
    s.max_expansions = a.max_expansions;
  }
  s.skip_after_failure = !a.no_skip;
  if (sub->count("--shard")) {
    const auto slash = a.shard.find('/');
    const std::string bad = "--shard must be i/N with 0 <= i < N, got '" + a.shard + "'";
    if (slash == std::string::npos) throw UsageError(bad);
    std::vector<std::uint64_t> i, n;
    try {
      i = bench::parse_range(a.shard.substr(0, slash), "--shard");
      n = bench::parse_range(a.shard.substr(slash + 1), "--shard");
    } catch (const UsageError&) {
      throw UsageError(bad);
    }
    if (i.size() != 1 || n.size() != 1 || n[0] < 1 || i[0] >= n[0] || n[0] > 100000) throw UsageError(bad);
    s.shard = static_cast<int>(i[0]);
    s.shards = static_cast<int>(n[0]);
  }
  bench::check_spec(s);
  return s;
}

void show(const bench::SweepProgress& p, bool tty) {
  const bench::Row& r = *p.row;
  std::cerr << (tty ? "\r\033[K" : "") << "[" << p.done << "/" << p.total << "] " << r.setting << " n=" << r.n
            << " seed=" << r.seed << " " << r.solver << ": " << r.status
            << (r.stop_reason.empty() ? "" : " (" + r.stop_reason + ")")
            << (r.cost >= 0 ? " cost=" + fmt::general(r.cost) : "")
            << (p.resumed ? " (already in the output)" : " time=" + fmt::fixed(r.time_s, 2) + "s")
            << (tty && p.done < p.total ? "" : "\n") << std::flush;
}

int run_experiment(const std::string& name, const Args& a, CLI::App* sub) {
  const bench::ExperimentSpec spec = make_spec(name, a, sub);  // UsageError before any file is touched
  if (a.out.empty() || a.out == "-") throw UsageError("-o must name a file: rows are appended to it");
  std::vector<bench::Row> existing;
  struct stat st {};
  if (::stat(a.out.c_str(), &st) == 0) {
    bool cut = false;
    existing = read_rows(a.out, true, &cut);
    if (cut) {  // drop the partial last line before appending after it
      std::string text;
      for (const auto& r : existing) text += bench::row_to_json(r) + "\n";
      write_output(a.out, text);
      std::cerr << "crp experiment: " << a.out << ": dropped a partial last line (an interrupted write)\n";
    }
  }
  const bool tty = ::isatty(2) != 0;
  std::size_t written = 0, skipped = 0, resumed = 0;
  bench::run_sweep(
      spec, existing,
      [&](const bench::Row& r) {
        append_line(a.out, bench::row_to_json(r));
        ++written;
        skipped += r.status == "skipped";
      },
      [&](const bench::SweepProgress& p) {
        resumed += p.resumed;
        if (tty || a.progress) show(p, tty);
      });
  std::cout << "crp experiment " << name << ": " << written << " rows appended to " << a.out << " (" << skipped
            << " skipped after a failure), " << resumed << " already present\n";
  return kExitOk;
}

void add_sweep(CLI::App& parent, const std::string& name, const std::string& help, int* exit_code) {
  auto a = std::make_shared<Args>();
  CLI::App* sub = parent.add_subcommand(name, help);
  const bench::ExperimentSpec d = bench::experiment_defaults(name);
  sub->add_option("-o,--output", a->out, "JSON-lines file the rows are appended to (rerun: resume)")->required();
  sub->add_option("--settings", a->settings, "scene settings (default: the paper's)");
  sub->add_option("--objects", a->objects, "object counts LO:HI[:STEP] or a list (badcase: repeats k)");
  sub->add_option("--seeds", a->seeds, "scene generator seeds LO:HI or a list (default 1:20)");
  sub->add_option("--solvers", a->solvers, "solver specs, e.g. greedy lookahead:k=2 astar");
  sub->add_option("--exits", a->exits, "exits per scene (default " + std::to_string(d.exits) + ")");
  sub->add_option("--exit-placement", a->exit_placement, "first-top or random (default " + d.exit_placement + ")");
  sub->add_option("--time-limit", a->time_limit, "seconds per solver run (default 400, the paper's)");
  sub->add_option("--max-memory", a->max_memory, "memory cap per solver run, e.g. 4G (default: half the RAM)");
  sub->add_option("--max-expansions", a->max_expansions, "a counted expansion limit per run (deterministic)");
  sub->add_option("--shard", a->shard, "i/N: run only the cases whose stable index % N == i");
  sub->add_flag("--no-skip", a->no_skip, "run every case, even after its point or a smaller n failed");
  sub->add_flag("--progress", a->progress, "progress lines on stderr even when it is not a terminal");
  sub->callback([name, a, sub, exit_code] { *exit_code = run_experiment(name, *a, sub); });
}

void add_merge(CLI::App& parent, int* exit_code) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  CLI::App* sub = parent.add_subcommand("merge", "join shard files: rows deduplicated, in a fixed order");
  sub->add_option("FILES", *files, "JSON-lines files of crp experiment")->required();
  sub->add_option("-o,--output", *out, "merged file (default: stdout)");
  sub->callback([files, out, exit_code] {
    std::vector<bench::Row> all;
    for (const auto& f : *files) {
      bool cut = false;
      auto rows = read_rows(f, false, &cut);
      all.insert(all.end(), rows.begin(), rows.end());
    }
    std::string text;
    for (const auto& r : bench::merge_rows(all)) text += bench::row_to_json(r) + "\n";
    write_output(*out, text);
    *exit_code = kExitOk;
  });
}

}  // namespace

void add_experiment(CLI::App& root, int* exit_code) {
  CLI::App* e = root.add_subcommand("experiment", "the paper's Section 6 experiments as resumable sweeps");
  e->require_subcommand(1);
  add_sweep(*e, "fig11", "Fig. 11: exact search time and cost on SRN, SRO, SAN, CRN", exit_code);
  add_sweep(*e, "fig12", "Fig. 12: SRN with greedy, multi-step, MCTS and exact search", exit_code);
  add_sweep(*e, "fig13", "Fig. 13: SRN with three random exits: exact, greedy, Voronoi + greedy", exit_code);
  add_sweep(*e, "badcase", "Section 6.1 bad case stacked k times: greedy against the optimum", exit_code);
  add_merge(*e, exit_code);
}

}  // namespace crp::cli
