# The lab's radius-limited flock driven by the three rules written in Python (flocking.py registers
# them as student_flocking). The same robots, network and gains as worlds/flocking_radius.yaml.
name: Python flocking, N = 20, rho = 4.5
seed: 20
time: {dt: 0.01, duration: 30}
robots:
  - model: double_integrator
    radius: 0.1
    count: 20
    position: {lattice: {min: [-5, -5], max: [5, 5], jitter: 0.8}}
    velocity: {normal: {mean: [1, 0.5], std: 1}}
network: {type: radius, rho: 4.5}
controller: {type: student_flocking, alpha: 1, beta: 0.5, gamma: 0.5, n: 1}
