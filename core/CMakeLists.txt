# kinsim::core — the perception core (organized normals, descriptors, motion). It never
# includes render/ headers: it works on any organized cloud.
file(GLOB_RECURSE KINSIM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kinsim_core STATIC ${KINSIM_CORE_SOURCES})
add_library(kinsim::core ALIAS kinsim_core)
set_target_properties(kinsim_core PROPERTIES EXPORT_NAME core OUTPUT_NAME kinsim_core
  LINKER_LANGUAGE CXX)
target_link_libraries(kinsim_core PUBLIC kinsim::common Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:kinsim_warnings> TBB::tbb)
# Same bits from every SIMD clone (common/simd.hpp) and from PCL's baseline build: no fused
# multiply-adds the source does not write.
target_compile_options(kinsim_core PRIVATE -ffp-contract=off)
# The pair kernel vectorizes only when the compiler may evaluate every lane's square roots,
# divisions and selects unconditionally; neither option changes a result.
set_source_files_properties(features/pair_bins.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
install(TARGETS kinsim_core EXPORT kinsimTargets)
install(DIRECTORY ./ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kinsim/core FILES_MATCHING PATTERN "*.hpp")
