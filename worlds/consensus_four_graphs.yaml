# Lab, consensus: the same four robots on the four 4-node graphs, side by side. `swarmbox sweep`
# runs one variant per graph (each with its own outputs in <index>_<label>/), then draws them
# together: compare_disagreement.png puts every graph's decay on one log axis beside its predicted
# rate k·λ₂ — the complete graph fastest (λ₂ = 4), the path slowest (λ₂ = 2 − √2).
name: Consensus on four graphs
time: {dt: 0.01, duration: 12}
physics: euler
robots:
  - model: single_integrator
    radius: 0
    position: [[0, 0], [4, 1], [3, 5], [-1, 3]]
network: {type: complete}
controller: {type: consensus, gain: 1}
sweep:
  key: network
  values:
    - {type: graph, named: complete}
    - {type: graph, named: cycle}
    - {type: graph, named: star}
    - {type: graph, named: path}
  labels: [complete K4, cycle C4, star S4, path P4]
