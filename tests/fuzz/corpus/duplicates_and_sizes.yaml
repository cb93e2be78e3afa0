name: dup
name: dup
time: {dt: 0.01, duration: 1e13}
robots:
  - {model: unicycle, count: 100000000, position: {normal: {mean: [0, 0], std: -1}}}
