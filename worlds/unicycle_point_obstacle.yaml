# Lab, navigation 2: a unicycle robot, x(0) = [2, 1, 1, pi/4], tracks the field's speed and heading
# (k1 = 1, k2 = 10) past a point obstacle at [4, 4] to the goal [6, 6]. It ends at the same minimum
# of U as the single integrator, about 0.115 m from the goal.
name: Unicycle around a point obstacle
seed: 1
time: {dt: 0.01, duration: 30}
obstacles:
  - {center: [4, 4], radius: 0}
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
expect: [no_collision, {reach_goal: {within: 4}}]
