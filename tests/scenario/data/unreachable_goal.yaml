name: unreachable_goal
goal:
  - right_of: {object: green_cube, reference: purple_cube, min: 0.25, max: 0.40}
