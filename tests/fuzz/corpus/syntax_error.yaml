name: [unterminated
time: {dt: 0.1
