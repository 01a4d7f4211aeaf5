# crp_bench: the benchmark harnesses behind `crp bench` (and `crp bench lmcut`,
# the root bound against LM-cut) and `crp scene bench`
# (docs/performance.md), and the paper's Section 6 experiments behind
# `crp experiment` (docs/experiments.md). They compose the generators, the solvers of the
# registry, the reduction and the scene oracle; the command line only calls them.
add_library(crp_bench STATIC
  src/abstract_bench.cpp
  src/experiment.cpp
  src/gadget_bench.cpp
  src/lmcut.cpp
  src/scene_bench.cpp
  src/stats.cpp)
target_include_directories(crp_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(crp_bench PUBLIC crp_common
  PRIVATE crp_model crp_mpsat crp_sequencing crp_geometry crp_reduction)
