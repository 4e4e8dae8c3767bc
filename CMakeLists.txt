cmake_minimum_required(VERSION 3.22)
project(kinsim VERSION 0.1.0 DESCRIPTION "Virtual Kinect and point-cloud perception benchmark"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(KINSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
# ASan + UBSan over everything (./build.sh sanitize); with clang also the libFuzzer targets of
# tests/fuzz (./build.sh fuzz). Both share one build folder.
option(KINSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(KINSIM_SANITIZE)
  set(KINSIM_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined
      -fno-omit-frame-pointer)
  add_compile_options(${KINSIM_SANITIZERS})
  add_link_options(${KINSIM_SANITIZERS})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # Coverage for the fuzzers; the sanitizer runtime stubs it in the other executables.
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
endif()
# The portable baseline is x86-64-v2; -DKINSIM_MARCH=native trades portability for speed.
set(KINSIM_MARCH "" CACHE STRING "Value for -march (empty: compiler default)")

include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(embree 3.13 REQUIRED)
find_package(assimp REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 QUIET)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)

# Warnings are errors only for our own code, never for consumers of the installed package.
add_library(kinsim_warnings INTERFACE)
target_compile_options(kinsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
if(KINSIM_MARCH)
  target_compile_options(kinsim_warnings INTERFACE -march=${KINSIM_MARCH})
endif()

include(cmake/KinsimPcl.cmake)
include(cmake/KinsimRosbag.cmake)

# Shared modules that the kinsim command loads with dlopen only when it needs them (the PCL and
# Open3D baselines, the ROS bag recorder): written beside the kinsim executable, installed in
# lib/kinsim/.
set(KINSIM_MODULE_DIR ${PROJECT_BINARY_DIR}/apps/kinsim)
set(KINSIM_MODULE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/kinsim)

add_subdirectory(common)
add_subdirectory(render)
add_subdirectory(procedural)
add_subdirectory(dataset)
add_subdirectory(core)
add_subdirectory(recognition)
add_subdirectory(harness)
add_subdirectory(apps)
add_subdirectory(python)

if(KINSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(KINSIM_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_subdirectory(tests/fuzz)
  endif()
endif()

# ---- Installed CMake package: find_package(kinsim) -> kinsim::common, render, procedural,
# dataset, core, recognition
include(CMakePackageConfigHelpers)
set(KINSIM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/kinsim)
install(EXPORT kinsimTargets NAMESPACE kinsim:: DESTINATION ${KINSIM_CMAKE_DIR})
configure_package_config_file(cmake/kinsimConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/kinsimConfig.cmake INSTALL_DESTINATION ${KINSIM_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/kinsimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/kinsimConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/kinsimConfigVersion.cmake DESTINATION ${KINSIM_CMAKE_DIR})
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/kinsim/scenes)
install(DIRECTORY meshes/assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/kinsim/meshes/assets)
