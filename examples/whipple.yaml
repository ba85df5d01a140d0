# Whipple shield (the study's Whipple runs, ~5,300 particles): a 2024 aluminium sphere
# hits a 1.6 mm 2024-T81 bumper; 120 mm behind it a 3.2 mm 2219-T87 rear wall.
# Bumper 9 particles thick, rear wall 15, projectile spacing ratio in 0.75-1.0 as in the
# study. Failure = perforation of, or detached spall from, the back of the rear wall.
# The rear wall is on hold (inactive) until the debris cloud approaches it.
#   sphc ballistic-limit examples/whipple.yaml --velocities "3,5,7,10 km/s"
title: "Whipple shield: 5 mm 2024 sphere, 7 km/s, 1.6 mm 2024-T81 / 120 mm / 3.2 mm 2219-T87"
geometry: cylindrical
scenario:
  projectile: {material: "2024", diameter: "5 mm", velocity: "7 km/s"}
  walls:
    - {name: bumper, material: 2024-T81, thickness: "1.6 mm", radius: "40 mm", particles: 9}
    - {name: rear_wall, material: 2219-T87, thickness: "3.2 mm", radius: "40 mm",
       standoff: "120 mm", particles: 15}
  resolution: {size_ratio: [0.75, 1.0], target_ratio: 0.85}
  savers: {hold_rear_wall: true, drop_bodies: true, absorbing_boundary: true, margin: "20 mm"}
# Impact scenarios take three block time-step levels unless run.step_levels says
# otherwise (step_levels: 1 is the global step; docs/physics.md, docs/impact.md).
run: {t_end: "40 us", output_every: "2 us"}
output: {dir: whipple}
