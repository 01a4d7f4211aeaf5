// The abstract cost oracle (paper Section 2 and shared spec crp-abstract):
// AbstractProblem answers "which removals are available now, at what cost"
// for an Instance; plan_cost replays a step list through any oracle.
#include <crp/problem.hpp>
#include <crp/solver.hpp>

#include <algorithm>
#include <bit>

namespace crp {

std::string_view status_name(Status s) {
  switch (s) {
    case Status::optimal: return "optimal";
    case Status::feasible: return "feasible";
    case Status::infeasible: return "infeasible";
    case Status::unknown: return "unknown";
  }
  return "unknown";
}

AbstractProblem::AbstractProblem(const Instance& inst)
    : inst_(&inst), travel_(travel_closure(inst.exit_travel)) {
  const int n = static_cast<int>(inst.objects.size());
  opts_.resize(n);
  bounds_.resize(n);
  for (int k = 0; k < n; ++k) {
    for (const auto& o : inst.objects[k].options) {
      Opt x{o.enter, o.leave, o.cost, {}};
      std::vector<std::uint64_t> words((n + 63) / 64, 0);
      for (int r : o.requires_) words[r >> 6] |= std::uint64_t{1} << (r & 63);
      for (std::size_t w = 0; w < words.size(); ++w)
        if (words[w]) x.req.emplace_back(static_cast<int>(w), words[w]);
      opts_[k].push_back(std::move(x));
      bounds_[k].push_back(OptionBound{o.enter, o.leave, o.cost});
    }
  }
}

int AbstractProblem::num_objects() const { return static_cast<int>(inst_->objects.size()); }
int AbstractProblem::num_exits() const { return static_cast<int>(inst_->exits.size()); }
int AbstractProblem::start() const { return inst_->start; }
double AbstractProblem::travel(int from, int to) const { return travel_[from][to]; }

void AbstractProblem::available(const ObjectSet& removed, std::vector<Move>& out) const {
  const std::uint64_t* w = removed.data();
  const int n = num_objects();
  for (int k = 0; k < n; ++k) {
    if (removed.has(k)) continue;
    const auto& ok = opts_[k];
    for (std::size_t i = 0; i < ok.size(); ++i) {
      bool ready = true;
      for (const auto& [wi, mask] : ok[i].req)
        if ((w[wi] & mask) != mask) { ready = false; break; }
      if (ready) out.push_back(Move{k, static_cast<int>(i), ok[i].enter, ok[i].leave, ok[i].cost});
    }
  }
}

const std::vector<OptionBound>& AbstractProblem::bounds(int object) const { return bounds_[object]; }

std::vector<RequirementBound> Problem::requirement_bounds(int object) const {
  std::vector<RequirementBound> out;
  for (const auto& b : bounds(object)) out.push_back(RequirementBound{b.enter, b.leave, b.cost, {}});
  return out;
}

// An abstract option's requirements are exact.
std::vector<RequirementBound> AbstractProblem::requirement_bounds(int object) const {
  std::vector<RequirementBound> out;
  for (const auto& o : inst_->objects[object].options) {
    std::vector<int> req = o.requires_;
    std::sort(req.begin(), req.end());
    req.erase(std::unique(req.begin(), req.end()), req.end());
    out.push_back(RequirementBound{o.enter, o.leave, o.cost, std::move(req)});
  }
  return out;
}

std::vector<std::vector<int>> AbstractProblem::interactions() const {
  const int n = num_objects();
  std::vector<std::vector<int>> adj(n);
  for (int k = 0; k < n; ++k)
    for (const auto& o : inst_->objects[k].options)
      for (int r : o.requires_) {
        adj[k].push_back(r);
        adj[r].push_back(k);
      }
  for (auto& a : adj) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  return adj;
}

std::string AbstractProblem::object_name(int k) const { return inst_->objects[k].name; }
std::string AbstractProblem::exit_name(int e) const { return inst_->exits[e]; }

double plan_cost(const Problem& p, const std::vector<Step>& steps) {
  ObjectSet removed(p.num_objects());
  int at = p.start();
  double total = 0.0;
  std::vector<Move> moves;
  for (const auto& s : steps) {
    if (s.object < 0 || s.object >= p.num_objects() || removed.has(s.object)) return kInf;
    moves.clear();
    p.available(removed, moves);
    const Move* found = nullptr;
    for (const auto& m : moves)
      if (m.object == s.object && m.option == s.option) { found = &m; break; }
    if (!found) return kInf;
    total += p.travel(at, found->enter) + found->cost;
    at = found->leave;
    removed.add(s.object);
  }
  if (removed.count() != p.num_objects()) return kInf;
  return total;
}

}  // namespace crp
