# Robotarium's uni_barriers example (rps/examples/barrier_certificates/uni_barriers.py) on
# GRITSbots: each robot's point 3 cm ahead of its axle goes for the point across the circle through
# the single-integrator ↔ unicycle map, and the unicycle barrier certificate (Robotarium's r + 2l on
# the projected points) keeps the axles 0.12 m apart and inside the arena. As in si_barriers, the
# symmetric start jams in the middle (a barrier deadlock): the arrival analysis says 0 of 8 arrived,
# which `swarmbox test` lists as unchecked.
name: Unicycle barrier certificates on GRITSbots (Robotarium's uni_barriers)
time: {dt: 0.033, duration: 15}
physics: euler
arena: {x: [-1.6, 1.6], y: [-1.0, 1.0]}
robots:
  - preset: gritsbot
    count: 8
    position: {circle: {center: [0, 0], radius: 0.8}}
    heading: [0.3, 1.2, 2.0, 2.9, 3.5, 4.4, 5.2, 6.0]
controller:
  type: go_to_goal
  goals: {circle: {center: [0, 0], radius: 0.8, phase: pi}}
  speed_limit: 0.15
  mapping: {si_to_unicycle: {projection_distance: 0.03}}
safety:
  barrier: {gain: 150, safety_radius: 0.12, magnitude_limit: 0.2, boundary: true}
expect:
  - no_collision
  - min_clearance: {at_least: 0.0}
