name: seed
time: {dt: 0.01, duration: 1}
robots: []
controller: {type: potential_field, goal: [0, 0]}
