# Robotarium's formation_control example (rps/examples/formation_control/formation_control.py):
# six GRITSbots form a hexagon of side 0.5 m, u_i = 10 Σ_j (‖p_j − p_i‖² − d_ij²)(p_j − p_i)
# over its rigid graph, capped at 0.75 × 0.2 m/s, kept apart by the single-integrator barrier at the
# axles and turned into (v, ω) by create_si_to_uni_dynamics(0.5, π/2).
name: Formation control of GRITSbots (Robotarium's formation_control)
time: {dt: 0.033, duration: 60}
physics: euler
arena: {x: [-1.6, 1.6], y: [-1.0, 1.0]}
robots:
  - preset: gritsbot
    count: 6
    position: [[0.78, 0.13], [0.29, 0.22], [-0.44, 0.49], [-0.34, -0.07], [-0.56, -0.51], [0.37, -0.27]]
    heading: [0.0, 1.0, 2.0, 3.0, -2.0, -1.0]
controller:
  type: formation
  gain: 10
  speed_limit: 0.15
  tolerance: 0.02
  distances:
    - [0,   0.5, 0,   1.0, 0,   0.5]
    - [0.5, 0,   0.5, 0,   1.0, 0  ]
    - [0,   0.5, 0,   0.5, 0,   1.0]
    - [1.0, 0,   0.5, 0,   0.5, 0  ]
    - [0,   1.0, 0,   0.5, 0,   0.5]
    - [0.5, 0,   1.0, 0,   0.5, 0  ]
  mapping: {si_to_unicycle_heading: {linear_velocity_gain: 0.5, angular_velocity_limit: pi/2}}
network:
  type: graph
  edges: [[0, 1], [0, 3], [0, 5], [1, 2], [1, 4], [2, 3], [2, 5], [3, 4], [4, 5]]
safety:
  barrier: {gain: 100, safety_radius: 0.15, magnitude_limit: 0.2, boundary: true}
expect:
  - no_collision
