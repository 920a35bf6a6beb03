# The paper's robustness claim (issue 14): an inappropriate learning rate gamma or weighting
# distribution varsigma makes the SOFC oscillate or go unstable, and the RBFN of the SFRBFNC removes
# that sensitivity. The same cases over a grid of gamma x varsigma (every joint the same value), SOFC
# vs SFRBFNC: Case 1 after the paper's cycles (SOFC 5, SFRBFNC 2), then Case 2 from the state each
# point's Case 1 learned, on the identified model results/ is made on.
#   build/release/armbench sweep experiments/sweeps/robustness.yaml --out results/sweeps/robustness --force
#   scripts/plot --sweep results/sweeps/robustness
sweep: robustness
description: "gamma x varsigma, SOFC vs SFRBFNC, Case 1 (paper's cycles) then Case 2"
cases:
  - case: ../case1.yaml
    controllers: [sofc, sfrbfnc]
  - case: ../case2.yaml
    controllers: [sofc, sfrbfnc]
set:
  model.actuators: ../models/rvm1_slide.identified.actuators.yaml   # relative to the case files
axes:
  - key: parameters.sofc.gamma          # learning rate, eq. (2); the paper: 0.7
    range: {from: 0.05, to: 5, count: 10, scale: log}
  - key: parameters.sofc.varsigma       # weighting distribution, eq. (2); the paper: 0.5
    range: {from: 0.1, to: 0.9, count: 9}
