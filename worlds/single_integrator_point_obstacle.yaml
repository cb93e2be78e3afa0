# Lab, navigation 1: a single-integrator robot (u = -grad U) reaches the goal [6, 6] past a point
# obstacle at [4, 4] with alpha = beta = 1. The repulsion is unbounded (power, n = 1), so the robot
# settles about 0.115 m beyond the goal, where attraction and repulsion balance.
name: Single integrator around a point obstacle
seed: 1
time: {dt: 0.01, duration: 30}
obstacles:
  - {center: [4, 4], radius: 0}
robots:
  - model: single_integrator
    radius: 0.05
    position: [2, 1]
controller:
  type: potential_field
  goal: [6, 6]
  alpha: 1
  beta: 1
  attractive: quadratic
  repulsive: {kind: power, n: 1}
# what the lab states, checked by `swarmbox test worlds/`
expect: [no_collision, {reach_goal: {within: 5}}]
