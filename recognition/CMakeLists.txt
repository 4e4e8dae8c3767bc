# kinsim::recognition — segmentation and the recognizers built on the core's descriptors
# (VFH/CVFH global, PFH/FPFH per point), with libsvm, FLANN and PCL underneath. Like the core it
# works on any organized cloud and keeps PCL types out of its public headers.
file(GLOB_RECURSE KINSIM_RECOGNITION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kinsim_recognition STATIC ${KINSIM_RECOGNITION_SOURCES})
add_library(kinsim::recognition ALIAS kinsim_recognition)
set_target_properties(kinsim_recognition PROPERTIES EXPORT_NAME recognition
  OUTPUT_NAME kinsim_recognition LINKER_LANGUAGE CXX)
# Debian's libsvm ships no CMake or pkg-config file.
find_path(KINSIM_LIBSVM_INCLUDE_DIR libsvm/svm.h REQUIRED)
find_library(KINSIM_LIBSVM_LIBRARY svm REQUIRED)
target_include_directories(kinsim_recognition SYSTEM PRIVATE ${KINSIM_LIBSVM_INCLUDE_DIR})
# FLANN's kd-tree (header-only, found by core/) indexes VFH signatures for chi-square search.
target_include_directories(kinsim_recognition SYSTEM PRIVATE ${KINSIM_FLANN_INCLUDE_DIR})
target_link_libraries(kinsim_recognition PUBLIC kinsim::core kinsim::common Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:kinsim_warnings> TBB::tbb ${KINSIM_LIBSVM_LIBRARY} ${KINSIM_LZ4_LIBRARY})
# PCL's plane RANSAC and Euclidean clustering reach segmentation/segmentation.cpp alone, as system
# headers. PCL_NO_PRECOMPILE instantiates the few templates it uses from PCL's own sources there,
# so that no executable linking the library loads libpcl_segmentation and the libraries it
# brings (features, filters, ml, octree): about 60 ms of dynamic linking at every process start.
find_package(PCL 1.13 REQUIRED COMPONENTS common sample_consensus search kdtree)
kinsim_pcl_sources(segmentation/segmentation.cpp)
set_property(SOURCE segmentation/segmentation.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  PCL_NO_PRECOMPILE)
# Eigen's false maybe-uninitialized warning inside PCL's covariance template, compiled here.
set_property(SOURCE segmentation/segmentation.cpp APPEND PROPERTY COMPILE_OPTIONS
  -Wno-maybe-uninitialized)
target_link_libraries(kinsim_recognition PRIVATE ${PCL_COMMON_LIBRARIES})
# The CVFH recognizer's exact kd-tree: FLANN, header-only, as the core finds it (with LZ4 for
# FLANN's index serialization).
target_include_directories(kinsim_recognition SYSTEM PRIVATE ${KINSIM_FLANN_INCLUDE_DIR})
target_link_libraries(kinsim_recognition PRIVATE ${KINSIM_LZ4_LIBRARY})
install(TARGETS kinsim_recognition EXPORT kinsimTargets)
install(DIRECTORY ./ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kinsim/recognition
  FILES_MATCHING PATTERN "*.hpp")
# The dense SVM kernel is cloned for AVX-512 / AVX2 / baseline: no fused multiply-adds, so
# every clone gives the same bits (as in core/).
set_source_files_properties(svm/dense_rbf_machines.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
