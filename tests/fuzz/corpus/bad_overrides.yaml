#set robots[99999999999].x=1
#set physics=eulr
name: seed
time: {dt: 0.01, duration: 1}
robots:
  - {model: single_integrator, position: [0, 0]}
