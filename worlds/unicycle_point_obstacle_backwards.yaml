# Lab, navigation 3: the unicycle of navigation 2 starting with heading pi, facing away from the goal:
# it first turns around (the heading tracker), then follows the field to the same minimum of U.
name: Unicycle around a point obstacle, starting backwards
seed: 1
time: {dt: 0.01, duration: 30}
obstacles:
  - {center: [4, 4], radius: 0}
robots:
  - model: unicycle
    radius: 0.05
    position: [2, 1]
    speed: 1
    heading: 3.141592653589793
controller:
  type: potential_field
  goal: [6, 6]
  alpha: 1
  beta: 1
  k1: 1
  k2: 10
# what the lab states, checked by `swarmbox test worlds/`
expect: [no_collision, {reach_goal: {within: 4}}]
