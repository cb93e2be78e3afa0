name: seed
time: {dt: 0.01, duration: 1}
robots:
  - {model: double_integrator, count: 20, position: {uniform: {min: [0, 0], max: [10, 10]}}, velocity: {normal: {mean: [1, 0], std: 0.5}}}
network: {type: radius, rho: 9}
controller: {type: flocking, law: olfati_saber, d: 7, a: 6, goal: {position: [1, 1], gain: 2}}
