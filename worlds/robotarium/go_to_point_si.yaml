# Robotarium's go_to_point_si example (rps/examples/go_to_goal/go_to_point_si.py): each GRITSbot's
# axle goes to its own goal as a single integrator (create_si_position_controller: gain 0.8,
# 0.15 m/s), the single-integrator barrier keeps the axles 0.15 m apart and inside the arena, and
# create_si_to_uni_dynamics turns each robot towards its velocity.
name: Go to point, single-integrator barrier (Robotarium's go_to_point_si)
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
  mapping: {si_to_unicycle_heading: {linear_velocity_gain: 1, angular_velocity_limit: pi}}
safety:
  barrier: {gain: 100, safety_radius: 0.15, magnitude_limit: 0.2, boundary: true}
expect:
  - no_collision: {between: walls}
  - reach_goal: {within: 30, tolerance: 0.06}
