name: seed
time: {dt: 0.01, duration: 1}
robots:
  - {model: single_integrator, count: 4, position: [[0, 0], [1, 0], [1, 1], [0, 1]]}
network: {type: graph, named: cycle, directed: true}
controller: {type: consensus, form: laplacian, repulsion: {beta: 1, kind: power, n: 2}}
