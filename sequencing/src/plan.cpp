// A solver's Result as a crp-plan v1 document (docs/formats.md#crp-plan):
// resolves object and exit names through the oracle, records the solver, its
// parameters (integers as integers) and the seed actually used, then hands
// the plain PlanRecord to the data layer's writer.
#include <crp/solver.hpp>

#include <cmath>

namespace crp {

nlohmann::json plan_to_json(const Problem& p, std::string_view instance_name, const SolverChoice& choice,
                            const RunOptions& opt, const Result& r) {
  PlanRecord rec;
  rec.instance = std::string(instance_name);
  rec.solver = choice.info ? choice.info->name : "";
  for (const auto& [k, v] : choice.params) {
    const ParamSpec* spec = nullptr;
    if (choice.info)
      for (const auto& s : choice.info->params)
        if (s.name == k) spec = &s;
    if (spec && !spec->choices.empty()) rec.params[k] = spec->choices.at(static_cast<std::size_t>(std::llround(v)));
    else if (spec && spec->integer) rec.params[k] = static_cast<long long>(std::llround(v));
    else rec.params[k] = v;
  }
  rec.seed = opt.seed;
  // A solver's own `seed` parameter overrides the run seed; 0 means "not given"
  // (mcts: seed 0 = use --seed), so the plan records the seed actually used.
  if (auto it = choice.params.find("seed"); it != choice.params.end() && it->second != 0)
    rec.seed = static_cast<std::uint64_t>(it->second);
  rec.status = std::string(status_name(r.status));
  rec.cost = r.cost;
  rec.lower_bound = r.lower_bound;
  rec.time_s = r.time_s;
  rec.expanded = r.expanded;
  rec.stored = r.stored;
  rec.peak_bytes = r.peak_bytes;
  rec.stop_reason = r.stop_reason;
  rec.deferred = r.deferred;
  for (const auto& s : r.steps)
    rec.steps.push_back({p.object_name(s.object), s.option, p.exit_name(s.enter), p.exit_name(s.leave), s.cost});
  return plan_record_to_json(rec);
}

}  // namespace crp
