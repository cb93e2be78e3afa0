# Eight robots from uniform random starts meet at their centroid over a ring: for every seed 1-10,
# within 1 cm by t = 12 s.
name: rendezvous on a ring
time: {dt: 0.05, duration: 15}
physics: euler
robots:
  - {model: single_integrator, radius: 0, count: 8, position: {uniform: {min: [-5, -5], max: [5, 5]}}}
network: {type: graph, named: cycle}
controller: {type: consensus, gain: 1}
expect:
  seeds: 1:10
  checks:
    - {consensus: {within: 12, tolerance: 0.01}}
