# Lab, flocking: alignment only (R1), N = 5, all-to-all. Velocities converge to the mean initial velocity; with no cohesion the relative positions drift and then freeze at offsets theory predicts, p_i - p_mean + (v_i(0) - v_mean)/(alpha N).
name: R1 alignment, N = 5
seed: 5
time: {dt: 0.01, duration: 20}
robots:
  - model: double_integrator
    radius: 0.1
    count: 5
    position: {lattice: {min: [-4, -4], max: [4, 4], jitter: 0.8}}
    velocity: {normal: {mean: [1, 0.5], std: 1}}
network: {type: complete}
controller: {type: flocking, alpha: 1, beta: 0, gamma: 0}
# what the lab states, checked by `swarmbox test worlds/`
expect: [no_collision, {flock: {aligned: {within: 2, tolerance: 1e-3}}}]
