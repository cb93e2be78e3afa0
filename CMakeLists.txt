cmake_minimum_required(VERSION 3.22)
project(swarmbox VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SWARMBOX_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(SWARMBOX_TESTS "Build the tests" ON)
option(SWARMBOX_PYTHON "Build the Python module (pybind11, Debian's python3)" ON)

include(GNUInstallDirs)
# the library is shared (one controller registry per process, loadable by the Python module); the
# installed programs find it next to them
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# Every dependency comes from a Debian package (scripts/setup.sh); nothing is downloaded.
find_package(box2d REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
# header-only, used privately (src/analysis/network_analysis.cpp): no consumer needs it
find_path(SPECTRA_INCLUDE_DIR Spectra/SymEigsShiftSolver.h REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)  # Debian's serial, thread-safe build
pkg_check_modules(CMARK REQUIRED IMPORTED_TARGET libcmark)  # the report's notes (CommonMark)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf)  # figures as PDF (--pdf)

function(swarmbox_warnings target)
  # -Wno-restrict: g++ 12 reports false positives in std::string concatenation (GCC bug 105329)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                                           -Wno-restrict)
  if(SWARMBOX_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# ---- the library: simulation, controllers, world files, outputs --------------------------------
include(cmake/world_sources.cmake)  # the world loader's sources, shared with the fuzzer (tests/fuzz)
add_library(swarmbox SHARED
  ${SWARMBOX_WORLD_SOURCES}
  src/state.cpp
  src/sim/dynamics.cpp
  src/sim/pending_headings.cpp
  src/sim/huge_pages.cpp
  src/sim/drive.cpp
  src/control/unicycle_mapping.cpp
  src/control/barrier.cpp
  src/control/safety_filter.cpp
  src/control/potential.cpp
  src/sim/spatial_grid.cpp
  src/sim/obstacle_grid.cpp
  src/sim/collision.cpp
  src/analysis/navigation_metrics.cpp
  src/analysis/arrival.cpp
  src/sim/network.cpp
  src/sim/adjacency.cpp
  src/sim/pairs.cpp
  src/sim/parallel.cpp
  src/sim/serial_scope.cpp
  src/analysis/spectral.cpp
  src/analysis/network_analysis.cpp
  src/analysis/consensus_metrics.cpp
  src/control/consensus.cpp
  src/control/flocking.cpp
  src/control/lanes/flocking_lanes.cpp
  src/control/olfati_saber.cpp
  src/analysis/flocking_metrics.cpp
  src/analysis/lattice_metrics.cpp
  src/analysis/analysis_plan.cpp
  src/analysis/user_metrics.cpp
  src/analysis/builtin_analyses.cpp
  src/analysis/findings.cpp
  src/analysis/consensus_findings.cpp
  src/analysis/flocking_findings.cpp
  src/analysis/navigation_findings.cpp
  src/analysis/expectations.cpp
  src/analysis/unchecked_outcomes.cpp
  src/sim/record.cpp
  src/sim/frame_record.cpp
  src/control/builtin.cpp
  src/control/navigation.cpp
  src/control/go_to_goal.cpp
  src/sim/backend.cpp
  src/sim/backend_euler.cpp
  src/sim/backend_box2d.cpp
  src/simulation.cpp
  src/study/study.cpp
  src/study/study_run.cpp
  src/study/study_journal.cpp
  src/study/sweep_spec.cpp
  src/study/statistics.cpp
  src/study/study_outputs.cpp
  src/study/serial_executor.cpp
  src/study/thread_executor.cpp
  src/study/sweep.cpp
  src/study/run_folder.cpp
  src/study/compare.cpp
  src/outputs/spool_file.cpp
  src/outputs/outputs.cpp
  src/outputs/metrics_csv.cpp
  src/outputs/output_folder.cpp
  src/outputs/atomic_file.cpp
  src/outputs/trajectory_csv.cpp
  src/outputs/trajectory_hdf5.cpp
  src/outputs/trajectory_hdf5_reader.cpp
  src/analysis/start_warnings.cpp
  src/outputs/summary_detail.cpp
  src/outputs/summary_json.cpp
  src/outputs/verdicts.cpp
  src/outputs/report_html.cpp
  src/outputs/html_page.cpp
  src/outputs/summary_tables.cpp
  src/outputs/world_json.cpp
  src/outputs/simulation_outputs.cpp
  src/outputs/junit_xml.cpp
  src/report/law_description.cpp
  src/report/report_sources.cpp
  src/report/report_notes.cpp
  src/report/notes_math.cpp
  src/report/report_appendix.cpp
  src/report/report_style.cpp
  src/report/lab_report.cpp
  src/report/print_figures.cpp
  src/report/pdf_print.cpp
  src/render/color.cpp
  src/render/image.cpp
  src/render/draw_list.cpp
  src/render/rectangle_raster.cpp
  src/render/svg.cpp
  src/render/pdf_figure.cpp
  src/render/font.cpp
  src/render/plot.cpp
  src/render/glyphs.cpp
  src/render/figure_layout.cpp
  src/render/headings.cpp
  src/render/reference_path.cpp
  src/render/figures.cpp
  src/render/flocking_figures.cpp
  src/render/metric_figures.cpp
  src/render/user_drawings.cpp
  src/render/sweep_figures.cpp
  src/render/compare_figures.cpp
  src/render/scene.cpp
  src/render/splat_layer.cpp
  src/render/video.cpp
  src/render/filmstrip.cpp
  src/render/pictures.cpp
  src/render/osmesa_canvas.cpp
  src/render/stb_implementation.cpp
)
add_library(swarmbox::swarmbox ALIAS swarmbox)
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/swarmbox/version.hpp @ONLY)
# a consumer compiles swarmbox's headers as C++20 without being told (std::span, concepts)
target_compile_features(swarmbox PUBLIC cxx_std_20)
target_include_directories(swarmbox PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                           $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                    PRIVATE src)
target_include_directories(swarmbox SYSTEM PRIVATE ${SPECTRA_INCLUDE_DIR})
target_link_libraries(swarmbox
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE box2d::box2d yaml-cpp PkgConfig::OSMESA PkgConfig::FFMPEG PkgConfig::HDF5 PkgConfig::CMARK PkgConfig::CAIRO ZLIB::ZLIB)
# calls inside the library may be inlined as in a static one: nothing interposes its symbols; and
# nothing reads errno after maths, so a square root is one instruction, not one and a guarded call
target_compile_options(swarmbox PRIVATE -fno-semantic-interposition -fno-math-errno)
set_target_properties(swarmbox PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
swarmbox_warnings(swarmbox)
# Vector lanes for the flocking law's walk (Debian's libxsimd-dev, header-only; its CMake package
# would also ask for xtl, which the headers alone do not need): on x86-64, one file for AVX-512 and
# one for AVX2, chosen at run time; the library itself stays built for any x86-64. No fused
# multiply-adds there: the lanes give the same bits as the candidates summed one at a time.
find_path(XSIMD_INCLUDE_DIR xsimd/xsimd.hpp)
if(XSIMD_INCLUDE_DIR AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  target_sources(swarmbox PRIVATE src/control/lanes/flocking_lanes_avx512.cpp src/control/lanes/flocking_lanes_avx2.cpp)
  target_include_directories(swarmbox SYSTEM PRIVATE ${XSIMD_INCLUDE_DIR})
  target_compile_definitions(swarmbox PRIVATE SWARMBOX_HAVE_LANES)
  # (GCC 12 warns of its own AVX-512 intrinsics' undefined registers, as maybe-uninitialized at -O2
  # and as uninitialized at the sanitizers' -O1: a known false positive)
  set_source_files_properties(src/control/lanes/flocking_lanes_avx512.cpp PROPERTIES COMPILE_OPTIONS
                              "-mavx512f;-ffp-contract=off;-Wno-maybe-uninitialized;-Wno-uninitialized")
  set_source_files_properties(src/control/lanes/flocking_lanes_avx2.cpp PROPERTIES COMPILE_OPTIONS
                              "-mavx2;-ffp-contract=off")
endif()
set_source_files_properties(src/render/stb_implementation.cpp PROPERTIES COMPILE_OPTIONS "-w")
# GCC 12's <regex> trips its own -Wmaybe-uninitialized inside std::function at -O1 with the
# sanitizers (scripts/sanitize.sh): a false positive in libstdc++ (tests/CMakeLists.txt does the same)
set_source_files_properties(src/report/tex_mathml.cpp src/report/law_description.cpp PROPERTIES COMPILE_OPTIONS
                            -Wno-maybe-uninitialized)

# ---- the command line: a library (the tests drive it in-process) and the executable ------------
add_library(swarmbox_cli STATIC
  src/cli/cli.cpp
  src/cli/commands.cpp
  src/cli/sweep_command.cpp
  src/cli/compare_command.cpp
  src/cli/merge_command.cpp
  src/cli/test_command.cpp
  src/cli/report_command.cpp
  src/cli/mpi_study.cpp
  src/cli/progress.cpp
  src/cli/completion.cpp
  src/cli/plugins.cpp
  src/cli/interrupts.cpp
)
target_include_directories(swarmbox_cli PUBLIC src/cli)
target_link_libraries(swarmbox_cli PUBLIC swarmbox PRIVATE CLI11::CLI11 ${CMAKE_DL_LIBS})
swarmbox_warnings(swarmbox_cli)
# MPI is optional: without it `mpirun swarmbox sweep` runs the whole study in every rank (and says so)
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_link_libraries(swarmbox_cli PRIVATE MPI::MPI_CXX)
  target_compile_definitions(swarmbox_cli PRIVATE SWARMBOX_HAVE_MPI)
  message(STATUS "swarmbox: MPI found (${MPI_CXX_LIBRARY_VERSION_STRING}): sweep runs under mpirun")
else()
  message(STATUS "swarmbox: no MPI: sweep runs serially (install libopenmpi-dev for mpirun)")
endif()

add_executable(swarmbox_app src/cli/main.cpp)
set_target_properties(swarmbox_app PROPERTIES OUTPUT_NAME swarmbox)
target_link_libraries(swarmbox_app PRIVATE swarmbox_cli)
swarmbox_warnings(swarmbox_app)

# ---- benchmarks (Google Benchmark, from Debian's libbenchmark-dev) -----------------------------
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(swarmbox_bench bench/bench_navigation.cpp)
  target_link_libraries(swarmbox_bench PRIVATE swarmbox box2d::box2d benchmark::benchmark)
  swarmbox_warnings(swarmbox_bench)
  add_executable(swarmbox_bench_flocking bench/bench_flocking.cpp)
  target_link_libraries(swarmbox_bench_flocking PRIVATE swarmbox box2d::box2d benchmark::benchmark)
  swarmbox_warnings(swarmbox_bench_flocking)
  add_executable(swarmbox_bench_obstacles bench/bench_flocking_obstacles.cpp)
  target_link_libraries(swarmbox_bench_obstacles PRIVATE swarmbox benchmark::benchmark)
  swarmbox_warnings(swarmbox_bench_obstacles)
  add_executable(swarmbox_bench_uniform bench/bench_uniform.cpp)
  target_link_libraries(swarmbox_bench_uniform PRIVATE swarmbox box2d::box2d benchmark::benchmark)
  target_compile_definitions(swarmbox_bench_uniform PRIVATE SWARMBOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  swarmbox_warnings(swarmbox_bench_uniform)
  add_executable(swarmbox_bench_trajectory bench/bench_trajectory_formats.cpp)
  target_link_libraries(swarmbox_bench_trajectory PRIVATE swarmbox)
  target_compile_definitions(swarmbox_bench_trajectory PRIVATE SWARMBOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  swarmbox_warnings(swarmbox_bench_trajectory)
  add_executable(swarmbox_bench_spectrum bench/bench_spectrum.cpp)
  target_link_libraries(swarmbox_bench_spectrum PRIVATE swarmbox benchmark::benchmark)
  swarmbox_warnings(swarmbox_bench_spectrum)
  add_executable(swarmbox_bench_render bench/bench_render.cpp)
  target_link_libraries(swarmbox_bench_render PRIVATE swarmbox benchmark::benchmark)
  target_compile_definitions(swarmbox_bench_render PRIVATE SWARMBOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  swarmbox_warnings(swarmbox_bench_render)
  # the roofline: a tight kernel of the flocking law beside swarmbox's whole run (BENCHMARKS.md)
  # explicit vector lanes for the kernel (libxsimd-dev, found for the library above)
  if(NOT XSIMD_INCLUDE_DIR)
    message(FATAL_ERROR "the benchmarks need xsimd's headers (Debian: libxsimd-dev)")
  endif()
  add_executable(swarmbox_bench_limit bench/bench_limit.cpp)
  target_include_directories(swarmbox_bench_limit SYSTEM PRIVATE ${XSIMD_INCLUDE_DIR})
  target_link_libraries(swarmbox_bench_limit PRIVATE swarmbox)
  # the kernel as tight as this machine allows (its vector width); swarmbox is built for any x86-64
  # (GCC 12 warns of its own AVX-512 intrinsics' undefined registers: a known false positive)
  target_compile_options(swarmbox_bench_limit PRIVATE -march=native -Wno-maybe-uninitialized)
  swarmbox_warnings(swarmbox_bench_limit)
  add_executable(swarmbox_bench_study bench/bench_study.cpp)
  target_link_libraries(swarmbox_bench_study PRIVATE swarmbox benchmark::benchmark)
  target_compile_definitions(swarmbox_bench_study PRIVATE SWARMBOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  swarmbox_warnings(swarmbox_bench_study)
endif()
# the law bench/bench_cli_law.py runs in Python, as a C++ plugin: what a Python law is measured against
add_library(bench_rotation_plugin MODULE bench/plugins/bench_rotation.cpp)
target_link_libraries(bench_rotation_plugin PRIVATE swarmbox)

# ---- the Python module (python/) -----------------------------------------------------------------
if(SWARMBOX_PYTHON)
  add_subdirectory(python)
endif()

# ---- install: headers, library, program and a CMake package (find_package(swarmbox CONFIG)) -------
include(CMakePackageConfigHelpers)
install(TARGETS swarmbox EXPORT swarmboxTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS swarmbox_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/swarmbox DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/include/swarmbox/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/swarmbox)
install(FILES LICENSE CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(EXPORT swarmboxTargets NAMESPACE swarmbox:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/swarmbox)
configure_package_config_file(cmake/swarmboxConfig.cmake.in ${PROJECT_BINARY_DIR}/swarmboxConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/swarmbox)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/swarmboxConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/swarmboxConfig.cmake ${PROJECT_BINARY_DIR}/swarmboxConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/swarmbox)
configure_file(cmake/swarmbox.pc.in ${PROJECT_BINARY_DIR}/swarmbox.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/swarmbox.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# ---- the shell's view: bash completion and the man page, both written from the program itself -----
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/swarmbox.bash
                   COMMAND swarmbox_app completion bash > ${PROJECT_BINARY_DIR}/swarmbox.bash
                   DEPENDS swarmbox_app COMMENT "bash completion from swarmbox's own options")
find_program(SWARMBOX_HELP2MAN help2man)
set(shell_files ${PROJECT_BINARY_DIR}/swarmbox.bash)
if(SWARMBOX_HELP2MAN)
  add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/swarmbox.1
                     COMMAND bash ${PROJECT_SOURCE_DIR}/cmake/man_page.sh $<TARGET_FILE:swarmbox_app>
                             ${PROJECT_BINARY_DIR}/swarmbox.1
                     DEPENDS swarmbox_app ${PROJECT_SOURCE_DIR}/cmake/man_page.sh COMMENT "man page (help2man)")
  list(APPEND shell_files ${PROJECT_BINARY_DIR}/swarmbox.1)
  install(FILES ${PROJECT_BINARY_DIR}/swarmbox.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "swarmbox: no help2man: no man page (scripts/setup.sh installs it)")
endif()
add_custom_target(swarmbox_shell_files ALL DEPENDS ${shell_files})
install(FILES ${PROJECT_BINARY_DIR}/swarmbox.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME swarmbox)

# ---- tests ---------------------------------------------------------------------------------------
if(SWARMBOX_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
