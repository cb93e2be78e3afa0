# Lab, consensus: a directed path: robot 0 leads (hears no one), robot i hears robot i - 1; all meet at the leader's start.
# All N = 4 graph worlds share one initial condition, so their convergence and final points compare
# directly. Point robots (radius 0) in the lab's discretization (physics: euler).
name: Consensus on a directed path with a leader
time: {dt: 0.01, duration: 40}
physics: euler
robots:
  - model: single_integrator
    radius: 0
    position: [[0, 0], [4, 1], [3, 5], [-1, 3]]
network:
  type: graph
  directed: true
  named: path
controller: {type: consensus, gain: 1}
