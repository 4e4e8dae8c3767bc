# PCL- and OSMesa-backed reference checks (their own executables).

# Our PCD writer against PCL itself; PCL's headers stay in this one translation unit.
find_package(PCL 1.13 REQUIRED COMPONENTS common io)
add_executable(kinsim_pcd_reference_tests pcd_pcl_test.cpp)
target_include_directories(kinsim_pcd_reference_tests SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(kinsim_pcd_reference_tests PRIVATE ${PCL_DEFINITIONS}
  KINSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" KINSIM_TEST_DATA_DIR="${KINSIM_TEST_DATA_DIR}")
target_link_libraries(kinsim_pcd_reference_tests PRIVATE kinsim_render_io kinsim_render_mesh
  ${PCL_LIBRARIES} GTest::gtest_main kinsim_warnings)
gtest_discover_tests(kinsim_pcd_reference_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The Embree caster against OpenGL rasterization (OSMesa, software); libOSMesa carries the GL
# entry points itself.
if(TARGET PkgConfig::OSMESA)
  add_executable(kinsim_osmesa_reference_tests osmesa_depth_test.cpp osmesa_rasterizer.cpp)
  target_compile_definitions(kinsim_osmesa_reference_tests PRIVATE
    KINSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(kinsim_osmesa_reference_tests PRIVATE kinsim::render PkgConfig::OSMESA
    GTest::gtest_main kinsim_warnings)
  gtest_discover_tests(kinsim_osmesa_reference_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()

# Exact normals against PCL NormalEstimation; kinsim::core itself never sees PCL.
find_package(PCL 1.13 REQUIRED COMPONENTS common io features search kdtree)
add_executable(kinsim_normals_reference_tests normals_pcl_test.cpp)
target_include_directories(kinsim_normals_reference_tests SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(kinsim_normals_reference_tests PRIVATE ${PCL_DEFINITIONS}
  KINSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" KINSIM_TEST_DATA_DIR="${KINSIM_TEST_DATA_DIR}")
target_link_libraries(kinsim_normals_reference_tests PRIVATE kinsim::core kinsim::render
  ${PCL_COMMON_LIBRARIES} ${PCL_FEATURES_LIBRARIES} ${PCL_SEARCH_LIBRARIES}
  ${PCL_KDTREE_LIBRARIES} ${PCL_IO_LIBRARIES} GTest::gtest_main kinsim_warnings)
gtest_discover_tests(kinsim_normals_reference_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# PFH and FPFH against PCL's PFHEstimation and FPFHEstimation; kinsim::core never sees PCL.
add_executable(kinsim_descriptors_reference_tests descriptors_pcl_test.cpp)
target_include_directories(kinsim_descriptors_reference_tests SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(kinsim_descriptors_reference_tests PRIVATE ${PCL_DEFINITIONS}
  KINSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" KINSIM_TEST_DATA_DIR="${KINSIM_TEST_DATA_DIR}")
target_link_libraries(kinsim_descriptors_reference_tests PRIVATE kinsim::core
  ${PCL_COMMON_LIBRARIES} ${PCL_FEATURES_LIBRARIES} ${PCL_SEARCH_LIBRARIES}
  ${PCL_KDTREE_LIBRARIES} ${PCL_IO_LIBRARIES} GTest::gtest_main kinsim_warnings)
gtest_discover_tests(kinsim_descriptors_reference_tests WORKING_DIRECTORY
  ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# VFH and CVFH against PCL's VFHEstimation and CVFHEstimation (PCL's VoxelGrid prepares the milk
# carton as PCL's own CVFH test does); the rendered clusters come from the kinsim binary.
find_package(PCL 1.13 REQUIRED COMPONENTS common io features search kdtree filters)
add_executable(kinsim_global_descriptors_reference_tests global_descriptors_pcl_test.cpp)
target_include_directories(kinsim_global_descriptors_reference_tests SYSTEM PRIVATE
  ${PCL_INCLUDE_DIRS})
target_compile_definitions(kinsim_global_descriptors_reference_tests PRIVATE ${PCL_DEFINITIONS}
  KINSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" KINSIM_TEST_DATA_DIR="${KINSIM_TEST_DATA_DIR}"
  KINSIM_BINARY="$<TARGET_FILE:kinsim>")
target_link_libraries(kinsim_global_descriptors_reference_tests PRIVATE kinsim::core
  ${PCL_COMMON_LIBRARIES} ${PCL_FEATURES_LIBRARIES} ${PCL_SEARCH_LIBRARIES}
  ${PCL_KDTREE_LIBRARIES} ${PCL_FILTERS_LIBRARIES} ${PCL_IO_LIBRARIES} GTest::gtest_main
  kinsim_warnings)
add_dependencies(kinsim_global_descriptors_reference_tests kinsim)
gtest_discover_tests(kinsim_global_descriptors_reference_tests WORKING_DIRECTORY
  ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
