# Lab, flocking: R1 + R2 + R3 with radius-limited communication (robots hear each other closer than
# rho). With rho = 4.5 m the 20 robots stay one flock; `swarmbox sweep` compares rho = 2, 3, 4.5: the
# smaller rho, the more pieces the flock breaks into (components.png, sweep.png).
# Its velocities are still 0.013 m/s apart at the end, short of the 1e-3 m/s the analysis calls
# aligned: `swarmbox test` lists that as unchecked; the check is that the flock stays connected.
name: Radius-limited flocking, N = 20
seed: 20
time: {dt: 0.01, duration: 30}
robots:
  - model: double_integrator
    radius: 0.1
    count: 20
    position: {lattice: {min: [-5, -5], max: [5, 5], jitter: 0.8}}
    velocity: {normal: {mean: [1, 0.5], std: 1}}
network: {type: radius, rho: 4.5}
controller: {type: flocking, alpha: 1, beta: 0.5, gamma: 0.5, separation: {kind: power, n: 1}}
sweep:
  key: network.rho
  values: [2, 3, 4.5]
# what the lab states, checked by `swarmbox test worlds/`
expect: [no_collision, {flock: {connected: true}}]
