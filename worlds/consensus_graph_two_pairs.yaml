# Lab, consensus: two disconnected pairs (0-1 and 2-3): lambda2 = 0, two components, each pair meets at its own mean.
# All N = 4 graph worlds share one initial condition, so their convergence and final points compare
# directly. Point robots (radius 0) in the lab's discretization (physics: euler).
name: Consensus on two disconnected pairs
time: {dt: 0.01, duration: 40}
physics: euler
robots:
  - model: single_integrator
    radius: 0
    position: [[0, 0], [4, 1], [3, 5], [-1, 3]]
network:
  type: graph
  edges: [[0, 1], [2, 3]]
controller: {type: consensus, gain: 1}
