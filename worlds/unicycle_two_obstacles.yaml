# Lab, navigation 6: two circular obstacles ([4, 4] and [6, 4], R = 0.2 each); their repulsive
# potentials add up. The unicycle threads past both to the minimum of U near the goal [6, 6].
name: Unicycle between two circular obstacles
seed: 1
time: {dt: 0.01, duration: 30}
obstacles:
  - {center: [4, 4], radius: 0.2}
  - {center: [6, 4], radius: 0.2}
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
  beta: 1
  k1: 1
  k2: 10
# what the lab states, checked by `swarmbox test worlds/`
expect: [no_collision, {reach_goal: {tolerance: 0.35}}]  # the minimum of U, 0.32 m off the goal
