name: analyses, metrics and drawings
time: {dt: 0.1, duration: 1}
robots:
  - {model: single_integrator, radius: 0, position: [[0, 0], [1, 0], [0, 1]]}
network: {type: graph, named: path}
analysis: [{consensus: {gain: 2, tolerance: 1e-4}}, flocking, {navigation: {goal: [1, 1], tolerance: 0.2}}]
metrics: [no_such_metric]
draw:
  - {polyline: [[1, 0], [0, 1], [-1, 0]], closed: true, label: square}
  - {points: [[2, 2]], label: waypoint}
  - {circle: {center: [0, 0], radius: 3}}
  - {network: final}
