name: seed
time: {dt: 0.01, duration: 1}
robots:
  - {model: unicycle, position: [0, 0]}
sweep: {key: robots[0].count, values: [1, "two", [3]]}
