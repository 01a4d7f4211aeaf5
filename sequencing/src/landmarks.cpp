// Requirement landmarks for the exact solvers' bound (docs/solvers.md
// "Requirement landmarks"). The exit-visiting bound charges every remaining
// object its cheapest option entering inside the visited exit set V and
// never looks at requirements; the paper's own lower-bound argument (Lemma 1,
// Section 4.4: the cap needs every purple, a purple needs a literal object,
// a literal object's cheap end needs a connection that needs it back) is all
// about them. Here the options' excesses over those cheapest costs are put
// into a delete-free task (facts "k removed", one action per requirement
// bound, preconditions its requirements) and bounded with LM-cut (Helmert &
// Domshlak 2009): disjunctive action landmarks with a cost partition.
#include "exact_common.hpp"

#include <algorithm>
#include <cmath>

namespace crp::exact {

Landmarks::Landmarks(const std::vector<std::vector<RequirementBound>>& rbs) : n_(static_cast<int>(rbs.size())) {
  acts_.resize(n_);
  for (int k = 0; k < n_; ++k)
    for (const auto& rb : rbs[k]) {
      Act a{rb.enter, rb.leave, rb.cost, static_cast<int>(reqs_.size()), 0, requirement_class(rb, k, n_)};
      for (int r : rb.requires_)
        if (r >= 0 && r < n_ && r != k) reqs_.push_back(r);
      a.req_end = static_cast<int>(reqs_.size());
      any_requirement_ = any_requirement_ || a.req_end > a.req_begin;
      acts_[k].push_back(a);
    }
  local_.assign(n_, -1);
  key_of_.assign(n_, -1);
}

void Landmarks::set_keys(const std::vector<int>& key_of, int split) {
  key_of_ = key_of;
  split_ = split;
}

// One task per call: the remaining objects' actions entering inside V, with
// their excess costs and their remaining requirements, in flat arrays.
void Landmarks::build_task(const int* rem, int nrem, int v, const double* mk, int cls) const {
  for (int i = 0; i < nrem; ++i) local_[rem[i]] = i;
  eff_.clear();
  cost_.clear();
  pre_begin_.clear();
  pre_.clear();
  for (int i = 0; i < nrem; ++i) {
    const int k = rem[i];
    const bool key = cls >= 0 && key_of_[k] >= 0;
    if (key && k != split_) {
      // Keys other than the split key count as removed (a relaxation): their
      // zero-cost actions would merge unrelated landmarks into one cut.
      eff_.push_back(i);
      cost_.push_back(0.0);
      pre_begin_.push_back(static_cast<int>(pre_.size()));
      continue;
    }
    for (const Act& a : acts_[k]) {
      if (!((v >> a.enter) & 1)) continue;
      if (key && k == split_ && a.cls != cls) continue;  // the split key held to its class
      // Jumps (enter != leave) spend their excess in the walk, and the key
      // route pays the keys' whole cost: zero here.
      const double c = (a.enter == a.leave && !key) ? std::max(0.0, a.cost - mk[i]) : 0.0;
      eff_.push_back(i);
      cost_.push_back(c);
      pre_begin_.push_back(static_cast<int>(pre_.size()));
      for (int r = a.req_begin; r < a.req_end; ++r)
        if (local_[reqs_[r]] >= 0) pre_.push_back(local_[reqs_[r]]);
    }
  }
  pre_begin_.push_back(static_cast<int>(pre_.size()));
  for (int i = 0; i < nrem; ++i) local_[rem[i]] = -1;
  // Per fact: the actions it is a precondition of, and its achievers.
  const int A = static_cast<int>(eff_.size());
  pre_of_begin_.assign(nrem + 1, 0);
  ach_begin_.assign(nrem + 1, 0);
  for (int a = 0; a < A; ++a) {
    ++ach_begin_[eff_[a] + 1];
    for (int j = pre_begin_[a]; j < pre_begin_[a + 1]; ++j) ++pre_of_begin_[pre_[j] + 1];
  }
  for (int i = 0; i < nrem; ++i) {
    pre_of_begin_[i + 1] += pre_of_begin_[i];
    ach_begin_[i + 1] += ach_begin_[i];
  }
  pre_of_.assign(pre_of_begin_[nrem], 0);
  ach_.assign(ach_begin_[nrem], 0);
  fill_.assign(pre_of_begin_.begin(), pre_of_begin_.end() - 1);
  fill2_.assign(ach_begin_.begin(), ach_begin_.end() - 1);
  for (int a = 0; a < A; ++a) {
    ach_[fill2_[eff_[a]]++] = a;
    for (int j = pre_begin_[a]; j < pre_begin_[a + 1]; ++j) pre_of_[fill_[pre_[j]]++] = a;
  }
}

// h^max of every fact under the current costs; pcf_[a] is the precondition
// that reached last (the costliest), -1 for "no precondition", -2 for an
// action never enabled. Returns the goal's h^max (the max over facts).
double Landmarks::hmax(int nrem) const {
  const int A = static_cast<int>(eff_.size());
  h_.assign(nrem, kInf);
  done_.assign(nrem, 0);
  unsat_.resize(A);
  pcf_.assign(A, -2);
  heap_.clear();
  auto offer = [&](int f, double val) {
    if (val < h_[f]) {
      h_[f] = val;
      heap_.push_back({val, f});
      std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
    }
  };
  for (int a = 0; a < A; ++a) {
    unsat_[a] = pre_begin_[a + 1] - pre_begin_[a];
    if (unsat_[a] == 0) {
      pcf_[a] = -1;
      offer(eff_[a], cost_[a]);
    }
  }
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
    const auto [hf, f] = heap_.back();
    heap_.pop_back();
    if (done_[f]) continue;
    done_[f] = 1;
    for (int j = pre_of_begin_[f]; j < pre_of_begin_[f + 1]; ++j) {
      const int a = pre_of_[j];
      if (--unsat_[a] == 0) {
        pcf_[a] = f;
        offer(eff_[a], cost_[a] + hf);
      }
    }
  }
  double goal = 0.0;
  goal_fact_ = -1;
  for (int f = 0; f < nrem; ++f)
    if (h_[f] > goal || goal_fact_ < 0 || (last_max_ && h_[f] == goal)) {
      goal = h_[f];
      goal_fact_ = f;
    }
  return goal;
}

// One cut of the justification graph: the actions from the part reachable
// from the initial state (without entering the goal zone) into the goal
// zone (facts that reach the goal over zero-cost edges). Its least cost w
// is the landmark's; every cut action pays w. drop[i] += w once per cut for
// each object i with an action in it. Returns w.
double Landmarks::one_cut(int nrem, double* drop) const {
  const int A = static_cast<int>(eff_.size());
  zone_.assign(nrem, 0);
  stack_.clear();
  zone_[goal_fact_] = 1;
  stack_.push_back(goal_fact_);
  while (!stack_.empty()) {
    const int f = stack_.back();
    stack_.pop_back();
    for (int j = ach_begin_[f]; j < ach_begin_[f + 1]; ++j) {
      const int a = ach_[j];
      if (cost_[a] == 0.0 && pcf_[a] >= 0 && !zone_[pcf_[a]]) {
        zone_[pcf_[a]] = 1;
        stack_.push_back(pcf_[a]);
      }
    }
  }
  // Forward from the initial state: zone_ 2 marks the reached part.
  cut_.clear();
  auto visit = [&](int a) {
    const int e = eff_[a];
    if (zone_[e] == 1) cut_.push_back(a);
    else if (zone_[e] == 0) {
      zone_[e] = 2;
      stack_.push_back(e);
    }
  };
  for (int a = 0; a < A; ++a)
    if (pcf_[a] == -1) visit(a);
  while (!stack_.empty()) {
    const int f = stack_.back();
    stack_.pop_back();
    for (int j = pre_of_begin_[f]; j < pre_of_begin_[f + 1]; ++j)
      if (pcf_[pre_of_[j]] == f) visit(pre_of_[j]);
  }
  double w = kInf;
  for (int a : cut_) w = std::min(w, cost_[a]);
  if (!(w > 0.0) || w == kInf) return 0.0;  // cannot happen for h^max(goal) > 0
  for (int a : cut_) {
    cost_[a] = cost_[a] - w > 0.0 ? cost_[a] - w : 0.0;
    const int i = eff_[a];
    if (seen_[i] != cut_id_) {
      seen_[i] = cut_id_;
      drop[i] += w;
    }
  }
  ++cut_id_;
  return w;
}

double Landmarks::bound(const int* rem, int nrem, int v, const double* mk, double* drop, int cls) const {
  std::fill(drop, drop + nrem, 0.0);
  if (!any_requirement_ || nrem == 0) return 0.0;
  build_task(rem, nrem, v, mk, cls);
  // Key variants start each cut from the last fact of greatest h^max (the
  // split key, the highest index, when it ties): a literal object's fact
  // would put two variables' landmarks into one cut.
  last_max_ = cls >= 0;
  seen_.assign(nrem, -1);
  cut_id_ = 0;
  double total = 0.0;
  for (int round = 0;; ++round) {
    const double g = hmax(nrem);
    if (g == kInf) {  // some object can never be removed from V: mark which
      for (int i = 0; i < nrem; ++i) drop[i] = h_[i] == kInf ? kInf : 0.0;
      return kInf;
    }
    if (!(g > 0.0)) break;
    const double w = one_cut(nrem, drop);
    if (w == 0.0) break;
    total += w;
    if (round >= kMaxCuts) break;  // every cut found so far is still a landmark
  }
  return total;
}

}  // namespace crp::exact
