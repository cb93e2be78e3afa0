# Flocking among obstacles, towards a goal: 100 double integrators (radius 0.2 m) cross a staggered
# field of 16 circular obstacles to the goal [60, 5]. Reynolds' three rules over a radius network,
# plus -beta grad U_rep from each obstacle's perimeter (Khatib's potential, 2 m of influence) and a
# navigational feedback to the goal. Box2D checks every contact: there is none; without `avoid`
# (--set controller.avoid=null) the flock ploughs into the obstacles.
name: Reynolds flocking among obstacles
seed: 9
time: {dt: 0.01, duration: 100}
obstacles:
  - {center: [20, -4], radius: 1.2}
  - {center: [20, 1], radius: 1.2}
  - {center: [20, 6], radius: 1.2}
  - {center: [20, 11], radius: 1.2}
  - {center: [27, -1.5], radius: 1.2}
  - {center: [27, 3.5], radius: 1.2}
  - {center: [27, 8.5], radius: 1.2}
  - {center: [27, 13.5], radius: 1.2}
  - {center: [34, -4], radius: 1.2}
  - {center: [34, 1], radius: 1.2}
  - {center: [34, 6], radius: 1.2}
  - {center: [34, 11], radius: 1.2}
  - {center: [41, -1.5], radius: 1.2}
  - {center: [41, 3.5], radius: 1.2}
  - {center: [41, 8.5], radius: 1.2}
  - {center: [41, 13.5], radius: 1.2}
robots:
  - model: double_integrator
    radius: 0.2
    count: 100
    position: {lattice: {min: [0, 0], max: [10, 10], jitter: 0.5}}
    velocity: [0, 0]
network: {type: radius, rho: 2.5}
controller:
  type: flocking
  alpha: 0.5
  beta: 0.02
  gamma: 2
  separation: {kind: power, n: 1}
  avoid: {beta: 2, kind: khatib, influence: 2}
  goal: {position: [60, 5], gain: 0.06, damping: 1.2}
