# Robotarium's consensus example (rps/examples/consensus/consensus.py): 12 GRITSbots on a cycle
# graph run u_i = Σ_j (p_j − p_i) on the points 5 cm ahead of their axles, through the
# single-integrator ↔ unicycle map (create_si_to_uni_mapping's default projection distance).
name: Consensus of GRITSbots on a cycle graph (Robotarium's consensus)
time: {dt: 0.033, duration: 33}
physics: euler
arena: {x: [-1.6, 1.6], y: [-1.0, 1.0]}
robots:
  - preset: gritsbot
    count: 12
    position: {circle: {center: [0, 0], radius: 0.8, phase: 0.2}}
    heading: [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, -2.5, -2.0, -1.5, -1.0, -0.5]
controller:
  type: consensus
  gain: 1
  mapping: {si_to_unicycle: {projection_distance: 0.05}}
network: {type: graph, named: cycle}
analysis: [{consensus: {tolerance: 0.01}}]
expect:
  - no_collision: {between: walls}
  - consensus: {within: 33, tolerance: 0.01}  # measured at the points the law drives: below 0.01 m from t ≈ 17 s
