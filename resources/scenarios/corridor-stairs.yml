# A corridor with a short flight of stairs and a person coming the other way (docs/simulation.md).
# Colours are [r, g, b] in 0..1; lengths in metres, angles in degrees.
name: corridor-stairs
camera: walking
auto_climb: true
mount: {height_m: 0.45, pitch_deg: 12, hfov_deg: 56}
gait: {step_frequency_hz: 1.5, stride_m: 0.08}
effects: on
scene:
  floor: {texture: tiles, colour: [0.85, 0.82, 0.75], second_colour: [0.5, 0.5, 0.5], scale_m: 0.3, contrast: 0.5}
  light: {direction: [0.4, 0.2, -1.0], directional: 0.7, ambient: 0.4, shadows: true}
  walls:
    - {centre: [2.5, 0.75], yaw_deg: 90, width_m: 5.0, height_m: 1.4, material: {texture: plaster, colour: [0.9, 0.88, 0.8]}}
    - {centre: [2.5, -0.75], yaw_deg: 90, width_m: 5.0, height_m: 1.4, material: {texture: bricks, colour: [0.6, 0.3, 0.2]}}
  stairs:
    - start: [1.6, 0.0]
      steps: 4
      riser_m: 0.05
      tread_m: 0.14
      width_m: 1.3
      landing_m: 1.0
      tread_material: {texture: wood, colour: [0.6, 0.42, 0.25]}
      riser_material: {texture: plaster, colour: [0.95, 0.95, 0.92]}
  movers:
    - {id: 1, kind: human, path: [[4.0, 0.2], [1.0, 0.2]], speed_mps: 0.5, height_m: 1.0, loop: true,
       material: {texture: flat, colour: [0.2, 0.3, 0.7]}, second_material: {texture: flat, colour: [0.9, 0.75, 0.6]}}
