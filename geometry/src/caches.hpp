// Internal: the oracle's two caches. Search revisits removed sets, so
// available() keeps (1) a state cache of the whole answer per removed set R,
// and (2) the projection memo (docs/scene.md, "Projection memo"): object k's
// moves keyed on R intersected with the objects they can depend on
// (relevant_objects in queries.hpp), so states that differ only far from k
// share k's moves. Not thread-safe: SceneProblem serialises access.
#pragma once
#include <crp/geometry.hpp>

#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace crp::geo::detail {

// The words of a removed set as a hash key.
std::string set_key(const ObjectSet& R);

class StateCache {
 public:
  // Appends the cached answer for R to out; false when absent.
  bool find(const ObjectSet& R, std::vector<Move>& out) const;
  void insert(const ObjectSet& R, std::vector<Move> mv);
  std::size_t bytes() const { return bytes_; }
  void clear();

 private:
  std::unordered_map<std::string, std::vector<Move>> map_;
  std::size_t bytes_ = 0;
};

class ProjectionMemo {
 public:
  explicit ProjectionMemo(int n) : relevant_(n), memo_(n) {}
  bool has_relevant(int k) const { return relevant_[k].has_value(); }
  void set_relevant(int k, ObjectSet rel) { relevant_[k] = std::move(rel); }
  // k's memoised moves in any state whose projection equals R's; null if none.
  const std::vector<Move>* find(int k, const ObjectSet& R) const;
  void insert(int k, const ObjectSet& R, std::vector<Move> mv);
  std::size_t bytes() const { return bytes_; }
  void clear();  // the entries; relevant sets stay (they are facts of the scene)

 private:
  std::string key(int k, const ObjectSet& R) const;
  std::vector<std::optional<ObjectSet>> relevant_;
  std::vector<std::unordered_map<std::string, std::vector<Move>>> memo_;
  std::size_t bytes_ = 0;
};

}  // namespace crp::geo::detail
