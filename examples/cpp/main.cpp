// Runs a world with the rendezvous controller and writes what `swarmbox run` writes.
//   run_rendezvous [WORLD] [OUT]   (default: rendezvous.yaml, renders/rendezvous)
#include <iostream>

#include <swarmbox/run_result.hpp>  // sim.result(): what the run concludes

#include "rendezvous.hpp"

int main(int argc, char** argv) {
  register_rendezvous();
  const std::string file = argc > 1 ? argv[1] : "rendezvous.yaml", out = argc > 2 ? argv[2] : "renders/rendezvous";
  try {
    swarmbox::Simulation sim(swarmbox::load_world(file), swarmbox::OutputOptions{});
    while (!sim.done()) sim.step();
    sim.write_outputs(out);
    std::cout << "wrote " << out << "\n" << swarmbox::collision_verdict(sim.world(), sim.result()) << "\n";
    return sim.collisions().episodes == 0 ? 0 : 3;
  } catch (const swarmbox::WorldError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}
