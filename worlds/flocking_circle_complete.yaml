# Lab, flocking: tracking a moving reference, all-to-all. Each robot adds k (v_ref - v_i) with
# v_ref(t) = [-R w sin(w t), R w cos(w t)], R = 20 m, w = 1 rad/s: after the transient the centroid
# runs round a circle of radius R k / sqrt(k^2 + w^2) = 19.6 m (k = 5), close to R.
name: Circle tracking, all-to-all
seed: 8
time: {dt: 0.01, duration: 30}
robots:
  - model: double_integrator
    radius: 0.1
    count: 10
    position: {lattice: {min: [-3, -3], max: [3, 3], jitter: 0.8}}
    velocity: {normal: {mean: [0, 0], std: 1}}
network: {type: complete}
controller:
  type: flocking
  alpha: 1
  beta: 1
  gamma: 1
  separation: {kind: power, n: 1}
  reference: {type: circle, radius: 20, omega: 1, gain: 5}
# what the lab states, checked by `swarmbox test worlds/`
expect: [no_collision, {flock: {aligned: {within: 20, tolerance: 1e-3}}}]
