#set controller.beta=20
#set robots[0].heading=3.14159
name: seed
time: {dt: 0.01, duration: 1}
robots:
  - {model: unicycle, position: [2, 1], speed: 1, heading: 0.78}
obstacles:
  - {center: [4, 4], radius: 0.2}
controller: {type: potential_field, goal: [6, 6], repulsive: {kind: khatib, influence: 1}}
