# Two libFuzzer targets under AddressSanitizer and UndefinedBehaviorSanitizer (clang):
#   fuzz_world     the world loader and --set parser
#   fuzz_readback  what swarmbox reads back: compare's run folders, merge's shards, --resume's journals
#   scripts/fuzz.sh   (what CI runs: a fixed time each, from the seed corpora)
cmake_minimum_required(VERSION 3.22)
project(swarmbox_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)  # run folders may hold trajectory.h5
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/world_sources.cmake)

set(sanitizers -fsanitize=fuzzer,address,undefined,float-cast-overflow -fno-sanitize-recover=all)
# the sources compiled once for both targets (fuzzer-no-link: instrumented, libFuzzer's main left out)
add_library(fuzz_sources OBJECT ${SWARMBOX_WORLD_SOURCES} ${SWARMBOX_READBACK_SOURCES})
target_include_directories(fuzz_sources PUBLIC ${swarmbox_root}/include ${swarmbox_root}/src)
target_link_libraries(fuzz_sources PUBLIC yaml-cpp nlohmann_json::nlohmann_json Eigen3::Eigen PkgConfig::HDF5)
target_compile_options(fuzz_sources PUBLIC -O1 -g
                       -fsanitize=fuzzer-no-link,address,undefined,float-cast-overflow -fno-sanitize-recover=all)

foreach(target fuzz_world fuzz_readback)
  add_executable(${target} ${target}.cpp)  # linking the object library adds its objects
  target_link_libraries(${target} PRIVATE fuzz_sources)
  target_compile_options(${target} PRIVATE ${sanitizers})
  target_link_options(${target} PRIVATE ${sanitizers})
endforeach()
