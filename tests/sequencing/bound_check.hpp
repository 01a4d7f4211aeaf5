// The check every bound test makes at a reachable state (docs/solvers.md
// "Bounds": every level must stay admissible from its frame as well as from
// scratch): the frame's own value and each successor's value against the
// exact cost to go of cost_to_go.hpp. Shared by bound_test.cpp and
// key_routes_test.cpp.
#pragma once

#include "../../sequencing/src/exact_common.hpp"  // white-box: BoundModel, BoundFrame
#include "cost_to_go.hpp"

#include <catch2/catch.hpp>

#include <vector>

namespace crp_test {

// Returns the number of successors checked.
inline long long check_frame(const crp::AbstractProblem& p, const crp::exact::BoundModel& b, const crp::ObjectSet& s,
                             unsigned mask, int e, CostToGo& opt) {
  crp::exact::BoundFrame f;
  b.prepare(s, e, f);
  CHECK(b.evaluate(f, e) <= opt(mask, e) + 1e-9);
  std::vector<crp::Move> moves;
  p.available(s, moves);
  long long checked = 0;
  for (const auto& m : moves) {
    const double vc = opt(mask | (1u << m.object), m.leave);
    if (vc == kInfD) continue;
    ++checked;
    INFO("successor " << m.object << " at " << m.leave << " opt=" << vc);
    CHECK(b.successor(f, m.object, m.leave, m.enter) <= vc + 1e-9);
  }
  return checked;
}

}  // namespace crp_test
