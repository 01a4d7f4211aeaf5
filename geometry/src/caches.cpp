// The state cache and the projection memo of the scene oracle (see
// caches.hpp; soundness of the memo in docs/scene.md, "Projection memo").
#include "caches.hpp"

namespace crp::geo::detail {

std::string set_key(const ObjectSet& R) {
  return std::string(reinterpret_cast<const char*>(R.data()), sizeof(std::uint64_t) * R.words());
}

bool StateCache::find(const ObjectSet& R, std::vector<Move>& out) const {
  auto it = map_.find(set_key(R));
  if (it == map_.end()) return false;
  out.insert(out.end(), it->second.begin(), it->second.end());
  return true;
}

void StateCache::insert(const ObjectSet& R, std::vector<Move> mv) {
  std::string k = set_key(R);
  bytes_ += k.size() + mv.size() * sizeof(Move) + 64;
  map_.emplace(std::move(k), std::move(mv));
}

void StateCache::clear() {
  map_.clear();
  bytes_ = 0;
}

std::string ProjectionMemo::key(int k, const ObjectSet& R) const {
  const ObjectSet& rel = *relevant_[k];
  std::vector<std::uint64_t> w(static_cast<std::size_t>(R.words()));
  for (int i = 0; i < R.words(); ++i) w[i] = R.data()[i] & rel.data()[i];
  return std::string(reinterpret_cast<const char*>(w.data()), sizeof(std::uint64_t) * w.size());
}

const std::vector<Move>* ProjectionMemo::find(int k, const ObjectSet& R) const {
  auto it = memo_[k].find(key(k, R));
  return it == memo_[k].end() ? nullptr : &it->second;
}

void ProjectionMemo::insert(int k, const ObjectSet& R, std::vector<Move> mv) {
  std::string kk = key(k, R);
  bytes_ += kk.size() + mv.size() * sizeof(Move) + 64;
  memo_[k].emplace(std::move(kk), std::move(mv));
}

void ProjectionMemo::clear() {
  for (auto& m : memo_) m.clear();
  bytes_ = 0;
}

}  // namespace crp::geo::detail
