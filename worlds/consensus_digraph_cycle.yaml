# Lab, consensus: a directed cycle (robot i hears robot i - 1): strongly connected, complex eigenvalues 1 +- i; all meet at the mean.
# All N = 4 graph worlds share one initial condition, so their convergence and final points compare
# directly. Point robots (radius 0) in the lab's discretization (physics: euler).
name: Consensus on a directed cycle
time: {dt: 0.01, duration: 40}
physics: euler
robots:
  - model: single_integrator
    radius: 0
    position: [[0, 0], [4, 1], [3, 5], [-1, 3]]
network:
  type: graph
  directed: true
  named: cycle
controller: {type: consensus, gain: 1}
# what the lab states, checked by `swarmbox test worlds/`
expect: [{consensus: {within: 10, tolerance: 1e-3}}]
