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
# Impact scenarios take three block time-step levels unless run.step_levels says
# otherwise (step_levels: 1 is the global step; docs/physics.md, docs/impact.md).
run: {t_end: "10 us", output_every: "0.5 us"}
output: {dir: single_wall_4600}
