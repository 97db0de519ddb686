# The built-in wall-ahead scenario (randomised by --seed), with its wall replaced by a brick wall 2 m ahead.
base: wall-ahead
scene:
  walls:
    - {centre: [2.05, 0.0], width_m: 3.0, height_m: 1.2, thickness_m: 0.1,
       material: {texture: bricks, colour: [0.55, 0.25, 0.18], second_colour: [0.75, 0.73, 0.68], scale_m: 0.25}}
