# Lab, consensus: convergence against N for all-to-all. `swarmbox sweep` runs this world once per
# robot count below; on the complete graph lambda2 = N, so the decay rate grows linearly with N and
# the time to consensus falls like 1/N. The sweep writes sweep.csv and sweep.png (rates and times
# against N, measured beside predicted). `swarmbox run` runs the first variant's base world (N = 5).
name: All-to-all consensus against N
seed: 3
time: {dt: 0.001, duration: 8}
physics: euler
robots:
  - model: single_integrator
    radius: 0
    count: 5
    position: {normal: {mean: [0, 0], std: 1}}
network: {type: complete}
controller: {type: consensus, gain: 1}
sweep:
  key: robots[0].count
  values: [2, 3, 5, 10, 20, 50, 100]
