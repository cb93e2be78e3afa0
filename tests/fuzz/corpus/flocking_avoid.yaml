name: seed
time: {dt: 0.01, duration: 1}
robots:
  - {model: double_integrator, count: 9, position: {lattice: {min: [0, 0], max: [4, 4], jitter: 0.5}}}
obstacles:
  - {center: [9, 9], radius: 1}
network: {type: radius, rho: 2}
controller: {type: flocking, alpha: 1, gamma: 1, avoid: {beta: 2, kind: khatib, influence: 2}, goal: {position: [20, 20], gain: 0.1}}
