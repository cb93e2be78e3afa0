# The sources of the world loader: reading, validating and expanding a world file. The library
# builds them with everything else; the fuzzer (tests/fuzz) builds just these.
get_filename_component(swarmbox_root "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
set(SWARMBOX_WORLD_SOURCES
  ${swarmbox_root}/src/world.cpp
  ${swarmbox_root}/src/control/registry.cpp
  ${swarmbox_root}/src/world_files/suggest.cpp
  ${swarmbox_root}/src/world_files/yaml_reader.cpp
  ${swarmbox_root}/src/world_files/number_expression.cpp
  ${swarmbox_root}/src/world_files/override.cpp
  ${swarmbox_root}/src/world_files/random.cpp
  ${swarmbox_root}/src/world_files/initial_conditions.cpp
  ${swarmbox_root}/src/world_files/network_reader.cpp
  ${swarmbox_root}/src/world_files/world_loader.cpp
  ${swarmbox_root}/src/world_files/expect_reader.cpp
  ${swarmbox_root}/src/world_files/controller_readers.cpp
  ${swarmbox_root}/src/world_files/flocking_reader.cpp
  ${swarmbox_root}/src/world_files/drive_reader.cpp
  ${swarmbox_root}/src/world_files/safety_reader.cpp
  ${swarmbox_root}/src/world_files/controller_params.cpp
  ${swarmbox_root}/src/sim/resources.cpp
  ${swarmbox_root}/src/outputs/output_options.cpp
  ${swarmbox_root}/src/world_files/text_file.cpp
  ${swarmbox_root}/src/world_files/report_reader.cpp
  ${swarmbox_root}/src/report/tex_mathml.cpp
)

# What reads a run's or a study's files back (compare, merge, --resume), beyond the world loader
set(SWARMBOX_READBACK_SOURCES
  ${swarmbox_root}/src/study/study.cpp
  ${swarmbox_root}/src/analysis/analysis_plan.cpp
  ${swarmbox_root}/src/analysis/arrival.cpp
  ${swarmbox_root}/src/study/study_journal.cpp
  ${swarmbox_root}/src/study/sweep_spec.cpp
  ${swarmbox_root}/src/study/run_folder.cpp
  ${swarmbox_root}/src/outputs/trajectory_hdf5_reader.cpp
  ${swarmbox_root}/src/sim/record.cpp
  ${swarmbox_root}/src/sim/huge_pages.cpp
  ${swarmbox_root}/src/sim/parallel.cpp
  ${swarmbox_root}/src/sim/serial_scope.cpp
  ${swarmbox_root}/src/state.cpp
  ${swarmbox_root}/src/sim/dynamics.cpp
  ${swarmbox_root}/src/sim/drive.cpp
)
