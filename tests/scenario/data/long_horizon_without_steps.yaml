name: long_horizon_without_steps
category: long_horizon
instructions:
  - "Put the red cube on the blue cube, then put the green cube on it."
  - "First place the red cube onto the blue cube. After that, set the green cube on the red cube."
  - "Stack the red cube on the blue cube and then the green cube on the red cube."
  - "Begin by putting the red cube on the blue cube; when that is done, put the green cube on it."
  - "Step one: red cube on blue cube. Step two: green cube on red cube."
goal:
  - stacked: {objects: [blue_cube, red_cube, green_cube]}
