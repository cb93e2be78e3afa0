# A flock of 20 on a radius network stays one flock and aligns its velocities.
name: one flock
seed: 3
time: {dt: 0.01, duration: 20}
physics: euler
robots:
  - model: double_integrator
    radius: 0
    count: 20
    position: {uniform: {min: [0, 0], max: [4, 4]}}
    velocity: {uniform: {min: [-1, -1], max: [1, 1]}}
network: {type: radius, rho: 3}
controller: {type: flocking, alpha: 1, beta: 0.5, gamma: 0.5}
expect:
  - {flock: {connected: true, aligned: {within: 15, tolerance: 0.01}}}
