# crp_geometry: the geometric pipeline of paper Section 3.2 (scenes, disc
# robot shortest paths on a visibility graph, grasp sampling, the scene cost
# oracle, generators, importer, Cairo rendering). CGAL is confined to
# src/cgal_ops.cpp (one translation unit: each costs ~30 s and >1 GB to build).
# Eigen: 2D rotations and frames inside geometry/src (docs/scene.md, "Eigen").
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(crp_geometry STATIC
  src/bases.cpp
  src/caches.cpp
  src/cgal_ops.cpp
  src/clusters.cpp
  src/cspace.cpp
  src/generate.cpp
  src/grasp.cpp
  src/import.cpp
  src/oracle.cpp
  src/pipeline.cpp
  src/plan.cpp
  src/plane.cpp
  src/queries.cpp
  src/render.cpp
  src/scene.cpp
  src/visgraph.cpp)
target_include_directories(crp_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)  # the plan writer realises steps on every core
target_link_libraries(crp_geometry PUBLIC crp_sequencing
  PRIVATE CGAL::CGAL Boost::boost PkgConfig::CAIRO Eigen3::Eigen Threads::Threads)
