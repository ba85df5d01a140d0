# Aluminium alloy 2024-T81: the study's single-wall plate (2 mm) and Whipple bumper (1.6 mm).
# Values and tags follow reference/materials.md (sections 2, 3, 4, 5, 9); every value says
# where it comes from. Tags: R read in a public copy, L literature value as usually quoted
# (primary not re-read), D derived here, A assumption / estimate.
schema_version: 1
name: Al2024-T81
aliases: [2024-T81, AA2024-T81, aluminium-2024-T81]
description: >-
  Aluminium 2024-T81 sheet/plate, MatWeb/ASM handbook values (what SPHC used: the study's
  Eq. (7) reproduces with rho 2.78 g/cm^3, BH 128, E 72.4 GPa), Steinberg 2024-T4 EOS with
  the MatWeb density, phase data of pure aluminium with the alloy solidus as melt onset.
date: 2026-12-13
references:
  - {key: MatWeb, citation: "MatWeb / ASM data sheet, aluminum 2024-T81 (asm.matweb.com, MA2024T81)"}
  - {key: ASM, citation: "ASM Metals Handbook Desk Edition, aluminium alloy property table"}
  - {key: pyBLOSSUM, citation: "shannonjryan/pyBLOSSUM data/material_data.csv (public repository)"}
  - {key: Steinberg, citation: "D. J. Steinberg, Equation of State and Strength Properties of Selected Materials, LLNL UCRL-MA-106439 Change 1 (1996); table as transcribed in irisvogon/vogon_1002 FronTier mg-eos.c"}
  - {key: CRC, citation: "CRC Handbook of Chemistry and Physics (pure aluminium data)"}
  - {key: NIST-ASD, citation: "NIST Atomic Spectra Database, ionisation energies and ground terms of Al I-IV"}
  - {key: Melosh89, citation: "H. J. Melosh, Impact Cratering (1989), Table AII.3; christophmschaefer/miluphcuda aluminum.till.cfg"}
  - {key: sheet, citation: "sphc reference/materials.md (data sheet of this project), sections 1-9"}
notes: >-
  No Johnson-Cook or Steinberg-Guinan set has been published for 2024-T81; the blocks below
  are the engineering fallbacks of the data sheet (tag A) and must be refitted before use in
  a validation. The EOS phase parameters expansion_decay and gamma_rolloff were fixed on pure
  aluminium's 1-bar energy ladder (docs/materials.md) and are used unchanged for the alloys.

properties:
  density:            {value: 2.78 g/cm^3, tag: R, source: MatWeb (Steinberg 2024-T4 has 2.785)}
  brinell_hardness:   {value: 128, tag: R, source: MatWeb; ASM}
  youngs_modulus:     {value: 72.4 GPa, tag: R, source: pyBLOSSUM; consistent with the study's Eq. (7) (sheet finding 2)}
  shear_modulus:      {value: 28 GPa, tag: R, source: pyBLOSSUM; matmatch (Steinberg 2024-T4 G0 28.6 GPa)}
  poisson_ratio:      {value: 0.33, tag: R, source: MatWeb}
  yield_strength:     {value: 450 MPa, tag: R, source: MatWeb (ASM 65 ksi = 448 MPa)}
  ultimate_strength:  {value: 485 MPa, tag: R, source: MatWeb (ASM 70 ksi = 483 MPa)}
  elongation:         {value: 0.06, tag: R, source: ASM Desk Edition (matmatch 4-7 %)}
  shear_strength:     {value: 295 MPa, tag: R, source: pyBLOSSUM (ASM 43 ksi = 296 MPa)}
  bar_speed:          {value: 5103 m/s, tag: D, source: "sqrt(E/rho) = sqrt(72.4 GPa / 2780 kg/m^3), the C of the JSC equations"}
  p_min:              {value: -1.3 GPa, tag: D, source: "minus the spall strength: the tension a rear wall sustains at impact strain rates (docs/materials.md, 'Tension'); SPHC used minus the yield strength, -450 MPa (sheet finding 7)"}
  spall_strength:     {value: 1.3 GPa, tag: L, source: "2024-family plate-impact data (Rosenberg et al. 1983; Kanel compilations), approximate 1.2-1.5 GPa"}
  specific_heat:      {value: 875 J/(kg*K), tag: R, source: MatWeb (100 C)}
  thermal_conductivity: {value: 151 W/(m*K), tag: R, source: MatWeb (T6/T8x tempers)}
  thermal_expansion:  {value: 23.2e-6 1/K, tag: R, source: MatWeb 20-100 C}
  solidus:            {value: 775 K, tag: R, source: MatWeb (502 C)}
  liquidus:           {value: 911 K, tag: R, source: MatWeb (638 C)}
  latent_heat_fusion: {value: 3.90e5 J/kg, tag: R, source: MakeItFrom (approximate)}

eos:
  sphc:
    c0:               {value: 5328 m/s, tag: L, source: Steinberg 2024-T4 (McQueen et al. 1970; Meyers 1994 Tab. 4.1)}
    s1:               {value: 1.338, tag: L, source: Steinberg 2024-T4}
    gamma0:           {value: 2.00, tag: L, source: Steinberg 2024-T4}
    gamma_gruen:      {value: 0.48, tag: D, source: "= Steinberg b (sheet finding 1: Gamma = b + (gamma0 - b) rho0/rho)"}
    gamma1:           {value: 1.52, tag: D, source: "= gamma0 - b (sheet finding 1)"}
    cv:               {value: 863 J/(kg*K), tag: L, source: Steinberg 2024-T4 (his C_p; MatWeb c_p 875)}
    T_melt:           {value: 775 K, tag: R, source: MatWeb solidus (melt onset; sheet s.5)}
    melt_curve:       {value: steinberg_guinan, tag: A, source: "SG melt law shifted through the 1-bar melt point (sheet finding 5)"}
    melt_Tm0:         {value: 1220 K, tag: L, source: Steinberg 2024-T4 melt law (not the 1-bar melting point)}
    melt_a:           {value: 1.5, tag: L, source: Steinberg 2024-T4}
    melt_gamma:       {value: 2.0, tag: L, source: Steinberg 2024-T4}
    L_fusion:         {value: 3.90e5 J/kg, tag: R, source: MakeItFrom (alloy)}
    T_vap:            {value: 2792 K, tag: L, source: CRC pure aluminium normal boiling point}
    L_vap:            {value: 1.090e7 J/kg, tag: L, source: CRC pure aluminium (294 kJ/mol)}
    atomic_mass:      {value: 26.9815385 g/mol, tag: R, source: pure aluminium (vapour of the alloy treated as Al)}
    molecular:        {value: false, tag: D, source: "Al vapour is atomic (Al2 D0 ~1.3 eV, negligible; sheet s.6.5)"}
    ionisation_energies: {value: [5.985769 eV, 18.82855 eV, 28.447642 eV], tag: L, source: "NIST-ASD Al I-III (cross-checked against kJ/mol values, sheet s.6.3)"}
    statistical_weights: {value: [6, 1, 2, 1], tag: L, source: "NIST-ASD ground terms Al I 2P, Al II 1S, Al III 2S, Al IV 1S"}
    z_max:            {value: 3, tag: D, source: three valence electrons; the L shell (120 eV) is a large gap (sheet s.6.3)}
    T_low:            {value: 8000 K, tag: A, source: "onset of ionisation, Zbar ~ 0.1 at 1e-4..1e-3 g/cm^3 (sheet s.6.7)"}
    T_high:           {value: 75000 K, tag: A, source: "Zbar ~ 2.9 at 1e-3 g/cm^3 (sheet s.6.7)"}
    expansion_decay:  {value: 0.3, tag: D, source: fixed on pure-Al 1-bar energy ladder (docs/materials.md)}
    gamma_rolloff:    {value: 10.0, tag: D, source: fixed on pure-Al 1-bar energy ladder (docs/materials.md)}
  mie_gruneisen:
    c0:               {value: 5328 m/s, tag: L, source: Steinberg 2024-T4}
    s1:               {value: 1.338, tag: L, source: Steinberg 2024-T4}
    gamma0:           {value: 2.00, tag: L, source: Steinberg 2024-T4}
    b:                {value: 0.48, tag: L, source: Steinberg 2024-T4}
    cv:               {value: 863 J/(kg*K), tag: L, source: Steinberg 2024-T4}
  tillotson:
    A:                {value: 75.2 GPa, tag: R, source: Melosh89 aluminium (cross-check EOS; pure Al set used for the alloy)}
    B:                {value: 65.0 GPa, tag: R, source: Melosh89}
    E0:               {value: 5.0 MJ/kg, tag: R, source: Melosh89}
    E_iv:             {value: 3.0 MJ/kg, tag: R, source: Melosh89 (Spheral uses 2.7)}
    E_cv:             {value: 13.9 MJ/kg, tag: R, source: Melosh89 (Spheral uses 14.1)}
    a:                {value: 0.5, tag: R, source: Melosh89}
    b:                {value: 1.63, tag: R, source: Melosh89}
    alpha:            {value: 5.0, tag: R, source: Melosh89}
    beta:             {value: 5.0, tag: R, source: Melosh89}
    cv:               {value: 863 J/(kg*K), tag: L, source: Steinberg 2024-T4 (temperature estimate only)}

strength:
  elastic_plastic:
    shear_modulus:    {value: 28 GPa, tag: R, source: pyBLOSSUM; matmatch}
    yield_stress:     {value: 450 MPa, tag: R, source: MatWeb 0.2 % yield}
    fracture_stress:  {value: 1.3 GPa, tag: L, source: "spall strength (the property spall_strength); SPHC fractured at the UTS, 485 MPa"}
  sphc_rate:
    shear_modulus:    {value: 28 GPa, tag: R, source: pyBLOSSUM}
    yield:            {value: 450 MPa, tag: R, source: MatWeb 0.2 % yield}
    uts:              {value: 485 MPa, tag: R, source: MatWeb ultimate tensile strength}
    fracture_strain:  {value: 0.06, tag: R, source: ASM elongation at break}
    fracture_stress:  {value: 1.3 GPa, tag: L, source: "spall strength (the property spall_strength); SPHC fractured at the UTS, 485 MPa"}
    C:                {value: 0.015, tag: A, source: "ln-rate coefficient as 2024-T351 Johnson-Cook C (SPHC's companion paper not at hand)"}
    epsdot0:          {value: 1 1/s, tag: A, source: reference strain rate of the ln-rate law}
  johnson_cook:
    shear_modulus:    {value: 28 GPa, tag: R, source: pyBLOSSUM}
    A:                {value: 450 MPa, tag: A, source: "engineering fallback = yield (sheet s.4.1); refit before use"}
    B:                {value: 150 MPa, tag: A, source: "true UTS ~510 MPa at eps ~0.05 (sheet s.4.1)"}
    n:                {value: 0.4, tag: A, source: sheet s.4.1 fallback}
    C:                {value: 0.015, tag: A, source: as 2024-T351 (sheet s.4.1 fallback)}
    m:                {value: 1.0, tag: A, source: sheet s.4.1 fallback}
    Tm:               {value: 775 K, tag: R, source: MatWeb solidus}
    Troom:            {value: 294 K, tag: L, source: Johnson & Cook 1983 convention}
    epsdot0:          {value: 1 1/s, tag: L, source: Johnson & Cook 1983 convention}
  steinberg_guinan:
    G0:               {value: 28.6 GPa, tag: L, source: Steinberg 2024-T4}
    Y0:               {value: 0.45 GPa, tag: A, source: "2024-T4 set with Y0 raised to the T81 yield (sheet s.4.3 fallback)"}
    Ymax:             {value: 0.76 GPa, tag: L, source: Steinberg 2024-T4}
    beta:             {value: 10.0, tag: A, source: "chosen so that Y(eps_p = 0.05) = UTS 485 MPa with n = 0.185 (sheet s.4.3 fallback)"}
    n:                {value: 0.185, tag: L, source: Steinberg 2024-T4}
    A:                {value: 6.52e-11, tag: L, source: "Steinberg 2024-T4, G'_P/G0 in 1/Pa (6.52 /Mbar); bare SI number as the plugin takes it"}
    B:                {value: 6.16e-4, tag: L, source: "Steinberg 2024-T4, -G'_T/G0 in 1/K"}
    Tm0:              {value: 1220 K, tag: L, source: Steinberg 2024-T4 melt law}
    gamma0:           {value: 2.0, tag: L, source: Steinberg 2024-T4}
    a:                {value: 1.5, tag: L, source: Steinberg 2024-T4}

default_eos: sphc
default_strength: elastic_plastic
