name: min_above_max
goal:
  - behind:
      object: green_cube
      reference: purple_cube
      min: 0.2
      max: 0.1
