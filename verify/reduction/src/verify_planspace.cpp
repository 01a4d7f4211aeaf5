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

PlanSpace plan_space(const Instance& inst, int pivot, double limit,
                     const std::function<bool(std::uint32_t, double)>& visit, std::vector<Step>* witness) {
  const int N = static_cast<int>(inst.objects.size());
  const int E = static_cast<int>(inst.exits.size());
  if (N > 22) throw std::logic_error("plan_space: at most 22 objects");
  // Own shortest-path closure of the exit travel matrix.
  std::vector<std::vector<double>> T = inst.exit_travel;
  if (T.empty()) T = {{0.0}};
  for (int k = 0; k < E; ++k)
    for (int i = 0; i < E; ++i)
      for (int j = 0; j < E; ++j) T[i][j] = std::min(T[i][j], T[i][k] + T[k][j]);
  struct Op {
    int enter, leave;
    double cost;
    std::uint32_t req;
  };
  std::vector<std::vector<Op>> ops(N);
  for (int k = 0; k < N; ++k)
    for (const Option& o : inst.objects[k].options) {
      std::uint32_t req = 0;
      for (int q : o.requires_) req |= 1u << q;
      ops[k].push_back({o.enter, o.leave, o.cost, req});
    }
  const std::uint32_t full = N == 32 ? ~0u : ((1u << N) - 1);
  const std::size_t S = std::size_t{1} << N;
  std::vector<double> g(S * E, kInf), h(S * E, kInf);
  g[static_cast<std::size_t>(inst.start)] = 0.0;
  PlanSpace out;
  for (std::uint32_t mask = 0; mask <= full; ++mask) {
    for (int e = 0; e < E; ++e) {
      const double ge = g[std::size_t(mask) * E + e];
      if (ge == kInf) continue;
      ++out.states;
      for (int k = 0; k < N; ++k) {
        if (mask >> k & 1u) continue;
        const std::uint32_t nm = mask | (1u << k);
        for (const Op& o : ops[k]) {
          if (o.req & ~mask) continue;
          double& t = g[std::size_t(nm) * E + o.leave];
          t = std::min(t, ge + T[e][o.enter] + o.cost);
        }
      }
    }
    if (mask == full) break;
  }
  for (int e = 0; e < E; ++e) {
    out.opt = std::min(out.opt, g[std::size_t(full) * E + e]);
    h[std::size_t(full) * E + e] = 0.0;
  }
  for (std::uint32_t mask = full; mask-- > 0;) {
    for (int e = 0; e < E; ++e) {
      double best = kInf;
      for (int k = 0; k < N; ++k) {
        if (mask >> k & 1u) continue;
        const std::uint32_t nm = mask | (1u << k);
        for (const Op& o : ops[k]) {
          if (o.req & ~mask) continue;
          best = std::min(best, T[e][o.enter] + o.cost + h[std::size_t(nm) * E + o.leave]);
        }
      }
      h[std::size_t(mask) * E + e] = best;
    }
  }
  const double tol = 1e-9 * std::max(1.0, std::fabs(limit));
  auto close = [&](double a, double b) { return std::fabs(a - b) <= tol; };
  for (std::uint32_t mask = 0; mask <= full; ++mask) {
    if (!(mask >> pivot & 1u)) {
      double best = kInf;
      int be = -1, bo = -1;
      for (int e = 0; e < E; ++e) {
        const double ge = g[std::size_t(mask) * E + e];
        if (ge == kInf) continue;
        for (std::size_t oi = 0; oi < ops[pivot].size(); ++oi) {
          const Op& o = ops[pivot][oi];
          if (o.req & ~mask) continue;
          const double tot = ge + T[e][o.enter] + o.cost + h[std::size_t(mask | (1u << pivot)) * E + o.leave];
          if (tot < best) best = tot, be = e, bo = static_cast<int>(oi);
        }
      }
      if (be >= 0 && best <= limit + tol && !visit(mask, best)) {
        if (witness) {
          // Back from (mask, be) to the start, then the pivot, then forward.
          std::vector<Step> head;
          std::uint32_t cm = mask;
          int ce = be;
          while (cm != 0 || ce != inst.start) {
            bool found = false;
            const double gc = g[std::size_t(cm) * E + ce];
            for (int k = 0; k < N && !found; ++k) {
              if (!(cm >> k & 1u)) continue;
              const std::uint32_t pm = cm & ~(1u << k);
              for (std::size_t oi = 0; oi < ops[k].size() && !found; ++oi) {
                const Op& o = ops[k][oi];
                if (o.leave != ce || (o.req & ~pm)) continue;
                for (int pe = 0; pe < E && !found; ++pe) {
                  const double gp = g[std::size_t(pm) * E + pe];
                  if (gp == kInf || !close(gp + T[pe][o.enter] + o.cost, gc)) continue;
                  head.push_back({k, static_cast<int>(oi), o.enter, o.leave, T[pe][o.enter] + o.cost});
                  cm = pm;
                  ce = pe;
                  found = true;
                }
              }
            }
            if (!found) throw std::logic_error("plan_space: cannot rebuild the path to a state");
          }
          std::reverse(head.begin(), head.end());
          const Op& po = ops[pivot][bo];
          head.push_back({pivot, bo, po.enter, po.leave, T[be][po.enter] + po.cost});
          cm = mask | (1u << pivot);
          ce = po.leave;
          while (cm != full) {
            bool found = false;
            const double hc = h[std::size_t(cm) * E + ce];
            for (int k = 0; k < N && !found; ++k) {
              if (cm >> k & 1u) continue;
              const std::uint32_t nm = cm | (1u << k);
              for (std::size_t oi = 0; oi < ops[k].size() && !found; ++oi) {
                const Op& o = ops[k][oi];
                if (o.req & ~cm) continue;
                const double c = T[ce][o.enter] + o.cost;
                if (!close(c + h[std::size_t(nm) * E + o.leave], hc)) continue;
                head.push_back({k, static_cast<int>(oi), o.enter, o.leave, c});
                cm = nm;
                ce = o.leave;
                found = true;
              }
            }
            if (!found) throw std::logic_error("plan_space: cannot rebuild the path to the goal");
          }
          *witness = head;
        }
        return out;
      }
    }
    if (mask == full) break;
  }
  return out;
}

}  // namespace crp::verify
