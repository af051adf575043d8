# Study used for the published book: chapter name (toc `file:` entry) -> parameters
# passed to that chapter's `parameters` cell.  An optional `all:` mapping is
# applied to every chapter that declares the name.  `blade` and `output_dir` are
# always set by tools/build_book.py and may not appear here.
# Defaults follow the thesis listing: 100 elements, 300 sweep points, 1-901 ft/s.
intro: {cg_chord_percent: 75.0}
summary: {cg_first: 25.0, cg_last: 90.0, cg_step: 5.0, band_kt: 180.0, elements: 50}
blade_and_modes: {elements: 100, n_bending: 3, n_torsion: 2}
theodorsen: {elements: 100, speed_min_ft_s: 1.0, speed_max_ft_s: 901.0, points: 300}
typical_section: {}
theory: {}
flutter_sweep: {cg_chord_percent: 75.0, fidelity: thesis, modes: "3", elements: 100, speed_min_ft_s: 1.0, speed_max_ft_s: 901.0, points: 300}
cg_study: {cg_first: 25.0, cg_last: 90.0, cg_step: 2.5, vg_cg_chord_percent: [60.0, 70.0, 75.0, 85.0], speed_min_ft_s: 1.0, speed_max_ft_s: 901.0, points: 300, elements: 100, modes: 3, band_kt: 180.0}
overspeed: {cg_first: 25.0, cg_last: 90.0, cg_step: 2.5, vg_cg_chord_percent: 75.0, speed_min_ft_s: 1.0, speed_max_ft_s: 901.0, points: 300, elements: 100, modes: 3, band_kt: 180.0}
audit: {cg_chord_percent: [65.0, 70.0, 75.0, 80.0, 90.0], vg_cg_chord_percent: 75.0, speed_min_ft_s: 1.0, speed_max_ft_s: 901.0, points: 300, elements: 100}
beyond: {cg_first: 25.0, cg_last: 90.0, cg_step: 5.0, speed_min_ft_s: 1.0, speed_max_ft_s: 901.0, points: 61, elements: 100, band_kt: 180.0, boundary_tolerance: 0.25, torsion_per_rev: 4.3, thrust_coefficient: 0.0066, hover_cg_chord_percent: 40.0, check_cg_chord_percent: [40.0, 75.0, 90.0], mode_sets: ["3+3", "4+4", "5+5"], element_counts: [50, 100, 200]}
beyond_hover: {cg_first: 25.0, cg_last: 90.0, cg_step: 5.0, speed_min_ft_s: 1.0, speed_max_ft_s: 901.0, points: 61, elements: 100, band_kt: 180.0, boundary_tolerance: 0.25, torsion_per_rev: 4.3, thrust_coefficient: 0.0066, hover_cg_chord_percent: 40.0, check_cg_chord_percent: [40.0, 75.0, 90.0], mode_sets: ["3+3", "4+4", "5+5"], element_counts: [50, 100, 200]}
beyond_wake: {cg_first: 25.0, cg_last: 90.0, cg_step: 5.0, speed_min_ft_s: 1.0, speed_max_ft_s: 901.0, points: 61, elements: 100, torsion_per_rev: 4.3, thrust_coefficient: 0.0066}
floquet: {cg_first: 25.0, cg_last: 90.0, cg_step: 5.0, speed_min_ft_s: 1.0, speed_max_ft_s: 901.0, points: 31, steps: 48, azimuth_speed_kt: 120.0, lag_counts: [2, 4, 7, 10]}
flap_lag: {theta_max_deg: 34.0, lag_first: 0.3, lag_last: 2.0, lag_step: 0.02}
flap_lag_torsion: {theta_max_deg: 20.0, modes: [5, 5, 3], mode_sets: [[3, 3, 2], [5, 5, 3], [7, 7, 4]], collective_points: 41, couplings: [0.25, 0.5, 0.75, 1.0]}
spanwise: {elements: 100, points: 61, speed_min_ft_s: 1.0, speed_max_ft_s: 901.0, cg_first: 25.0, cg_last: 90.0, cg_step: 5.0, band_kt: 180.0, mode_sets: ["3+3", "4+4", "5+5", "6+6", "7+7"], element_counts: [50, 100, 200]}
maps: {cg_first: 20.0, cg_last: 40.0, cg_step: 0.5, map_parameter: torsional_stiffness, map_relative: [0.8, 0.85, 0.9, 0.95, 1.0, 1.05, 1.1, 1.15, 1.2, 1.25, 1.3], fidelity: corrected, method: p, modes: "4+4", elements: 100, points: 61, band_kt: 180.0, mc_samples: 200, mc_seed: 1}
validation: {}
# The build's facts (rotorflutter.book.build_facts): the model, its convergence study and the
# first-instability table, computed once before the chapters run and read by all of them.
facts: {cg_first: 25.0, cg_last: 90.0, cg_step: 5.0, convergence_cg: [40.0, 60.0, 75.0, 90.0], floquet_points: 61, floquet_steps: 48, boundary_tolerance: 0.1}
