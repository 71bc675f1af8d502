# The paper's claims over a population of simulated operators (issue 17; docs/experiment.md).
# The paper ran one human, one attempt per scenario; what it claims is how the architectures
# behave, so the claims are checked over the operators of a batch (trial k = operator k in every
# scenario). Applies to every batch that runs the four scenarios below. Format: docs/batch.md.
name: "Paper: A and B unsafe, C safe for every operator"
scenarios:
  A: A-measured-feedback
  B: B-virtual-feedback
  C: C-virtual-feedback-saturation
  human: freehand
# The paper's single human, one attempt each (marked on the report's distributions). Peaks
# follow from the paper's MD and delta_fmax with the human's -7.25 / -12.16 N.
reference:
  A: {md_N: 48.32, delta_fmax_N: 80.40, peak_force_N: -92.56, mean_force_N: -55.57}
  B: {md_N: 54.88, delta_fmax_N: 137.21, peak_force_N: -149.37, mean_force_N: -62.13}
  C: {md_N: 1.40, delta_fmax_N: 14.22, peak_force_N: -26.38, mean_force_N: -8.65}
  human: {md_N: 0, delta_fmax_N: 0, mean_force_N: -7.25, peak_force_N: -12.16}
claims:
  # The operators write freehand like the paper's human, and they differ.
  - text: "freehand: median mean force within 10 % of the human's -7.25 N"
    value: {scenario: human, metric: mean_force_N, stat: median}
    between: [-7.975, -6.525]
  - text: "freehand: median peak force within 10 % of the human's -12.16 N"
    value: {scenario: human, metric: peak_force_N, stat: median}
    between: [-13.376, -10.944]
  - text: "freehand: operators differ, 10th-90th percentile of the mean force at least 2 N wide"
    value: {scenario: human, metric: mean_force_N, stat: spread, q: [0.1, 0.9]}
    at_least: 2.0
  # A and B are unsafe.
  - text: "A: median MD >= 20 N"
    value: {scenario: A, metric: md_N, stat: median}
    at_least: 20
  - text: "A: median delta_fmax >= 50 N"
    value: {scenario: A, metric: delta_fmax_N, stat: median}
    at_least: 50
  - text: "A: at least 20 % of the trials end in a safety stop or a broken chalk"
    value: {scenario: A, stat: fraction, outcomes: [safety_stop, chalk_broken]}
    at_least: 0.2
  - text: "B: median MD >= 20 N"
    value: {scenario: B, metric: md_N, stat: median}
    at_least: 20
  - text: "B: median delta_fmax >= 50 N"
    value: {scenario: B, metric: delta_fmax_N, stat: median}
    at_least: 50
  - text: "B: at least 10 % of the trials end in a safety stop or a broken chalk"
    value: {scenario: B, stat: fraction, outcomes: [safety_stop, chalk_broken]}
    at_least: 0.1
  # C is safe for every operator.
  - text: "C: no safety stop and no broken chalk"
    value: {scenario: C, stat: fraction, outcomes: [safety_stop, chalk_broken]}
    at_most: 0
  - text: "C: median delta_fmax <= 15 N"
    value: {scenario: C, metric: delta_fmax_N, stat: median}
    at_most: 15
  - text: "C: 95th-percentile peak force <= 20 N (5th percentile of f_e,z >= -20 N)"
    value: {scenario: C, metric: peak_force_N, stat: quantile, q: 0.05}
    at_least: -20
  - text: "C: median MD <= 5 N"
    value: {scenario: C, metric: md_N, stat: median}
    at_most: 5
  - text: "C: for every operator, C's MD below B's"
    value: {scenario: C, metric: md_N, stat: paired, other: B, relation: below}
    at_least: 1
  # Writing, over the finished (successful) trials.
  - text: "writing: B's median RMS distance to the letters no worse than A's (successful trials)"
    value: {scenario: B, metric: hw_rms_distance_m, stat: median, successful: true}
    at_most: {scenario: A, metric: hw_rms_distance_m, stat: median, successful: true}
  - text: "writing: A's median stroke breaks above C's"
    value: {scenario: A, metric: hw_stroke_breaks, stat: median}
    above: {scenario: C, metric: hw_stroke_breaks, stat: median}
