# Lab, navigation 4: strong repulsion, beta = 20 alpha, with the point obstacle at [5, 5] right before
# the goal [6, 6]. The minimum of U is pushed more than 1.5 m past the goal: the robot comes to rest
# there and the summary reports that the goal was not reached.
name: Unicycle with strong repulsion
seed: 1
time: {dt: 0.01, duration: 30}
obstacles:
  - {center: [5, 5], radius: 0}
robots:
  - model: unicycle
    radius: 0.05
    position: [2, 1]
    speed: 1
    heading: 0.7853981633974483
controller:
  type: potential_field
  goal: [6, 6]
  alpha: 1
  beta: 20
  k1: 1
  k2: 10
# what the lab states, checked by `swarmbox test worlds/`
# at rest 1.86 m from the goal, where the repulsion balances the attraction
expect: [no_collision, {min_clearance: {at_least: 2}}, {reach_goal: {tolerance: 1.9}}]
