// Internal: the oracle's counters (reported by SceneProblem::stats() and
// `crp scene solve`'s "oracle" field). Atomic, so the queries that are safe to
// run from several threads at once (distance(), detail()) may count too.
#pragma once
#include <crp/geometry.hpp>

#include <atomic>
#include <cstdint>

namespace crp::geo::detail {

struct Counters {
  std::atomic<std::uint64_t> queries{0};        // available() calls
  std::atomic<std::uint64_t> cache_hits{0};     // ... answered by the state cache
  std::atomic<std::uint64_t> memo_hits{0};      // object move lists answered by the projection memo
  std::atomic<std::uint64_t> dijkstra_runs{0};  // Dijkstra searches, every query kind

  OracleStats snapshot(std::size_t nodes, std::size_t edges) const {
    OracleStats s;
    s.queries = queries.load();
    s.cache_hits = cache_hits.load();
    s.memo_hits = memo_hits.load();
    s.dijkstra_runs = dijkstra_runs.load();
    s.nodes = nodes;
    s.edges = edges;
    return s;
  }
};

}  // namespace crp::geo::detail
