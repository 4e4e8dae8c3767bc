# One GoogleTest executable per folder; ctest discovers every test case.
find_package(GTest REQUIRED)
include(GoogleTest)

set(KINSIM_TEST_DATA_DIR ${PROJECT_SOURCE_DIR}/tests/data)

function(kinsim_test_folder name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_compile_definitions(${name} PRIVATE
    KINSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    KINSIM_TEST_DATA_DIR="${KINSIM_TEST_DATA_DIR}"
    KINSIM_BINARY="$<TARGET_FILE:kinsim>")
  target_link_libraries(${name} PRIVATE kinsim_warnings GTest::gtest_main ${ARGN})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

# mesh and io tests link only their own stage, so each stage builds and tests alone.
kinsim_test_folder(kinsim_mesh_tests mesh kinsim_render_mesh)
kinsim_test_folder(kinsim_io_tests io kinsim_render_io kinsim_render_mesh kinsim::procedural)
kinsim_test_folder(kinsim_render_tests render kinsim::render embree nlohmann_json::nlohmann_json)
if(TARGET kinsim_render_tests)
  add_dependencies(kinsim_render_tests kinsim_rosbag)  # the rosbag layout loads it
endif()
kinsim_test_folder(kinsim_procedural_tests procedural kinsim::procedural)
kinsim_test_folder(kinsim_harness_tests harness kinsim::render nlohmann_json::nlohmann_json)
kinsim_test_folder(kinsim_core_tests core kinsim::core nlohmann_json::nlohmann_json)
if(TARGET kinsim_core_tests)
  add_dependencies(kinsim_core_tests kinsim)
endif()
if(TARGET kinsim_harness_tests)
  add_dependencies(kinsim_harness_tests kinsim)
  # The golden comparison rules, the shape classes' per-point ground truth and the training
  # instances' seed selection are tested in-process, from the harness library.
  target_link_libraries(kinsim_harness_tests PRIVATE kinsim::harness)
endif()
kinsim_test_folder(kinsim_recognition_tests recognition kinsim::recognition
  nlohmann_json::nlohmann_json)
# The readers of untrusted input as the fuzz targets call them (tests/fuzz/), and the test that
# reads every input of the fuzz corpora again.
add_library(kinsim_fuzz_readers STATIC fuzz/fuzz_readers.cpp)
target_link_libraries(kinsim_fuzz_readers PUBLIC kinsim::core kinsim::render kinsim::dataset
  kinsim::recognition nlohmann_json::nlohmann_json PRIVATE kinsim_warnings)
kinsim_test_folder(kinsim_fuzz_corpus_tests fuzz kinsim_fuzz_readers)
# The fast golden cases (< 30 s); `kinsim golden check` without --fast runs the full set.
add_test(NAME golden_check_fast
  COMMAND $<TARGET_FILE:kinsim> golden check --fast --golden-dir ${PROJECT_SOURCE_DIR}/golden)
set_tests_properties(golden_check_fast PROPERTIES TIMEOUT 120 LABELS golden)
# Segmentation and recognition are tested on frames the renderer makes.
if(TARGET kinsim_recognition_tests)
  target_link_libraries(kinsim_recognition_tests PRIVATE kinsim::render)
endif()
kinsim_test_folder(kinsim_noise_tests noise kinsim::render)
if(TARGET kinsim_noise_tests)
  add_dependencies(kinsim_noise_tests kinsim)
endif()
kinsim_test_folder(kinsim_dataset_tests dataset kinsim::dataset nlohmann_json::nlohmann_json)
if(TARGET kinsim_dataset_tests)
  add_dependencies(kinsim_dataset_tests kinsim)
endif()
# A real one-node Slurm cluster runs the job array of docs/datasets.md (needs root, slurm-wlm and munge;
# select with `ctest -L slurm`, leave out with `-LE slurm`).
add_test(NAME dataset_slurm_array
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dataset/slurm_array_test.sh $<TARGET_FILE:kinsim>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(dataset_slurm_array PROPERTIES LABELS "slurm;integration" TIMEOUT 400
  RUN_SERIAL TRUE)
add_subdirectory(reference)

# The installed CMake package, used by a separate project (examples/).
add_test(NAME installed_package_builds_examples
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/check_installed_package.sh ${PROJECT_BINARY_DIR}
          ${PROJECT_SOURCE_DIR})
set_tests_properties(installed_package_builds_examples PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)

# The Python module (python/): one pytest run per file of tests/python, with the module from
# build/python and the kinsim command whose output its frames are compared with.
if(TARGET kinsim_python)
  file(GLOB KINSIM_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test_file ${KINSIM_PYTHON_TESTS})
    get_filename_component(name ${test_file} NAME_WE)
    add_test(NAME python_${name}
      COMMAND ${KINSIM_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python_${name} PROPERTIES TIMEOUT 120 LABELS python ENVIRONMENT
      "PYTHONPATH=${KINSIM_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;KINSIM_BINARY=$<TARGET_FILE:kinsim>;KINSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
