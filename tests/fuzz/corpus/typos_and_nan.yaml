name: seed
time: {dt: 0.01, duration: 1}
robots:
  - {model: unicycle, position: [0, 0]}
controller: {type: potential_field, goal: [0, 0], bta: 2, alpha: .inf, vmax: .nan}
view: {min: [1, 1], max: [0, 0]}
