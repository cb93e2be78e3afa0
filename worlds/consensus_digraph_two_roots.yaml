# Lab, consensus: a digraph with two roots (robots 0 and 3 hear no one; 1 hears 0, 2 hears 3): no rooted spanning tree, no consensus.
# All N = 4 graph worlds share one initial condition, so their convergence and final points compare
# directly. Point robots (radius 0) in the lab's discretization (physics: euler).
name: Consensus on a digraph with two roots
time: {dt: 0.01, duration: 40}
physics: euler
robots:
  - model: single_integrator
    radius: 0
    position: [[0, 0], [4, 1], [3, 5], [-1, 3]]
network:
  type: graph
  directed: true
  edges: [[1, 0], [2, 3]]
controller: {type: consensus, gain: 1}
