// The balance bound of docs/solvers.md ("Balance bound"): the exact minimum,
// over one bound option per remaining object, of the options' costs plus the
// cheapest travel that gives the robot's route its degrees (an Eulerian trail
// from the current exit through every chosen option a -> b). It is the
// integer version of the robot-flow relaxation that the potentials of level 2
// solve fractionally (paper Section 5.3 asks for an admissible heuristic), and
// it is what the potentials leave on the table when the best route chains
// jumps a -> b -> c with no travel at all: many orders of the same chain
// share one f, and the fractional bound sits a few hundredths below it.
// Requirements and connectivity are ignored, which only lowers the value.
#include "exact_common.hpp"

#include <algorithm>
#include <cmath>

namespace crp::exact {

namespace {

constexpr int kBits = 12;                     // per exit in a packed degree vector
constexpr std::int64_t kOffset = 1 << (kBits - 1);
constexpr std::uint64_t kMask = (1u << kBits) - 1;
constexpr std::size_t kMaxStates = 1 << 14;   // beyond this the call gives up (returns its base)
constexpr std::size_t kMaxCache = 1 << 20;

std::uint64_t unit(int x) { return std::uint64_t{1} << (kBits * x); }

}  // namespace

BalanceBound::BalanceBound(const Problem& p) : e_(p.num_exits()) {
  t_.assign(static_cast<std::size_t>(e_) * e_, 0.0);
  for (int i = 0; i < e_; ++i)
    for (int j = 0; j < e_; ++j) t_[i * e_ + j] = p.travel(i, j);
  for (int k = 0; k < e_; ++k)  // travel is the closure already; this keeps it exact if not
    for (int i = 0; i < e_; ++i)
      for (int j = 0; j < e_; ++j) t_[i * e_ + j] = std::min(t_[i * e_ + j], t_[i * e_ + k] + t_[k * e_ + j]);
  opts_.resize(p.num_objects());
  for (int k = 0; k < p.num_objects(); ++k) opts_[k] = p.bounds(k);
  zero_ = 0;
  for (int x = 0; x < e_; ++x) zero_ += static_cast<std::uint64_t>(kOffset) * unit(x);
}

// Cheapest travel whose out-minus-in degree at each exit is s[x] (sum 0), on
// the metric travel*: a transportation problem, solved by successive shortest
// paths over the sources and sinks (at most 2 |E| nodes, and every
// augmentation empties a source or fills a sink).
double BalanceBound::transport(const int* s) const {
  const int E = e_;
  int supply[kMaxBoundExits], demand[kMaxBoundExits];
  int flow[kMaxBoundExits][kMaxBoundExits] = {};
  int left = 0;
  for (int x = 0; x < E; ++x) {
    supply[x] = std::max(0, s[x]);
    demand[x] = std::max(0, -s[x]);
    left += supply[x];
  }
  double total = 0.0;
  while (left > 0) {
    // Bellman-Ford over nodes 0..E-1 (sources side) and E..2E-1 (sinks side):
    // source x -> sink y costs t(x, y); sink y -> source x costs -t(x, y) if
    // flow(x, y) > 0. Starts: sources with supply left.
    double dist[2 * kMaxBoundExits];
    int prev[2 * kMaxBoundExits];
    for (int v = 0; v < 2 * E; ++v) dist[v] = kInf, prev[v] = -1;
    for (int x = 0; x < E; ++x)
      if (supply[x] > 0) dist[x] = 0.0;
    for (int round = 0; round < 2 * E; ++round) {
      bool changed = false;
      for (int x = 0; x < E; ++x) {
        if (dist[x] == kInf) continue;
        for (int y = 0; y < E; ++y) {
          const double d = dist[x] + t_[x * E + y];
          if (d < dist[E + y] - 1e-12) dist[E + y] = d, prev[E + y] = x, changed = true;
        }
      }
      for (int y = 0; y < E; ++y) {
        if (dist[E + y] == kInf) continue;
        for (int x = 0; x < E; ++x) {
          if (flow[x][y] <= 0) continue;
          const double d = dist[E + y] - t_[x * E + y];
          if (d < dist[x] - 1e-12) dist[x] = d, prev[x] = E + y, changed = true;
        }
      }
      if (!changed) break;
    }
    int sink = -1;
    for (int y = 0; y < E; ++y)
      if (demand[y] > 0 && dist[E + y] < kInf && (sink < 0 || dist[E + y] < dist[E + sink])) sink = y;
    if (sink < 0) return kInf;  // cannot happen on a complete metric; be safe
    // The path back to its source, and the amount it can carry.
    int amount = demand[sink];
    int v = E + sink;
    while (prev[v] >= 0) {
      const int u = prev[v];
      if (v < E) amount = std::min(amount, flow[v][u - E]);  // a backward step u = sink -> v = source
      v = u;
    }
    amount = std::min(amount, supply[v]);
    supply[v] -= amount;
    demand[sink] -= amount;
    left -= amount;
    v = E + sink;
    while (prev[v] >= 0) {
      const int u = prev[v];
      if (v >= E) flow[u][v - E] += amount, total += amount * t_[u * E + (v - E)];
      else flow[v][u - E] -= amount, total -= amount * t_[v * E + (u - E)];
      v = u;
    }
  }
  return total;
}

// min over end exits z of transport(s) with s[x] = [x = exit] - [x = z] - d[x],
// where d = fixed + the packed degree vector `key`. Cached by (d, exit) when
// d packs into 12 bits per exit.
double BalanceBound::route(std::uint64_t key, const int* fixed, int exit) const {
  int d[kMaxBoundExits];
  std::uint64_t total = 0;
  bool packs = true;
  for (int x = 0; x < e_; ++x) {
    d[x] = fixed[x] + static_cast<int>(static_cast<std::int64_t>((key >> (kBits * x)) & kMask) - kOffset);
    packs = packs && d[x] > -kOffset && d[x] < kOffset;
    total += static_cast<std::uint64_t>(d[x] + kOffset) << (kBits * x);
  }
  const std::uint64_t ck = total | (static_cast<std::uint64_t>(exit) << 60);
  if (packs) {
    const auto hit = cache_.find(ck);
    if (hit != cache_.end()) return hit->second;
  }
  double best = kInf;
  for (int z = 0; z < e_; ++z) {
    int s[kMaxBoundExits];
    for (int x = 0; x < e_; ++x) s[x] = (x == exit) - (x == z) - d[x];
    best = std::min(best, transport(s));
  }
  if (packs) {
    if (cache_.size() >= kMaxCache) cache_.clear();
    cache_.emplace(ck, best);
  }
  return best;
}

double BalanceBound::value(const ObjectSet& removed, int exit, const double* pi, double theta) const {
  if (e_ < 2 || e_ > kMaxBoundExits) return 0.0;
  const int n = static_cast<int>(opts_.size());
  // The flow dual at pi (docs/solvers.md "Bounds", level 2): base is a lower
  // bound on every choice, and a choice costs at least base plus the excess
  // of its options over their object's least reduced cost. So an option whose
  // excess alone reaches theta - base is never part of a choice below theta.
  double base = 0.0, fixed_cost = 0.0;
  int fixed[kMaxBoundExits] = {};
  amb_.clear();
  amb_opts_.clear();
  double top = pi[0];
  for (int x = 1; x < e_; ++x) top = std::max(top, pi[x]);
  red_.clear();
  for (int k = 0; k < n; ++k) {
    if (removed.has(k)) continue;
    double u = kInf;
    for (const auto& b : opts_[k]) u = std::min(u, b.cost - pi[b.enter] + pi[b.leave]);
    if (u == kInf) return kInf;
    base += u;
    red_.push_back(u);
  }
  base += pi[exit] - top;
  const double slack = theta - base;
  if (!(slack > 0.0)) return base;
  std::size_t i = 0;
  for (int k = 0; k < n; ++k) {
    if (removed.has(k)) continue;
    const double u = red_[i++];
    const std::size_t first = amb_opts_.size();
    for (const auto& b : opts_[k]) {
      const double x = b.cost - pi[b.enter] + pi[b.leave] - u;
      if (x < slack) amb_opts_.push_back(Choice{b.enter, b.leave, b.cost, x});
    }
    if (amb_opts_.size() - first == 1) {  // one option left: it is fixed
      const Choice c = amb_opts_.back();
      amb_opts_.pop_back();
      fixed_cost += c.cost;
      fixed[c.enter] += 1;
      fixed[c.leave] -= 1;
      base += c.excess;
    } else {
      amb_.push_back(static_cast<int>(first));
    }
  }
  amb_.push_back(static_cast<int>(amb_opts_.size()));
  if (amb_.size() > static_cast<std::size_t>(kOffset)) return base;
  // DP over the undecided objects: packed degree vector -> (least cost, its
  // excess).
  cur_.assign(1, State{zero_, 0.0, 0.0});
  for (std::size_t j = 0; j + 1 < amb_.size(); ++j) {
    nxt_.clear();
    for (const auto& st : cur_)
      for (int o = amb_[j]; o < amb_[j + 1]; ++o) {
        const Choice& c = amb_opts_[o];
        const double ex = st.excess + c.excess;
        if (base + ex >= theta) continue;
        nxt_.push_back(State{st.key + unit(c.enter) - unit(c.leave), st.cost + c.cost, ex});
      }
    std::sort(nxt_.begin(), nxt_.end(), [](const State& a, const State& b) {
      return a.key != b.key ? a.key < b.key : a.cost < b.cost;
    });
    cur_.clear();
    for (const auto& st : nxt_)
      if (cur_.empty() || cur_.back().key != st.key) cur_.push_back(st);
    if (cur_.size() > kMaxStates) return base;
    if (cur_.empty()) return theta;  // every choice costs at least theta
  }
  double best = theta;
  for (const auto& st : cur_) best = std::min(best, fixed_cost + st.cost + route(st.key, fixed, exit));
  return std::max(best, base);
}

}  // namespace crp::exact
