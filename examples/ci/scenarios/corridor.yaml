# A unicycle drives to its goal past an obstacle: it must arrive within 5 s and never touch it.
name: corridor
time: {dt: 0.01, duration: 8}
robots:
  - {model: unicycle, radius: 0.2, position: [0, 0], heading: 0}
obstacles:
  - {center: [4, 2], radius: 0.5}
controller: {type: potential_field, goal: [6, 6], alpha: 1, beta: 1, k1: 1, k2: 10}
expect:
  - no_collision
  - {min_clearance: {at_least: 0.2}}
  - {reach_goal: {within: 5, tolerance: 0.3}}
