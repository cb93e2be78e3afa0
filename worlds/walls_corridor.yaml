# A potential field through a gap between two walls: each wall repels like a point obstacle at
# its point nearest the robot (docs/worlds.md, walls), and in Box2D the walls are edges a robot
# cannot cross.
name: Potential field through a gap between walls
time: {dt: 0.01, duration: 30}
walls:
  - {from: [2, -3], to: [2, -0.6]}
  - {from: [2, 0.6], to: [2, 3]}
robots:
  - model: single_integrator
    radius: 0.1
    count: 3
    position: [[0, -1.5], [0, 0.2], [0, 1.5]]
controller:
  type: potential_field
  goal: [4, 0]
  alpha: 1
  beta: 0.05
  repulsive: {kind: khatib, influence: 0.5}
  vmax: 1
expect:
  - no_collision: {between: walls}
  - reach_goal: {within: 30}
