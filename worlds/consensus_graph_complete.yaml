# Lab, consensus: the complete graph K4 (lambda2 = 4): the fastest of the N = 4 graphs; all meet at the mean.
# All N = 4 graph worlds share one initial condition, so their convergence and final points compare
# directly. Point robots (radius 0) in the lab's discretization (physics: euler).
name: Consensus on the complete graph K4
time: {dt: 0.01, duration: 40}
physics: euler
robots:
  - model: single_integrator
    radius: 0
    position: [[0, 0], [4, 1], [3, 5], [-1, 3]]
network:
  type: graph
  named: complete
controller: {type: consensus, gain: 1}
# what the lab states, checked by `swarmbox test worlds/`
expect: [{consensus: {within: 2.5, tolerance: 1e-3}}]
