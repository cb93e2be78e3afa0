# Robotarium's go_to_pose_hybrid example (rps/examples/go_to_goal/go_to_pose_hybrid.py): GRITSbots
# drive to poses of their own with Robotarium's hybrid approach-then-rotate law,
# kept apart and inside the arena by Robotarium's unicycle barrier certificate.
name: Go to pose, the hybrid law (Robotarium's go_to_pose_hybrid)
time: {dt: 0.033, duration: 35}
physics: euler
arena: {x: [-1.6, 1.6], y: [-1.0, 1.0]}
robots:
  - preset: gritsbot
    count: 5
    position: [[-1.2, -0.6], [-0.6, 0.6], [0.0, -0.5], [0.7, 0.5], [1.2, -0.3]]
    heading: [0.0, -1.5, 2.0, pi, 1.0]
controller:
  type: go_to_pose
  law: hybrid
  poses: [[1.0, 0.5, 0.0], [0.5, -0.6, pi/2], [-0.8, 0.4, pi], [-1.2, -0.5, -pi/2], [0.2, 0.7, 0.5]]
# Robotarium's create_uni_barrier_certificate_with_boundary() with its defaults
safety:
  barrier: {gain: 150, safety_radius: 0.12, magnitude_limit: 0.2, boundary: true, projection_distance: 0.03}
expect:
  - no_collision
  - reach_goal: {within: 35}
