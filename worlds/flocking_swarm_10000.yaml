# Flocking at swarm scale: 10000 double integrators, R1 + R2 + R3 over a radius network (rho = 1.7 m,
# about 9 neighbours each at this density), found with the O(N) grid. Render it with --video.
name: Flocking swarm, N = 10000
seed: 10000
time: {dt: 0.01, duration: 20}
robots:
  - model: double_integrator
    radius: 0.1
    count: 10000
    position: {lattice: {min: [0, 0], max: [99.0, 99.0], jitter: 0.6}}
    velocity: {normal: {mean: [1, 0.3], std: 0.5}}
network: {type: radius, rho: 1.7}
controller: {type: flocking, alpha: 0.5, beta: 0.05, gamma: 0.1, separation: {kind: power, n: 1}}
