# Single wall, ~4,600 particles (the study's fine resolution): wall 34 particles thick.
# Same impact as single_wall_950.yaml.
title: "Single wall, ~4,600 particles: 1 mm 6061-T6 sphere, 7 km/s, 2 mm 2024-T81"
geometry: cylindrical
scenario:
  projectile: {material: 6061-T6, diameter: "1 mm", velocity: "7 km/s"}
  walls:
    - {name: plate, material: 2024-T81, thickness: "2 mm", radius: "7.5 mm"}
  resolution: {wall_particles: 34}
  t_end: "10 us"
# add step_levels: 3 to run: for block time steps (about 1.4x (single wall) and 1.9x
# (Whipple) faster on two cores; docs/physics.md, "Block time steps", docs/impact.md)
run: {t_end: "10 us", output_every: "0.5 us"}
output: {dir: single_wall_4600}
