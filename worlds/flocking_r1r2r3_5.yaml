# Lab, flocking: alignment, cohesion and separation (R1 + R2 + R3), N = 5, all-to-all. Separation (power repulsion, n = 1) holds the robots apart: the minimum separation stays above zero and nothing collides.
name: R1 + R2 + R3 flocking, N = 5
seed: 5
time: {dt: 0.01, duration: 20}
robots:
  - model: double_integrator
    radius: 0.1
    count: 5
    position: {lattice: {min: [-4, -4], max: [4, 4], jitter: 0.8}}
    velocity: {normal: {mean: [1, 0.5], std: 1}}
network: {type: complete}
controller: {type: flocking, alpha: 1, beta: 1, gamma: 1, separation: {kind: power, n: 1}}
# what the lab states, checked by `swarmbox test worlds/`
expect: [no_collision, {flock: {aligned: {within: 20, tolerance: 1e-3}}}]
