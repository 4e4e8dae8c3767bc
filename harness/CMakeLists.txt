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

# kinsim bench core measures against PCL 1.13 and Open3D 0.16 in the same process. Each baseline
# is one translation unit built into its own shared module, which the harness loads with dlopen
# (bench/baseline_module.cpp) when the benchmark runs: the kinsim executable links neither
# library, so no other command loads PCL, VTK or Open3D at start-up. The modules are written
# beside the kinsim executable and installed in lib/kinsim/.
list(REMOVE_ITEM KINSIM_HARNESS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bench/pcl_baseline.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bench/open3d_baseline.cpp)
target_compile_definitions(kinsim_harness PRIVATE
  KINSIM_MODULE_INSTALL_DIR="${KINSIM_MODULE_INSTALL_DIR}")
target_link_libraries(kinsim_harness PRIVATE ${CMAKE_DL_LIBS})
set(KINSIM_BASELINE_MODULES)

# PCL's headers reach bench/pcl_baseline.cpp only, as system headers, so their warnings stay out
# of ours.
find_package(PCL 1.13 REQUIRED COMPONENTS common features search kdtree io)
add_library(kinsim_pcl_baseline MODULE bench/pcl_baseline.cpp)
kinsim_pcl_sources(bench/pcl_baseline.cpp)
target_link_libraries(kinsim_pcl_baseline PRIVATE kinsim_warnings kinsim::common
  ${PCL_COMMON_LIBRARIES} ${PCL_FEATURES_LIBRARIES} ${PCL_SEARCH_LIBRARIES}
  ${PCL_KDTREE_LIBRARIES} ${PCL_IO_LIBRARIES})
list(APPEND KINSIM_BASELINE_MODULES kinsim_pcl_baseline)

# Open3D is optional: without it the benchmark says that its rows were not built.
find_package(Open3D QUIET)  # its version file accepts only an exact request
find_package(OpenMP QUIET COMPONENTS CXX)
if(Open3D_FOUND AND Open3D_VERSION VERSION_GREATER_EQUAL 0.16 AND OpenMP_CXX_FOUND)
  message(STATUS "Open3D ${Open3D_VERSION}: kinsim bench core compares with it")
  add_library(kinsim_open3d_baseline MODULE bench/open3d_baseline.cpp)
  # Open3D's include folder as a system one, so its warnings stay out of ours.
  get_target_property(KINSIM_OPEN3D_INCLUDES Open3D::Open3D INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(kinsim_open3d_baseline SYSTEM PRIVATE ${KINSIM_OPEN3D_INCLUDES})
  target_link_libraries(kinsim_open3d_baseline PRIVATE kinsim_warnings kinsim::common
    Open3D::Open3D OpenMP::OpenMP_CXX)
  list(APPEND KINSIM_BASELINE_MODULES kinsim_open3d_baseline)
  target_compile_definitions(kinsim_harness PRIVATE KINSIM_OPEN3D_BASELINE=1)
else()
  message(STATUS "Open3D 0.16 not found: kinsim bench core runs without its Open3D rows")
  target_compile_definitions(kinsim_harness PRIVATE KINSIM_OPEN3D_BASELINE=0)
endif()
set_target_properties(${KINSIM_BASELINE_MODULES} PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${KINSIM_MODULE_DIR})
install(TARGETS ${KINSIM_BASELINE_MODULES} LIBRARY DESTINATION ${KINSIM_MODULE_INSTALL_DIR})
set(KINSIM_BASELINE_MODULES ${KINSIM_BASELINE_MODULES} PARENT_SCOPE)

# The build type reaches the benchmark's machine record only (one file, so changing it rebuilds
# that file alone).
set_source_files_properties(bench/bench_machine.cpp PROPERTIES COMPILE_DEFINITIONS
  KINSIM_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
