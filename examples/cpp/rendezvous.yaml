# The example project's world: 16 single-integrator bodies (radius 0.1 m) on a jittered lattice
# meet under the user's rendezvous controller, Box2D checking every contact.
name: Rendezvous with collision avoidance
seed: 11
time: {dt: 0.02, duration: 20}
physics: box2d
robots:
  - model: single_integrator
    radius: 0.1
    count: 16
    position: {lattice: {min: [0, 0], max: [8, 8], jitter: 0.5}}
controller: {type: rendezvous, gain: 0.5, rho: 20, avoid: 0.5, safety: 0.3, vmax: 1}
