// The scene cost oracle (paper Section 3.2, "General algorithm structure"):
// SceneProblem wires the built pipeline (pipeline.hpp: C-space, visibility
// graph, grasps and base poses), its queries (queries.hpp), the caches
// (caches.hpp) and the counters (stats.hpp) behind crp::Problem.
//
// Incremental by construction: the visibility graph is built once over every
// obstacle vertex, base pose and exit; removing objects never rebuilds
// anything, a state's graph is the original one filtered by blockers.
#include "caches.hpp"
#include "pipeline.hpp"
#include "queries.hpp"
#include "stats.hpp"

#include <crp/geometry.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <tuple>

namespace crp::geo {

using namespace detail;

struct SceneProblem::Impl {
  Pipeline p;
  OracleOptions opt;
  mutable Counters counters;
  mutable std::once_flag bounds_once;
  mutable std::vector<std::vector<OptionBound>> bounds;  // written once, under bounds_once
  mutable std::vector<std::vector<RequirementBound>> req_bounds;  // the same, with requirements
  mutable std::mutex cache_mutex;                        // guards the two caches
  mutable StateCache cache;
  mutable ProjectionMemo memo;
  mutable RelevanceScratch scratch;    // guarded by cache_mutex; dropped once every object has its set
  mutable std::uint64_t computed = 0;  // uncached available() answers so far
  mutable int relevant_left = 0;       // objects whose relevant set is still unknown
  mutable std::once_flag regions_once;
  mutable std::vector<int> regions;    // written once, under regions_once

  Impl(const Scene& s, OracleOptions o) : p(build_pipeline(s)), opt(o), memo(p.n), relevant_left(p.n) {}

  // Lower bounds: each object with every other object removed (monotonicity).
  void compute_bounds() const {
    bounds.resize(p.n);
    req_bounds.resize(p.n);
    for (int k = 0; k < p.n; ++k) {
      ObjectSet R(p.n);
      for (int j = 0; j < p.n; ++j)
        if (j != k) R.add(j);
      // Only k's base poses are read: each search stops once they are settled.
      const ExitDists D = exit_dists(p, R, nullptr, counters, base_nodes(p, k));
      std::vector<Move> mv;
      moves_for(p, R, D, k, mv);
      for (const auto& m : mv) bounds[k].push_back(OptionBound{m.enter, m.leave, m.cost});
      req_bounds[k] = requirement_entries(k, D);
    }
  }

  // Object k's requirement bounds (RequirementBound, crp/problem.hpp): per
  // base pose and exit pair, the pose's cost with every other object gone and
  // its blockers (fingers, base disc, objects on top) as requirements; only
  // the cheapest entry per (enter, leave, blockers) is kept, and an entry is
  // dropped when one with fewer blockers is as cheap. Path blockers are
  // left out (a subset of the requirements is still sound).
  std::vector<RequirementBound> requirement_entries(int k, const ExitDists& D) const {
    std::map<std::tuple<int, int, std::vector<int>>, double> best;
    for (const BaseCand& bc : p.reach.bases[k])
      for (int a = 0; a < p.E; ++a)
        for (int b = 0; b < p.E; ++b) {
          const double c = D[a][bc.node] + D[b][bc.node];
          if (!std::isfinite(c)) continue;
          auto [it, fresh] = best.try_emplace({a, b, bc.blockers}, c);
          if (!fresh) it->second = std::min(it->second, c);
        }
    std::vector<RequirementBound> all;
    for (const auto& [key, c] : best) all.push_back(RequirementBound{std::get<0>(key), std::get<1>(key), c, std::get<2>(key)});
    std::vector<RequirementBound> out;
    for (std::size_t i = 0; i < all.size(); ++i) {
      bool dominated = false;
      for (std::size_t j = 0; j < all.size() && !dominated; ++j) {
        if (i == j || all[j].enter != all[i].enter || all[j].leave != all[i].leave) continue;
        if (all[j].cost > all[i].cost) continue;
        if (!std::includes(all[i].requires_.begin(), all[i].requires_.end(), all[j].requires_.begin(),
                           all[j].requires_.end()))
          continue;
        // j covers i; of two equal entries the earlier one stays.
        dominated = all[j].requires_.size() < all[i].requires_.size() || all[j].cost < all[i].cost || j < i;
      }
      if (!dominated) out.push_back(all[i]);
    }
    return out;
  }

  // Every unremoved object's moves in R, through the projection memo: the
  // exit distances are computed only when some object misses.
  std::vector<Move> memo_moves(const ObjectSet& R) const {
    std::vector<std::vector<Move>> per(p.n);
    std::optional<ExitDists> D;
    for (int k = 0; k < p.n; ++k) {
      if (R.has(k)) continue;
      if (!memo.has_relevant(k)) {
        memo.set_relevant(k, relevant_objects(p, k, scratch, counters));
        if (--relevant_left == 0) scratch = RelevanceScratch{};
      }
      if (const auto* hit = memo.find(k, R)) {
        ++counters.memo_hits;
        per[k] = *hit;
        continue;
      }
      if (!D) D = exit_dists(p, R, nullptr, counters);
      moves_for(p, R, *D, k, per[k]);
      memo.insert(k, R, per[k]);
    }
    std::vector<Move> mv;
    for (const auto& v : per) mv.insert(mv.end(), v.begin(), v.end());
    return mv;
  }

  std::vector<Move> direct_moves(const ObjectSet& R) const {
    const ExitDists D = exit_dists(p, R, nullptr, counters);
    std::vector<Move> mv;
    for (int k = 0; k < p.n; ++k)
      if (!R.has(k)) moves_for(p, R, D, k, mv);
    return mv;
  }
};

SceneProblem::SceneProblem(const Scene& scene, OracleOptions opt) : impl_(std::make_unique<Impl>(scene, opt)) {}
SceneProblem::~SceneProblem() = default;

int SceneProblem::num_objects() const { return impl_->p.n; }
int SceneProblem::num_exits() const { return impl_->p.E; }
int SceneProblem::start() const { return impl_->p.s.start; }
double SceneProblem::travel(int from, int to) const { return impl_->p.travel[from][to]; }
const Scene& SceneProblem::scene() const { return impl_->p.s; }
const std::vector<Grasp>& SceneProblem::grasps(int k) const { return impl_->p.reach.grasps.at(k); }
std::vector<SceneProblem::BaseCandidate> SceneProblem::base_candidates(int k) const {
  std::vector<BaseCandidate> out;
  for (const auto& bc : impl_->p.reach.bases.at(k)) out.push_back({impl_->p.vg.nodes[bc.node].p, bc.grasp, bc.blockers});
  return out;
}
std::string SceneProblem::object_name(int k) const { return impl_->p.s.objects[k].name; }
std::string SceneProblem::exit_name(int e) const { return impl_->p.s.exits[e].name; }

const std::vector<OptionBound>& SceneProblem::bounds(int object) const {
  std::call_once(impl_->bounds_once, [this] { impl_->compute_bounds(); });
  return impl_->bounds[object];
}

std::vector<RequirementBound> SceneProblem::requirement_bounds(int object) const {
  std::call_once(impl_->bounds_once, [this] { impl_->compute_bounds(); });
  return impl_->req_bounds[object];
}

OracleStats SceneProblem::stats() const {
  return impl_->counters.snapshot(impl_->p.vg.nodes.size(), boost::num_edges(impl_->p.vg.g));
}

std::vector<std::vector<int>> SceneProblem::interactions() const {
  // Sound without any analysis: every object may interact with every other.
  // ClusteredProblem (clusters.cpp) proves the finer answer.
  const int n = impl_->p.n;
  std::vector<std::vector<int>> adj(n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      if (j != k) adj[k].push_back(j);
  return adj;
}

void SceneProblem::available(const ObjectSet& removed, std::vector<Move>& out) const {
  Impl& im = *impl_;
  ++im.counters.queries;
  std::lock_guard<std::mutex> lock(im.cache_mutex);
  if (im.cache.find(removed, out)) {
    ++im.counters.cache_hits;
    return;
  }
  // The memo starts after a warm-up (OracleOptions::memo_warmup).
  const int warmup = im.opt.memo_warmup < 0 ? im.p.n : im.opt.memo_warmup;
  const bool memo = im.opt.projection_memo && im.computed++ >= static_cast<std::uint64_t>(warmup);
  std::vector<Move> mv = memo ? im.memo_moves(removed) : im.direct_moves(removed);
  out.insert(out.end(), mv.begin(), mv.end());
  if (im.cache.bytes() + im.memo.bytes() > im.opt.cache_bytes) {
    im.cache.clear();
    im.memo.clear();
  }
  im.cache.insert(removed, std::move(mv));
}

StepDetail SceneProblem::detail(const ObjectSet& removed, int k, int option) const {
  return realise(impl_->p, removed, k, option, impl_->counters);
}

std::vector<int> SceneProblem::exit_regions() const {
  std::call_once(impl_->regions_once, [this] {
    const Scene& s = scene();
    ObjectSet all(num_objects());
    for (int k = 0; k < num_objects(); ++k) all.add(k);
    impl_->regions.assign(num_objects(), 0);
    // One search per exit with every object gone; a midpoint's distance is
    // then the least of |c v| + d(exit, v) over the nodes v it sees (the
    // exit's own node among them), as distance() would find it.
    const ExitDists D = exit_dists(impl_->p, all, nullptr, impl_->counters);
    for (int k = 0; k < num_objects(); ++k) {
      Point c{0, 0};
      for (const Point& v : s.objects[k].shape) c = {c.x + v.x, c.y + v.y};
      const double nv = static_cast<double>(s.objects[k].shape.size());
      c = {c.x / nv, c.y / nv};
      const std::vector<double> d = point_exit_dists(impl_->p, all, D, c);
      double best = kInf;
      for (int e = 0; e < num_exits(); ++e) {
        const Point m = s.exits[e].mid();
        const double de = std::isfinite(d[e]) ? d[e] : std::hypot(c.x - m.x, c.y - m.y);
        if (de < best) best = de, impl_->regions[k] = e;
      }
    }
  });
  return impl_->regions;
}

double SceneProblem::distance(const ObjectSet& removed, Point from, Point to, std::vector<Point>* path) const {
  return shortest_path(impl_->p, removed, from, to, path, impl_->counters);
}

}  // namespace crp::geo
