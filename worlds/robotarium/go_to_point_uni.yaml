# Robotarium's go_to_point_uni example (rps/examples/go_to_goal/go_to_point_uni.py): each
# GRITSbot's point 3 cm ahead of its axle goes to its own goal (create_uni_position_controller:
# gain 0.8, 0.15 m/s), filtered by the unicycle barrier certificate with the arena's boundary.
name: Go to point on GRITSbots (Robotarium's go_to_point_uni)
time: {dt: 0.033, duration: 30}
physics: euler
arena: {x: [-1.6, 1.6], y: [-1.0, 1.0]}
robots:
  - preset: gritsbot
    count: 6
    position: [[-1.2, 0.6], [-0.5, -0.5], [0.1, 0.6], [0.6, -0.6], [1.2, 0.4], [1.1, -0.3]]
    heading: [0.3, -2.0, 1.2, 3.0, -0.7, 2.2]
controller:
  type: go_to_goal
  goals: [[0.9, -0.5], [1.0, 0.5], [-0.6, -0.6], [-1.1, 0.4], [-0.2, -0.1], [0.3, 0.1]]
  gain: 0.8
  speed_limit: 0.15
  tolerance: 0.05
  mapping: {si_to_unicycle: {projection_distance: 0.03}}
safety:
  barrier: {gain: 150, safety_radius: 0.12, magnitude_limit: 0.2, boundary: true}
expect:
  - no_collision
  - reach_goal: {within: 30, tolerance: 0.06}
