# The kinsim command: one file per subcommand.
file(GLOB KINSIM_HARNESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(kinsim ${KINSIM_HARNESS_SOURCES})
target_compile_definitions(kinsim PRIVATE KINSIM_VERSION="${PROJECT_VERSION}"
  KINSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(kinsim PRIVATE kinsim_warnings kinsim::render kinsim::core kinsim::recognition
  nlohmann_json::nlohmann_json embree TBB::tbb)
if(TARGET CLI11::CLI11)
  target_link_libraries(kinsim PRIVATE CLI11::CLI11)
endif()
install(TARGETS kinsim)

# kinsim bench core measures against PCL 1.13 in the same process. PCL's headers reach only
# pcl_baseline.cpp (as system headers, so their warnings stay out of ours); its libraries link
# into this executable alone.
find_package(PCL 1.13 REQUIRED COMPONENTS common features search kdtree io)
# (-isystem /usr/include would break the standard library's #include_next, so it is skipped.)
set(KINSIM_PCL_FLAGS ${PCL_DEFINITIONS})
foreach(dir ${PCL_INCLUDE_DIRS})
  if(NOT dir STREQUAL "/usr/include")
    list(APPEND KINSIM_PCL_FLAGS "-isystem${dir}")
  endif()
endforeach()
set_source_files_properties(pcl_baseline.cpp PROPERTIES COMPILE_OPTIONS "${KINSIM_PCL_FLAGS}")
target_link_libraries(kinsim PRIVATE ${PCL_COMMON_LIBRARIES} ${PCL_FEATURES_LIBRARIES}
  ${PCL_SEARCH_LIBRARIES} ${PCL_KDTREE_LIBRARIES} ${PCL_IO_LIBRARIES})

# The build type reaches the benchmark's machine record only (one file, so changing it rebuilds
# that file alone).
set_source_files_properties(bench_machine.cpp PROPERTIES COMPILE_DEFINITIONS
  KINSIM_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
