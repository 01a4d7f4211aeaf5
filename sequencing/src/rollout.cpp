// The move order and the shared greedy rollout (see rollout.hpp; paper
// Section 5.2 and Prop. 1).
#include "rollout.hpp"

#include <algorithm>

namespace crp::kit {

bool before(const Candidate& a, const Candidate& b) {
  if (a.step != b.step) return a.step < b.step;
  if (a.move.object != b.move.object) return a.move.object < b.move.object;
  return a.move.option < b.move.option;
}

void candidates(const Problem& p, const ObjectSet& removed, int exit, std::vector<Move>& scratch,
                std::vector<Candidate>& out) {
  scratch.clear();
  out.clear();
  p.available(removed, scratch);
  for (const auto& m : scratch) {
    if (m.object < 0 || m.object >= removed.size() || removed.has(m.object)) continue;
    out.push_back(Candidate{m, p.travel(exit, m.enter) + m.cost});
  }
  std::sort(out.begin(), out.end(), before);
}

Step to_step(const Candidate& c) {
  return Step{c.move.object, c.move.option, c.move.enter, c.move.leave, c.step};
}

std::uint64_t rollout_bytes(int n) {
  return static_cast<std::uint64_t>(n) * sizeof(Step) + static_cast<std::uint64_t>(ObjectSet(n).words()) * 8u;
}

RolloutEnd greedy_rollout(const Problem& p, ObjectSet removed, int exit, std::vector<Step>& steps,
                          Budget* budget, const Budget* deadline) {
  const int n = p.num_objects();
  const std::uint64_t bytes = budget ? rollout_bytes(n) : 0;
  std::vector<Move> moves;
  for (int left = n - removed.count(); left > 0; --left) {
    if (budget && !budget->spend(1, bytes)) return RolloutEnd::stopped;
    if (deadline && !deadline->may_complete()) return RolloutEnd::stopped;
    moves.clear();
    p.available(removed, moves);
    bool found = false;
    Candidate best;
    for (const auto& m : moves) {
      if (m.object < 0 || m.object >= n || removed.has(m.object)) continue;
      const Candidate c{m, p.travel(exit, m.enter) + m.cost};
      if (!found || before(c, best)) best = c;
      found = true;
    }
    if (!found) return RolloutEnd::dead_end;
    steps.push_back(to_step(best));
    removed.add(best.move.object);
    exit = best.move.leave;
  }
  return RolloutEnd::complete;
}

double steps_cost(const std::vector<Step>& steps) {
  double total = 0.0;
  for (const Step& s : steps) total += s.cost;
  return total;
}

Result no_plan_in_time(int n) {
  Result r;
  r.status = Status::unknown;
  r.lower_bound = 0.0;
  r.stop_reason = "time-limit";
  r.stored = 1;
  r.peak_bytes = rollout_bytes(n);
  return r;
}

}  // namespace crp::kit
