# Deliberately failing, and kept out of the default run (scenarios/): the corridor's robot cannot
# arrive within 1 s. `swarmbox test failing/` shows what a failure looks like in CI.
name: corridor, too fast
time: {dt: 0.01, duration: 8}
robots:
  - {model: unicycle, radius: 0.2, position: [0, 0], heading: 0}
obstacles:
  - {center: [4, 2], radius: 0.5}
controller: {type: potential_field, goal: [6, 6], alpha: 1, beta: 1, k1: 1, k2: 10}
expect:
  - {reach_goal: {within: 1, tolerance: 0.3}}
