# Aluminium alloy 2024 as the study's Whipple projectile spheres. The study says only "2024";
# we take the T351/T4 temper (solution treated, naturally aged; T351 is T4 stress-relieved by
# stretching, mechanically the same): it is the temper of the published Johnson-Cook set and
# of Steinberg's 2024-T4 EOS/strength data (reference/materials.md section 9, "Al2024").
# Tags: R read in a public copy, L literature value as usually quoted, D derived, A assumption.
schema_version: 1
name: Al2024-T351
aliases: [Al2024, "2024", 2024-T351, AA2024-T351]
description: >-
  Aluminium 2024-T351 (T4 family), the temper assumed for the study's 2024 projectiles:
  MatWeb/ASM handbook values, Steinberg 2024-T4 EOS and Steinberg-Guinan strength,
  Johnson-Cook 2024-T351 flow and damage, phase data of pure aluminium with the alloy solidus.
date: 2026-12-13
references:
  - {key: MatWeb, citation: "MatWeb / ASM data sheet, aluminum 2024-T4 / T351 (asm.matweb.com, MA2024T4)"}
  - {key: ASM, citation: "ASM Metals Handbook Desk Edition, aluminium alloy property table"}
  - {key: pyBLOSSUM, citation: "shannonjryan/pyBLOSSUM data/material_data.csv (public repository)"}
  - {key: Steinberg, citation: "D. J. Steinberg, Equation of State and Strength Properties of Selected Materials, LLNL UCRL-MA-106439 Change 1 (1996); EOS table as transcribed in irisvogon/vogon_1002 FronTier mg-eos.c"}
  - {key: JC83, citation: "G. R. Johnson, W. H. Cook, 7th Int. Symp. Ballistics (1983)"}
  - {key: JC85, citation: "G. R. Johnson, W. H. Cook, Eng. Fract. Mech. 21 (1985) 31"}
  - {key: CRC, citation: "CRC Handbook of Chemistry and Physics (pure aluminium data)"}
  - {key: NIST-ASD, citation: "NIST Atomic Spectra Database, ionisation energies and ground terms of Al I-IV"}
  - {key: Melosh89, citation: "H. J. Melosh, Impact Cratering (1989), Table AII.3; christophmschaefer/miluphcuda aluminum.till.cfg"}
  - {key: sheet, citation: "sphc reference/materials.md (data sheet of this project), sections 1-9"}
notes: >-
  T3 values for comparison (sheet s.3): yield 345 MPa, UTS 483 MPa, elongation 18 %.
  The Johnson-Cook set often labelled "2024-T351" with A 369 MPa is Lesuer's 2024-T3 set.

properties:
  density:            {value: 2.78 g/cm^3, tag: R, source: MatWeb T4 (Steinberg 2024-T4 has 2.785)}
  brinell_hardness:   {value: 120, tag: R, source: MatWeb / ASM}
  youngs_modulus:     {value: 73.1 GPa, tag: R, source: MatWeb (pyBLOSSUM 72.4 GPa)}
  shear_modulus:      {value: 28 GPa, tag: R, source: pyBLOSSUM}
  poisson_ratio:      {value: 0.33, tag: R, source: MatWeb}
  yield_strength:     {value: 324 MPa, tag: R, source: ASM table / MatWeb T4-T351}
  ultimate_strength:  {value: 469 MPa, tag: R, source: ASM table / MatWeb T4}
  elongation:         {value: 0.19, tag: R, source: MatWeb T4 (19-20 %)}
  shear_strength:     {value: 285 MPa, tag: R, source: pyBLOSSUM}
  bar_speed:          {value: 5128 m/s, tag: D, source: sqrt(E/rho) = sqrt(73.1 GPa / 2780 kg/m^3)}
  p_min:              {value: -1.3 GPa, tag: D, source: "minus the spall strength: the tension a rear wall sustains at impact strain rates (docs/materials.md, 'Tension'); SPHC used minus the yield strength, -324 MPa (sheet finding 7)"}
  spall_strength:     {value: 1.3 GPa, tag: L, source: "2024-family plate-impact data, approximate 1.2-1.5 GPa (Rosenberg et al. 1983; Kanel)"}
  specific_heat:      {value: 875 J/(kg*K), tag: R, source: btimetals 2024 sheet; MatWeb}
  thermal_conductivity: {value: 120 W/(m*K), tag: R, source: MatWeb T3/T4}
  thermal_expansion:  {value: 23.2e-6 1/K, tag: R, source: MatWeb 20-100 C}
  solidus:            {value: 775 K, tag: R, source: MatWeb (502 C)}
  liquidus:           {value: 911 K, tag: R, source: MatWeb (638 C)}
  latent_heat_fusion: {value: 3.90e5 J/kg, tag: R, source: MakeItFrom (approximate)}

eos:
  sphc:
    c0:               {value: 5328 m/s, tag: L, source: Steinberg 2024-T4}
    s1:               {value: 1.338, tag: L, source: Steinberg 2024-T4}
    gamma0:           {value: 2.00, tag: L, source: Steinberg 2024-T4}
    gamma_gruen:      {value: 0.48, tag: D, source: "= Steinberg b (sheet finding 1)"}
    gamma1:           {value: 1.52, tag: D, source: "= gamma0 - b (sheet finding 1)"}
    cv:               {value: 863 J/(kg*K), tag: L, source: Steinberg 2024-T4 (his C_p)}
    T_melt:           {value: 775 K, tag: R, source: MatWeb solidus (melt onset)}
    melt_curve:       {value: steinberg_guinan, tag: A, source: "SG melt law shifted through the 1-bar melt point (sheet finding 5)"}
    melt_Tm0:         {value: 1220 K, tag: L, source: Steinberg 2024-T4 melt law}
    melt_a:           {value: 1.5, tag: L, source: Steinberg 2024-T4}
    melt_gamma:       {value: 2.0, tag: L, source: Steinberg 2024-T4}
    L_fusion:         {value: 3.90e5 J/kg, tag: R, source: MakeItFrom (alloy)}
    T_vap:            {value: 2792 K, tag: L, source: CRC pure aluminium normal boiling point}
    L_vap:            {value: 1.090e7 J/kg, tag: L, source: CRC pure aluminium (294 kJ/mol)}
    atomic_mass:      {value: 26.9815385 g/mol, tag: R, source: pure aluminium (the alloy's vapour treated as Al)}
    molecular:        {value: false, tag: D, source: "Al vapour is atomic (sheet s.6.5)"}
    ionisation_energies: {value: [5.985769 eV, 18.82855 eV, 28.447642 eV], tag: L, source: "NIST-ASD Al I-III (sheet s.6.3)"}
    statistical_weights: {value: [6, 1, 2, 1], tag: L, source: "NIST-ASD ground terms of Al I-IV"}
    z_max:            {value: 3, tag: D, source: three valence electrons (sheet s.6.3)}
    T_low:            {value: 8000 K, tag: A, source: "onset of ionisation (sheet s.6.7)"}
    T_high:           {value: 75000 K, tag: A, source: "Zbar ~ 2.9 at 1e-3 g/cm^3 (sheet s.6.7)"}
    expansion_decay:  {value: 0.3, tag: D, source: fixed on the pure-Al 1-bar energy ladder (docs/materials.md)}
    gamma_rolloff:    {value: 10.0, tag: D, source: fixed on the pure-Al 1-bar energy ladder (docs/materials.md)}
  mie_gruneisen:
    c0:               {value: 5328 m/s, tag: L, source: Steinberg 2024-T4}
    s1:               {value: 1.338, tag: L, source: Steinberg 2024-T4}
    gamma0:           {value: 2.00, tag: L, source: Steinberg 2024-T4}
    b:                {value: 0.48, tag: L, source: Steinberg 2024-T4}
    cv:               {value: 863 J/(kg*K), tag: L, source: Steinberg 2024-T4}
  tillotson:
    A:                {value: 75.2 GPa, tag: R, source: Melosh89 aluminium (pure-Al set)}
    B:                {value: 65.0 GPa, tag: R, source: Melosh89}
    E0:               {value: 5.0 MJ/kg, tag: R, source: Melosh89}
    E_iv:             {value: 3.0 MJ/kg, tag: R, source: Melosh89}
    E_cv:             {value: 13.9 MJ/kg, tag: R, source: Melosh89}
    a:                {value: 0.5, tag: R, source: Melosh89}
    b:                {value: 1.63, tag: R, source: Melosh89}
    alpha:            {value: 5.0, tag: R, source: Melosh89}
    beta:             {value: 5.0, tag: R, source: Melosh89}
    cv:               {value: 863 J/(kg*K), tag: L, source: Steinberg 2024-T4 (temperature estimate only)}

strength:
  elastic_plastic:
    shear_modulus:    {value: 28 GPa, tag: R, source: pyBLOSSUM}
    yield_stress:     {value: 324 MPa, tag: R, source: ASM / MatWeb T4-T351}
    fracture_stress:  {value: 1.3 GPa, tag: L, source: "spall strength (the property spall_strength); SPHC fractured at the UTS, 469 MPa"}
  sphc_rate:
    shear_modulus:    {value: 28 GPa, tag: R, source: pyBLOSSUM}
    yield:            {value: 324 MPa, tag: R, source: ASM / MatWeb T4-T351}
    uts:              {value: 469 MPa, tag: R, source: ASM / MatWeb T4}
    fracture_strain:  {value: 0.19, tag: R, source: MatWeb T4 elongation}
    fracture_stress:  {value: 1.3 GPa, tag: L, source: "spall strength (the property spall_strength); SPHC fractured at the UTS, 469 MPa"}
    C:                {value: 0.015, tag: L, source: JC83 2024-T351 strain-rate coefficient}
    epsdot0:          {value: 1 1/s, tag: L, source: JC83 convention}
  johnson_cook:
    shear_modulus:    {value: 28 GPa, tag: R, source: pyBLOSSUM}
    A:                {value: 265 MPa, tag: L, source: JC83 2024-T351}
    B:                {value: 426 MPa, tag: L, source: JC83 2024-T351}
    n:                {value: 0.34, tag: L, source: JC83 2024-T351}
    C:                {value: 0.015, tag: L, source: JC83 2024-T351}
    m:                {value: 1.00, tag: L, source: JC83 2024-T351}
    Tm:               {value: 775 K, tag: L, source: JC83 2024-T351}
    Troom:            {value: 294 K, tag: L, source: JC83}
    epsdot0:          {value: 1 1/s, tag: L, source: JC83}
    D1:               {value: 0.13, tag: L, source: JC85 2024-T351}
    D2:               {value: 0.13, tag: L, source: JC85 2024-T351}
    D3:               {value: -1.50, tag: L, source: JC85 2024-T351}
    D4:               {value: 0.011, tag: L, source: JC85 2024-T351}
    D5:               {value: 0.0, tag: L, source: JC85 2024-T351}
  steinberg_guinan:
    G0:               {value: 28.6 GPa, tag: L, source: Steinberg 2024-T4}
    Y0:               {value: 0.26 GPa, tag: L, source: Steinberg 2024-T4}
    Ymax:             {value: 0.76 GPa, tag: L, source: Steinberg 2024-T4}
    beta:             {value: 310.0, tag: L, source: Steinberg 2024-T4}
    n:                {value: 0.185, tag: L, source: Steinberg 2024-T4}
    A:                {value: 6.52e-11, tag: L, source: "Steinberg 2024-T4, G'_P/G0 in 1/Pa (6.52 /Mbar); bare SI number"}
    B:                {value: 6.16e-4, tag: L, source: "Steinberg 2024-T4, -G'_T/G0 in 1/K"}
    Tm0:              {value: 1220 K, tag: L, source: Steinberg 2024-T4 melt law}
    gamma0:           {value: 2.0, tag: L, source: Steinberg 2024-T4}
    a:                {value: 1.5, tag: L, source: Steinberg 2024-T4}

default_eos: sphc
default_strength: elastic_plastic
