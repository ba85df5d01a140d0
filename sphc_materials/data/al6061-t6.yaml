# Aluminium alloy 6061-T6: the study's single-wall projectile spheres.
# Tags: R read in a public copy, L literature value as usually quoted, D derived, A assumption.
schema_version: 1
name: Al6061-T6
aliases: [6061-T6, AA6061-T6, aluminium-6061-T6]
description: >-
  Aluminium 6061-T6: MatWeb handbook values (rho 2.70 g/cm^3 as SPHC used, sheet finding 2),
  Steinberg 6061-T6 EOS with the MatWeb density, Steinberg-Guinan and Johnson-Cook strength,
  phase data of pure aluminium with the alloy solidus as melt onset.
date: 2026-12-13
references:
  - {key: MatWeb, citation: "MatWeb 6061-T6 data sheet (public copies at mfgproto.com, glemco.com)"}
  - {key: ASM, citation: "ASM Metals Handbook Desk Edition, aluminium alloy property table"}
  - {key: Steinberg, citation: "D. J. Steinberg, UCRL-MA-106439 Change 1 (1996); EOS table as transcribed in irisvogon/vogon_1002 FronTier mg-eos.c"}
  - {key: Payette, citation: "sandialabs/Payette Source/Materials/Database/al_6061.py (public repository)"}
  - {key: Uintah, citation: "Uintah/Uintah StandAlone/inputs/MPM/MaterialData SCG_6061T6_Al.xml, JCDamage6061T6Al.xml"}
  - {key: Lesuer01, citation: "D. R. Lesuer, G. J. Kay, M. M. LeBlanc, UCRL-JC-134118 (2001), Tab. 1"}
  - {key: Marsh80, citation: "S. P. Marsh (ed.), LASL Shock Hugoniot Data (1980)"}
  - {key: CRC, citation: "CRC Handbook of Chemistry and Physics (pure aluminium data)"}
  - {key: NIST-ASD, citation: "NIST Atomic Spectra Database, ionisation energies and ground terms of Al I-IV"}
  - {key: Melosh89, citation: "H. J. Melosh, Impact Cratering (1989), Table AII.3; christophmschaefer/miluphcuda aluminum.till.cfg"}
  - {key: sheet, citation: "sphc reference/materials.md (data sheet of this project), sections 1-9"}
notes: >-
  Marsh's 6061 data fit Us = 5.35 + 1.34 up (km/s) differs from Steinberg's (5.24, 1.40) by
  under 1.5 % in pressure for up = 1-5 km/s (sheet s.2.1); Steinberg's is used for consistency
  with gamma0 and b. Johnson-Cook damage gives a negative failure strain above triaxiality
  1.35 (sheet finding 6): eps_f_min clamps it.

properties:
  density:            {value: 2.70 g/cm^3, tag: R, source: MatWeb (Steinberg/Marsh 2.703)}
  brinell_hardness:   {value: 95, tag: R, source: MatWeb}
  youngs_modulus:     {value: 68.9 GPa, tag: R, source: MatWeb}
  shear_modulus:      {value: 26.0 GPa, tag: R, source: MatWeb (Steinberg G0 27.6 GPa)}
  poisson_ratio:      {value: 0.33, tag: R, source: MatWeb}
  yield_strength:     {value: 276 MPa, tag: R, source: MatWeb}
  ultimate_strength:  {value: 310 MPa, tag: R, source: MatWeb}
  elongation:         {value: 0.12, tag: R, source: "AA, 1.6 mm sheet (0.17 for 1/2-in bar, MatWeb)"}
  shear_strength:     {value: 207 MPa, tag: R, source: MatWeb}
  bar_speed:          {value: 5052 m/s, tag: D, source: sqrt(E/rho) = sqrt(68.9 GPa / 2700 kg/m^3)}
  p_min:              {value: -1.2 GPa, tag: D, source: "minus the spall strength: the tension a rear wall sustains at impact strain rates (docs/materials.md, 'Tension'); SPHC used minus the yield strength, -276 MPa (sheet finding 7)"}
  spall_strength:     {value: 1.2 GPa, tag: L, source: "plate-impact compilations, approximate 1.0-1.7 GPa (Kanel)"}
  specific_heat:      {value: 896 J/(kg*K), tag: R, source: MatWeb}
  thermal_conductivity: {value: 167 W/(m*K), tag: R, source: MatWeb}
  thermal_expansion:  {value: 23.6e-6 1/K, tag: R, source: MatWeb}
  solidus:            {value: 855 K, tag: R, source: MatWeb (582 C)}
  liquidus:           {value: 925 K, tag: R, source: MatWeb (652 C)}
  latent_heat_fusion: {value: 3.90e5 J/kg, tag: R, source: MakeItFrom (approximate)}

eos:
  sphc:
    c0:               {value: 5240 m/s, tag: R, source: Steinberg 6061-T6 (FronTier table; Payette)}
    s1:               {value: 1.40, tag: R, source: Steinberg 6061-T6}
    gamma0:           {value: 1.97, tag: R, source: Steinberg 6061-T6}
    gamma_gruen:      {value: 0.48, tag: D, source: "= Steinberg b (sheet finding 1)"}
    gamma1:           {value: 1.49, tag: D, source: "= gamma0 - b (sheet finding 1)"}
    cv:               {value: 885 J/(kg*K), tag: R, source: Steinberg 6061-T6 (his C_p; MatWeb c_p 896)}
    T_melt:           {value: 855 K, tag: R, source: MatWeb solidus (melt onset)}
    melt_curve:       {value: steinberg_guinan, tag: A, source: "SG melt law shifted through the 1-bar melt point (sheet finding 5)"}
    melt_Tm0:         {value: 1220 K, tag: R, source: Uintah SCG 6061-T6 melt law}
    melt_a:           {value: 1.5, tag: R, source: Uintah SCG 6061-T6}
    melt_gamma:       {value: 1.97, tag: R, source: Uintah SCG 6061-T6}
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
    c0:               {value: 5240 m/s, tag: R, source: Steinberg 6061-T6 (Marsh80 fit 5350 m/s)}
    s1:               {value: 1.40, tag: R, source: Steinberg 6061-T6 (Marsh80 fit 1.34)}
    gamma0:           {value: 1.97, tag: R, source: Steinberg 6061-T6}
    b:                {value: 0.48, tag: R, source: Steinberg 6061-T6}
    cv:               {value: 885 J/(kg*K), tag: R, source: Steinberg 6061-T6}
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
    cv:               {value: 885 J/(kg*K), tag: R, source: Steinberg 6061-T6 (temperature estimate only)}

strength:
  elastic_plastic:
    shear_modulus:    {value: 26.0 GPa, tag: R, source: MatWeb}
    yield_stress:     {value: 276 MPa, tag: R, source: MatWeb}
    fracture_stress:  {value: 1.2 GPa, tag: L, source: "spall strength (the property spall_strength); SPHC fractured at the UTS, 310 MPa"}
  sphc_rate:
    shear_modulus:    {value: 26.0 GPa, tag: R, source: MatWeb}
    yield:            {value: 276 MPa, tag: R, source: MatWeb}
    uts:              {value: 310 MPa, tag: R, source: MatWeb}
    fracture_strain:  {value: 0.12, tag: R, source: AA elongation (1.6 mm sheet)}
    fracture_stress:  {value: 1.2 GPa, tag: L, source: "spall strength (the property spall_strength); SPHC fractured at the UTS, 310 MPa"}
    C:                {value: 0.002, tag: L, source: Lesuer01 6061-T6 Johnson-Cook C}
    epsdot0:          {value: 1 1/s, tag: L, source: Johnson-Cook convention}
  johnson_cook:
    shear_modulus:    {value: 26.0 GPa, tag: R, source: MatWeb}
    A:                {value: 324 MPa, tag: L, source: Lesuer01 Tab. 1 (corroborated in a public materials file)}
    B:                {value: 114 MPa, tag: L, source: Lesuer01 Tab. 1; Payette}
    n:                {value: 0.42, tag: L, source: Lesuer01 Tab. 1; Payette}
    C:                {value: 0.002, tag: L, source: Lesuer01 Tab. 1}
    m:                {value: 1.34, tag: L, source: Lesuer01 Tab. 1}
    Tm:               {value: 925 K, tag: L, source: Lesuer01 (liquidus; 855-934 K also used)}
    Troom:            {value: 294 K, tag: L, source: Johnson-Cook convention}
    epsdot0:          {value: 1 1/s, tag: L, source: Johnson-Cook convention}
    D1:               {value: -0.77, tag: R, source: Uintah JCDamage6061T6Al.xml (after Lesuer)}
    D2:               {value: 1.45, tag: R, source: Uintah JCDamage6061T6Al.xml}
    D3:               {value: -0.47, tag: R, source: Uintah JCDamage6061T6Al.xml}
    D4:               {value: 0.0, tag: R, source: Uintah JCDamage6061T6Al.xml}
    D5:               {value: 1.60, tag: R, source: Uintah JCDamage6061T6Al.xml}
    eps_f_min:        {value: 0.01, tag: A, source: "floor on the failure strain (sheet finding 6)"}
  steinberg_guinan:
    G0:               {value: 27.6 GPa, tag: R, source: Uintah SCG_6061T6_Al.xml}
    Y0:               {value: 0.29 GPa, tag: R, source: Uintah SCG_6061T6_Al.xml}
    Ymax:             {value: 0.68 GPa, tag: R, source: Uintah SCG_6061T6_Al.xml}
    beta:             {value: 125.0, tag: R, source: Uintah SCG_6061T6_Al.xml}
    n:                {value: 0.10, tag: R, source: Uintah SCG_6061T6_Al.xml}
    A:                {value: 6.5e-11, tag: R, source: "Uintah SCG_6061T6_Al.xml, 1/Pa (6.5 /Mbar); bare SI number"}
    B:                {value: 6.2e-4, tag: R, source: "Uintah SCG_6061T6_Al.xml, 1/K"}
    Tm0:              {value: 1220 K, tag: R, source: Uintah SCG_6061T6_Al.xml}
    gamma0:           {value: 1.97, tag: R, source: Uintah SCG_6061T6_Al.xml}
    a:                {value: 1.5, tag: R, source: Uintah SCG_6061T6_Al.xml}

default_eos: sphc
default_strength: elastic_plastic
