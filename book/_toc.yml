# Table of contents: tools/build_book.py executes every notebook chapter listed here.
format: jb-book
root: intro
chapters:
  - file: summary
  - file: rerun
  - file: blade_and_modes
  - file: theodorsen
  - file: typical_section
  - file: theory
  - file: flutter_sweep
  - file: cg_study
  - file: overspeed
  - file: audit
  - file: beyond
  - file: beyond_hover
  - file: beyond_wake
  - file: floquet
  - file: flap_lag
  - file: flap_lag_torsion
  - file: spanwise
  - file: maps
  - file: validation
  - file: references
