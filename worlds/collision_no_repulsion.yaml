# Collision validation: with beta = 0 there is no repulsion, so the single-integrator robot heads
# straight for the goal [6, 6] through the obstacle at [4.1, 3.4] (R = 0.3) on its way. The euler
# backend lets it pass through (and reports the overlap); the box2d backend stops it at the surface
# and it slides around. Run with --fail-on-collision to make the contact an error (exit status 3).
name: Driving through an obstacle without repulsion
seed: 1
time: {dt: 0.01, duration: 15}
obstacles:
  - {center: [4.1, 3.4], radius: 0.3}
robots:
  - model: single_integrator
    radius: 0.05
    position: [2, 1]
controller:
  type: potential_field
  goal: [6, 6]
  alpha: 1
  beta: 0
