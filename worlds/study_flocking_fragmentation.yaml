# Study: does the flock break up? R1 + R2 + R3 on a radius network from uniform random starts,
# over the communication radius rho and the separation gain gamma, 20 seeds each (4 × 4 × 20 = 320
# runs). A small rho leaves robots out of earshot and the flock ends in pieces; a strong gamma
# spreads the robots until neighbours fall out of range. sweep.png draws the components against
# rho, one line per gamma with its 95% band; sweep_heatmap.png the mean components and the share
# of runs that ended fragmented over the rho × gamma grid.
name: Flock fragmentation against rho and gamma, 20 seeds
seed: 1
time: {dt: 0.01, duration: 20}
robots:
  - model: double_integrator
    radius: 0.1
    count: 20
    position: {uniform: {min: [-5, -5], max: [5, 5]}}
    velocity: {normal: {mean: [1, 0.5], std: 1}}
network: {type: radius, rho: 3}
controller: {type: flocking, alpha: 1, beta: 0.5, gamma: 0.5, separation: {kind: power, n: 1}}
sweep:
  vary:
    - key: network.rho
      values: [1.5, 2, 3, 4.5]
    - key: controller.gamma
      values: [0.2, 0.5, 1, 2]
  seeds: 1:20
