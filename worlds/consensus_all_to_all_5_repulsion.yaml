# Lab, consensus with repulsion: five robots of radius 0.05 m, all-to-all, each also pushed away from
# the others by the power repulsion (beta = 0.05, n = 1). The group gathers but stops at a finite
# spacing: the summary's minimum separation stays above zero and nothing collides.
name: All-to-all consensus with repulsion, N = 5
seed: 5
time: {dt: 0.01, duration: 10}
physics: box2d
robots:
  - model: single_integrator
    radius: 0.05
    count: 5
    position: {normal: {mean: [0, 0], std: 1}}
network: {type: complete}
controller:
  type: consensus
  gain: 1
  repulsion: {beta: 0.05, kind: power, n: 1}
