# Header-only helpers shared by render/ and core/ (threading, timing).
add_library(kinsim_common INTERFACE)
add_library(kinsim::common ALIAS kinsim_common)
set_target_properties(kinsim_common PROPERTIES EXPORT_NAME common)
target_include_directories(kinsim_common INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/kinsim>)
target_link_libraries(kinsim_common INTERFACE TBB::tbb Eigen3::Eigen)
install(TARGETS kinsim_common EXPORT kinsimTargets)
install(DIRECTORY ./ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kinsim/common FILES_MATCHING PATTERN "*.hpp")
