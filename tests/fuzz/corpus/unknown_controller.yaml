name: seed
time: {dt: 0.01, duration: 1}
robots:
  - {model: unicycle, position: [0, 0]}
controller: {type: rendezvous, gain: 2}
