# kinsim::render — scene model, meshes and primitives, sensor, Embree casting, noise, writers.
# The stages compile as four object libraries (mesh with sensor and frame; io; scene; cast with
# noise and sequence), so mesh and io build and test alone; together they form the one installed
# static library.
# TinyGLTF precedes assimp: assimp's draco carries its own tinygltf, and the first one in the
# link line is the one every caller gets.
set(KINSIM_RENDER_DEPS embree TinyGLTF::TinyGLTF assimp::assimp yaml-cpp
    nlohmann_json::nlohmann_json PNG::PNG JPEG::JPEG OpenEXR::OpenEXR TBB::tbb)
set(KINSIM_RENDER_PARTS)

function(kinsim_render_part name)
  set(patterns)
  foreach(p ${ARGN})
    list(APPEND patterns ${CMAKE_CURRENT_SOURCE_DIR}/${p})
  endforeach()
  file(GLOB sources CONFIGURE_DEPENDS ${patterns})
  if(NOT sources)
    return()
  endif()
  add_library(kinsim_render_${name} OBJECT ${sources})
  target_compile_definitions(kinsim_render_${name} PRIVATE KINSIM_VERSION="${PROJECT_VERSION}")
  target_link_libraries(kinsim_render_${name}
    PUBLIC kinsim::common Eigen3::Eigen ${KINSIM_RENDER_DEPS} PRIVATE kinsim_warnings)
  set(KINSIM_RENDER_PARTS ${KINSIM_RENDER_PARTS} kinsim_render_${name} PARENT_SCOPE)
endfunction()

kinsim_render_part(mesh mesh/*.cpp sensor/*.cpp frame/*.cpp)
kinsim_render_part(io io/*.cpp)
kinsim_render_part(scene scene/*.cpp)
# The default scene is compiled in (see render/scene/default_scene.hpp).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/default.yaml)
file(READ ${PROJECT_SOURCE_DIR}/scenes/default.yaml KINSIM_DEFAULT_SCENE)
configure_file(scene/default_scene.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_scene.cpp @ONLY)
target_sources(kinsim_render_scene PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/default_scene.cpp)
kinsim_render_part(cast cast/*.cpp noise/*.cpp noise/structured_light/*.cpp sequence/*.cpp)
# The caster's per-packet loops select between computed values; without FP traps to honour the
# compiler vectorizes them. Results are unchanged: no operation is reordered or contracted.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(cast/caster.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
  # The noise stages' row loops run as AVX-512 / AVX2 / baseline clones (common/simd.hpp): no
  # contraction, so every clone gives the same bits; no errno from sqrt, so it vectorizes.
  # Only in files of row loops: with -fno-trapping-math GCC stops inlining Eigen's packet
  # functions, which the Gaussian draws (counter_rng.hpp) need.
  set_source_files_properties(noise/pixel_stages.cpp noise/lateral_resample_row.cpp
    noise/counter_rng.cpp noise/window_links.cpp
    noise/structured_light/block_matcher.cpp noise/structured_light/projector_irradiance.cpp
    PROPERTIES COMPILE_OPTIONS
    "-fno-trapping-math;-fno-math-errno;-ffp-contract=off")
endif()

# The ROS bag recorder (sequence/rosbag/) is a shared module that sequence/bag_module.cpp loads
# with dlopen for the rosbag layout only: nothing that links kinsim::render loads ROS's libraries
# (librospack brings the Python runtime) at start-up, and ROS's headers reach only these sources.
# It uses render's headers, not its code, so it links no kinsim library.
file(GLOB KINSIM_ROSBAG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sequence/rosbag/*.cpp)
add_library(kinsim_rosbag MODULE ${KINSIM_ROSBAG_SOURCES})
target_include_directories(kinsim_rosbag PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(kinsim_rosbag PRIVATE kinsim_ros Eigen3::Eigen kinsim_warnings)
set_target_properties(kinsim_rosbag PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${KINSIM_MODULE_DIR})
install(TARGETS kinsim_rosbag LIBRARY DESTINATION ${KINSIM_MODULE_INSTALL_DIR})
# Where bag_module.cpp looks for it: the prefix's lib/kinsim relative to the executable, the
# install folder and the build folder.
foreach(definition "KINSIM_MODULE_INSTALL_DIR=\"${KINSIM_MODULE_INSTALL_DIR}\""
    "KINSIM_MODULE_INSTALL_PATH=\"${CMAKE_INSTALL_FULL_LIBDIR}/kinsim\""
    "KINSIM_MODULE_BUILD_PATH=\"${KINSIM_MODULE_DIR}\"")
  set_property(SOURCE sequence/bag_module.cpp APPEND PROPERTY COMPILE_DEFINITIONS ${definition})
endforeach()

set(objects)
foreach(part ${KINSIM_RENDER_PARTS})
  list(APPEND objects $<TARGET_OBJECTS:${part}>)
endforeach()
add_library(kinsim_render STATIC ${objects})
add_library(kinsim::render ALIAS kinsim_render)
set_target_properties(kinsim_render PROPERTIES EXPORT_NAME render OUTPUT_NAME kinsim_render
  LINKER_LANGUAGE CXX)
target_link_libraries(kinsim_render PUBLIC kinsim::common Eigen3::Eigen
  PRIVATE ${KINSIM_RENDER_DEPS} ${CMAKE_DL_LIBS})
install(TARGETS kinsim_render EXPORT kinsimTargets)
# import_detail.hpp and gltf_accessor.hpp are the mesh importers' private helpers, yaml_reader.hpp
# the YAML loaders'.
install(DIRECTORY ./ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kinsim/render FILES_MATCHING PATTERN "*.hpp"
  PATTERN "import_detail.hpp" EXCLUDE PATTERN "gltf_accessor.hpp" EXCLUDE
  PATTERN "yaml_reader.hpp" EXCLUDE)
