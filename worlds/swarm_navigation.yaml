# A swarm of 1,000 unicycles (no inter-robot control yet) descends one potential field past nine
# circular obstacles towards a goal on the right: the renderer's and the benchmark's big world
# (BENCHMARKS.md). Robots start with random headings and are stopped by bodies they meet.
name: 1,000 unicycles in one potential field
seed: 5
time: {dt: 0.01, duration: 10}
obstacles:
  - {center: [0, 0], radius: 1}
  - {center: [6, 4], radius: 0.8}
  - {center: [-5, 6], radius: 1.2}
  - {center: [8, -6], radius: 0.6}
  - {center: [-8, -4], radius: 1}
  - {center: [3, -9], radius: 0.7}
  - {center: [-2, 10], radius: 0.5}
  - {center: [10, 10], radius: 1}
  - {center: [-10, 12], radius: 0.9}
robots:
  - model: unicycle
    radius: 0.15
    count: 1000
    position: {uniform: {min: [-25, -25], max: [-15, 25]}}
    speed: 0
    heading: {uniform: {min: -3.14159, max: 3.14159}}
controller: {type: potential_field, goal: [20, 2], alpha: 0.2, beta: 0.05, vmax: 3}
