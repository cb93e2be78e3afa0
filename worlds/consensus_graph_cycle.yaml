# Lab, consensus: the cycle C4 (lambda2 = 2); all meet at the mean of the initial positions.
# All N = 4 graph worlds share one initial condition, so their convergence and final points compare
# directly. Point robots (radius 0) in the lab's discretization (physics: euler).
name: Consensus on the cycle C4
time: {dt: 0.01, duration: 40}
physics: euler
robots:
  - model: single_integrator
    radius: 0
    position: [[0, 0], [4, 1], [3, 5], [-1, 3]]
network:
  type: graph
  named: cycle
controller: {type: consensus, gain: 1}
# what the lab states, checked by `swarmbox test worlds/`
expect: [{consensus: {within: 5, tolerance: 1e-3}}]
