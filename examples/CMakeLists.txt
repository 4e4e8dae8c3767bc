# Small programs that each show one thing, built against the installed kinsim package:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<kinsim install prefix>
cmake_minimum_required(VERSION 3.22)
project(kinsim_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(kinsim REQUIRED)

add_executable(render_one_frame render_one_frame.cpp)
target_link_libraries(render_one_frame PRIVATE kinsim::render)

add_executable(one_generated_model one_generated_model.cpp)
target_link_libraries(one_generated_model PRIVATE kinsim::dataset kinsim::procedural)
