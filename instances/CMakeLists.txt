# crp_mpsat: monotone planar 3-SAT formulas (paper Section 4.1): files,
# validation, embedding, generators, enumerator and Cairo rendering.
# Shipped instance files live in instances/data with instances/manifest.json.
file(GLOB CRP_MPSAT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(crp_mpsat STATIC ${CRP_MPSAT_SOURCES})
target_include_directories(crp_mpsat PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(crp_mpsat PUBLIC crp_common PRIVATE PkgConfig::CAIRO)
