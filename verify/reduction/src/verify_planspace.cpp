// Exhaustive plan space of a small crp-abstract instance, for the backward
// certificate of the reduction (proof of Theorem 1: "any plan of cost <= T
// decodes to a satisfying assignment"). Instead of trusting one solver's
// plan, it builds the shortest costs from the start g(R, e) and to the goal
// h(R, e) over every (removed set, exit) state (the semantics of shared spec
// crp-abstract.md, its own travel closure, nothing shared with the solvers)
// and visits every state from which a pivot object (the cap) can be removed
// on some plan of cost <= limit.
#include <crp/verify.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace crp::verify {

namespace {

struct Op {
  int enter, leave;
  double cost;
  std::uint32_t req;  // objects that must be gone, as a bitmask
};

// The instance as bitmask data, and the two tables over (removed set, exit):
// g = cheapest cost from the start, h = cheapest cost to the goal.
struct Tables {
  int N = 0, E = 0, start = 0;
  std::uint32_t full = 0;
  std::vector<std::vector<double>> T;  // own shortest-path closure of the exit travel
  std::vector<std::vector<Op>> ops;    // per object
  std::vector<double> g, h;
  std::size_t at(std::uint32_t mask, int e) const { return std::size_t(mask) * E + e; }
};

Tables prepare(const Instance& inst) {
  Tables t;
  t.N = static_cast<int>(inst.objects.size());
  t.E = static_cast<int>(inst.exits.size());
  t.start = inst.start;
  if (t.N > 22) throw std::logic_error("plan_space: at most 22 objects");
  t.T = inst.exit_travel;
  if (t.T.empty()) t.T = {{0.0}};
  for (int k = 0; k < t.E; ++k)
    for (int i = 0; i < t.E; ++i)
      for (int j = 0; j < t.E; ++j) t.T[i][j] = std::min(t.T[i][j], t.T[i][k] + t.T[k][j]);
  t.ops.resize(t.N);
  for (int k = 0; k < t.N; ++k)
    for (const Option& o : inst.objects[k].options) {
      std::uint32_t req = 0;
      for (int q : o.requires_) req |= 1u << q;
      t.ops[k].push_back({o.enter, o.leave, o.cost, req});
    }
  t.full = t.N == 32 ? ~0u : ((1u << t.N) - 1);
  const std::size_t S = std::size_t{1} << t.N;
  t.g.assign(S * t.E, kInf);
  t.h.assign(S * t.E, kInf);
  return t;
}

// g over every reachable state, in increasing masks; counts the states and
// reads the optimum off the full set.
void forward_table(Tables& t, PlanSpace& out) {
  t.g[std::size_t(t.start)] = 0.0;
  for (std::uint32_t mask = 0; mask <= t.full; ++mask) {
    for (int e = 0; e < t.E; ++e) {
      const double ge = t.g[t.at(mask, e)];
      if (ge == kInf) continue;
      ++out.states;
      for (int k = 0; k < t.N; ++k) {
        if (mask >> k & 1u) continue;
        const std::uint32_t nm = mask | (1u << k);
        for (const Op& o : t.ops[k]) {
          if (o.req & ~mask) continue;
          double& x = t.g[t.at(nm, o.leave)];
          x = std::min(x, ge + t.T[e][o.enter] + o.cost);
        }
      }
    }
    if (mask == t.full) break;
  }
  for (int e = 0; e < t.E; ++e) out.opt = std::min(out.opt, t.g[t.at(t.full, e)]);
}

// h over every state, in decreasing masks (0 on the full set).
void backward_table(Tables& t) {
  for (int e = 0; e < t.E; ++e) t.h[t.at(t.full, e)] = 0.0;
  for (std::uint32_t mask = t.full; mask-- > 0;) {
    for (int e = 0; e < t.E; ++e) {
      double best = kInf;
      for (int k = 0; k < t.N; ++k) {
        if (mask >> k & 1u) continue;
        const std::uint32_t nm = mask | (1u << k);
        for (const Op& o : t.ops[k]) {
          if (o.req & ~mask) continue;
          best = std::min(best, t.T[e][o.enter] + o.cost + t.h[t.at(nm, o.leave)]);
        }
      }
      t.h[t.at(mask, e)] = best;
    }
  }
}

// A cheapest plan prefix from the start to state (mask, e), rebuilt from g.
std::vector<Step> path_to(const Tables& t, std::uint32_t mask, int e, double tol) {
  std::vector<Step> head;
  std::uint32_t cm = mask;
  int ce = e;
  while (cm != 0 || ce != t.start) {
    bool found = false;
    const double gc = t.g[t.at(cm, ce)];
    for (int k = 0; k < t.N && !found; ++k) {
      if (!(cm >> k & 1u)) continue;
      const std::uint32_t pm = cm & ~(1u << k);
      for (std::size_t oi = 0; oi < t.ops[k].size() && !found; ++oi) {
        const Op& o = t.ops[k][oi];
        if (o.leave != ce || (o.req & ~pm)) continue;
        for (int pe = 0; pe < t.E && !found; ++pe) {
          const double gp = t.g[t.at(pm, pe)];
          if (gp == kInf || !(std::fabs(gp + t.T[pe][o.enter] + o.cost - gc) <= tol)) continue;
          head.push_back({k, static_cast<int>(oi), o.enter, o.leave, t.T[pe][o.enter] + o.cost});
          cm = pm;
          ce = pe;
          found = true;
        }
      }
    }
    if (!found) throw std::logic_error("plan_space: cannot rebuild the path to a state");
  }
  std::reverse(head.begin(), head.end());
  return head;
}

// A cheapest plan suffix from state (mask, e) to the goal, rebuilt from h.
void path_from(const Tables& t, std::uint32_t mask, int e, double tol, std::vector<Step>& out) {
  std::uint32_t cm = mask;
  int ce = e;
  while (cm != t.full) {
    bool found = false;
    const double hc = t.h[t.at(cm, ce)];
    for (int k = 0; k < t.N && !found; ++k) {
      if (cm >> k & 1u) continue;
      const std::uint32_t nm = cm | (1u << k);
      for (std::size_t oi = 0; oi < t.ops[k].size() && !found; ++oi) {
        const Op& o = t.ops[k][oi];
        if (o.req & ~cm) continue;
        const double c = t.T[ce][o.enter] + o.cost;
        if (!(std::fabs(c + t.h[t.at(nm, o.leave)] - hc) <= tol)) continue;
        out.push_back({k, static_cast<int>(oi), o.enter, o.leave, c});
        cm = nm;
        ce = o.leave;
        found = true;
      }
    }
    if (!found) throw std::logic_error("plan_space: cannot rebuild the path to the goal");
  }
}

// The cheapest plan through state `mask` that removes the pivot there:
// its cost, the exit before the pivot and the pivot's option (-1: none).
struct Through {
  double cost = kInf;
  int exit = -1, option = -1;
};
Through through_pivot(const Tables& t, std::uint32_t mask, int pivot) {
  Through best;
  for (int e = 0; e < t.E; ++e) {
    const double ge = t.g[t.at(mask, e)];
    if (ge == kInf) continue;
    for (std::size_t oi = 0; oi < t.ops[pivot].size(); ++oi) {
      const Op& o = t.ops[pivot][oi];
      if (o.req & ~mask) continue;
      const double tot = ge + t.T[e][o.enter] + o.cost + t.h[t.at(mask | (1u << pivot), o.leave)];
      if (tot < best.cost) best = {tot, e, static_cast<int>(oi)};
    }
  }
  return best;
}

}  // namespace

PlanSpace plan_space(const Instance& inst, int pivot, double limit,
                     const std::function<bool(std::uint32_t, double)>& visit, std::vector<Step>* witness) {
  Tables t = prepare(inst);
  PlanSpace out;
  forward_table(t, out);
  backward_table(t);
  // Visiting: every state before the pivot on a plan <= limit, until the
  // visitor refuses one; its plan is then the witness.
  const double tol = 1e-9 * std::max(1.0, std::fabs(limit));
  for (std::uint32_t mask = 0; mask <= t.full; ++mask) {
    if (!(mask >> pivot & 1u)) {
      const Through b = through_pivot(t, mask, pivot);
      if (b.exit >= 0 && b.cost <= limit + tol && !visit(mask, b.cost)) {
        if (witness) {
          std::vector<Step> plan = path_to(t, mask, b.exit, tol);
          const Op& po = t.ops[pivot][b.option];
          plan.push_back({pivot, b.option, po.enter, po.leave, t.T[b.exit][po.enter] + po.cost});
          path_from(t, mask | (1u << pivot), po.leave, tol, plan);
          *witness = plan;
        }
        return out;
      }
    }
    if (mask == t.full) break;
  }
  return out;
}

}  // namespace crp::verify
