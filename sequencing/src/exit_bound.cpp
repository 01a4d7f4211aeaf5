// The exact solvers' admissible bounds (docs/solvers.md "Bounds"; paper
// Section 5.3 asks for "an admissible heuristic" for the search): the
// exit-visiting bound, the same bound on potential-reduced costs (the dual
// of the robot-flow relaxation), and the frames that let astar bound every
// successor of an expanded set from that set's work in O(2^|E|).
#include "exact_common.hpp"

#include <algorithm>
#include <cmath>

namespace crp::exact {

namespace {

constexpr int kRootIterations = 400;  // ascent steps for the root's potentials
constexpr double kRootStep = 0.5;     // first step, in units of the largest travel*
constexpr double kStateStep = 0.1;

// The objects not in `removed`, on the stack unless there are many.
class Remaining {
 public:
  Remaining(const ObjectSet& removed, int n) {
    if (n > kOnStack) heap_.resize(n);
    int* out = data();
    for (int k = 0; k < n; ++k)
      if (!removed.has(k)) out[count_++] = k;
  }
  const int* data() const { return heap_.empty() ? stack_ : heap_.data(); }
  int* data() { return heap_.empty() ? stack_ : heap_.data(); }
  int count() const { return count_; }

 private:
  static constexpr int kOnStack = 512;
  int stack_[kOnStack];
  std::vector<int> heap_;
  int count_ = 0;
};

bool in(int v, int x) { return (v >> x) & 1; }

}  // namespace

BoundModel::BoundModel(const Problem& p, int level, int ascent)
    : n_(p.num_objects()), e_(p.num_exits()), ascent_(ascent), cheap_(kit::cheapest_bound(p)) {
  t_.assign(e_, std::vector<double>(e_, 0.0));
  for (int i = 0; i < e_; ++i)
    for (int j = 0; j < e_; ++j) {
      t_[i][j] = p.travel(i, j);
      scale_ = std::max(scale_, t_[i][j]);
    }
  free_thr_.assign(n_, kInf);
  opts_.resize(n_);
  for (int k = 0; k < n_; ++k) {
    opts_[k] = p.bounds(k);
    for (const auto& b : opts_[k]) free_thr_[k] = std::min(free_thr_[k], b.cost - t_[b.enter][b.leave]);
    if (opts_[k].empty()) free_thr_[k] = -kInf;
  }
  level_ = (level >= kBoundExits && e_ >= 2 && e_ <= kMaxBoundExits) ? std::min(level, kBoundLandmarks) : kBoundSimple;
  if (level >= kBoundLandmarks && e_ >= 1 && e_ <= kMaxBoundExits) {
    rbs_.resize(n_);
    for (int k = 0; k < n_; ++k) rbs_[k] = p.requirement_bounds(k);
    lm_ = Landmarks(rbs_);
    use_landmarks_ = lm_.active();
    if (use_landmarks_) level_ = kBoundLandmarks;  // with one exit too: V = {that exit}
  }
  pi_root_.assign(e_, 0.0);
  if (level_ >= kBoundPotentials && e_ >= 2) {
    const Remaining all(ObjectSet(n_), n_);
    ascend(all.data(), all.count(), p.start(), pi_root_.data(), kRootIterations, kRootStep);
  }
  if (level_ >= kBoundLandmarks) {
    const int subsets = 1 << e_;
    const double zero[kMaxBoundExits] = {};
    m_plain_.resize(static_cast<std::size_t>(n_) * subsets);
    for (int k = 0; k < n_; ++k)
      for (int v = 0; v < subsets; ++v) m_plain_[static_cast<std::size_t>(k) * subsets + v] = reduced_min_in(k, zero, v);
  }
  // Key routes: only where routes matter (two exits or more) and
  // requirements exist; kept only when they raise the root's bound.
  if (level >= kBoundKeys && level_ == kBoundLandmarks && e_ >= 2) choose_keys(p.start());
}

// The robot-flow relaxation's dual for the objects `rem`, the robot at
// `exit`: sum over them of min over bounds (c - pi_a + pi_b), plus
// pi_exit - max pi. It is a lower bound whenever pi_x - pi_y <= travel*(x,y)
// (docs/solvers.md "Bounds"). `grad` gets a supergradient.
double BoundModel::flow_dual(const int* rem, int nrem, int exit, const double* pi, double* grad) const {
  std::fill(grad, grad + e_, 0.0);
  double v = 0.0;
  for (int i = 0; i < nrem; ++i) {
    double best = kInf;
    int a = 0, b = 0;
    for (const auto& ob : opts_[rem[i]]) {
      const double r = ob.cost - pi[ob.enter] + pi[ob.leave];
      if (r < best) best = r, a = ob.enter, b = ob.leave;
    }
    if (best == kInf) return kInf;
    v += best;
    grad[a] -= 1.0;
    grad[b] += 1.0;
  }
  const int top = static_cast<int>(std::max_element(pi, pi + e_) - pi);
  grad[exit] += 1.0;
  grad[top] -= 1.0;
  return v + pi[exit] - pi[top];
}

// Projected supergradient ascent on flow_dual from `pi` (which must be
// feasible; e_ entries); leaves the best feasible pi seen in `pi`. Any
// feasible pi is admissible, so the ascent need not converge. Deterministic.
// Runs once per expansion: no heap allocation.
void BoundModel::ascend(const int* rem, int nrem, int exit, double* pi, int iterations, double step0) const {
  if (scale_ <= 0.0) return;
  double cur[kMaxBoundExits], grad[kMaxBoundExits];
  std::copy(pi, pi + e_, cur);
  double best = flow_dual(rem, nrem, exit, cur, grad);
  if (best == kInf) return;
  for (int it = 0; it < iterations; ++it) {
    double norm = 0.0;
    for (int x = 0; x < e_; ++x) norm += grad[x] * grad[x];
    if (norm == 0.0) return;
    const double step = step0 * scale_ / std::sqrt(norm * (1.0 + it));
    for (int x = 0; x < e_; ++x) cur[x] += step * grad[x];
    // Back into pi_x - pi_y <= travel*(x,y): Bellman-Ford on the closure.
    for (int round = 0; round < e_; ++round)
      for (int x = 0; x < e_; ++x)
        for (int y = 0; y < e_; ++y) cur[x] = std::min(cur[x], cur[y] + t_[x][y]);
    const double v = flow_dual(rem, nrem, exit, cur, grad);
    if (v > best) {
      best = v;
      std::copy(cur, cur + e_, pi);
    }
  }
}

// m~_k(V): object k's cheapest reduced bound entering inside V.
double BoundModel::reduced_min_in(int k, const double* pi, int v) const {
  double m = kInf;
  for (const auto& b : opts_[k])
    if (in(v, b.enter)) m = std::min(m, b.cost - pi[b.enter] + pi[b.leave]);
  return m;
}

// Sums and walks of one view for the objects `rem`.
void BoundModel::fill_view(const int* rem, int nrem, int view, BoundFrame& f) const {
  const int E = e_, subsets = 1 << E;
  const double* pi = f.pi[view];
  double d[BoundFrame::kSubsets][kMaxBoundExits][kMaxBoundExits];
  for (int v = 0; v < subsets; ++v) {
    f.sum[view][v] = 0.0;
    f.blocked[view][v] = 0;
    for (int i = 0; i < E; ++i)
      for (int j = 0; j < E; ++j) d[v][i][j] = std::max(0.0, t_[i][j] - pi[i] + pi[j]);
  }
  // Sums of m~_k(V), and the jumps a -> b of the remaining options entering
  // inside V, weighted by their excess over the object's cheapest in V.
  for (int i = 0; i < nrem; ++i) {
    const int k = rem[i];
    for (int v = 0; v < subsets; ++v) {
      const double mk = reduced_min_in(k, pi, v);
      if (mk == kInf) {
        ++f.blocked[view][v];
        continue;
      }
      f.sum[view][v] += mk;
      for (const auto& b : opts_[k]) {
        if (b.enter == b.leave || !in(v, b.enter)) continue;
        const double jw = b.cost - pi[b.enter] + pi[b.leave] - mk;
        d[v][b.enter][b.leave] = std::min(d[v][b.enter][b.leave], jw);
      }
    }
  }
  for (int v = 0; v < subsets; ++v) {
    auto& dv = d[v];
    for (int k = 0; k < E; ++k)
      for (int i = 0; i < E; ++i)
        for (int j = 0; j < E; ++j) dv[i][j] = std::min(dv[i][j], dv[i][k] + dv[k][j]);
    // The route ends somewhere: pi_start - pi_end closes the telescoped
    // potentials (zero for pi = 0).
    double tail[kMaxBoundExits];
    for (int last = 0; last < E; ++last) {
      tail[last] = kInf;
      for (int end = 0; end < E; ++end) tail[last] = std::min(tail[last], dv[last][end] - pi[end]);
    }
    // Held-Karp over the subsets of V from each start x in V.
    for (int x = 0; x < E; ++x) {
      f.walk[view][v][x] = kInf;
      if (!in(v, x)) continue;
      double best[BoundFrame::kSubsets][kMaxBoundExits];
      for (int u = 0; u < subsets; ++u)
        for (int i = 0; i < E; ++i) best[u][i] = kInf;
      best[1 << x][x] = 0.0;
      for (int u = 0; u < subsets; ++u) {
        if ((u & ~v) || !in(u, x)) continue;
        for (int last = 0; last < E; ++last) {
          const double b = best[u][last];
          if (b == kInf) continue;
          for (int y = 0; y < E; ++y)
            if (!in(u, y) && in(v, y)) best[u | (1 << y)][y] = std::min(best[u | (1 << y)][y], b + dv[last][y]);
        }
      }
      double w = kInf;
      for (int last = 0; last < E; ++last)
        if (best[v][last] < kInf) w = std::min(w, best[v][last] + tail[last]);
      f.walk[view][v][x] = w + pi[x];
    }
  }
}

// The landmark values of every exit set V on the plain view (see
// Landmarks); a V that some object cannot enter is left to `blocked`.
void BoundModel::fill_landmarks(const int* rem, int nrem, BoundFrame& f) const {
  const int subsets = 1 << e_;
  f.lm_drop.resize(static_cast<std::size_t>(subsets) * n_);
  const double zero[kMaxBoundExits] = {};
  std::vector<double>& mk = lm_mk_;
  std::vector<double>& drop = lm_drop_;
  mk.resize(nrem);
  drop.resize(nrem);
  bool any = false;
  for (int v = 1; v < subsets; ++v) {
    double* out = f.lm_drop.data() + static_cast<std::size_t>(v) * n_;
    f.lm[v] = 0.0;
    for (int i = 0; i < nrem; ++i) out[rem[i]] = 0.0;
    if (f.blocked[0][v] > 0) continue;
    for (int i = 0; i < nrem; ++i) mk[i] = reduced_min_in(rem[i], zero, v);
    f.lm[v] = lm_.bound(rem, nrem, v, mk.data(), drop.data());
    for (int i = 0; i < nrem; ++i) out[rem[i]] = drop[i];
    any = any || f.lm[v] > 0.0;
  }
  if (any) ++f.landmark_frames;
}

void BoundModel::prepare(const ObjectSet& removed, int exit, BoundFrame& f, bool potentials) const {
  f.simple = simple(removed);
  f.views = 0;
  f.landmarks = false;
  if (level_ < kBoundExits) return;
  const Remaining rem(removed, n_);
  for (int x = 0; x < e_; ++x) f.pi[0][x] = 0.0;
  fill_view(rem.data(), rem.count(), 0, f);
  f.views = 1;
  f.key_slots = 0;
  if (level_ >= kBoundKeys) fill_keys(removed, rem.data(), rem.count(), f);
  // With a key term, its class landmarks stand in for the plain ones.
  if (level_ >= kBoundLandmarks && use_landmarks_ && f.key_slots == 0) {
    fill_landmarks(rem.data(), rem.count(), f);
    f.landmarks = true;
  }
  if (level_ < kBoundPotentials || !potentials || e_ < 2) return;
  std::copy(pi_root_.begin(), pi_root_.end(), f.pi[1]);
  ascend(rem.data(), rem.count(), exit, f.pi[1], ascent_, kStateStep);
  fill_view(rem.data(), rem.count(), 1, f);
  f.views = 2;
}

double BoundModel::evaluate(BoundFrame& f, int exit) const {
  double h = f.simple;
  for (int w = 0; w < f.views; ++w) {
    const bool keyed = w == 0 && f.key_slots > 0;
    KeyCandidate cands[BoundFrame::kSubsets];
    int count = 0;
    double m = kInf;
    for (int v = 0; v < (1 << e_); ++v) {
      if (!in(v, exit) || f.blocked[w][v] != 0) continue;
      const double lm = (w == 0 && f.landmarks) ? f.lm[v] : 0.0;
      const double h1 = f.walk[w][v][exit] + f.sum[w][v];
      const double term = h1 + lm;
      if (keyed) cands[count++] = {v, f.keys_gone, h1, f.sum[0][v] - f.key_sum[v], term};
      else if (term < kInf) m = std::min(m, term);
    }
    if (keyed) m = keyed_min(f, cands, count, exit, -1, -1);
    h = std::max(h, m);
  }
  return h;
}

double BoundModel::successor(BoundFrame& f, int object, int exit, int enter) const {
  double h = f.simple - cheap_.min_cost[object];
  double before_last = h;
  for (int w = 0; w < f.views; ++w) {
    if (w == f.views - 1) before_last = h;
    const bool keyed = w == 0 && f.key_slots > 0;
    KeyCandidate cands[BoundFrame::kSubsets];
    int count = 0;
    double m = kInf;
    for (int v = 0; v < (1 << e_); ++v) {
      if (!in(v, exit)) continue;
      const double mk = reduced_min_in(object, f.pi[w], v);
      const int blocked = f.blocked[w][v] - (mk == kInf ? 1 : 0);
      if (blocked > 0) continue;  // a remaining object cannot enter V: no route of V
      double lm = 0.0;
      if (w == 0 && f.landmarks) {
        const double d = f.lm_drop[static_cast<std::size_t>(v) * n_ + object];
        // An unsolvable task stays unsolvable unless `object` was the reason.
        // S's landmarks without an action of `object` hold for S + object
        // only if its move was an action of V's task: it entered inside V.
        if (f.lm[v] == kInf) lm = d == kInf ? 0.0 : kInf;
        else lm = in(v, enter) ? f.lm[v] - d : 0.0;
        if (lm == kInf) continue;
      }
      const double mine = mk == kInf ? 0.0 : mk;
      const double h1 = f.walk[w][v][exit] + f.sum[w][v] - mine;
      const double term = h1 + lm;
      if (keyed) {
        const int key = keys_.key_of(object);
        const unsigned gone = key >= 0 ? f.keys_gone | (1u << key) : f.keys_gone;
        const double nonkey = f.sum[0][v] - f.key_sum[v] - (key >= 0 ? 0.0 : mine);
        cands[count++] = {v, gone, h1, nonkey, term};
      } else if (term < kInf) {
        m = std::min(m, term);
      }
    }
    if (keyed) m = keyed_min(f, cands, count, exit, object, enter);
    h = std::max(h, m);
  }
  ++f.bounded;
  if (f.views > 1 && h > before_last) ++f.last_view_won;
  return h;
}

double BoundModel::lower_bound(const ObjectSet& removed, int exit) const {
  BoundFrame f;
  prepare(removed, exit, f);
  return evaluate(f, exit);
}

}  // namespace crp::exact
