# crp_geometry: the geometric pipeline of paper Section 3.2 (scenes, disc
# robot shortest paths on a visibility graph, grasp sampling, the scene cost
# oracle, generators, importer, Cairo rendering). CGAL is confined to
# src/cgal_ops.cpp (one translation unit: each costs ~30 s and >1 GB to build).
find_package(CGAL REQUIRED)
find_package(Boost REQUIRED)

file(GLOB CRP_GEO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(crp_geometry STATIC ${CRP_GEO_SOURCES})
target_include_directories(crp_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(crp_geometry PUBLIC crp_common crp_sequencing nlohmann_json::nlohmann_json
  PRIVATE CGAL::CGAL Boost::boost PkgConfig::CAIRO)
