# Study: time to consensus against N, over 30 random starts. All-to-all with k = 1 has lambda2 = N,
# so the disagreement decays at about N per second and the time to reach the tolerance falls like
# 1/N; the seeds spread it by how far apart the robots happen to start. `swarmbox sweep` runs the
# 5 × 30 = 150 runs (seconds; `mpirun -n K swarmbox sweep ...` spreads them over K ranks) and
# writes sweep_stats.csv (each N's mean, deviation and 95% interval) and sweep.png (a band).
name: Time to consensus against N, 30 seeds
seed: 1
time: {dt: 0.001, duration: 4}
physics: euler
robots:
  - model: single_integrator
    radius: 0
    count: 5
    position: {uniform: {min: [-5, -5], max: [5, 5]}}
network: {type: complete}
controller: {type: consensus, gain: 1}
sweep:
  vary:
    - key: robots[0].count
      values: [5, 10, 20, 50, 100]
  seeds: 1:30
