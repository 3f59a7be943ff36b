strategy: rrt
filter: {bandwidth: 0.35}
