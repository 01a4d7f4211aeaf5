// The model's small helpers (paper Section 2): removed-set bitsets and the
// closure of the exit travel under shortest paths (the robot may travel
// between exits along the boundary through other exits).
#include <crp/model.hpp>

#include <bit>

namespace crp {

int ObjectSet::count() const {
  int c = 0;
  for (auto w : w_) c += std::popcount(w);
  return c;
}

bool ObjectSet::contains_all(const ObjectSet& other) const {
  for (std::size_t i = 0; i < w_.size(); ++i)
    if ((other.w_[i] & ~w_[i]) != 0) return false;
  return true;
}

std::vector<std::vector<double>> travel_closure(const std::vector<std::vector<double>>& m) {
  auto d = m;
  const std::size_t n = d.size();
  for (std::size_t i = 0; i < n; ++i) d[i][i] = 0.0;
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        if (d[i][k] + d[k][j] < d[i][j]) d[i][j] = d[i][k] + d[k][j];
  return d;
}

}  // namespace crp
