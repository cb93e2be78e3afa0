name: seed
time: {dt: 0.01, duration: 1}
robots:
  - {model: single_integrator, count: 3, position: [[0, 0], [1, 0], [1, 1]]}
network: {type: graph, edges: [[0, 1], [1, 2], [2, 0]], weights: [1, 2, -1]}
controller: {type: consensus}
