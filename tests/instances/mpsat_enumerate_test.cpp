// Tests of the exhaustive MPSAT enumerator (docs/mpsat.md "Enumerator"):
// its output equals an independent brute force over all clause tuples
// filtered by the validator, has no duplicates up to clause order, keeps
// duplicate clauses, and the documented counts hold.
#include <catch2/catch.hpp>

#include <crp/mpsat.hpp>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <set>

using namespace crp::mpsat;

namespace {
// Canonical key: variable count plus the sorted list of sorted clauses.
std::string key(const Formula& f) {
  std::vector<std::vector<int>> cs = f.clauses;
  for (auto& c : cs) std::sort(c.begin(), c.end());
  std::sort(cs.begin(), cs.end());
  std::string k = std::to_string(f.num_vars) + ":";
  for (const auto& c : cs) {
    for (int l : c) k += std::to_string(l) + ",";
    k += ";";
  }
  return k;
}
}  // namespace

TEST_CASE("enumerate: equals a brute force over clause tuples", "[mpsat][enum]") {
  const int max_vars = 3, max_clauses = 4;
  std::set<std::string> brute;
  for (int n = 1; n <= max_vars; ++n) {
    std::vector<std::vector<int>> cand;  // every monotone clause over 1..n
    for (int mask = 1; mask < (1 << n); ++mask) {
      std::vector<int> c;
      for (int v = 1; v <= n; ++v)
        if (mask >> (v - 1) & 1) c.push_back(v);
      if (c.size() > 3) continue;
      cand.push_back(c);
      for (int& l : c) l = -l;
      cand.push_back(c);
    }
    const int k = static_cast<int>(cand.size());
    for (int m = 0; m <= max_clauses; ++m) {
      std::vector<int> idx(static_cast<std::size_t>(m), 0);
      while (true) {
        Formula f;
        f.num_vars = n;
        for (int i : idx) f.clauses.push_back(cand[i]);
        bool valid = true;
        try {
          validate(f);
        } catch (const crp::InputError&) {
          valid = false;
        }
        if (valid) brute.insert(key(f));
        int p = m - 1;
        while (p >= 0 && ++idx[p] == k) idx[p--] = 0;
        if (p < 0) break;
      }
    }
  }
  const auto all = enumerate(max_vars, max_clauses);
  std::set<std::string> got;
  for (const auto& f : all) {
    REQUIRE_NOTHROW(validate(f));
    REQUIRE(f.order.size() == static_cast<std::size_t>(f.num_vars));
    for (std::size_t p = 0; p < f.order.size(); ++p) REQUIRE(f.order[p] == static_cast<int>(p) + 1);
    for (const auto& c : f.clauses) REQUIRE(std::is_sorted(c.begin(), c.end(), [](int a, int b) { return std::abs(a) < std::abs(b); }));
    got.insert(key(f));
  }
  CHECK(got.size() == all.size());  // no duplicates up to clause order
  CHECK(got == brute);
  CHECK(all.size() == 3046);  // the count stated in docs/mpsat.md
}

TEST_CASE("enumerate: keeps duplicate clauses, drops identical 3-clauses", "[mpsat][enum]") {
  const auto all = enumerate(3, 2);
  std::set<std::string> keys;
  for (const auto& f : all) keys.insert(key(f));
  CHECK(keys.count("2:1,2,;1,2,;") == 1);
  CHECK(keys.count("1:-1,;-1,;") == 1);
  CHECK(keys.count("3:1,2,3,;1,2,3,;") == 0);  // identical 3-clauses cross
  CHECK(keys.count("3:") == 1);                // no clauses at all
  std::map<int, int> per_n;
  for (const auto& f : all) per_n[f.num_vars]++;
  CHECK(per_n[1] == 6);  // {}, {1}, {-1}, {1,1}, {1,-1}, {-1,-1}
}

TEST_CASE("enumerate: bad bounds are usage errors", "[mpsat][enum]") {
  CHECK_THROWS_AS(enumerate(-1, 2), crp::UsageError);
  CHECK(enumerate(0, 3).empty());
}
