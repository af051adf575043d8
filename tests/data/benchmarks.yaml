# Published reference values for rotorflutter kernel tests.
# Every numeric value below was read from the cited source via the research
# search tools; values not found in a readable source are omitted (see the
# `not_found` list at the end).  Tolerances are relative unless stated.

beam_roots:
  cantilever:
    source: >-
      W. T. Thomson & M. D. Dahleh, "Theory of Vibration with Applications",
      5th ed., Prentice Hall 1998 (Taylor & Francis reprint 2010),
      Appendix D "Normal Modes of Uniform Beams", Sec. D.3 Clamped-Free Beam,
      p. 510 (columns beta_n*l and (beta_n*l)**2).
    url: "https://digilib.universitaspertamina.ac.id/ebook/Theory%20of%20Vibration%20with%20Applications/files/basic-html/page523.html"
    equation: "cos(bL)*cosh(bL) = -1"
    values: [1.8751, 4.6941, 7.8548]
    values_squared: [3.5160, 22.0345, 61.6972]
    frequency_ratio_to_first: [1.0000, 6.2669, 17.5475]
    tolerance: 5.0e-5
    tolerance_reason: "table printed to 4 decimals (half-unit of last digit ~ 3e-5 relative on 1.8751)"
    note: "Exact roots 1.875104069, 4.694091133, 7.854757438 round to the tabulated values."
  pinned_free:
    source: >-
      W. T. Thomson & M. D. Dahleh, "Theory of Vibration with Applications",
      5th ed., Table 9.5-1 "(beta_1 l)**2" (Sec. 9.5 Euler Equation for Beams, p. 283),
      row "Hinged-free": fundamental 0 (rigid), second mode 15.4, third mode 50.0.
    url: "https://digilib.universitaspertamina.ac.id/ebook/Theory%20of%20Vibration%20with%20Applications/files/basic-html/page296.html"
    equation: "tan(bL) = tanh(bL)"
    values_squared: [0.0, 15.4, 50.0]
    tolerance: 5.0e-3
    tolerance_reason: "table printed to 3 significant figures"
    note: >-
      Published values are (beta*L)**2, including the rigid-body mode 0. Exact elastic roots
      beta*L = 3.926602, 7.068583 give (beta*L)**2 = 15.418, 49.965, which round to 15.4 and 50.0.
      The same table gives cantilever (beta*L)**2 = 3.52, 22.0, 61.7 and clamped-hinged 15.4, 50.0, 104.0.
  fixed_free_torsion:
    source: "closed form (no table needed): uniform fixed-free shaft, omega_n = (n - 1/2)*pi*sqrt(GJ/(I_p L**2))"
    values_expr: "(n - 0.5)*pi, n = 1, 2, 3"
    note: "Analytical; not a published table value. 1.5707963, 4.7123890, 7.8539816."

theodorsen:
  source: null
  rows: []
  note: >-
    NOT FOUND. No published C(k)=F+iG table (Theodorsen NACA Rep. 496, Bisplinghoff-Ashley-Halfman,
    Fung, Scanlan & Rosenbaum, Desmarais NASA TM-81838) was readable through the research tools
    (only title pages / abstracts were retrievable). No numbers are recorded here on purpose.
    Indirect check available instead: the typical-section benchmarks below (Perry 2015; Kaiser &
    Quero 2022) were reproduced to all printed digits with exact Bessel/Hankel C(k), which
    exercises C(k) near k = 0.28 and k = 0.44.

theodorsen_search_log_2: >-
  Second pass also NOT FOUND: find_string "0.8319", "0.1723", "-0.1723", "0.7276", "0.5979", "0.5394",
  "0.1886", "0.83192" and semantic searches of code/docs/pages/issues found only code computing C(k)
  from Hankel/Bessel functions or the R.T. Jones-type rational fits (e.g. jiy352/theodorsen_python,
  ImperialCollegeLondon/flexibleaircraftbook 03Airfoil/theodorsen.m), never a tabulated F, G with a
  citation. The pages corpus returns only the first part of long documents (NACA Rep. 496 on Scribd,
  Desmarais NASA TM-81838 on dokumen.tips), so the tables deep inside were unreachable.
rotating_beam: []
rotating_beam_note: >-
  NOT FOUND. Tables of Wright, Smith, Thresher & Wang (1982), Hodges & Rutkowski (1981),
  Banerjee (2000) were not readable via the tools (search returned only abstracts / first pages).
  No values recorded.
rotating_beam_search_log_2: >-
  Second pass also NOT FOUND: find_string on "3.6816", "4.1373", "4.7973", "22.1810",
  "Hodges and Rutkowski" returned only unrelated hits; rotating-beam code found
  (ebranlard/welib welib/FEM/matlab/fClampedBeamModesRotating.m, ThinRotatingBeam_FEM.m;
  luizpancini/AeroBeams.jl sweptTipRotor; GXBeam rotating example) computes frequencies but
  hard-codes no published rotating-beam table. Yntema (1955) K0/K1 also not found.

yntema:
  source: null
  K0: null
  K1: null
  root: null
  note: >-
    NOT FOUND / NOT CONFIRMED. Yntema (1955) NACA TN 3459 text was not retrievable; the project's
    K0 = [6.38, 17.63, 35.05], K1 = [9.18, 26.02, 52.2] (hinged) could not be confirmed against
    the report, and whether they are hinged or hingeless values remains unverified.

typical_section:
  - name: "Perry NASA standard case (recomputation of NACA Rep. 496 flexure-torsion case)"
    mu: 10.0
    mu_definition: "m/(pi*rho*b**2); published as inverse mass ratio pi*rho*b**2/m = 0.1"
    a: -0.4
    x_alpha: 0.2
    r_alpha_sq: 0.25
    sigma: 0.5
    omega_h: "50 rad/s"
    omega_alpha: "100 rad/s"
    semichord: "1 ft"
    flutter_speed_dimensional: "173.26 ft/s"
    reduced_frequency: 0.4355
    flutter_speed: 1.7326
    flutter_speed_note: "U/(b*omega_alpha) derived from the published 173.26 ft/s with b = 1 ft, omega_alpha = 100 rad/s (unit division only)"
    frequency_ratio: 0.7546
    frequency_ratio_note: "omega/omega_alpha derived as k*U/(b*omega_alpha) from the two published numbers; not printed in the source"
    method: "exact Theodorsen determinant (flutter point; k-method / p-k / exact coincide at g = 0, no structural damping)"
    source: >-
      B. Perry III, "Recomputation of NACA Report 496 ...", NASA/TP-2015-218765 (2015), Appendix C,
      Table CI: U_f = 173.26 ft/s, k_f = 0.4355.  Quoted in flavioluiz/ContourRoots,
      docs/tutorials/09_aeroelasticity.md, Sec. 9.6 and 9.8 (commit fb8903467e00af37c1d87af2ee8481085b237c78).
    primary_source_verified: false
    independent_check: >-
      Helper's k-method with scipy Hankel C(k): U/(b*omega_alpha) = 1.732624, k = 0.435536,
      omega/omega_alpha = 0.754620 (agrees with published to printed precision).
    tolerance: 5.0e-4
    tolerance_reason: "published speed printed to 5 significant figures, k to 4"
  - name: "Kaiser & Quero dimensional 2-DOF section"
    mass_per_span: "292.4823 kg/m"
    static_moment: "73.1206 kg"
    I_alpha: "113.482 kg*m"
    k_h: "913960 N/m**2"
    k_alpha: "419650 N"
    semichord: "1 m"
    a: -0.15
    density: "1.225 kg/m**3"
    mu: 76.0
    x_alpha: 0.25
    r_alpha_sq: 0.388
    sigma: 0.91925
    nondim_note: "mu, x_alpha, r_alpha_sq, sigma converted by the helper from the published dimensional data (m/(pi rho b^2), S/(m b), I/(m b^2), sqrt(kh/m)/sqrt(ka/I))"
    flutter_speed_dimensional: "212.2 m/s"
    method: "p-k method (Kaiser & Quero Eq. 4); at the flutter point identical to k-method/exact"
    source: >-
      C. Kaiser & D. Quero, "Effect of Aerodynamic Damping Approximations on Aeroelastic
      Eigensensitivities", Aerospace 9(3):127 (2022), doi:10.3390/aerospace9030127, Table 1
      (data) and flutter speed 212.2 m/s.  Quoted in flavioluiz/ContourRoots,
      docs/tutorials/09_aeroelasticity.md Sec. 9.8.
    primary_source_verified: false
    independent_check: "Helper's k-method: U_f = 212.173 m/s, omega_f = 58.438 rad/s, k_f = 0.27542 (ContourRoots reports the same)."
    tolerance: 5.0e-4
    tolerance_reason: "published to 4 significant figures"
  - name: "Hodges & Pierce typical section (a = -1/5, e = -1/10, mu = 20, r^2 = 6/25, sigma = 2/5)"
    mu: 20.0
    mu_definition: "m/(rho*pi*b**2)"
    a: -0.2
    e_cg: -0.1
    x_alpha: 0.1
    x_alpha_note: "x_theta = e - a = 1/10 (as coded in the quoting source)"
    r_alpha_sq: 0.24
    r_alpha_sq_definition: "I_P/(m*b**2), radius of gyration about the reference point P"
    sigma: 0.4
    lift_curve_slope: "2*pi"
    flutter_speed: 2.2
    flutter_speed_qualifier: "approximate ('around 2.2'), U/(b*omega_theta)"
    method: >-
      Eigenvalue (state-space) stability sweep with Peters finite-state inflow (N = 6) and with a
      Wagner-function unsteady model; both give ~2.2. Steady / quasi-steady models give
      'significantly lower' flutter speeds (no number printed).
    source: >-
      D. H. Hodges & G. A. Pierce, "Introduction to Structural Dynamics and Aeroelasticity",
      Cambridge Univ. Press (2002; 2nd ed. 2011), Ch. 5 typical-section flutter example (steady and
      Peters N=6 results).  Parameters and the 'around 2.2' result read in byuflowlab/Aeroelasticity.jl,
      docs/src/literate/section-stability.jl (commit 7ab558d74ee2fec3cd9fd29ea7eb9031fc7041bb), which
      states its steady and Peters results 'match the results presented by Hodges and Pierce'.
    primary_source_verified: false
    value_origin: >-
      The 2.2 is the quoting repository's own computation (read off its plot), stated by it to agree
      with the Hodges & Pierce figures; Hodges & Pierce's own printed number was NOT seen.
    tolerance: 5.0e-2
    tolerance_reason: "only 'around 2.2' is printed; use as a coarse sanity check (p-k/Theodorsen and Peters N=6 differ slightly)"
typical_section_not_found: >-
  Hodges & Pierce (2002/2011) Figs. 5.3-5.4 / 5.19-5.20 case (mu=20, a=-1/5, e=-1/10, r^2=6/25,
  sigma=2/5), Theodorsen & Garrick NACA Rep. 685, and Lee, Price & Wong (1999) (mu=100, a=-0.5,
  x_alpha=0.25, r_alpha=0.5, omega-bar=0.2) were not readable; no published numbers recorded.

fixed_wing:
  goland:
    semispan: "20 ft (6.096 m)"
    chord: "6 ft (1.8288 m); semichord 0.9144 m"
    elastic_axis: "33% chord from leading edge"
    center_of_gravity: "43% chord from leading edge"
    mass_per_span: "35.71 kg/m (0.746 slug/ft by unit conversion)"
    I_alpha_about_EA: "8.64 kg*m**2/m (1.943 slug*ft**2/ft by unit conversion)"
    EI: "9.77e6 N*m**2 (23.65e6 lb*ft**2 by unit conversion)"
    GJ: "0.987e6 N*m**2 (2.39e6 lb*ft**2 by unit conversion)"
    density: "1.225 kg/m**3 (sea level)"
    parameter_sources: >-
      SI values as given in luizpancini/AeroBeams.jl test/examples/GolandWingFlutter.jl (citing
      Palacios & Epureanu 2011, AIAA 2011-1917): L=6.096, c=1.8288, EA 0.33, CG 0.43, EI=9.77e6,
      GJ=0.99e6, m=35.71, I=8.64; and flavioluiz/ContourRoots docs/tutorials/11_continuous_wing.md
      (citing A. A. Cal 1992 PhD thesis, City Univ. London, Table 2.4): EI=9.773e6, GJ=9.876e5,
      m=35.717, I_alpha=8.642.  Imperial equivalents are helper unit conversions, consistent with
      the brief's 0.746 slug/ft, 1.943 slug ft^2/ft, 23.65e6 and 2.39e6 lb ft^2.
    flutter_speed: "137.2 m/s (450 ft/s)"
    flutter_frequency: "70.7 rad/s"
    source: >-
      Goland (1945) J. Appl. Mech. 12(4):A197-A208 and Goland & Luke (1948) exact solution, as
      quoted (value + attribution) in a public repository test ("Goland wing: uniform cantilever,
      exact strip-theory flutter 137.2 m/s at 70.7 rad/s"; find_string hit id 71081974235).
      450 ft/s is the helper's unit conversion.
    primary_source_verified: false
    modes_used: "exact (Goland & Luke closed-form solution) per the quoting source"
    tolerance: 1.0e-2
    tolerance_reason: "secondary quote, 4 significant figures; modal-truncation differences of ~0.2-1% are typical"
    recomputations:
      - source: "flavioluiz/ContourRoots docs/tutorials/11_continuous_wing.md Sec. 11.5 (commit 737253dff5df049ac13c51ba058ae8ca4d44bcc7); open-source computation, not a journal paper"
        method: "exact continuous beam (no modal truncation) + exact Theodorsen strip theory, sea level"
        flutter_speed: "136.984 m/s"
        flutter_frequency: "70.033 rad/s"
        vacuum_frequencies_uncoupled: "bending 49.49, 310.16 rad/s; torsion 87.11, 261.32 rad/s (S=0 case)"
        fem_convergence: "8 el/8 modes 137.308; 16/12 137.065; 32/20 137.004; 64/28 136.989; 128/36 136.985 m/s"
        note: "The tutorial states that the commonly quoted ~137 m/s / ~70 rad/s come from few-mode models."
      - source: >-
          Murua, Palacios & Graham (2010) AIAA 2010-8226 Table 2, as quoted in a public repository
          tutorial (find_string hit id 70084143799)
        values:
          - {reference: "Goland (1945) as reported by Murua et al.", method: analytical, flutter_speed: "175.6 m/s"}
          - {reference: "Wang et al. (2006) AIAA 2006-1640", method: "ZAERO panel", flutter_speed: "174.3 m/s"}
          - {reference: "Wang et al. (2006)", method: UVLM, flutter_speed: "163.8 m/s"}
          - {reference: "Murua et al. (2010)", method: UVLM, flutter_speed: "165 m/s"}
        note: >-
          CAUTION: these are 3-D aerodynamics results and the flight condition (density/altitude)
          is not given in the quote; they are NOT comparable with the sea-level strip-theory
          137 m/s value. Recorded only for completeness; do not use as a strip-theory test target.
      - source: >-
          Palacios & Epureanu (2011), "An Intrinsic Description of the Nonlinear Aeroelasticity of Very
          Flexible Wings", AIAA 2011-1917 (doi:10.2514/6.2011-1917), as quoted in byuflowlab/Aeroelasticity.jl
          docs/src/literate/goland-stability.jl (commit 255c533083ab5b5f002e525b7aa21542806e6189)
        primary_source_verified: false
        method: "lifting-line (strip) aerodynamics with 2-D unsteady sections, geometrically exact beam"
        flight_condition: "rho = 1.02 kg/m**3 (quoting source's input); lift slope 0.85*2*pi per section in the quoting source's model"
        flutter_speed: "141 m/s"
        flutter_frequency: "69.8 rad/s"
        note: >-
          The quoting repository's own model (GXBeam + lifting line, Peters N=6 sections, 8 elements,
          rho = 1.02, a0 = 0.85*2*pi) gives 140 m/s and 69.0 rad/s (an older docs/src/examples.md version
          says 140 m/s, 69.7 rad/s). luizpancini/AeroBeams.jl test/examples/GolandWingFlutter.jl, citing
          the same Palacios & Epureanu parameters, sets altitude = 1867 m with a standard atmosphere
          (i.e. rho ~ 1.02 kg/m**3), not sea level.
    density_caution: >-
      The Palacios & Epureanu (2011) recomputation, as set up by two open-source codes
      (Aeroelasticity.jl, AeroBeams.jl), uses rho = 1.02 kg/m**3 (~1867 m), whereas this entry's `density` says sea level (1.225 kg/m**3).
      The sea-level figure is consistent with Bisplinghoff-Ashley-Halfman Sec. 9.3 style inputs
      (rho = 0.002378 slug/ft**3 appears in a public MATLAB Goland strip-theory script, find_string id
      19310733760) and with the ContourRoots sea-level recomputation (136.98 m/s), but the flight
      condition behind the quoted "137.2 m/s / 70.7 rad/s" pair was NOT confirmed in a primary source.
      Do not mix the 1.02 kg/m**3 results (~140-141 m/s) with the sea-level target.
    not_found: "Patil, Hodges & Cesnik (2001) J. Aircraft 38(1) numbers could not be read."

rotor_blade_flutter_thesis:
  source: >-
    Naval Postgraduate School-style thesis "fully coupled, quasi-3D analysis of rotor blade
    flutter" (uniform-beam UH-60 blade averaged over 20-90% span, Rayleigh modes, Theodorsen),
    Ch. IV Summary, as posted at https://zh.scribd.com/document/381070012/a308180-Summary
    (author/title page not retrieved).
  results:
    - "UH-60 model blade stable over 0-180 kt until the CG is moved aft of 70% chord"
    - "first-torsion and first-bending coupled modes converge near 91.8 rad/s"
  coalescence_frequency: "91.8 rad/s"
  cg_stability_limit: "70% chord"
  tolerance: 2.0e-2
  tolerance_reason: "printed as 'approximately'; blade data of the thesis Table 1 (its Ref. 15) not retrieved"
  note: "Likely the method the project re-implements; useful as a regression target only if the kernel uses the same blade data."

uh60a_blade_frequencies:
  source: null
  modes: []
  search_log_2: >-
    Second pass also NOT FOUND: pages/code searches for UH-60A blade frequencies (/rev at 27 rad/s),
    "4.7/rev", "2.8/rev", Kufeld & Bousman catalog, Guruswamy OVERFLOW UH-60A paper (vdocument.in,
    only its first page is stored), and the NPS thesis results chapter (zh.scribd.com/document/381069717/
    a4180-Result, Table 1 of averaged H-60 blade data is beyond the stored excerpt). Only rotor speed
    27 rad/s, R = 26.83 ft, c = 1.73 ft appear in public code (dj1127/SSCMTSVT SSCMTSVT/H60.m), no modes.
  note: "NOT FOUND. No readable table of UH-60A blade frequencies (Kufeld & Bousman airloads catalog, Davis 1981, etc.)."

isa_density:
  source: >-
    U.S. Standard Atmosphere, 1976 (NOAA/NASA/USAF, U.S. GPO 1976), as tabulated by secondary sources
    (see each row). Primary document not opened.
  primary_source_verified: false
  rows:
    - altitude: "0 ft / 0 m"
      density_slug_ft3: 0.0023769
      density_kg_m3: 1.225
      read_at: "http://scipp.ucsc.edu/outreach/balloon/atmos/1976%20Standard%20Atmosphere.htm ('US Standard Atmosphere, 1976 - as published by NOAA, NASA, and USAF': r0 = 1.225 kg/m3 = 0.0023769 slug/ft3)"
    - altitude: "5000 ft (geopotential)"
      density_slug_ft3: 0.002048
      printed_as: "20.48 (10^-4 slugs/ft^3)"
      read_at: "https://www.engineeringtoolbox.com/standard-atmosphere-d_604.html, table 'U.S. Standard Atmosphere vs. Altitude - Imperial Units'"
      tolerance: 2.5e-4
      tolerance_reason: "printed to 4 significant figures (half unit of last digit = 2.4e-4 relative)"
    - altitude: "10000 ft (geopotential)"
      density_slug_ft3: 0.001756
      printed_as: "17.56 (10^-4 slugs/ft^3)"
      read_at: "https://www.engineeringtoolbox.com/standard-atmosphere-d_604.html, same table"
      tolerance: 3.0e-4
      tolerance_reason: "printed to 4 significant figures (half unit = 2.8e-4 relative); geometric vs geopotential 10000 ft differs by ~5 ft, ~1.4e-4 in density"
    - altitude: "1000 m (geometric Z)"
      density_kg_m3: 1.1117
      read_at: >-
        Mechanical Engineers' Handbook Vol. 4, Table 6 'Thermophysical Properties of the U.S. Standard
        Atmosphere', p. 12 (https://digilib.universitaspertamina.ac.id/ebook/Mechanical%20Engineers'%20Handbook%20(Volume%204)/files/basic-html/page23.html);
        also 1.11166 in airinnova/ambiance tests/table_data.py (commit 345ba06a43bdecacca5749ea20ceb1c998b26450, 'Tabularised data from standard atmosphere')
    - altitude: "2000 m (geometric Z)"
      density_kg_m3: 1.0066
      read_at: "Mechanical Engineers' Handbook Vol. 4, Table 6 (same page); 1.00655 in airinnova/ambiance tests/table_data.py"
    - altitude: "3000 m (geometric Z)"
      density_kg_m3: 0.9093
      read_at: "Mechanical Engineers' Handbook Vol. 4, Table 6 (same page)"
  not_found: >-
    No readable table row exactly at 1524 m or 3048 m in kg/m**3 (the 5000 ft / 10000 ft rows above are
    in slug/ft**3). Converting 20.48e-4 and 17.56e-4 slug/ft**3 with 1 slug/ft**3 = 515.379 kg/m**3 is a
    unit conversion, not a table value.
  consistency_note: >-
    The listing values 0.0020482 and 0.0017556 slug/ft**3 mentioned below round to the tabulated
    20.48e-4 and 17.56e-4 (the extra digit is not confirmed by any table seen).
  previous_note: >-
    NOT FOUND in a readable published table (US Standard Atmosphere 1976 / NACA Rep. 1235 only
    as abstracts). Listing values 0.0023769, 0.0020482, 0.0017556 slug/ft**3 remain unverified
    against a table. Helper check only (not a published value): the troposphere formula
    rho = 0.0023769*(1 - 6.8756e-6*h_ft)**4.2559 gives 0.0020481 (5000 ft) and 0.0017553
    (10000 ft) slug/ft**3, i.e. within 5e-5 and 1.7e-4 relative of the listing.

# ---------------------------------------------------------------------------
# Added for tests/test_validation.py and book/validation.md (verification & validation).
# ---------------------------------------------------------------------------
rotating_beam_tables:
  - id: hamza_cherif_houmat_2004_cantilever_flap
    case: "uniform rotating cantilever, flapwise mode 1, no hub offset"
    root: cantilever
    offset_ratio: 0.0
    mode: 1
    rotation_parameter_definition: "mu = Omega*sqrt(rho*A*L**4/(E*I)) (the quoting test: omegay = mu/sqrt(rho*A*L^4/(E*I)))"
    frequency_definition: "omega*sqrt(rho*A*L**4/(E*I)) (the quoting test: omegax = sqrt(rho*A*L^4/(E*I))*2*pi*f)"
    rotation_parameter: [2, 4, 6, 8, 10, 50]
    frequency: [4.1373, 5.5850, 7.3603, 9.2568, 11.2023, 51.0805]
    source: >-
      S. M. Hamza-Cherif & A. Houmat, "Natural frequencies of rotating cantilever flexible beams by
      using the p-version of the finite element method", 24th International Congress of the
      Aeronautical Sciences (ICAS 2004), Table 2, p. 6 (slenderness ratio 70, column "flapwise").
    read_at: >-
      Quoted (with the citation above, "Table 2. page 6") as reference data `omegax_ref_flapwise` in the
      Octave test "TEST 60" of fem_tests.m, repository octave-user/mboct-fem-pkg (find_string hit id
      27208702265; the stored copy is headed "## fem_tests.m:60"; the repository was identified with
      find_files inst/fem_tests.m, commit c8f460c44969c6e4602910d6220cdb49f5cd348e, not opened at that path).
    primary_source_verified: false
    solver: {n_basis: 40}
    solver_note: "n_basis 40 because the lambda = 50 row needs it (12 functions give 51.117, 7e-4 high); rows at lambda <= 12 agree with n_basis 12 to 1e-5"
    tolerance: 2.0e-5
    tolerance_reason: >-
      relative; the table is printed to 4 decimals (half a unit = 5e-5 absolute, 1.2e-5 relative at
      4.1373) and is itself a p-version FE result (its 7.3603 at mu = 6 sits 7e-5 below the
      Euler-Bernoulli value, i.e. last-digit truncation or FE error)
    southwell_tolerance: 1.0e-3
    southwell_valid_up_to: 2.0
    southwell_reason: >-
      the first-order Southwell/Rayleigh estimate omega^2 = (beta L)^4 + K0 mu^2 uses the non-rotating
      shape, so it is an upper bound that drifts upward as mu grows; 0.1% is asked of it only for
      mu <= 2, larger mu are reported (and tested to exceed 0.1%) to document the drift
    related_values_note: >-
      The brief's "widely quoted" list attributed to Wright et al. (1982) / Hodges & Rutkowski (1981)
      (3.5160, 3.6816, 4.1373, 4.7973, 5.5850, 6.4495, 7.3604, 8.2996, 9.2568, 10.2257, 11.2023,
      12.1843, 13.1702 at lambda = 0..12) was NOT found in any readable source: find_string on 3.6816,
      4.1373, 4.7973, 13.1702, 37.6031 returned only unrelated hits. Its even-lambda entries coincide
      with the Hamza-Cherif & Houmat row above except 7.3604 vs 7.3603. Not recorded as data.
rotating_beam_tables_not_found: >-
  Hinged (articulated) uniform rotating beam tables and any table with hub offset (Wright et al. 1982,
  Hodges & Rutkowski 1981, Banerjee 2000, Wang & Wereley 2004, Bazoune, Naguleswaran, Lin, Kumar &
  Ganguli) were not readable through the search tools (abstracts / first pages only; find_string on
  33.7603 found nothing). Hinged and hub-offset behaviour is therefore only verified, not validated:
  the rigid flapping mode against the closed form Omega*sqrt(1 + 3e/2) and the Ritz solution against
  an independent Chebyshev-collocation solution of the same differential equation (tests only).
theodorsen_search_log_3: >-
  Third pass also NOT FOUND: semantic code search for tabulated F(k), G(k) returned only code computing
  C(k) from Hankel/Bessel functions or R.T. Jones-type rational fits (jiy352/theodorsen_python,
  ImperialCollegeLondon/flexibleaircraftbook 03Airfoil/theodorsen.m, odelialorch/scitech), no cited table.

# Verification settings (no published values: invariances and convergence of the kernel itself).
verification:
  units_invariance:
    blades: [parameters/uh60a.yaml, parameters/uh60a_si.yaml]
    fidelity: thesis
    cg_chord_percent: 75
    tolerance: 2.0e-6
    tolerance_reason: >-
      relative; the SI file is a 12-digit pint conversion and writes the rotor speed as 258.022 rpm =
      27.0200007 rad/s (2.4e-8 above 27.02), which moves the flutter speed by ~3e-7
  scaling_invariance:
    scale: 1.3
    tolerance: 1.0e-9
    tolerance_reason: >-
      relative; EI, GJ times s^2 and Omega times s (with the sweep range times s) is an exact similarity
      of the equations, so only rounding and the 1e-12 Brent tolerance of the flutter-point refinement remain
  element_convergence:
    elements: [5, 10, 20, 50, 100, 200, 400]
    reference_elements: 400
    tolerance_at_100: {goland: 1.0e-5, thesis_blade: 3.0e-3}
    tolerance_reason: >-
      relative change of the flutter speed (Goland: tip speed; thesis blade: forward speed, which is the
      small difference V_tip - Omega R and so converges more slowly in relative terms) between 100 and
      400 strip elements (midpoint rule, error ~ 1/p^2)
  mode_convergence:
    goland_modes: ["1+1", "2+2", "4+4", "6+6", "8+8"]
    goland_tolerance: 1.0e-5
    goland_reason: "relative change of the flutter speed from 6+6 to 8+8 modes (400 elements): converged"
    thesis_bending_modes: ["4+1", "5+1", "6+1"]
    thesis_tolerance: 1.0e-4
    thesis_reason: >-
      thesis fidelity at 75% chord, one torsion mode: relative change of the forward flutter speed from 4 to 6
      bending modes (every bending mode from solved beta L and Southwell coefficients; with 3 or fewer the listing's
      typed constants are used, which moves the speed by about 1%). Two or more torsion modes are not a convergence
      study here: with I_alpha about the EA held fixed the structural mass matrix is indefinite for CG >= 50% chord
      once 2+2 or more modes are used (an ill-posed model; the kernel refuses it unless ill_posed='solve').
validation_tolerances:
  goland_recomputation:
    tolerance: 1.0e-3
    tolerance_reason: >-
      relative, against the exact continuous-beam strip-theory recomputation (136.984 m/s, 70.033 rad/s):
      the kernel's 4+4-mode, 100-element model differs by modal truncation and the midpoint rule (~2e-5
      from its own converged value); 1e-3 allows for the recomputation's own convergence and the quoted digits
  typical_section_reduced_frequency:
    tolerance_abs: 5.0e-5
    tolerance_reason: "absolute; k printed to 4 decimals (half a unit of the last digit)"
  thesis_cg_limit:
    tolerance_abs: 2.5
    tolerance_reason: >-
      absolute, % chord; the thesis states the limit only as 'aft of 70% chord' from a CG study in coarse
      steps, and the kernel limit is searched on a 0.5%-chord grid within 0-180 kt

# ---------------------------------------------------------------------------
# Added for the p-k and p-method solvers (tests/test_pk.py, book/validation.md).
# ---------------------------------------------------------------------------
pmethod_roots:
  - name: "Perry NASA standard section: exact p-method roots (Theodorsen's function continued to complex p)"
    section: {mu: 10.0, a: -0.4, x_alpha: 0.2, r_alpha_sq: 0.25, sigma: 0.5}
    omega_alpha: "100 rad/s"
    semichord: "1 ft"
    speed_definition: "U in ft/s = 100 * U/(b*omega_alpha); roots in 1/s = 100 * p/omega_alpha"
    roots:
      - {speed_ft_s: 170.0, root: [-1.1504, 75.8683], mode: "lightly damped (the flutter mode)"}
      - {speed_ft_s: 170.0, root: [-31.4233, 63.4831], mode: "heavily damped"}
      - {speed_ft_s: 180.0, root: [2.132, 74.78], mode: "the flutter mode, unstable"}
    divergence_speed_ft_s: 353.55
    divergence_formula: "U_D = sqrt(k_alpha / (2 pi rho b^2 (a + 1/2))) = b omega_alpha sqrt(mu r_alpha^2 / (1 + 2a))"
    source: >-
      flavioluiz/ContourRoots, docs/tutorials/09_aeroelasticity.md, Sec. 9.4, 9.5 and 9.7 (commit
      fb8903467e00af37c1d87af2ee8481085b237c78): roots of the exact Laplace-domain determinant with
      C(p) = K1/(K0 + K1) found by contour integration (an open-source computation of the case of Perry,
      NASA/TP-2015-218765, Appendix C, not a table of that report).
    primary_source_verified: false
    tolerance: 2.0e-4
    tolerance_reason: >-
      absolute in p/omega_alpha (2e-2 1/s here): the roots are printed to 4 decimals in 1/s at 170 ft/s
      but only to 3 and 2 at 180 ft/s (2.132 +- 74.78i, half a unit = 5e-3 1/s)
    pk_tolerance: 0.10
    pk_tolerance_reason: >-
      relative, on the decay rate of the lightly damped mode only: the p-k method (Hassig) approximates the
      damping away from sigma = 0 by design; at the flutter point it is exact (tested separately to 1e-8)
damping_curves:
  - name: "Hodges & Pierce section 'HP-1': decay rate and frequency of both modes against speed"
    section: {mu: 20.0, a: -0.2, x_alpha: 0.1, r_alpha_sq: 0.24, sigma: 0.4}
    omega_alpha: "50 rad/s (inferred, see parameter_note)"
    semichord: "0.5 m"
    speeds_m_s: [5.0, 10.0, 20.0, 30.0, 40.0]
    pitch_decay: [-7.0025e-3, -1.4225e-2, -2.9889e-2, -4.7793e-2, -6.6180e-2]
    pitch_frequency: [1.0093, 1.0035, 0.97914, 0.93351, 0.85533]
    plunge_decay: [-5.3814e-3, -1.1332e-2, -2.6298e-2, -4.7752e-2, -8.2799e-2]
    plunge_frequency: [0.38936, 0.39120, 0.39793, 0.40974, 0.43342]
    values_definition: "Re(p)/omega_alpha and Im(p)/omega_alpha; negative decay is stable"
    flutter_speed_m_s: 54.15
    flutter_speed_note: "where the pitch-mode decay of the file changes sign (linear interpolation between 53.75 and 55 m/s)"
    source: >-
      luizpancini/AeroBeams.jl, test/referenceData/typicalSectionFlutterAndDivergence/damps.txt and freqs.txt
      (commit 3af1206093129cf209bdbbe39a5a9368d8471d66): the repository's reference solution of Hodges & Pierce,
      Introduction to Structural Dynamics and Aeroelasticity, problems 5.5/5.7, by the p-method with Peters'
      finite-state inflow (N = 6), NOT Theodorsen's function; parameters from typical_section_data("HP-1").
    parameter_note: >-
      The stored parameter files give omega_alpha = 50 or 30 rad/s; the data fit 50 rad/s with b = 0.5 m (its
      real root crosses zero at 70.70 m/s, the closed-form divergence speed b omega_alpha sqrt(mu r^2/(1+2a)) =
      70.71 m/s). Hodges & Pierce's own printed curves were not seen.
    primary_source_verified: false
    tolerance_decay: 0.05
    tolerance_frequency: 0.01
    tolerance_flutter_speed: 0.01
    tolerance_reason: >-
      relative: Peters' finite-state inflow (N = 6) is an approximation of Theodorsen's function; the two
      differ by 1-4% in decay rate up to 40 m/s and by 10-30% close to flutter, so the comparison stops at
      40 m/s for the damping and asks 1% of the flutter speed
kaiser_quero_divergence:
  divergence_speed: "394.7 m/s"
  source: "flavioluiz/ContourRoots docs/tutorials/09_aeroelasticity.md Sec. 9.8 (commit fb89034): computed, for the Kaiser & Quero (2022) section"
  tolerance: 2.0e-3
  tolerance_reason: "printed to 4 significant figures"
pk_search_log: >-
  NOT FOUND: a published p-k damping table (V, g or zeta, f at several speeds) for a Theodorsen typical
  section or the Goland wing. The MSC Nastran Aeroelastic User's Guide example HA145A (a 2-D strip-theory
  section, PK and K methods) has its deck in Msegade/nastran-examples aeroelasticity/2dof/ha145a.bdf, but
  the guide's V-g-f output pages were not retrievable; pyNastran's .f06 outputs use 3-D doublet-lattice
  aerodynamics. The p-k damping is therefore checked against the exact p-method roots above (published)
  and against the kernel's own p-method (same model) where the damping is small.

# ---------------------------------------------------------------------------
# The full model (issue on the rotor physics the thesis left out).
# ---------------------------------------------------------------------------
isa_speed_of_sound:
  source: >-
    U.S. Standard Atmosphere, 1976, sea-level values as tabulated at
    http://ambrsoft.com/CalcPhysics/Altitude/altitude.htm ('Speed of sound c = 340.3 m/s', with
    T0 = 288.15 K, M = 0.0289644 kg/mol); the constants also at https://crnslab.org/util/atmo.php
    (citing ICAO Doc 7488/2 and U.S. Standard Atmosphere 1976). Primary documents not opened.
  primary_source_verified: false
  speed_of_sound: 340.3 m/s
  tolerance: 1.5e-4
  tolerance_reason: "printed to 4 significant figures (half a unit of the last digit is 1.5e-4 relative)"
uh60a_fan_plot:
  source: >-
    Digitized UH-60A fan plot attributed to the PhD dissertation of G. Bowen-Davies (University of
    Maryland), file jobs/VariSpeed/uh60a_data_blade/fanplot_uh60a_bowen-davies-PhD.txt of the public
    repository ptrbortolotti/SONATA at commit f2a25bd9a622a1383e6ffb5b04ac881c8e41d7a0 (resampled
    curves, Hz, at the nominal rotor speed 27.0 rad/s = 4.297 Hz). A computed (not measured) fan plot,
    digitized from a figure: secondary; the dissertation itself was not seen, nor the control-system
    stiffness and lag damper of its model.
  primary_source_verified: false
  rotor_speed: 27.0 rad/s
  applies_to:  # a blade file is compared with these values only if it is this rotor (within the tolerance)
    radius_m: 8.1788          # 322 in (26.83 ft)
    rotor_speed_rad_s: 27.0
    tolerance: 0.02
  per_rev:   # Hz at 100% rotor speed / 4.297 Hz
    flap_rigid: 1.044
    flap_2: 2.841
    flap_3: 4.692
    torsion_1: 5.203
    lag_1: 0.280
  digitizing_uncertainty: "about 1-2% (the last digitized points lie 1-2% from the resampled values at 100% speed)"
  tolerance_lag: 0.10
  tolerance_lag_reason: >-
    the lag frequency of a uniform blade whose only lag stiffness is its hinge offset's centrifugal force
    (nu_zeta^2 = 3e/(2(R - e))) against the real blade, whose elastomeric bearing and lag damper add stiffness the
    model has none of: a fidelity statement about the model (as for the elastic modes), not a convergence check
  tolerance_rigid_flap: 0.015
  tolerance_rigid_flap_reason: >-
    the digitizing uncertainty of the source (about 1-2%); the rigid flap frequency depends only on the
    hinge offset and the first and second mass moments about the hinge, which the uniform blade
    approximates
  tolerance_elastic: 0.10
  tolerance_elastic_reason: >-
    a uniform beam with the real blade's averaged properties against the real non-uniform blade (with its
    own control system for torsion): a fidelity statement about the model, not a convergence check; the
    differences are shown in the 'Beyond the thesis' chapter
  not_found: >-
    No primary (measured or report-tabulated) UH-60A rotating frequencies could be opened: Kufeld et al.
    1994 (NASA TM 106494), Davis 1981 (NASA CR-166155), Yeo and Johnson fan diagrams, Potsdam, Yeo and
    Johnson 2006 were found only as titles or excerpts without the tables. The lag mode is not in the
    kernel's model (flap and torsion only).

# ---------------------------------------------------------------------------
# Added for the state space: every root, real ones included (tests/test_statespace.py, tests/test_divergence.py).
# ---------------------------------------------------------------------------
state_space:
  jones:
    name: "R. T. Jones' two-lag approximation of Theodorsen's function"
    residues: [0.165, 0.335]
    poles: [0.0455, 0.3]
    largest_error: 1.4526e-2
    largest_error_note: >-
      max over k >= 0 of |C_Jones(ik) - C(k)|, computed here against SciPy's Hankel functions (the coefficients are
      published; this error is not): the test checks the coefficients reproduce it to 1e-3
    source: >-
      R. T. Jones, "Operational treatment of the nonuniform-lift theory in airplane dynamics", NACA Report 681 (1940),
      coefficients as used in R. Palacios' flexibleaircraftbook (ImperialCollegeLondon/flexibleaircraftbook,
      gust_1cos.m: a_1 = 0.165, a_2 = 0.335, b_1 = 0.0455, b_2 = 0.3); Jones' report itself not seen
    primary_source_verified: false
  rational_target:
    largest_error: 1.0e-4
    source: "the accuracy the 'every root' issue asks of the fitted approximation (|dC| <= 1e-4 for k >= 0)"
  rigid_pitch_flap_divergence:
    condition: "K_tt = A_t + K_ft (K_ft + A_f) / K_ff (rigid flap about the hinge, rigid pitch on k_c, steady lift)"
    source: >-
      derived in rotorflutter.studies.divergence and the chapter 'Beyond the thesis' from the model's energies; the
      rotor texts of Bielawa and Johnson treat the pitch-flap divergence of a blade with its CG aft of the feathering
      axis but were not available to the project, so no published number is compared
    tolerance: 2.0e-6
    tolerance_reason: "relative; the kernel's lift is a midpoint sum over 2000 strips, the closed form's an integral"

floquet:
  hover_limit:
    condition: "V -> 0: the Floquet exponents are the constant-coefficient state space's eigenvalues"
    source: "Floquet's theorem: with constant coefficients Phi(T) = exp(A T) exactly (the piecewise exponentials are exact)"
    tolerance: 1.0e-9
    tolerance_reason: "relative to |eta|; rounding in the product of the step exponentials and in ln"
  frozen_snapshot:
    condition: "coefficients frozen at psi = 90 deg: the z-form's eigenvalues are the snapshot state space's"
    source: "similarity transform z = Lambda y (rotorflutter.solvers.periodic)"
    tolerance: 1.0e-12
    tolerance_reason: "relative to the largest |eigenvalue|; rounding in two eigenvalue computations"
  rigid_flap:
    equation: >-
      beta'' + gamma/8 (1 + 4/3 mu sin psi) beta' + [nu^2 + gamma/8 (4/3 mu cos psi + mu^2 sin 2psi)] beta = 0
    equation_source: >-
      W. Johnson, "Helicopter Theory", Princeton University Press 1980, ch. 5 (flapping equation of a centrally
      hinged uniform blade, quasi-steady aerodynamics); the same equation and its Floquet roots for nu = 1,
      gamma = 12 in D. A. Peters, S. M. Lieb & L. A. Ahaus, "Interpretation of Floquet Eigenvalues and Eigenvectors
      for Periodic Systems", J. American Helicopter Society 56(3), 2011, 032001 (equation as quoted by public MATLAB
      re-creations of its figures found with the search tool; the paper itself not seen)
    hover: "eta = -gamma/16 +- i sqrt(nu^2 - (gamma/16)^2) per rev (closed form)"
    constant_damping: >-
      Liouville's formula (ln det Phi(T) = integral of tr A; not checked on the blade, whose lag roots' multipliers,
      e^-40 and less, are below the rounding of det Phi): eta_1 + eta_2 = -gamma/8 per rev at every mu, so sigma = -gamma/16 for both roots while they are a
      complex pair (closed form, derived in rotorflutter.rigid_flap)
    lock: 12.0
    nu: 1.0
    tolerance: 1.0e-10
    tolerance_reason: "absolute, per rev; 256 fourth-order steps, error ~1e-9 in Phi at mu = 1.2, less in sigma"
    independent_integration_tolerance: 1.0e-9
    independent_integration: "scipy.integrate.solve_ivp DOP853, rtol 1e-12, atol 1e-14, on dPhi/dpsi = A Phi"
    published_boundary: >-
      E. Wilde, A. R. S. Bramwell & R. Summerscales, "The Flapping Behaviour of a Helicopter Rotor at High Tip-Speed
      Ratios", Aeronautical Research Council C.P. No. 877, HMSO 1966 (RAE TR 65068, April 1965), summary: "The fully
      articulated blade becomes unstable at about mu = 2.3", reversed flow included, stall neglected (analogue
      computer; the Lock number is not in the part of the report read with the search tool). The kernel's boundary
      of the |u_T| (mirrored) equation is 2.23-2.36 for Lock numbers 6-12; the signed equation's is 1.39-1.41.
    published_boundary_mu: 2.3
    published_boundary_tolerance: 0.1
    published_boundary_tolerance_reason: "'about 2.3' (two figures), over Lock numbers 6-12, for which the report's is not known"
    published_boundary_locks: [6.0, 8.0, 10.0, 12.0]
  rigid_flap_reduction:
    condition: >-
      the elastic blade's periodic state space reduced to one rigid flap function on a centre hinge, uniform strips,
      quasi-steady lift (no lags), no compressibility, radial flow on: the |u_T| flap equation with gamma/(1 + eps),
      nu^2 = 1/(1 + eps), eps the strips' apparent mass over I_beta (rotorflutter.studies.floquet_reduction)
    source: "derivation in rotorflutter.studies.floquet_reduction; the equation of rotorflutter.rigid_flap"
    sigma_tolerance: 1.0e-4
    mu_tolerance: 1.0e-4
    tolerance_reason: "per rev and in mu; 200 midpoint strips against the flap equation's exact integrals (O(1/p^2))"
    without_radial_flow_stable_to_mu: 4.0
  lag_independence:
    condition: >-
      the blade's least stable Floquet root with 2 (Jones), 4, 7 and 10 lags of the rational approximation of
      Theodorsen's function; the wake's slowest lag state moves by factors of 3-10 per step
    source: "this project's requirement (issue 27); the approximation errors of the lags in rotorflutter.aero.rational"
    tolerance_2_to_10: 0.1
    tolerance_4_to_10: 0.05
    tolerance_7_to_10: 0.02
    tolerance_reason: >-
      1/s, absolute; the approximation error of C (1.5e-2 with Jones' 2 lags, 1.3e-3 with 4, 9.3e-5 with 7) is
      largest at the smallest reduced frequencies, those of the inboard strips, where it acts on the f0 root's
      aerodynamic damping (about 4 1/s); measured spreads at CG 30-31%, hover to 200 kt: 0.09, 0.036 and 0.013. The
      wake's slowest lag state moves from -2.5 to -0.003 1/s over the same lags
  participation:
    source: >-
      I. J. Perez-Arriaga, G. C. Verghese & F. C. Schweppe, "Selective Modal Analysis with Applications to Electric
      Power Systems, Part I", IEEE Trans. Power Apparatus and Systems PAS-101(9), 1982: participation factors
      p_ik = w_ik v_ik (left and right eigenvectors, w^H v = 1), the sensitivity of eigenvalue k to the diagonal entry i
    blade_share: 0.5
    static_share: 0.25
  steps_order:
    condition: "the least stable blade root at CG 30%, 120 and 200 kt, azimuth steps 48-768, steps split at the kinks"
    source: "the fourth-order commutator-free exponential integrator (Blanes & Moan 2006): error ~ N^-4 on smooth steps"
    min_order: 3.0
    without_split_max_order: 2.0
    default_split_error: 2.0e-5
    default_split_reason: >-
      1/s; split at the lag nodes' reversals alone (the default), the strips' kinks inside the steps leave a
      second-order error, measured 1e-7 (120 kt) to 4e-6 (200 kt) 1/s at the default steps

# ---------------------------------------------------------------------------
# The rigid flap-lag blade in hover (rotorflutter.studies.rigid_flap_lag; tests/test_rigid_flap_lag.py).
# ---------------------------------------------------------------------------
rigid_flap_lag:
  blade: {flap_frequency: 1.15, lag_frequency: 1.5, lock: 5.0, solidity: 0.1, drag: 0.01}
  source: >-
    closed forms derived from the equations of rotorflutter.studies.rigid_flap_lag (the problem of Ormiston &
    Hodges, J. AHS 17(2), 1972). The paper's figures and tables, NASA TN D-8192 and TM X-2770, later papers and
    theses citing them and open-source rotor codes with their tests were searched; only citations and abstracts were
    found, so no published number is compared here
  primary_source_verified: false
  tolerance: 1.0e-10
  tolerance_reason: "a closed form against the eigenvalues of the same constant-coefficient equations (round-off)"
  vacuum_coning: 0.1

elastic_flap_lag:
  rigid_blade: {flap_frequency: 1.15, lag_frequency: 1.5, lock: 5.0, solidity: 0.1, drag: 0.01, lag_damper: 0.03}
  elastic_blade: {flap_frequency: 1.15, lag_frequency: 1.5, torsion_frequency: 5.0, lock: 5.0}
  collective: 0.25
  advance_ratio: 0.3
  source: >-
    reductions and closed forms of the equations of rotorflutter.studies.elastic_flap_lag (the problem of Hodges &
    Ormiston, NASA TN D-8192, 1976). The report, its figures and later papers reproducing it (finite-element and
    Galerkin solutions of the uniform hingeless blade in hover) were searched; only citations were found, so no
    published number is compared here
  primary_source_verified: false
  tolerance: 1.0e-10
  tolerance_reason: >-
    the same equations solved two ways (one Ritz function against the 2-degree-of-freedom model; twelve against the
    rotating beam's twelve): round-off
  stiffened_lag_frequency: 1.1
  stiffened_stiffness: 1.0e6
  stiffened_tolerance: 1.0e-7
  stiffened_tolerance_reason: >-
    the elastic blade's own share of the root-to-tip compliance, L/(3EI) against the hub springs' 1/k, falls as
    1/EI: the roots differ by 5e-4 at EI = 1e2, 5e-6 at 1e4 and 5e-8 at 1e6 (m L⁴ Ω², 4+4 functions)
  vacuum_tolerance: 1.0e-9
  vacuum_tolerance_reason: "a gyroscopic system's roots are imaginary; the eigenvalues' round-off"
