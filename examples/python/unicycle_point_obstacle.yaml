# The lab's unicycle past a point obstacle, driven by the potential field and tracker written in
# Python (potential_field.py registers them as student_potential_field). The same robot, obstacle,
# goal and gains as worlds/unicycle_point_obstacle.yaml.
name: Python unicycle around a point obstacle
seed: 1
time: {dt: 0.01, duration: 30}
obstacles:
  - {center: [4, 4], radius: 0}
robots:
  - model: unicycle
    radius: 0.05
    position: [2, 1]
    speed: 1
    heading: 0.7853981633974483
controller: {type: student_potential_field, goal: [6, 6], alpha: 1, beta: 1, k1: 1, k2: 10}
