# The sources of the world loader: reading, validating and expanding a world file. The library
# builds them with everything else; the fuzzer (tests/fuzz) builds just these.
get_filename_component(swarmbox_root "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
set(SWARMBOX_WORLD_SOURCES
  ${swarmbox_root}/src/world.cpp
  ${swarmbox_root}/src/control/registry.cpp
  ${swarmbox_root}/src/io/suggest.cpp
  ${swarmbox_root}/src/io/yaml_reader.cpp
  ${swarmbox_root}/src/io/number_expression.cpp
  ${swarmbox_root}/src/io/override.cpp
  ${swarmbox_root}/src/io/random.cpp
  ${swarmbox_root}/src/io/initial_conditions.cpp
  ${swarmbox_root}/src/io/network_reader.cpp
  ${swarmbox_root}/src/io/world_loader.cpp
  ${swarmbox_root}/src/io/controller_readers.cpp
  ${swarmbox_root}/src/io/flocking_reader.cpp
  ${swarmbox_root}/src/io/controller_params.cpp
  ${swarmbox_root}/src/io/resources.cpp
  ${swarmbox_root}/src/io/output_options.cpp
  ${swarmbox_root}/src/io/text_file.cpp
)

# What reads a run's or a study's files back (compare, merge, --resume), beyond the world loader
set(SWARMBOX_READBACK_SOURCES
  ${swarmbox_root}/src/study/study.cpp
  ${swarmbox_root}/src/study/study_journal.cpp
  ${swarmbox_root}/src/study/sweep_spec.cpp
  ${swarmbox_root}/src/study/run_folder.cpp
  ${swarmbox_root}/src/sim/record.cpp
  ${swarmbox_root}/src/state.cpp
  ${swarmbox_root}/src/sim/dynamics.cpp
)
