name: seed
time: {dt: 0.01, duration: 1}
robots:
  - {model: unicycle, radius: -1, position: [0, 0]}
controller: {type: potential_field, goal: [0, 0]}
