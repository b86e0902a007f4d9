name: off_table
scene:
  objects:
    beer can: {position: [1.5, 0.0]}
goal:
  - on_table: {object: beer_can}
