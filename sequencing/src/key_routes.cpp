// Key routes, the exact solvers' bound level 4 (docs/solvers.md "Key
// routes"). The exit-visiting bound of level 1 knows which exits a plan must
// visit but not in which order, and the requirement landmarks of level 3
// know what must be removed before what but not where the robot is. The
// paper's Lemma 1 (Section 4.4) needs both at once: the gray objects are
// removed at M after a clause that is cheap only at L or R (so the robot
// comes back to M), and the cap is either taken from M after every purple
// (so one literal object per variable is removed the dear way) or by its
// outer handle (so the robot visits L again after it). A key route follows a
// few key objects exactly; the rest keep the level-1 terms, and the landmarks
// are recomputed per class of the split key. Lock groups (small requirement
// chains, such as a unit clause's) join the keys when they raise the bounds
// one move after the root, where a failed clause first costs something.
#include "exact_common.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

namespace crp::exact {

namespace {

bool in(int v, int x) { return (v >> x) & 1; }

// One way to remove a key: a requirement bound, its key requirements as a
// mask of key indices, and its requirement_class.
struct KeyOption {
  int key, enter, leave, cls;
  double cost;
  unsigned needs;
};

}  // namespace

KeyRoutes::KeyRoutes(const std::vector<std::vector<double>>& t, const std::vector<std::vector<OptionBound>>& opts,
                     const std::vector<std::vector<RequirementBound>>& rbs, const std::vector<double>& m,
                     std::vector<int> keys, int split)
    : e_(static_cast<int>(t.size())), subsets_(1 << e_), keys_(std::move(keys)) {
  const int n = static_cast<int>(opts.size()), K = static_cast<int>(keys_.size()), E = e_;
  key_of_.assign(n, -1);
  for (int i = 0; i < K; ++i) key_of_[keys_[i]] = i;
  split_ = split < 0 ? -1 : key_of_[split];
  std::vector<KeyOption> kopts;
  for (int i = 0; i < K; ++i)
    for (const auto& rb : rbs[keys_[i]]) {
      KeyOption o{i, rb.enter, rb.leave, requirement_class(rb, keys_[i], n), rb.cost, 0u};
      for (int r : rb.requires_)
        if (r >= 0 && r < n && r != keys_[i] && key_of_[r] >= 0) o.needs |= 1u << key_of_[r];
      kopts.push_back(o);
    }
  const int C = classes();
  const unsigned full = (1u << K) - 1;
  q_.assign(static_cast<std::size_t>(C) * subsets_ * (full + 1) * E, kInf);
  // c[(gone * 2^E + visited) * E + x]: the least cost to finish from there.
  std::vector<double> c(static_cast<std::size_t>(full + 1) * subsets_ * E);
  for (int v = 1; v < subsets_; ++v) {
    // G_V without the keys: travel* plus the non-key jumps entering inside V,
    // weighted by their excess over the object's cheapest in V, closed.
    double d[kMaxBoundExits][kMaxBoundExits];
    for (int x = 0; x < E; ++x)
      for (int y = 0; y < E; ++y) d[x][y] = t[x][y];
    for (int k = 0; k < n; ++k) {
      const double mk = m[static_cast<std::size_t>(k) * subsets_ + v];
      if (key_of_[k] >= 0 || mk == kInf) continue;
      for (const auto& b : opts[k])
        if (b.enter != b.leave && in(v, b.enter)) d[b.enter][b.leave] = std::min(d[b.enter][b.leave], b.cost - mk);
    }
    for (int k = 0; k < E; ++k)
      for (int x = 0; x < E; ++x)
        for (int y = 0; y < E; ++y) d[x][y] = std::min(d[x][y], d[x][k] + d[k][y]);
    for (int cls = 0; cls < C; ++cls) {
      std::fill(c.begin(), c.end(), kInf);
      // Every step adds a key or a visited exit, so the combined mask grows:
      // descending masks see every successor first.
      for (int idx = static_cast<int>((full << E) | (subsets_ - 1)); idx >= 0; --idx) {
        const unsigned gone = static_cast<unsigned>(idx) >> E;
        const int seen = idx & (subsets_ - 1);
        if (seen & ~v) continue;
        double* row = &c[static_cast<std::size_t>(idx) * E];
        for (int x = 0; x < E; ++x) {
          if (gone == full && seen == v) {
            row[x] = 0.0;
            continue;
          }
          double best = kInf;
          for (int y = 0; y < E; ++y)
            if (in(v, y) && !in(seen, y))
              best = std::min(best, d[x][y] + c[(static_cast<std::size_t>(gone) * subsets_ + (seen | (1 << y))) * E + y]);
          for (const auto& o : kopts) {
            if ((gone >> o.key) & 1u) continue;
            if (o.key == split_ && o.cls != cls) continue;
            if (!in(v, o.enter) || (o.needs & ~gone)) continue;
            const std::size_t to = (static_cast<std::size_t>(gone | (1u << o.key)) * subsets_ + (seen | (1 << o.enter))) * E;
            best = std::min(best, d[x][o.enter] + o.cost + c[to + o.leave]);
          }
          row[x] = best;
        }
      }
      for (unsigned gone = 0; gone <= full; ++gone)
        for (int x = 0; x < E; ++x)
          if (in(v, x))
            q_[((static_cast<std::size_t>(cls) * subsets_ + v) * (full + 1) + gone) * E + x] =
                c[(static_cast<std::size_t>(gone) * subsets_ + (1 << x)) * E + x];
    }
  }
}

void BoundModel::set_keys(std::vector<int> keys, int split) {
  if (keys.empty() || rbs_.empty()) {
    keys_ = KeyRoutes();
    lm_.set_keys(std::vector<int>(n_, -1), -1);
    return;
  }
  std::vector<int> sorted = keys;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end() ||
      static_cast<int>(keys.size()) > KeyRoutes::kMaxAllKeys || sorted.front() < 0 || sorted.back() >= n_ ||
      (split >= 0 && !std::binary_search(sorted.begin(), sorted.end(), split)))
    throw std::invalid_argument("key routes: keys must be distinct objects, at most KeyRoutes::kMaxAllKeys, with the split key among them");
  keys_ = KeyRoutes(t_, opts_, rbs_, m_plain_, std::move(keys), split);
  lm_.set_keys(keys_.key_of_all(), keys_.split_object());
  level_ = kBoundKeys;
}

// The root's value with these keys: without landmarks (the cheap first
// choice) the least key route plus the other objects' m_k(V); with them,
// the whole bound of the root.
double BoundModel::key_root_value(const std::vector<int>& keys, int split, int start, bool with_landmarks) {
  if (with_landmarks) {
    set_keys(keys, split);
    return lower_bound(ObjectSet(n_), start);
  }
  const KeyRoutes kr(t_, opts_, rbs_, m_plain_, keys, split);
  const int subsets = 1 << e_;
  double best = kInf;
  for (int v = 1; v < subsets; ++v) {
    if (!in(v, start)) continue;
    double sum = 0.0;
    for (int k = 0; k < n_ && sum < kInf; ++k)
      if (kr.key_of(k) < 0) sum += m_plain_[static_cast<std::size_t>(k) * subsets + v];
    bool blocked = sum == kInf;
    for (int k : keys) blocked = blocked || m_plain_[static_cast<std::size_t>(k) * subsets + v] == kInf;
    if (!blocked) best = std::min(best, kr.route(0, v, 0, start) + sum);
  }
  return best;
}

// The choice of keys, once per model (docs/solvers.md "Key routes"). A pair
// (k, j), j among the requirements of a bound of k, is scored by what
// waiting for j costs k at the least: over k's bounds, the bound's excess
// over k's cheapest, plus (if it needs j) j's least excess plus the travel
// from where j leaves to where the bound enters. Among the twelve best pairs
// (ties: k with fewer bounds first), the union of one or two pairs (three if
// two raised it) with the best root route value is taken; then, greedily,
// objects related to a key by a requirement while the value rises; then a
// split key among the objects that have bounds of both classes (the eight
// naming the most requirements), judged by the root's whole bound. Kept
// only if the root's bound rises over level 3's.
void BoundModel::choose_keys(int start) {
  const double level3 = lower_bound(ObjectSet(n_), start);
  auto better = [](double a, double b) { return a > b + 1e-9 * (1.0 + std::fabs(b)); };
  // (-score, number of k's bounds, (k, j)): fewer ways for k bind the order more.
  std::vector<std::pair<std::pair<double, int>, std::pair<int, int>>> pairs;
  for (int k = 0; k < n_; ++k) {
    std::vector<int> named;
    for (const auto& rb : rbs_[k])
      for (int j : rb.requires_)
        if (j >= 0 && j < n_ && j != k && std::find(named.begin(), named.end(), j) == named.end()) named.push_back(j);
    for (int j : named) {
      double score = kInf;
      for (const auto& rb : rbs_[k]) {
        double wait = 0.0;
        if (std::find(rb.requires_.begin(), rb.requires_.end(), j) != rb.requires_.end()) {
          wait = kInf;
          for (const auto& oj : opts_[j]) wait = std::min(wait, oj.cost - cheap_.min_cost[j] + t_[oj.leave][rb.enter]);
        }
        score = std::min(score, rb.cost - cheap_.min_cost[k] + wait);
      }
      if (score > 0.0 && score < kInf) pairs.push_back({{-score, static_cast<int>(rbs_[k].size())}, {k, j}});
    }
  }
  std::sort(pairs.begin(), pairs.end());
  if (pairs.size() > 12) pairs.resize(12);
  const double base = key_root_value({}, -1, start, false);
  std::vector<int> keys;
  double cur = base;
  const int P = static_cast<int>(pairs.size());
  // Unions of one and two pairs; of three only if two raised the value.
  for (int size = 1; size <= 3; ++size) {
    if (size == 3 && keys.empty()) break;
    for (unsigned mask = 1; mask < (1u << P); ++mask) {
      if (std::popcount(mask) != size) continue;
      std::vector<int> with;
      for (int i = 0; i < P; ++i)
        if ((mask >> i) & 1u)
          for (int o : {pairs[i].second.first, pairs[i].second.second})
            if (std::find(with.begin(), with.end(), o) == with.end()) with.push_back(o);
      if (static_cast<int>(with.size()) > KeyRoutes::kMaxKeys) continue;
      const double val = key_root_value(with, -1, start, false);
      if (better(val, cur)) cur = val, keys = with;
    }
  }
  if (keys.empty()) return;
  while (static_cast<int>(keys.size()) < KeyRoutes::kMaxKeys) {
    std::vector<char> related(n_, 0);
    for (int k = 0; k < n_; ++k)
      for (const auto& rb : rbs_[k])
        for (int j : rb.requires_) {
          if (j < 0 || j >= n_ || j == k) continue;
          const bool kk = std::find(keys.begin(), keys.end(), k) != keys.end();
          const bool jk = std::find(keys.begin(), keys.end(), j) != keys.end();
          if (kk && !jk) related[j] = 1;
          if (jk && !kk) related[k] = 1;
        }
    int add = -1;
    for (int c = 0; c < n_; ++c) {
      if (!related[c]) continue;
      std::vector<int> more = keys;
      more.push_back(c);
      const double val = key_root_value(more, -1, start, false);
      if (better(val, cur)) cur = val, add = c;
    }
    if (add < 0) break;
    keys.push_back(add);
  }
  // Split candidates: both classes present; most requirements first.
  std::vector<std::pair<int, int>> cand;  // (-requirements named, object)
  for (int k = 0; k < n_; ++k) {
    int most = -1;
    bool none = false;
    for (const auto& rb : rbs_[k]) {
      if (requirement_class(rb, k, n_) == 1) none = true;
      else most = std::max(most, static_cast<int>(rb.requires_.size()));
    }
    if (none && most > 0) cand.push_back({-most, k});
  }
  std::sort(cand.begin(), cand.end());
  if (cand.size() > 8) cand.resize(8);
  std::vector<int> best_keys = keys;
  int best_split = -1;
  double best = key_root_value(keys, -1, start, true);
  for (const auto& [neg, s] : cand) {
    std::vector<int> with = keys;
    if (std::find(with.begin(), with.end(), s) == with.end()) {
      if (static_cast<int>(with.size()) == KeyRoutes::kMaxKeys) continue;
      with.push_back(s);
    }
    const double val = key_root_value(with, s, start, true);
    if (better(val, best)) best = val, best_keys = with, best_split = s;
  }
  if (better(best, level3)) set_keys(best_keys, best_split);
  else set_keys({}, -1);
  if (keys_.active()) add_lock_groups(start);
}

// Lock groups (docs/solvers.md "Key routes"): from an object whose bounds
// name exactly one non-key object, the objects named breadth first, up to
// kGroup of them, such as a clause that waits for its only connection,
// which waits for the clause or for the literal object, whose cheap part
// waits for that connection. The root
// does not need such a group: the cost it locks in appears only after a
// move, such as the other literal object going first. So a group is judged
// one move deep: by the bounds of the root's successors (each object that
// has a bound naming no requirement, removed by it), which it must raise
// somewhere and lower nowhere, without lowering the root. The groups are
// added best first while the keys stay within kMaxAllKeys.
void BoundModel::add_lock_groups(int start) {
  constexpr int kGroup = 4;
  const std::vector<int> base = keys_.keys();
  const int split = keys_.split_object();
  std::vector<char> is_key(n_, 0);
  for (int k : base) is_key[k] = 1;
  // The objects a bound of k names, keys aside.
  auto named = [&](int k) {
    std::vector<int> out;
    for (const auto& rb : rbs_[k])
      for (int r : rb.requires_)
        if (r >= 0 && r < n_ && r != k && !is_key[r] && std::find(out.begin(), out.end(), r) == out.end()) out.push_back(r);
    return out;
  };
  std::vector<std::vector<int>> groups;
  for (int c = 0; c < n_; ++c) {
    if (is_key[c] || named(c).size() != 1) continue;
    std::vector<int> g{c};
    for (std::size_t i = 0; i < g.size() && static_cast<int>(g.size()) < kGroup; ++i)
      for (int r : named(g[i]))
        if (static_cast<int>(g.size()) < kGroup && std::find(g.begin(), g.end(), r) == g.end()) g.push_back(r);
    std::sort(g.begin(), g.end());
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
  }
  if (groups.empty()) return;
  // The root's successors: (object, its cost from the start, the exit it leaves the robot at).
  struct Child {
    int k, leave;
    double cost;
  };
  std::vector<Child> children;
  for (int k = 0; k < n_; ++k)
    for (const auto& rb : rbs_[k]) {
      if (requirement_class(rb, k, n_) != 1) continue;
      const double c = t_[start][rb.enter] + rb.cost;
      auto it = std::find_if(children.begin(), children.end(), [&](const Child& ch) { return ch.k == k && ch.leave == rb.leave; });
      if (it == children.end()) children.push_back({k, rb.leave, c});
      else it->cost = std::min(it->cost, c);
    }
  auto values = [&](std::vector<double>& out) {
    out.clear();
    out.push_back(lower_bound(ObjectSet(n_), start));
    ObjectSet s(n_);
    for (const auto& ch : children) {
      s.add(ch.k);
      out.push_back(ch.cost + lower_bound(s, ch.leave));
      s.remove(ch.k);
    }
  };
  const double tol = 1e-9;
  std::vector<double> now, with;
  values(now);
  auto lowers = [&] {  // some value of `with` is below its value in `now`
    for (std::size_t j = 0; j < now.size(); ++j)
      if (with[j] < now[j] - tol * (1.0 + std::fabs(now[j]))) return true;
    return false;
  };
  std::vector<std::pair<double, int>> gains;  // (-gain, group)
  for (int i = 0; i < static_cast<int>(groups.size()); ++i) {
    if (base.size() + groups[i].size() > static_cast<std::size_t>(KeyRoutes::kMaxAllKeys)) continue;
    std::vector<int> keys = base;
    keys.insert(keys.end(), groups[i].begin(), groups[i].end());
    set_keys(keys, split);
    values(with);
    double gain = 0.0;
    for (std::size_t j = 0; j < now.size(); ++j) gain += std::max(0.0, with[j] - now[j]);
    if (!lowers() && gain > tol * (1.0 + now[0])) gains.push_back({-gain, i});
  }
  std::sort(gains.begin(), gains.end());
  std::vector<int> keys = base;
  for (const auto& [neg, i] : gains) {
    std::vector<int> more = keys;
    for (int k : groups[i])
      if (std::find(more.begin(), more.end(), k) == more.end()) more.push_back(k);
    if (more.size() == keys.size() || more.size() > static_cast<std::size_t>(KeyRoutes::kMaxAllKeys)) continue;
    set_keys(more, split);
    values(with);
    if (lowers()) continue;
    keys = more;
    now = with;
  }
  set_keys(keys, split);
}

// The key term's frame for the set `removed` (its remaining objects `rem`):
// which keys are gone and the remaining keys' share of sum[0]; the class
// landmarks wait until a bound needs them (key_landmarks).
void BoundModel::fill_keys(const ObjectSet& removed, const int* rem, int nrem, BoundFrame& f) const {
  f.key_slots = 0;
  if (!keys_.active()) return;
  const auto& keys = keys_.keys();
  const int K = static_cast<int>(keys.size()), subsets = 1 << e_;
  f.keys_gone = 0;
  for (int i = 0; i < K; ++i)
    if (removed.has(keys[i])) f.keys_gone |= 1u << i;
  if (f.keys_gone == (1u << K) - 1) return;
  const int split = keys_.split_object();
  f.key_slots = (split >= 0 && !removed.has(split)) ? 2 : 1;
  for (int v = 0; v < subsets; ++v) {
    f.key_sum[v] = 0.0;
    for (int i = 0; i < K; ++i) {
      const double mk = m_plain_[static_cast<std::size_t>(keys[i]) * subsets + v];
      if (!removed.has(keys[i]) && mk < kInf) f.key_sum[v] += mk;
    }
  }
  f.key_rem.assign(rem, rem + nrem);
  f.key_drop.resize(static_cast<std::size_t>(2) * BoundFrame::kSubsets * n_);
  for (int c = 0; c < 2; ++c)
    for (int v = 0; v < BoundFrame::kSubsets; ++v) f.key_ready[c][v] = false;
  f.key_counted = false;
}

// Class cls's landmark value of V for the frame's set (computed once).
double BoundModel::key_landmarks(BoundFrame& f, int cls, int v) const {
  if (f.key_ready[cls][v]) return f.key_lm[cls][v];
  f.key_ready[cls][v] = true;
  const int nrem = static_cast<int>(f.key_rem.size()), subsets = 1 << e_;
  double* out = f.key_drop.data() + (static_cast<std::size_t>(cls) * BoundFrame::kSubsets + v) * n_;
  for (int k : f.key_rem) out[k] = 0.0;
  f.key_lm[cls][v] = 0.0;
  if (!use_landmarks_) return 0.0;
  std::vector<double>& mk = lm_mk_;
  std::vector<double>& drop = lm_drop_;
  mk.resize(nrem);
  drop.resize(nrem);
  for (int i = 0; i < nrem; ++i) mk[i] = m_plain_[static_cast<std::size_t>(f.key_rem[i]) * subsets + v];
  f.key_lm[cls][v] = lm_.bound(f.key_rem.data(), nrem, v, mk.data(), drop.data(), cls);
  for (int i = 0; i < nrem; ++i) out[f.key_rem[i]] = drop[i];
  if (f.key_lm[cls][v] > 0.0 && !f.key_counted) {
    ++f.landmark_frames;
    f.key_counted = true;
  }
  return f.key_lm[cls][v];
}

// The key term's parts before landmarks, per class in use, for k's exit set
// and the frame's set (object < 0) or the frame's set plus `object`:
// max(h1, key route + the other objects' m_k(V)). h1 is the plain walk plus
// sum, nonkey the remaining non-keys' sum of m_k(V), gone the keys gone, all
// for the bounded set. Also the floor, max(plain, least base).
void BoundModel::key_bases(const BoundFrame& f, int exit, int object, KeyCandidate& k) const {
  const bool split_now = object >= 0 && object == keys_.split_object();
  k.slots = split_now ? 1 : f.key_slots;
  for (int c = 0; c < k.slots; ++c)
    k.base[c] = std::max(k.h1, keys_.route(f.key_slots == 2 && !split_now ? c : 0, k.v, k.gone, exit) + k.nonkey);
  k.floor = std::max(k.plain, k.slots == 2 ? std::min(k.base[0], k.base[1]) : k.base[0]);
}

// The key term of k's exit set: the least, over the classes in use, of the
// class's base plus its landmarks, for a move of `object` entering at
// `enter` (or the frame's set, object < 0). A class whose base already
// meets the best so far, or the caller's cutoff (the least term of the other
// exit sets), is not asked for its landmarks (they only add): the result is
// min(cutoff, term), which leaves the caller's minimum over exit sets
// exactly as the term would.
double BoundModel::key_term(BoundFrame& f, const KeyCandidate& k, int object, int enter, double cutoff) const {
  const bool split_now = object >= 0 && object == keys_.split_object();
  const int first = (k.slots == 2 && k.base[1] < k.base[0]) ? 1 : 0;
  double best = cutoff;
  for (int i = 0; i < k.slots; ++i) {
    const int c = (first + i) % k.slots;
    if (!(k.base[c] < best)) continue;
    double lm = 0.0;  // split_now: the class of the split key's move is not known
    if (!split_now) {
      lm = key_landmarks(f, c, k.v);
      if (object >= 0) {
        const double d = f.key_drop[(static_cast<std::size_t>(c) * BoundFrame::kSubsets + k.v) * n_ + object];
        if (lm == kInf) lm = d == kInf ? 0.0 : kInf;
        else lm = in(k.v, enter) ? lm - d : 0.0;
      }
    }
    if (lm < kInf) best = std::min(best, k.base[c] + lm);
  }
  return best;
}

// The least term over the candidate exit sets, max(plain, key term) each.
// Landmarks are the dear part, so the sets are taken in the order of their
// floors (the terms without the key landmarks) and the scan stops at the
// first floor that meets the least term found: no later set can lower it.
// The value is the plain minimum's, exactly.
double BoundModel::keyed_min(BoundFrame& f, KeyCandidate* cands, int count, int exit, int object, int enter) const {
  for (int i = 0; i < count; ++i) key_bases(f, exit, object, cands[i]);
  std::sort(cands, cands + count, [](const KeyCandidate& a, const KeyCandidate& b) {
    return a.floor < b.floor || (a.floor == b.floor && a.v > b.v);
  });
  double m = kInf;
  for (int i = 0; i < count && cands[i].floor < m; ++i) {
    const double term = std::max(cands[i].plain, key_term(f, cands[i], object, enter, m));
    if (term < kInf) m = std::min(m, term);
  }
  return m;
}

}  // namespace crp::exact
