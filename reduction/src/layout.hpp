// The layout of the reduced instance, as plain data shared by the stages of
// reduce() (reduce.cpp) and reusable by any other construction of the same
// gadgets: the planar embedding the gadgets follow (paper Section 4.1, Fig. 4:
// clause heights and the left-to-right leg order at each variable), and the
// object index of every gadget piece (Sections 4.2-4.4, Fig. 6). Private to
// reduction/; docs/reduction.md has the object table.
#pragma once

#include <crp/mpsat.hpp>

#include <map>
#include <utility>
#include <vector>

namespace crp::reduction::detail {

inline int var_of_lit(int lit) { return lit < 0 ? -lit : lit; }

// Object indices, in the order the instance lists them: per encoded variable
// G_i, O_i, P_i; then one lime/yellow per literal occurrence, clause by
// clause; then the clause objects, the cap and the two grays.
struct Layout {
  int n = 0;                                 // encoded variables
  int m = 0;                                 // encoded clauses
  mpsat::Embedding emb;                      // of the encoded formula (empty legs when n = 0)
  std::vector<bool> positive;                // per encoded clause: monotone positive (a lime clause)
  std::vector<int> green, orange, purple;    // per encoded var (index 0 unused)
  std::map<std::pair<int, int>, int> conn;   // (encoded var, encoded clause) -> its lime/yellow
  std::vector<std::vector<int>> conns_of_clause;  // per encoded clause, in literal order
  std::vector<int> clause_obj;               // per encoded clause
  int cap = -1, gray_left = -1, gray_right = -1;
  int objects = 0;                           // K + n: every object of the instance

  // The lowest lime (pos) or yellow of variable i: the connection of its
  // leftmost leg on that side, or -1 when it has none (Section 4.2: the
  // lowest part of G_i / O_i waits for it).
  int lowest(int i, bool pos) const {
    const auto& legs = pos ? emb.pos_legs[i] : emb.neg_legs[i];
    return legs.empty() ? -1 : conn.at({i, legs.front()});
  }
  // The clause a gray waits for under GrayRule::lowest: the clause of the
  // lowest connection of the lowest variable that has one on that side.
  int lowest_clause(bool pos) const {
    for (int i = 1; i <= n; ++i) {
      const auto& legs = pos ? emb.pos_legs[i] : emb.neg_legs[i];
      if (!legs.empty()) return legs.front();
    }
    return -1;
  }
};

// The layout of an encoded (normalised) formula; f must be valid.
Layout layout_of(const mpsat::Formula& encoded);

}  // namespace crp::reduction::detail
