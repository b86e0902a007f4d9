name: x
goal: []
