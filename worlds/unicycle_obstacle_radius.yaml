# Lab, navigation 5 compared: the circular obstacle with R = 0.2, 0.5 and 1.0 m. `swarmbox sweep`
# runs one variant per radius and overlays the paths in compare_trajectories.png, each run's
# obstacle outlined in its colour: the bigger the obstacle, the wider the detour, and the farther
# beyond the goal the unicycle comes to rest (the repulsion still reaches the goal at [6, 6]).
name: Unicycle around a circular obstacle of three radii
seed: 1
time: {dt: 0.01, duration: 30}
obstacles:
  - {center: [5, 5], radius: 0.2}
robots:
  - model: unicycle
    radius: 0.05
    position: [2, 1]
    speed: 1
    heading: pi/4
controller: {type: potential_field, goal: [6, 6], alpha: 1, beta: 1, k1: 1, k2: 10}
sweep:
  key: obstacles[0].radius
  values: [0.2, 0.5, 1.0]
  labels: [R = 0.2 m, R = 0.5 m, R = 1.0 m]
# what the lab states, checked by `swarmbox test worlds/`
expect: [no_collision, {reach_goal: {tolerance: 0.45}}]  # R = 0.2: at rest 0.39 m beyond the goal
