// swarmbox: a 2-D multi-robot simulator. See README.md.
#include "cli.hpp"

int main(int argc, char** argv) {
  return swarmbox::cli::run_cli(argc, argv);
}
