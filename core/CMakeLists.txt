# kinsim::core — the perception core (organized normals, descriptors, motion). It never
# includes render/ headers: it works on any organized cloud.
file(GLOB_RECURSE KINSIM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kinsim_core STATIC ${KINSIM_CORE_SOURCES})
add_library(kinsim::core ALIAS kinsim_core)
set_target_properties(kinsim_core PROPERTIES EXPORT_NAME core OUTPUT_NAME kinsim_core
  LINKER_LANGUAGE CXX)
# FLANN (header-only here) gives the PCL-compatible CVFH the neighbour order of PCL's kd-tree;
# its headers pull in LZ4 for index serialization.
find_path(KINSIM_FLANN_INCLUDE_DIR flann/algorithms/kdtree_single_index.h REQUIRED)
find_library(KINSIM_LZ4_LIBRARY lz4 REQUIRED)
target_include_directories(kinsim_core SYSTEM PRIVATE ${KINSIM_FLANN_INCLUDE_DIR})
target_link_libraries(kinsim_core PUBLIC kinsim::common Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:kinsim_warnings> TBB::tbb ${KINSIM_LZ4_LIBRARY})
# Same bits from every SIMD clone (common/simd.hpp) and from PCL's baseline build: no fused
# multiply-adds the source does not write.
target_compile_options(kinsim_core PRIVATE -ffp-contract=off)
# The pair kernel vectorizes only when the compiler may evaluate every lane's square roots,
# divisions and selects unconditionally; neither option changes a result.
set_source_files_properties(features/pair_bins.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
# The batch eigen solver's loop vectorizes only when GCC may also compute the square roots and
# quotients of the branch not taken (no FP traps: values and rounding are unchanged).
set_source_files_properties(normals/smallest_eigenpairs.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
# The batched eigen solve's and the run windows' square roots vectorize only without errno
# (never read here).
set_source_files_properties(normals/lane_planes.cpp normals/run_moments.cpp
  PROPERTIES COMPILE_OPTIONS -fno-math-errno)
install(TARGETS kinsim_core EXPORT kinsimTargets)
install(DIRECTORY ./ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kinsim/core FILES_MATCHING PATTERN "*.hpp")
