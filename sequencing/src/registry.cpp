// The one solver registry (paper Section 5's algorithms behind one interface).
// Each solver declares its parameters once (configs.hpp); that table drives
// `crp solvers`, the parsing of `--solver name:k=v,...`, every range check
// and the typed config the solver receives.
#include "rollout.hpp"
#include "solvers.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <new>
#include <sstream>

namespace crp {

const std::vector<SolverInfo>& solver_registry() {
  static const std::vector<SolverInfo> all = [] {
    std::vector<SolverInfo> v;
    v.push_back(dp_solver());
    v.push_back(astar_solver());
    v.push_back(greedy_solver());
    v.push_back(lookahead_solver());
    v.push_back(beam_solver());
    v.push_back(mcts_solver());
    v.push_back(voronoi_solver());
    return v;
  }();
  return all;
}

const SolverInfo* find_solver(std::string_view name) {
  for (const auto& s : solver_registry())
    if (s.name == name) return &s;
  return nullptr;
}

namespace {
std::string known_solvers() {
  std::string out;
  for (const auto& s : solver_registry()) out += (out.empty() ? "" : ", ") + s.name;
  return out;
}
std::string format_number(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}
}  // namespace

SolverChoice parse_solver_spec(std::string_view spec) {
  auto colon = spec.find(':');
  std::string name(spec.substr(0, colon));
  SolverChoice choice;
  choice.info = find_solver(name);
  if (!choice.info) throw UsageError("unknown solver '" + name + "' (known: " + known_solvers() + ")");
  for (const auto& p : choice.info->params) choice.params[p.name] = p.def;
  if (colon == std::string_view::npos) return choice;
  std::string_view rest = spec.substr(colon + 1);
  while (!rest.empty()) {
    auto comma = rest.find(',');
    std::string_view kv = rest.substr(0, comma);
    rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    auto eq = kv.find('=');
    if (eq == std::string_view::npos || eq == 0)
      throw UsageError("solver parameter '" + std::string(kv) + "' is not of the form key=value");
    std::string key(kv.substr(0, eq));
    std::string val(kv.substr(eq + 1));
    const ParamSpec* ps = nullptr;
    for (const auto& p : choice.info->params)
      if (p.name == key) ps = &p;
    if (!ps) {
      std::string keys;
      for (const auto& p : choice.info->params) keys += (keys.empty() ? "" : ", ") + p.name;
      throw UsageError("solver '" + name + "' has no parameter '" + key + "'" +
                       (keys.empty() ? std::string(" (it takes none)") : " (parameters: " + keys + ")"));
    }
    if (!ps->choices.empty()) {  // a named choice: the value is the name's index
      const auto it = std::find(ps->choices.begin(), ps->choices.end(), val);
      if (it == ps->choices.end()) {
        std::string names;
        for (const auto& c : ps->choices) names += (names.empty() ? "" : "|") + c;
        throw UsageError("parameter " + name + ":" + key + " must be one of " + names + ", got '" + val + "'");
      }
      choice.params[key] = static_cast<double>(it - ps->choices.begin());
      continue;
    }
    char* end = nullptr;
    double x = std::strtod(val.c_str(), &end);
    if (val.empty() || end != val.c_str() + val.size() || !std::isfinite(x))
      throw UsageError("parameter " + name + ":" + key + " must be a number, got '" + val + "'");
    if (ps->integer && x != std::floor(x))
      throw UsageError("parameter " + name + ":" + key + " must be an integer, got '" + val + "'");
    if (x < ps->lo || x > ps->hi)
      throw UsageError("parameter " + name + ":" + key + "=" + val + " is out of range [" +
                       format_number(ps->lo) + ", " + format_number(ps->hi) + "]");
    choice.params[key] = x;
  }
  return choice;
}

namespace {

// An allocation the solver's tables could not get (std::bad_alloc) is a
// memory limit the budget did not foresee (docs/solvers.md, "Limits and what
// they return"): the tables are gone once the exception has unwound, and the
// greedy rollout from the start, which holds one plan, gives the answer with
// stop_reason memory-limit. Should the rollout itself run out, the exception
// goes to the caller (the CLI reports it, docs/formats.md "Exit codes").
Result out_of_memory(const Problem& p) {
  Result r;
  std::vector<Step> steps;
  r.stop_reason = "memory-limit";
  if (kit::greedy_rollout(p, ObjectSet(p.num_objects()), p.start(), steps) != kit::RolloutEnd::complete) {
    r.status = Status::infeasible;  // a dead end proves that no plan exists (paper Prop. 1)
    return r;
  }
  r.status = Status::feasible;
  r.cost = kit::steps_cost(steps);
  r.steps = std::move(steps);
  return r;
}

}  // namespace

Result solve(const Problem& p, const SolverChoice& choice, const RunOptions& opt) {
  if (!choice.info) throw UsageError("no solver chosen");
  RunOptions o = opt;
  if (o.limits.started == std::chrono::steady_clock::time_point{}) o.limits.started = std::chrono::steady_clock::now();
  Result r;
  try {
    r = choice.info->run(p, choice.params, o);
  } catch (const std::bad_alloc&) {
    r = out_of_memory(p);
  }
  r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - o.limits.started).count();
  return r;
}

}  // namespace crp
