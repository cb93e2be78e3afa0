# Lab, navigation 5: a circular obstacle (centre [5, 5], R = 0.2): the repulsion acts on the distance
# to its perimeter, d = (p - c)(1 - R/|p - c|). The unicycle ends about 0.39 m beyond the goal.
name: Unicycle around a circular obstacle
seed: 1
time: {dt: 0.01, duration: 30}
obstacles:
  - {center: [5, 5], radius: 0.2}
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
# the lab's point: it rests at the minimum of U, which the repulsion moves 0.39 m off the goal
expect: [no_collision, {reach_goal: {tolerance: 0.45}}]
