# Lab, flocking: alignment and cohesion (R1 + R2), N = 10, all-to-all. The flock contracts onto its moving centroid: without separation the bodies touch and Box2D reports the contacts.
name: R1 + R2 alignment and cohesion, N = 10
seed: 10
time: {dt: 0.01, duration: 20}
robots:
  - model: double_integrator
    radius: 0.1
    count: 10
    position: {lattice: {min: [-4, -4], max: [4, 4], jitter: 0.8}}
    velocity: {normal: {mean: [1, 0.5], std: 1}}
network: {type: complete}
controller: {type: flocking, alpha: 1, beta: 1, gamma: 0}
