# Olfati-Saber's Algorithm 1, free flocking: 150 double integrators from random positions and
# velocities, only the alpha-term (the lattice potential and velocity consensus over the alpha-net,
# range r = 1.2 d). The flock settles into alpha-lattices, possibly several pieces (the paper's
# "regular fragmentation"): the deviation energy falls to zero and neighbours end d = 7 m apart
# (summary.json: flocking.lattice; lattice.png). The network draws the alpha-net in frames.
name: Olfati-Saber free flocking (Algorithm 1)
seed: 95
time: {dt: 0.01, duration: 60}
robots:
  - model: double_integrator
    radius: 0.2
    count: 150
    position: {uniform: {min: [0, 0], max: [86, 86]}}
    velocity: {uniform: {min: [-1, -1], max: [1, 1]}}
network: {type: radius, rho: 8.4}
controller: {type: flocking, law: olfati_saber, d: 7, r: 8.4}
