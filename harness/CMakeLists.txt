# kinsim::harness — what the kinsim command runs, as a library in rooms: benchmarks (bench/),
# golden checks (golden/, one file per case family, named as its JSON), the experiments
# (experiments/; shapes/, caran/, retrieval/ and tabletop/ hold an experiment's parts), the
# noise and motion validations (validation/), the pictures they draw (pictures/) and the runs
# of the file-in, file-out subcommands (tools/). No CLI11 here: the command line binds these
# functions' plain option structs in apps/kinsim/.
file(GLOB KINSIM_HARNESS_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/golden/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/experiments/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/experiments/shapes/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/experiments/caran/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/experiments/retrieval/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/experiments/tabletop/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/validation/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pictures/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cpp)
add_library(kinsim_harness STATIC ${KINSIM_HARNESS_SOURCES})
add_library(kinsim::harness ALIAS kinsim_harness)
target_compile_definitions(kinsim_harness PRIVATE KINSIM_VERSION="${PROJECT_VERSION}"
  KINSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(kinsim_harness PUBLIC kinsim::dataset kinsim::procedural kinsim::render
  kinsim::core kinsim::recognition
  nlohmann_json::nlohmann_json PRIVATE kinsim_warnings embree TBB::tbb)

# kinsim bench core measures against PCL 1.13 in the same process. PCL's headers reach only
# bench/pcl_baseline.cpp (as system headers, so their warnings stay out of ours); its libraries
# link into the harness alone.
find_package(PCL 1.13 REQUIRED COMPONENTS common features search kdtree io)
kinsim_pcl_sources(bench/pcl_baseline.cpp)
target_link_libraries(kinsim_harness PRIVATE ${PCL_COMMON_LIBRARIES} ${PCL_FEATURES_LIBRARIES}
  ${PCL_SEARCH_LIBRARIES} ${PCL_KDTREE_LIBRARIES} ${PCL_IO_LIBRARIES})

# The build type reaches the benchmark's machine record only (one file, so changing it rebuilds
# that file alone).
set_source_files_properties(bench/bench_machine.cpp PROPERTIES COMPILE_DEFINITIONS
  KINSIM_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
