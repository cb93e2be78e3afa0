# Lab, navigation 4 compared: the same unicycle starting with θ(0) = π/4 (towards the goal) and
# θ(0) = π (away from it). `swarmbox sweep` overlays both paths; compare_velocities.png shows the
# speed and the heading (wrapped to (−π, π]) side by side: facing away, the tracker first brakes
# and reverses while the heading swings round.
name: Unicycle, heading at the start
seed: 1
time: {dt: 0.01, duration: 30}
obstacles:
  - {center: [4, 4], radius: 0}
robots:
  - model: unicycle
    radius: 0.05
    position: [2, 1]
    speed: 1
    heading: pi/4
controller: {type: potential_field, goal: [6, 6], alpha: 1, beta: 1, k1: 1, k2: 10}
sweep:
  key: robots[0].heading
  values: [pi/4, pi]
  labels: [θ(0) = π/4, θ(0) = π]
# what the lab states, checked by `swarmbox test worlds/`
expect: [no_collision, {reach_goal: {within: 4}}]
