# Lab, consensus: the star S4 (lambda2 = 1), robot 0 at the centre.
# All N = 4 graph worlds share one initial condition, so their convergence and final points compare
# directly. Point robots (radius 0) in the lab's discretization (physics: euler).
name: Consensus on the star S4
time: {dt: 0.01, duration: 40}
physics: euler
robots:
  - model: single_integrator
    radius: 0
    position: [[0, 0], [4, 1], [3, 5], [-1, 3]]
network:
  type: graph
  named: star
controller: {type: consensus, gain: 1}
# what the lab states, checked by `swarmbox test worlds/`
expect: [{consensus: {within: 10, tolerance: 1e-3}}]
