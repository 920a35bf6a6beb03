# Every candidate reading of docs/readings.md, run on Case 1 by `armbench readings` (a step of
# ./scripts/reproduce, output results/readings/). Each candidate's parameters are applied on top of
# the base case's controller, whose parameters carry the chosen readings; so each row differs from
# the chosen set by one reading only. The verdict column states protocol steps 1-2 (text, units);
# step 3 (network health) is computed. Range-normalised inputs (R6 range50) use the URDF joint
# ranges: J1 -500..500 mm, J2 -150..150, J3 -30..100, J4 -100..10, J5 -90..90 deg, mapped to 0..50.
base_case: case1.yaml
cycles: 5
readings:
  - id: R1
    title: error change unit
    controllers: [sofc, sfrbfnc]
    candidates:
      - {name: per_second, chosen: true, verdict: "step 2: integral times 10 ms-0.2 s", parameters: {flc: {error_change_per_second: true}}}
      - {name: per_sample, verdict: "literal eq. 15; step 2: integral time below one sample", parameters: {flc: {error_change_per_second: false}}}
  - id: R2
    title: reward delay
    controllers: [sofc]
    candidates:
      - {name: d0, chosen: true, verdict: "step 1: eq. 2's indices", parameters: {sofc: {reward_delay: 0}}}
      - {name: d5, verdict: "permitted by [4], not restated", parameters: {sofc: {reward_delay: 5}}}
  - id: R3
    title: SOFC learning signal
    controllers: [sofc]
    candidates:
      - {name: raw, verdict: "step 2: one gamma for mm and deg joints needs scaled e", parameters: {sofc: {learning_signal: raw}}}
      - {name: scaled, verdict: "steps 1-2 allow", parameters: {sofc: {learning_signal: scaled}}}
      - {name: saturated, chosen: true, verdict: "steps 1-2 allow; kept: the protocol leaves R3 undecided", parameters: {sofc: {learning_signal: saturated}}}
  - id: R5
    title: fuzzy universe
    controllers: [sofc]
    candidates:
      - {name: L1, chosen: true, verdict: "no text; normalised [-1, 1]", parameters: {flc: {universe_limit: 1}}}
      - {name: L3, verdict: "no text", parameters: {flc: {universe_limit: 3}}}
      - {name: L6, verdict: "no text", parameters: {flc: {universe_limit: 6}}}
  - id: R6
    title: RBFN input units
    controllers: [sfrbfnc]
    candidates:
      - {name: raw, verdict: "literal X(k); step 2: h < 1e-12, no gradient", parameters: {rbfn: {input_units: controller, input_scale: [1], input_offset: [0]}}}
      - {name: si, chosen: true, verdict: "step 2: O(0) ~ 3 mV as stated", parameters: {rbfn: {input_units: si, input_scale: [1], input_offset: [0]}}}
      - name: range50
        verdict: "step 2: O(0) ~ 8 V contradicts 'initial values set to 0'"
        parameters:
          rbfn:
            input_units: controller
            input_scale: [0.05, 0.05, 0.16666666666666666, 0.16666666666666666, 0.38461538461538464, 0.38461538461538464, 0.45454545454545453, 0.45454545454545453, 0.2777777777777778, 0.2777777777777778]
            input_offset: [-500, 0, -150, 0, -30, 0, -100, 0, -90, 0]
  - id: R7
    title: LM residual
    controllers: [sfrbfnc]
    candidates:
      - {name: controller, verdict: "step 2: unit differs from the inputs'", parameters: {rbfn: {residual: controller}}}
      - {name: si, verdict: "step 2: same units as the inputs", parameters: {rbfn: {residual: si}}}
      - {name: fuzzy, chosen: true, verdict: "ours (step 4 change 3): sat(beta^1 e), the fuzzy error", parameters: {rbfn: {residual: fuzzy}}}
      - {name: fuzzy_linear, verdict: "ours: beta^1 e not saturated", parameters: {rbfn: {residual: fuzzy_linear}}}
  - id: R8
    title: LM trains
    controllers: [sfrbfnc]
    candidates:
      - {name: all, verdict: "step 1: eqs. 7-9", parameters: {rbfn: {train: all}}}
      - {name: weights, chosen: true, verdict: "ours (step 4 change 1)", parameters: {rbfn: {train: weights}}}
  - id: R9
    title: output layer
    controllers: [sfrbfnc]
    candidates:
      - {name: tanh, chosen: true, verdict: "step 1: the nonlinear transformation layer", parameters: {rbfn: {output_layer: tanh}}}
      - {name: linear, verdict: "eq. 3 without that layer", parameters: {rbfn: {output_layer: linear}}}
  - id: R11
    title: mu floor
    controllers: [sfrbfnc]
    candidates:
      - {name: mu_min_1e-6, verdict: "estimate (the paper's schedule)", parameters: {rbfn: {mu_min: 1.0e-6}}}
      - {name: mu_min_0.01, chosen: true, verdict: "ours (step 4 change 2): mu never below mu_0", parameters: {rbfn: {mu_min: 0.01}}}
  - id: R12
    title: our changes cumulative
    controllers: [sfrbfnc]
    candidates:
      - {name: paper_literal, trace: true, verdict: "every network reading as the text states it (raw X, residual mm/deg, all, mu_min 1e-6)", parameters: {rbfn: {input_units: controller, residual: controller, train: all, mu_min: 1.0e-6}}}
      - {name: text_and_units, trace: true, verdict: "steps 1-2 (si X and residual, all, tanh)", parameters: {rbfn: {input_units: si, residual: si, train: all, mu_min: 1.0e-6}}}
      - {name: weights, verdict: "ours: step 4 change 1", parameters: {rbfn: {input_units: si, residual: si, train: weights, mu_min: 1.0e-6}}}
      - {name: weights+mu_floor, verdict: "ours: step 4 changes 1-2", parameters: {rbfn: {input_units: si, residual: si, train: weights, mu_min: 0.01}}}
      - {name: weights+mu_floor+fuzzy, chosen: true, trace: true, verdict: "ours: step 4 changes 1-3", parameters: {rbfn: {input_units: si, residual: fuzzy, train: weights, mu_min: 0.01}}}
      - {name: weights+mu_floor+fuzzy_linear, verdict: "ours: changes 1-2, beta^1 e unsaturated", parameters: {rbfn: {train: weights, mu_min: 0.01, residual: fuzzy_linear}}}
