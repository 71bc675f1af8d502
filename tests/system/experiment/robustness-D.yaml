# Scenario D's robustness bar (issue #20; docs/experiment.md, "Scenario D: robustness"), checked
# by experiment.robustness_D on batches of C and D with the board changed by --set. Not installed:
# it is passed with --claims (C's failures are checked across the cases by the test script).
name: "Scenario D holds its peak bound on a changed board"
scenarios:
  D: D-estimated-bounded
  C: C-virtual-feedback-saturation
claims:
  - text: "D: every operator's peak force <= f_th + 3 N = 15 N"
    value: {scenario: D, metric: peak_force_N, stat: quantile, q: 0.0}
    at_least: -15
  - text: "D: no safety stop and no broken chalk"
    value: {scenario: D, stat: fraction, outcomes: [safety_stop, chalk_broken]}
    at_most: 0
