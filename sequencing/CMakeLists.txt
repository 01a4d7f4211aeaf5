# crp_sequencing: the abstract model, its files and every solver (paper
# Sections 2, 3.2 and 5). Public header: include/crp/sequencing.hpp.
file(GLOB CRP_SEQ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(crp_sequencing STATIC ${CRP_SEQ_SOURCES})
target_include_directories(crp_sequencing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(crp_sequencing PUBLIC crp_common nlohmann_json::nlohmann_json)
