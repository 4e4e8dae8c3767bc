# kinsim::procedural — seeded parametric generators (furniture, household objects, shape
# classes) that build render/mesh models. Above render, below dataset.
file(GLOB KINSIM_PROCEDURAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kinsim_procedural STATIC ${KINSIM_PROCEDURAL_SOURCES})
add_library(kinsim::procedural ALIAS kinsim_procedural)
set_target_properties(kinsim_procedural PROPERTIES EXPORT_NAME procedural
  OUTPUT_NAME kinsim_procedural)
target_link_libraries(kinsim_procedural PUBLIC kinsim::render kinsim::common Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:kinsim_warnings>)
install(TARGETS kinsim_procedural EXPORT kinsimTargets)
install(DIRECTORY ./ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kinsim/procedural
  FILES_MATCHING PATTERN "*.hpp")
