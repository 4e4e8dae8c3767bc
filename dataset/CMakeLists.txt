# kinsim::dataset — dataset generation: spec, plan, per-instance stages, manifest and merge.
# Above render and procedural.
file(GLOB KINSIM_DATASET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kinsim_dataset STATIC ${KINSIM_DATASET_SOURCES})
add_library(kinsim::dataset ALIAS kinsim_dataset)
set_target_properties(kinsim_dataset PROPERTIES EXPORT_NAME dataset OUTPUT_NAME kinsim_dataset)
target_compile_definitions(kinsim_dataset PRIVATE KINSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(kinsim_dataset PUBLIC kinsim::procedural kinsim::render kinsim::common
  Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:kinsim_warnings> embree yaml-cpp TBB::tbb)
install(TARGETS kinsim_dataset EXPORT kinsimTargets)
install(DIRECTORY ./ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kinsim/dataset
  FILES_MATCHING PATTERN "*.hpp")
