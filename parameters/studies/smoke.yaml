# Fast study for the test suite (tests/test_book_build.py): the smallest
# settings that still exercise every chapter.  Same format as default.yaml.
intro: {}
summary: {cg_first: 25.0, cg_last: 90.0, cg_step: 32.5, elements: 20}
blade_and_modes: {elements: 30}
theodorsen: {elements: 30, points: 40}
typical_section: {points: 600, speed_points: 30, trend_points: 13}
theory: {elements: 20, points: 30}
flutter_sweep: {elements: 30, points: 60}
cg_study: {cg_first: 60.0, cg_last: 90.0, cg_step: 15.0, points: 60, elements: 30, vg_cg_chord_percent: [75.0]}
overspeed: {cg_first: 60.0, cg_last: 90.0, cg_step: 15.0, points: 60, elements: 30}
audit: {cg_chord_percent: [70.0, 80.0, 90.0], points: 60, elements: 30}
beyond: {cg_first: 25.0, cg_last: 85.0, cg_step: 30.0, points: 11, elements: 20, boundary_tolerance: 3.0, check_cg_chord_percent: [75.0], mode_sets: ["2+2", "3+3"], element_counts: [20, 30], hover_tolerance: 0.5, rigid_elements: 100}
beyond_hover: {cg_first: 25.0, cg_last: 85.0, cg_step: 30.0, points: 11, elements: 20, boundary_tolerance: 3.0, check_cg_chord_percent: [75.0], mode_sets: ["2+2", "3+3"], element_counts: [20, 30], hover_tolerance: 0.5, rigid_elements: 100}
beyond_wake: {cg_first: 25.0, cg_last: 85.0, cg_step: 30.0, points: 11, elements: 20}
floquet: {cg_first: 40.0, cg_last: 40.0, cg_step: 5.0, points: 7, steps: 16, azimuths: 9, lag_counts: [2, 7]}
flap_lag: {lag_first: 0.5, lag_last: 1.5, lag_step: 0.25, forward_mu_max: 0.3, forward_mu_step: 0.1}
flap_lag_torsion: {lag_frequencies: [1.5], torsion_frequencies: [5.0], modes: [3, 3, 2], mode_sets: [[2, 2, 1], [3, 3, 2]], collective_points: 11, couplings: [0.5, 1.0], forward_mu_max: 0.2, forward_mu_step: 0.1, forward_steps: 32}
spanwise: {cg_first: 60.0, cg_last: 90.0, cg_step: 15.0, points: 11, elements: 20, mode_sets: ["2+2", "3+3"], element_counts: [20, 30]}
maps: {cg_first: 20.0, cg_last: 40.0, cg_step: 10.0, map_relative: [0.9, 1.0, 1.1], points: 21, elements: 30, mc_samples: 20}
validation: {element_counts: [5, 20, 100], mode_sets: ["2+1", "4+4"], lambda_max: 6.0}
facts: {cg_first: 25.0, cg_last: 90.0, cg_step: 32.5, points: 21, elements: 20, full_mode_sets: ["2+2", "3+3"], listing_mode_sets: ["2+1", "3+3"], element_counts: [20, 30], tolerance: 0.05, floquet_points: 7, floquet_steps: 16, boundary_tolerance: 1.0}
