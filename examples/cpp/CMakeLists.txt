# A project of a swarmbox user: a rendezvous controller of its own, a program that runs it, a
# plugin that lets `swarmbox run` drive it, and a test that fails on any collision — what a team
# puts in its CI. It builds against the *installed*
# swarmbox:
#   cmake --install build --prefix /opt/swarmbox
#   cmake -S examples/cpp -B /tmp/rendezvous -DCMAKE_PREFIX_PATH=/opt/swarmbox
#   cmake --build /tmp/rendezvous && ctest --test-dir /tmp/rendezvous
cmake_minimum_required(VERSION 3.22)
project(rendezvous_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(swarmbox CONFIG REQUIRED)
find_package(doctest REQUIRED)

add_library(rendezvous STATIC rendezvous.cpp)
target_link_libraries(rendezvous PUBLIC swarmbox::swarmbox)
set_target_properties(rendezvous PROPERTIES POSITION_INDEPENDENT_CODE ON)

# the same controller for the swarmbox program itself: swarmbox run --plugin ./librendezvous_plugin.so ...
add_library(rendezvous_plugin MODULE plugin.cpp)
target_link_libraries(rendezvous_plugin PRIVATE rendezvous)

# the program: run the world, write what swarmbox run writes
add_executable(run_rendezvous main.cpp)
target_link_libraries(run_rendezvous PRIVATE rendezvous)

# the test: the swarm gathers, and nothing ever touches
add_executable(rendezvous_test test_rendezvous.cpp)
target_link_libraries(rendezvous_test PRIVATE rendezvous doctest::doctest)
target_compile_definitions(rendezvous_test PRIVATE RENDEZVOUS_WORLD="${CMAKE_CURRENT_SOURCE_DIR}/rendezvous.yaml")

enable_testing()
add_test(NAME rendezvous_test COMMAND rendezvous_test)
