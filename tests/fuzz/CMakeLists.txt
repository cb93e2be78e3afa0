# The world loader under libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer (clang):
#   scripts/fuzz.sh   (what CI runs: a fixed time, from the seed corpus)
cmake_minimum_required(VERSION 3.22)
project(swarmbox_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/world_sources.cmake)

set(sanitizers -fsanitize=fuzzer,address,undefined,float-cast-overflow -fno-sanitize-recover=all)
add_executable(fuzz_world fuzz_world.cpp ${SWARMBOX_WORLD_SOURCES})
target_include_directories(fuzz_world PRIVATE ${swarmbox_root}/include ${swarmbox_root}/src)
target_link_libraries(fuzz_world PRIVATE yaml-cpp nlohmann_json::nlohmann_json Eigen3::Eigen)
target_compile_options(fuzz_world PRIVATE -O1 -g ${sanitizers})
target_link_options(fuzz_world PRIVATE ${sanitizers})
