// `crp bench --gadgets`: the exact solvers on the reduction's gadget
// instances (paper Section 4, Theorem 1: three exits M, L, R) built from
// random MPSAT formulas (mpsat::generate); docs/performance.md.
#include "runs.hpp"

#include <crp/bench.hpp>
#include <crp/format.hpp>
#include <crp/mpsat.hpp>
#include <crp/reduction.hpp>

#include <algorithm>
#include <ostream>
#include <sstream>

namespace crp::bench {
namespace {

// The gadget instance of seed slot i: formulas whose pure-literal
// normalisation leaves almost nothing (fewer than 10 objects) are skipped,
// the next seed is taken.
reduction::Reduced gadget_instance(int vars, int clauses, int i, std::uint64_t* seed) {
  mpsat::GenSpec g;
  g.vars = vars;
  g.clauses = clauses;
  g.seed = static_cast<std::uint64_t>(100 * vars + 10 * i + 1);
  reduction::Reduced red = reduction::reduce(mpsat::generate(g));
  for (int tries = 0; red.instance.objects.size() < 10 && tries < 9; ++tries) {
    ++g.seed;
    red = reduction::reduce(mpsat::generate(g));
  }
  *seed = g.seed;
  return red;
}

std::string header(const Plan& p) {
  std::ostringstream md;
  md << "\nGadget instances of the reduction (`crp::reduction::reduce`, 3 exits, default Params) from "
        "`mpsat::generate` formulas (vars, clauses; seed = 100 vars + 10 i + 1, or the next ones while the "
        "instance has fewer than 10 objects):\n\n";
  std::size_t cols = 3;
  md << "| vars | clauses | objects (median) |";
  for (const auto* s : p.exact) {
    md << " " << s->name << " solved | " << s->name << " time (median) | " << s->name << " expanded |";
    cols += 3;
  }
  if (p.exact.size() > 1) md << " expansions " << p.exact[0]->name << "/" << p.exact[1]->name << " |", ++cols;
  md << "\n|";
  for (std::size_t i = 0; i < cols; ++i) md << "---|";
  md << "\n";
  return md.str();
}

std::string shape_row(Plan& p, int vars, int clauses, std::ostream& log) {
  std::vector<std::vector<Run>> runs(p.exact.size());
  std::vector<double> objs, ratios;
  for (int i = 0; i < p.seeds; ++i) {
    std::uint64_t seed = 0;
    const reduction::Reduced red = gadget_instance(vars, clauses, i, &seed);
    const AbstractProblem prob(red.instance);
    objs.push_back(prob.num_objects());
    p.ro.seed = seed;
    std::vector<Result> ex;
    for (const auto* s : p.exact) ex.push_back(solve(prob, parse_solver_spec(s->name), p.ro));
    for (std::size_t e = 0; e < ex.size(); ++e)
      log << "  gadget vars=" << vars << " clauses=" << clauses << " seed=" << seed
          << " objects=" << prob.num_objects() << " " << run_fields(p, *p.exact[e], ex[e])
          << (ex[e].stop_reason.empty() ? "" : " stop=" + ex[e].stop_reason) << "\n";
    for (std::size_t e = 1; e < ex.size(); ++e)
      if (ex[0].status == Status::optimal && ex[e].status == Status::optimal) {
        check_agree(ex[0], ex[e], "bench: " + p.exact[0]->name + " and " + p.exact[e]->name +
                                      " disagree on gadget seed " + std::to_string(seed));
        if (e == 1) ratios.push_back(static_cast<double>(ex[0].expanded) / std::max<double>(1.0, ex[1].expanded));
      }
    for (std::size_t e = 0; e < ex.size(); ++e) runs[e].push_back(Run{ex[e]});
  }
  auto expanded = [](const Result& r) { return static_cast<double>(r.expanded); };
  std::ostringstream md;
  md << "| " << vars << " | " << clauses << " | " << fmt::fixed(median(objs), 0) << " |";
  for (const auto& v : runs)
    md << " " << solved_cell(v) << " | " << median_time_cell(v, p.limit) << " | " << fmt::count(median_of(v, expanded))
       << " |";
  if (p.exact.size() > 1) md << " " << (ratios.empty() ? std::string("-") : fmt::fixed(median(ratios), 0) + "x") << " |";
  md << "\n";
  log.flush();
  return md.str();
}

}  // namespace

std::string gadget_tables(Plan p, std::ostream& log) {
  std::string md = header(p);
  const std::vector<std::pair<int, int>> shapes = {{4, 4}, {6, 8}, {10, 15}, {14, 24}};
  for (const auto& [vars, clauses] : shapes) md += shape_row(p, vars, clauses, log);
  return md;
}

}  // namespace crp::bench
