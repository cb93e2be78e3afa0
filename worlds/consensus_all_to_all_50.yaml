# Lab, consensus: all-to-all with N = 50 robots from the lab's randn initial positions. The complete
# graph has lambda2 = N, so the disagreement decays like exp(-N t): more robots, faster consensus
# (dt = 0.001 keeps dt * N small, so the discrete protocol is close to the continuous one).
name: All-to-all consensus, N = 50
seed: 50
time: {dt: 0.001, duration: 0.6}
physics: euler
robots:
  - model: single_integrator
    radius: 0
    count: 50
    position: {normal: {mean: [0, 0], std: 1}}
network: {type: complete}
controller: {type: consensus, gain: 1}
# what the lab states, checked by `swarmbox test worlds/`
expect: [{consensus: {within: 0.5, tolerance: 1e-3}}]
