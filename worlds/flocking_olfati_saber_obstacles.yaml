# Olfati-Saber's Algorithm 3, squeezing: the 150-agent flock heads for the goal [260, 50] through a
# 30 m gap between two obstacles of radius 20 m. A beta-agent on each obstacle (its nearest perimeter
# point, moving tangentially) keeps the agents d' = 4.2 m off; the flock narrows through the gap
# without touching an obstacle and re-joins beyond it as one lattice (frames draw the alpha-net).
name: Olfati-Saber squeezing between obstacles (Algorithm 3)
seed: 95
time: {dt: 0.01, duration: 120}
obstacles:
  - {center: [150, 15], radius: 20}
  - {center: [150, 85], radius: 20}
robots:
  - model: double_integrator
    radius: 0.2
    count: 150
    position: {uniform: {min: [0, 7], max: [86, 93]}}
    velocity: {uniform: {min: [-1, -1], max: [1, 1]}}
network: {type: radius, rho: 8.4}
controller: {type: flocking, law: olfati_saber, d: 7, r: 8.4, c1_gamma: 0.02, goal: {position: [260, 50]}}
