# The kinsim command: one file per subcommand.
file(GLOB KINSIM_HARNESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(kinsim ${KINSIM_HARNESS_SOURCES})
target_compile_definitions(kinsim PRIVATE KINSIM_VERSION="${PROJECT_VERSION}"
  KINSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(kinsim PRIVATE kinsim_warnings kinsim::render kinsim::core
  nlohmann_json::nlohmann_json embree TBB::tbb)
if(TARGET CLI11::CLI11)
  target_link_libraries(kinsim PRIVATE CLI11::CLI11)
endif()
install(TARGETS kinsim)
