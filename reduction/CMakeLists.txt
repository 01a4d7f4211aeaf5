# crp_reduction: MPSAT -> gadget CRP instances (paper Section 4.2-4.4,
# Lemma 1, Theorem 1, Corollary 1), forward/backward certificates, SVG.
file(GLOB CRP_RED_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(CRP_RED_SOURCES)
  add_library(crp_reduction STATIC ${CRP_RED_SOURCES})
  target_include_directories(crp_reduction PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(crp_reduction PUBLIC crp_common crp_sequencing crp_mpsat PRIVATE PkgConfig::CAIRO)
else()
  add_library(crp_reduction INTERFACE)
endif()
