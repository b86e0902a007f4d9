# A single_arm family whose side constraints put the cube and its reference on opposite sides:
# no zones draw lets one arm do it, so the file must fail to load at the randomize block.
name: undrawable
category: single_arm
instructions: ["Put the red cube on the blue cube.", "Stack the red cube on the blue cube.", "The red cube goes onto the blue cube.", "Set the red cube on the blue cube.", "Place the red cube on top of the blue cube."]
scene:
  objects:
    red_cube: {position: [0.50, -0.475]}
    blue_cube: {position: [0.60, -0.40]}
  randomize: {draw: zones, opposite_sides: [[red_cube, blue_cube]]}
goal:
  - on_top: {object: red_cube, reference: blue_cube}
