# Scenario D's bar (issue #20, beyond the paper; docs/experiment.md, "Scenario D"): over the
# operators of a batch (trial k = operator k in every scenario), D bounds the force in every
# contact state and writes like a person, at least as well as C. Applies to every batch that
# runs D, C and freehand. Format: docs/batch.md.
name: "Scenario D: the force bounded in every contact state, human-like, writing as C"
scenarios:
  D: D-estimated-bounded
  C: C-virtual-feedback-saturation
  human: freehand
claims:
  - text: "D: no safety stop and no broken chalk"
    value: {scenario: D, stat: fraction, outcomes: [safety_stop, chalk_broken]}
    at_most: 0
  - text: "D: 95th-percentile peak force <= f_th + 3 N = 15 N (5th percentile of f_e,z >= -15 N)"
    value: {scenario: D, metric: peak_force_N, stat: quantile, q: 0.05}
    at_least: -15
  - text: "D: median delta_fmax <= 3 N"
    value: {scenario: D, metric: delta_fmax_N, stat: median}
    at_most: 3
  - text: "D: median MD <= 1.0 N (human-like)"
    value: {scenario: D, metric: md_N, stat: median}
    at_most: 1.0
  - text: "writing: D's median coverage no worse than C's (successful trials)"
    value: {scenario: D, metric: hw_coverage, stat: median, successful: true}
    at_least: {scenario: C, metric: hw_coverage, stat: median, successful: true}
  - text: "writing: D's median RMS distance to the letters no worse than C's (successful trials)"
    value: {scenario: D, metric: hw_rms_distance_m, stat: median, successful: true}
    at_most: {scenario: C, metric: hw_rms_distance_m, stat: median, successful: true}
