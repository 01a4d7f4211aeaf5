# crp_reduction: MPSAT -> gadget CRP instances (paper Section 4.2-4.4,
# Lemma 1, Theorem 1, Corollary 1), forward/backward certificates, drawing.
# Data only: it links the data layer, never a solver or the geometry.
add_library(crp_reduction STATIC
  src/layout.hpp
  src/reduce.cpp
  src/render.cpp
  src/scene.cpp)
target_include_directories(crp_reduction PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(crp_reduction PUBLIC crp_model crp_mpsat PRIVATE PkgConfig::CAIRO)
