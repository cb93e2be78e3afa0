# Olfati-Saber's Algorithm 2: the same 150 agents and start as the free-flocking world, with the
# gamma-term steering the group to the goal [150, 100] (-c1 (q_i - q_r) - c2 p_i, c2 = 2 sqrt(c1)).
# Where free flocking fragments, the group objective keeps one connected alpha-lattice, which
# arrives at the goal (relative connectivity 1 at the end; lattice.png).
name: Olfati-Saber flocking to a goal (Algorithm 2)
seed: 95
time: {dt: 0.01, duration: 100}
robots:
  - model: double_integrator
    radius: 0.2
    count: 150
    position: {uniform: {min: [0, 0], max: [86, 86]}}
    velocity: {uniform: {min: [-1, -1], max: [1, 1]}}
network: {type: radius, rho: 8.4}
controller: {type: flocking, law: olfati_saber, d: 7, r: 8.4, c1_gamma: 0.05, goal: {position: [150, 100]}}
# what the lab states, checked by `swarmbox test worlds/`: aligned to 1e-3 m/s for good from
# t ≈ 53.7 s (it first dips below at 42.4 s, then rises above again until 53.7 s)
expect: [no_collision, {flock: {aligned: {within: 60, tolerance: 1e-3}}}]
