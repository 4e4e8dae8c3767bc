# libFuzzer targets, one per reader of untrusted input (fuzz_readers.cpp, built with the tests):
# ./build.sh fuzz [SECONDS] runs each from its corpus in tests/fuzz/corpus/<reader>/. Built only
# with KINSIM_SANITIZE and clang.
foreach(reader pcd scene noise_profile dataset_spec gltf mesh model_file)
  add_executable(fuzz_${reader} fuzz_${reader}.cpp)
  target_link_libraries(fuzz_${reader} PRIVATE kinsim_fuzz_readers kinsim_warnings)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
endforeach()
