find_package(doctest REQUIRED)
include(doctest)

add_executable(swarmbox_tests
  main.cpp
  test_potential.cpp
  test_dynamics.cpp
  test_pending_headings.cpp
  test_world_loader.cpp
  test_number_expressions.cpp
  test_lab_figures.cpp
  test_figure_print.cpp
  test_backends.cpp
  test_navigation_outcomes.cpp
  test_collision.cpp
  test_cli.cpp
  test_worlds.cpp
  test_interrupt.cpp
  test_render.cpp
  test_pictures.cpp
  test_svg.cpp
  test_consensus.cpp
  test_network_analysis.cpp
  test_pairs.cpp
  test_flocking.cpp
  test_contact_verdicts.cpp
  test_findings.cpp
  test_flocking_obstacles.cpp
  test_olfati_saber.cpp
  test_abuse.cpp
  test_threads.cpp
  test_summary_detail.cpp
  test_simulation.cpp
  test_controllers.cpp
  test_lab_report.cpp
  test_compare.cpp
  test_trajectory_hdf5.cpp
  test_sweep_jobs.cpp
  test_report.cpp
  test_study.cpp
  test_video_frames.cpp
  test_nothing_lost.cpp
  test_output_rule.cpp
  test_analyses.cpp
  test_user_drawings.cpp
  test_expectations.cpp
  test_robotarium_models.cpp
  test_imperfect_sensing.cpp
)
target_link_libraries(swarmbox_tests PRIVATE swarmbox swarmbox_cli doctest::doctest PkgConfig::FFMPEG)
target_include_directories(swarmbox_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(swarmbox_tests PRIVATE SWARMBOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                  SWARMBOX_BINARY="$<TARGET_FILE:swarmbox_app>")
add_dependencies(swarmbox_tests swarmbox_app)
swarmbox_warnings(swarmbox_tests)
# GCC 12's <regex> trips its own -Wmaybe-uninitialized inside std::function when built at -O1 with
# the sanitizers (scripts/sanitize.sh): a false positive in libstdc++, not in these tests
set_source_files_properties(test_report.cpp test_svg.cpp test_expectations.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
doctest_discover_tests(swarmbox_tests WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
add_test(NAME "every doctest case runs under ctest: no name holds a semicolon"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_names.sh $<TARGET_FILE:swarmbox_tests>)

# plugins that misbehave (test_nothing_lost.cpp loads them into the swarmbox program)
foreach(plugin misbehaving_laws bad_registration)
  add_library(test_plugin_${plugin} MODULE plugins/${plugin}.cpp)
endforeach()
# the crash is the plugin's, as it would be in a user's: uninstrumented even in the sanitizers' build
target_compile_options(test_plugin_misbehaving_laws PRIVATE -fno-sanitize=all)
add_library(test_plugin_same_name_a MODULE plugins/same_name.cpp)
add_library(test_plugin_same_name_b MODULE plugins/same_name.cpp)
foreach(plugin misbehaving_laws bad_registration same_name_a same_name_b)
  target_link_libraries(test_plugin_${plugin} PRIVATE swarmbox)
  add_dependencies(swarmbox_tests test_plugin_${plugin})
endforeach()
target_compile_definitions(swarmbox_tests PRIVATE SWARMBOX_TEST_PLUGINS="$<TARGET_FILE_DIR:test_plugin_same_name_a>")

# examples/cpp, a user's project, built against this build installed into a scratch prefix
add_test(NAME "the example project builds against the installed package and its collision test passes"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installed_example.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties("the example project builds against the installed package and its collision test passes"
                     PROPERTIES TIMEOUT 600)

# the core umbrella parses neither Eigen nor the JSON library; the heavier headers stand alone
add_test(NAME "swarmbox.hpp stays light: no Eigen, no JSON library; run_result.hpp and all.hpp compile alone"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/core_header.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CXX_COMPILER})

# the shipped worlds' expect: blocks: what the lab states, held by every build
add_test(NAME "swarmbox test worlds/ passes: every shipped world shows what the lab states"
         COMMAND swarmbox_app test ${PROJECT_SOURCE_DIR}/worlds -q)

# studies under mpirun (Debian's openmpi-bin): byte-identical to the serial study, whatever the ranks
find_program(SWARMBOX_MPIRUN mpirun)
if(MPI_CXX_FOUND AND SWARMBOX_MPIRUN)
  add_test(NAME "a study under mpirun -n 2 and -n 3 writes the serial study's files, and resumes after a signal"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study_mpi.sh $<TARGET_FILE:swarmbox_app> ${PROJECT_SOURCE_DIR}
                   ${SWARMBOX_MPIRUN})
  set_tests_properties("a study under mpirun -n 2 and -n 3 writes the serial study's files, and resumes after a signal"
                       PROPERTIES TIMEOUT 600 LABELS mpi)
endif()

# the Python module's suite (pytest, Debian's python3-pytest) against build/python
if(SWARMBOX_PYTHON_BUILT)
  add_test(NAME "the Python module passes its pytest suite"
           COMMAND ${SWARMBOX_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python
           WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties("the Python module passes its pytest suite" PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SWARMBOX_BINARY=$<TARGET_FILE:swarmbox_app>"
                       TIMEOUT 600)
endif()
