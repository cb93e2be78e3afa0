# Lab, flocking: a gain study of separation. `swarmbox sweep` runs R1 + R2 + R3 with N = 10 for three
# separation gains: the larger gamma, the larger the spacing (about (gamma/beta)^(1/3) for a pair) and
# the cohesion radius. `swarmbox run` runs the middle gain.
name: Separation gain study, N = 10
seed: 10
time: {dt: 0.01, duration: 20}
robots:
  - model: double_integrator
    radius: 0.1
    count: 10
    position: {lattice: {min: [-4, -4], max: [4, 4], jitter: 0.8}}
    velocity: {normal: {mean: [1, 0.5], std: 1}}
network: {type: complete}
controller: {type: flocking, alpha: 1, beta: 1, gamma: 1, separation: {kind: power, n: 1}}
sweep:
  key: controller.gamma
  values: [0.2, 1, 5]
