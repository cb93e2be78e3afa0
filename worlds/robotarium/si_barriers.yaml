# Robotarium's si_barriers example (rps/examples/barrier_certificates/si_barriers.py): single
# integrators on a circle each head for the point across it, and a barrier certificate keeps them
# 0.17 m apart and inside the arena. From this symmetric start they jam in the middle and stay there,
# on a ring 0.29 m from the centre: each robot's goal term is cancelled by its barrier constraints (a
# deadlock, as any barrier certificate can have), so the arrival analysis says 0 of 8 arrived, which
# `swarmbox test` lists as unchecked.
name: Single-integrator barrier certificates (Robotarium's si_barriers)
time: {dt: 0.033, duration: 15}
physics: euler
arena: {x: [-1.6, 1.6], y: [-1.0, 1.0]}
robots:
  - model: single_integrator
    radius: 0.055
    count: 8
    position: {circle: {center: [0, 0], radius: 0.8, phase: 0.1}}
controller:
  type: go_to_goal
  goals: {circle: {center: [0, 0], radius: 0.8, phase: 0.1 + pi}}
  gain: 1
  speed_limit: 0.15
safety:
  barrier: {gain: 100, safety_radius: 0.17, magnitude_limit: 0.2, boundary: true}
expect:
  - no_collision
  - min_clearance: {at_least: 0.05}
