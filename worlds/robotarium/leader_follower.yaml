# Robotarium's leader_follower example (rps/examples/leader_follower/leader_follower.py): a leader
# GRITSbot goes round four waypoints (create_si_position_controller: gain 0.8, 0.1 m/s) while three
# followers keep 0.2 m from the robots they hear (the formation law, gain 10, capped at 0.15 m/s;
# follower 1 hears the leader), all turned into (v, ω) by create_si_to_uni_dynamics(0.8) and kept
# apart by the unicycle barrier certificate on those inputs.
# The followers trail a leader that keeps moving, so the formation's pairs are not at 0.2 m at the
# end (0.2 m off): the formation analysis says "NOT formed", which `swarmbox test` lists as unchecked.
name: Leader and followers (Robotarium's leader_follower)
time: {dt: 0.033, duration: 60}
physics: euler
arena: {x: [-1.6, 1.6], y: [-1.0, 1.0]}
robots:
  - label: leader
    preset: gritsbot
    position: [[0.0, 0.0]]
    heading: [0.0]
    controller:
      type: go_to_goal
      waypoints: [[-1, 0.8], [-1, -0.8], [1, -0.8], [1, 0.8]]
      gain: 0.8
      speed_limit: 0.1
      tolerance: 0.05
  - label: followers
    preset: gritsbot
    count: 3
    position: [[0.35, 0.3], [0.4, -0.3], [-0.3, 0.35]]
    heading: [1.0, -2.0, 2.5]
controller:
  type: formation
  distances: 0.2
  gain: 10
  speed_limit: 0.15
  mapping: {si_to_unicycle_heading: {linear_velocity_gain: 0.8}}
network:
  type: graph
  directed: true
  edges: [[1, 0], [1, 2], [1, 3], [2, 1], [2, 3], [3, 1], [3, 2]]
safety:
  barrier: {gain: 150, safety_radius: 0.12, magnitude_limit: 0.2, boundary: true, acts_on: inputs, projection_distance: 0.03}
expect:
  - no_collision: {between: walls}
