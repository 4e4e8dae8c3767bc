# The kinsim command: main.cpp registers the subcommands of commands.hpp; each *_command.cpp binds
# its options with CLI11 (the only folder that includes it) and calls the harness or a library.
file(GLOB KINSIM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(kinsim ${KINSIM_APP_SOURCES})
target_compile_definitions(kinsim PRIVATE KINSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(kinsim PRIVATE kinsim_warnings kinsim::harness kinsim::dataset
  kinsim::procedural kinsim::render kinsim::core kinsim::recognition nlohmann_json::nlohmann_json embree TBB::tbb)
if(TARGET CLI11::CLI11)
  target_link_libraries(kinsim PRIVATE CLI11::CLI11)
endif()
# bench core loads the baseline modules at run time, render --layout rosbag the bag module:
# building kinsim builds them.
add_dependencies(kinsim ${KINSIM_BASELINE_MODULES} kinsim_rosbag)
install(TARGETS kinsim)
