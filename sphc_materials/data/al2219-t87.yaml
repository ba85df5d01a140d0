# Aluminium alloy 2219-T87: the study's Whipple rear wall (3.2 mm).
# No shock Hugoniot, Steinberg-Guinan or Johnson-Cook set has been published for 2219-T87
# (reference/materials.md finding 3): the EOS is an explicit 2024 analogue (tag A) and the
# strength-model sets are engineering fallbacks (tag A) to refit before validation use.
# Tags: R read in a public copy, L literature value as usually quoted, D derived, A assumption.
schema_version: 1
name: Al2219-T87
aliases: [2219-T87, AA2219-T87, aluminium-2219-T87]
description: >-
  Aluminium 2219-T87: MatWeb handbook values; EOS estimated as a 2024 analogue (C0 from the
  static bulk sound speed scaled by the 2024 Hugoniot/static ratio), phase data of pure
  aluminium with the alloy solidus as melt onset.
date: 2026-12-13
references:
  - {key: MatWeb, citation: "MatWeb / ASM data sheet, aluminum 2219-T87 (asm.matweb.com, MA2219T87)"}
  - {key: ASM, citation: "ASM Metals Handbook Desk Edition, aluminium alloy property table"}
  - {key: pyBLOSSUM, citation: "shannonjryan/pyBLOSSUM data/material_data.csv (public repository)"}
  - {key: Steinberg, citation: "D. J. Steinberg, UCRL-MA-106439 Change 1 (1996) (2024-T4 values used as analogue)"}
  - {key: Christiansen03, citation: "E. L. Christiansen, NASA TP-2003-210788 (rear-wall yield 57 ksi)"}
  - {key: CRC, citation: "CRC Handbook of Chemistry and Physics (pure aluminium data)"}
  - {key: NIST-ASD, citation: "NIST Atomic Spectra Database, ionisation energies and ground terms of Al I-IV"}
  - {key: Melosh89, citation: "H. J. Melosh, Impact Cratering (1989), Table AII.3; christophmschaefer/miluphcuda aluminum.till.cfg"}
  - {key: sheet, citation: "sphc reference/materials.md (data sheet of this project), sections 1-9"}
notes: >-
  C0 = 5300 m/s is an estimate: static bulk speed sqrt(K/rho) = 5.02 km/s (E 73.1 GPa,
  nu 0.33) times the 2024 ratio of Hugoniot C0 to static bulk speed, 5.328/5.053 (sheet s.2.1).
  S1, gamma0 and b are copied from 2024-T4.

properties:
  density:            {value: 2.84 g/cm^3, tag: R, source: MatWeb}
  brinell_hardness:   {value: 130, tag: R, source: MatWeb}
  youngs_modulus:     {value: 73.1 GPa, tag: R, source: MatWeb (73.8 GPa in pyBLOSSUM)}
  shear_modulus:      {value: 27 GPa, tag: R, source: MatWeb (estimated)}
  poisson_ratio:      {value: 0.33, tag: R, source: MatWeb (estimated)}
  yield_strength:     {value: 393 MPa, tag: R, source: "MatWeb; ASM 57 ksi (the Christiansen BLE input)"}
  ultimate_strength:  {value: 476 MPa, tag: R, source: MatWeb}
  elongation:         {value: 0.10, tag: R, source: MatWeb}
  shear_strength:     {value: 276 MPa, tag: R, source: ASM 40 ksi (pyBLOSSUM 280 MPa)}
  bar_speed:          {value: 5073 m/s, tag: D, source: sqrt(E/rho) = sqrt(73.1 GPa / 2840 kg/m^3)}
  p_min:              {value: -1.3 GPa, tag: D, source: "minus the spall strength: the tension a rear wall sustains at impact strain rates (docs/materials.md, 'Tension'); SPHC used minus the yield strength, -393 MPa (sheet finding 7)"}
  spall_strength:     {value: 1.3 GPa, tag: A, source: "no data; assumed as 2024 (1.2-1.4 GPa, sheet s.3)"}
  specific_heat:      {value: 864 J/(kg*K), tag: R, source: 2219 sheet (100 C)}
  thermal_conductivity: {value: 121 W/(m*K), tag: R, source: MatWeb T8x}
  thermal_expansion:  {value: 22.5e-6 1/K, tag: R, source: MatWeb}
  solidus:            {value: 816 K, tag: R, source: MatWeb (543 C)}
  liquidus:           {value: 916 K, tag: R, source: MatWeb (643 C)}
  latent_heat_fusion: {value: 3.90e5 J/kg, tag: R, source: MakeItFrom (approximate)}

eos:
  sphc:
    c0:               {value: 5300 m/s, tag: A, source: "estimate, no Hugoniot data (see notes; sheet finding 3)"}
    s1:               {value: 1.338, tag: A, source: copied from Steinberg 2024-T4}
    gamma0:           {value: 2.00, tag: A, source: copied from Steinberg 2024-T4}
    gamma_gruen:      {value: 0.48, tag: A, source: "= b of 2024-T4 (sheet finding 1)"}
    gamma1:           {value: 1.52, tag: A, source: "= gamma0 - b (sheet finding 1)"}
    cv:               {value: 864 J/(kg*K), tag: R, source: 2219 sheet c_p (100 C)}
    T_melt:           {value: 816 K, tag: R, source: MatWeb solidus (melt onset)}
    melt_curve:       {value: steinberg_guinan, tag: A, source: "SG melt law shifted through the 1-bar melt point (sheet finding 5)"}
    melt_Tm0:         {value: 1220 K, tag: A, source: 2024-T4 melt law used as analogue}
    melt_a:           {value: 1.5, tag: A, source: 2024-T4 analogue}
    melt_gamma:       {value: 2.0, tag: A, source: 2024-T4 analogue}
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
    c0:               {value: 5300 m/s, tag: A, source: "estimate, no Hugoniot data (see notes)"}
    s1:               {value: 1.338, tag: A, source: copied from Steinberg 2024-T4}
    gamma0:           {value: 2.00, tag: A, source: copied from Steinberg 2024-T4}
    b:                {value: 0.48, tag: A, source: copied from Steinberg 2024-T4}
    cv:               {value: 864 J/(kg*K), tag: R, source: 2219 sheet c_p}
  tillotson:
    A:                {value: 75.2 GPa, tag: A, source: Melosh89 pure-aluminium set used as analogue}
    B:                {value: 65.0 GPa, tag: A, source: Melosh89}
    E0:               {value: 5.0 MJ/kg, tag: A, source: Melosh89}
    E_iv:             {value: 3.0 MJ/kg, tag: A, source: Melosh89}
    E_cv:             {value: 13.9 MJ/kg, tag: A, source: Melosh89}
    a:                {value: 0.5, tag: A, source: Melosh89}
    b:                {value: 1.63, tag: A, source: Melosh89}
    alpha:            {value: 5.0, tag: A, source: Melosh89}
    beta:             {value: 5.0, tag: A, source: Melosh89}
    cv:               {value: 864 J/(kg*K), tag: R, source: 2219 sheet c_p (temperature estimate only)}

strength:
  elastic_plastic:
    shear_modulus:    {value: 27 GPa, tag: R, source: MatWeb (estimated)}
    yield_stress:     {value: 393 MPa, tag: R, source: MatWeb / ASM 57 ksi}
    fracture_stress:  {value: 1.3 GPa, tag: A, source: "spall strength (the property spall_strength); SPHC fractured at the UTS, 476 MPa"}
  sphc_rate:
    shear_modulus:    {value: 27 GPa, tag: R, source: MatWeb (estimated)}
    yield:            {value: 393 MPa, tag: R, source: MatWeb / ASM 57 ksi}
    uts:              {value: 476 MPa, tag: R, source: MatWeb}
    fracture_strain:  {value: 0.10, tag: R, source: MatWeb elongation}
    fracture_stress:  {value: 1.3 GPa, tag: A, source: "spall strength (the property spall_strength); SPHC fractured at the UTS, 476 MPa"}
    C:                {value: 0.01, tag: A, source: "ln-rate coefficient, as the sheet's JC fallback (s.4.1)"}
    epsdot0:          {value: 1 1/s, tag: A, source: reference strain rate of the ln-rate law}
  johnson_cook:
    shear_modulus:    {value: 27 GPa, tag: R, source: MatWeb (estimated)}
    A:                {value: 393 MPa, tag: A, source: "engineering fallback = yield (sheet s.4.1); refit before use"}
    B:                {value: 300 MPa, tag: A, source: "true UTS ~510 MPa at eps ~0.07 (sheet s.4.1)"}
    n:                {value: 0.4, tag: A, source: sheet s.4.1 fallback}
    C:                {value: 0.01, tag: A, source: sheet s.4.1 fallback}
    m:                {value: 1.0, tag: A, source: sheet s.4.1 fallback}
    Tm:               {value: 816 K, tag: R, source: MatWeb solidus}
    Troom:            {value: 294 K, tag: L, source: Johnson-Cook convention}
    epsdot0:          {value: 1 1/s, tag: L, source: Johnson-Cook convention}

default_eos: sphc
default_strength: elastic_plastic
