# The data layer (docs/architecture.md), below every algorithm:
#  crp_model - the abstract CRP model (paper Section 2), crp-abstract and
#              crp-plan files, removed sets, the random generator, PDDL export
#  crp_mpsat - monotone planar 3-SAT formulas (paper Section 4.1): files,
#              validation, embedding, generators, enumerator, rendering
# Shipped instance files live in instances/data with instances/manifest.json.
add_library(crp_model STATIC
  model/src/abstract_io.cpp
  model/src/model.cpp
  model/src/pddl.cpp
  model/src/random.cpp)
target_include_directories(crp_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/model/include)
target_link_libraries(crp_model PUBLIC crp_common nlohmann_json::nlohmann_json)

add_library(crp_mpsat STATIC
  mpsat/src/common.cpp
  mpsat/src/embed.cpp
  mpsat/src/enumerate.cpp
  mpsat/src/generate.cpp
  mpsat/src/io.cpp
  mpsat/src/render.cpp)
target_include_directories(crp_mpsat PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/mpsat/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/mpsat/src)
target_link_libraries(crp_mpsat PUBLIC crp_common PRIVATE PkgConfig::CAIRO)
