# The Python module `kinsim` (pybind11 and numpy from Debian): the package kinsim/ (its Python
# files) with the extension kinsim/_kinsim*.so, assembled in build/python/ so that
# PYTHONPATH=build/python python3 -c "import kinsim" works from the build tree. Built only when
# pybind11 is found; docs/python.md describes the API.

# A sanitized extension cannot be loaded by an interpreter built without the sanitizer runtime.
if(KINSIM_SANITIZE)
  message(STATUS "KINSIM_SANITIZE: the Python module kinsim is not built")
  return()
endif()
# Debian's interpreter: its numpy and pytest are the ones the build installs.
if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the kinsim module is built for")
endif()
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "pybind11 not found: the Python module kinsim is not built")
  return()
endif()

set(KINSIM_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
set(KINSIM_PYTHON_EXECUTABLE ${PYTHON_EXECUTABLE} PARENT_SCOPE)
set(KINSIM_PYTHON_DIR ${KINSIM_PYTHON_DIR} PARENT_SCOPE)

# NO_EXTRAS: no link-time optimization (the libraries it links are built without it) and no
# stripping; symbols stay hidden.
pybind11_add_module(kinsim_python MODULE NO_EXTRAS
  module.cpp scene.cpp frame.cpp noise.cpp core.cpp)
set_target_properties(kinsim_python PROPERTIES OUTPUT_NAME _kinsim
  LIBRARY_OUTPUT_DIRECTORY ${KINSIM_PYTHON_DIR}/kinsim)
target_compile_definitions(kinsim_python PRIVATE KINSIM_VERSION="${PROJECT_VERSION}"
  KINSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(kinsim_python PRIVATE kinsim::render kinsim::core kinsim_warnings)
# The static libraries' symbols stay inside the extension: calls between them bind directly
# (not through the PLT), and they cannot clash with another extension's copies of yaml-cpp,
# assimp or tinygltf.
target_link_options(kinsim_python PRIVATE -Wl,--exclude-libs,ALL)

# The package's Python files, copied beside the extension (again whenever one changes).
file(GLOB KINSIM_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kinsim/*.py)
foreach(file ${KINSIM_PYTHON_FILES})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${KINSIM_PYTHON_DIR}/kinsim/${name} COPYONLY)
endforeach()

# Installed under PREFIX/lib/pythonX.Y/dist-packages, where Debian's python3 looks for
# /usr/local (other prefixes: add the folder to PYTHONPATH).
set(KINSIM_PYTHON_INSTALL_DIR
  lib/python${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR}/dist-packages CACHE STRING
  "Where ./build.sh install puts the Python package kinsim (relative to the prefix)")
install(TARGETS kinsim_python LIBRARY DESTINATION ${KINSIM_PYTHON_INSTALL_DIR}/kinsim)
install(FILES ${KINSIM_PYTHON_FILES} DESTINATION ${KINSIM_PYTHON_INSTALL_DIR}/kinsim)
