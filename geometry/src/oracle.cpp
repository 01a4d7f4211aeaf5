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

#include <cmath>
#include <mutex>

namespace crp::geo {

using namespace detail;

struct SceneProblem::Impl {
  Pipeline p;
  OracleOptions opt;
  mutable Counters counters;
  mutable std::once_flag bounds_once;
  mutable std::vector<std::vector<OptionBound>> bounds;  // written once, under bounds_once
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
    for (int k = 0; k < p.n; ++k) {
      ObjectSet R(p.n);
      for (int j = 0; j < p.n; ++j)
        if (j != k) R.add(j);
      const ExitDists D = exit_dists(p, R, nullptr, counters);
      std::vector<Move> mv;
      moves_for(p, R, D, k, mv);
      for (const auto& m : mv) bounds[k].push_back(OptionBound{m.enter, m.leave, m.cost});
    }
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
std::string SceneProblem::object_name(int k) const { return impl_->p.s.objects[k].name; }
std::string SceneProblem::exit_name(int e) const { return impl_->p.s.exits[e].name; }

const std::vector<OptionBound>& SceneProblem::bounds(int object) const {
  std::call_once(impl_->bounds_once, [this] { impl_->compute_bounds(); });
  return impl_->bounds[object];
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
    for (int k = 0; k < num_objects(); ++k) {
      Point c{0, 0};
      for (const Point& v : s.objects[k].shape) c = {c.x + v.x, c.y + v.y};
      const double nv = static_cast<double>(s.objects[k].shape.size());
      c = {c.x / nv, c.y / nv};
      double best = kInf;
      for (int e = 0; e < num_exits(); ++e) {
        const Point m = s.exits[e].mid();
        double d = distance(all, m, c);
        if (!std::isfinite(d)) d = std::hypot(c.x - m.x, c.y - m.y);
        if (d < best) best = d, impl_->regions[k] = e;
      }
    }
  });
  return impl_->regions;
}

double SceneProblem::distance(const ObjectSet& removed, Point from, Point to, std::vector<Point>* path) const {
  return shortest_path(impl_->p, removed, from, to, path, impl_->counters);
}

}  // namespace crp::geo
