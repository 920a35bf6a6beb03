# CI regression bounds (armbench reproduce --write-thresholds). Each bound is
# max(margin x the value of an honest run, floor); the gated cycle is each controller's
# reported cycle (Case 1: the paper's count, Cases 2-3: 1). Regenerate after an intended change
# of the plant or the controllers, and say why in the commit.
margin: 1.500
floor: 0.001000
cases:
  case1:
    flc:
      cycle: 1
      channels:
        J1: {max: 0.822305, rms: 0.275127}
        J2: {max: 0.050348, rms: 0.018028}
        J3: {max: 0.020298, rms: 0.007203}
        J4: {max: 0.050415, rms: 0.017977}
        J5: {max: 1.364230, rms: 0.691329}
        J6: {max: 0.001000, rms: 0.001000}
    hfnc:
      cycle: 5
      channels:
        J1: {max: 13.356739, rms: 2.227841}
        J2: {max: 1.996106, rms: 0.773057}
        J3: {max: 0.038169, rms: 0.008763}
        J4: {max: 2.744333, rms: 1.197875}
        J5: {max: 2.720548, rms: 0.646150}
        J6: {max: 0.001000, rms: 0.001000}
    pid:
      cycle: 1
      channels:
        J1: {max: 0.562295, rms: 0.321521}
        J2: {max: 1.179286, rms: 0.676172}
        J3: {max: 2.001977, rms: 1.152497}
        J4: {max: 0.869148, rms: 0.498575}
        J5: {max: 1.995008, rms: 1.078416}
        J6: {max: 0.001000, rms: 0.001000}
    sfrbfnc:
      cycle: 2
      channels:
        J1: {max: 0.870559, rms: 0.258720}
        J2: {max: 0.137964, rms: 0.084340}
        J3: {max: 0.032235, rms: 0.013493}
        J4: {max: 0.351929, rms: 0.137916}
        J5: {max: 0.579854, rms: 0.170570}
        J6: {max: 0.001000, rms: 0.001000}
    sofc:
      cycle: 5
      channels:
        J1: {max: 0.886586, rms: 0.273668}
        J2: {max: 0.166394, rms: 0.081573}
        J3: {max: 0.040522, rms: 0.015567}
        J4: {max: 0.312751, rms: 0.093243}
        J5: {max: 0.466130, rms: 0.193193}
        J6: {max: 0.001000, rms: 0.001000}
  case2:
    flc:
      cycle: 1
      channels:
        J1: {max: 1.011970, rms: 0.277155}
        J2: {max: 0.039301, rms: 0.015223}
        J3: {max: 0.020149, rms: 0.006110}
        J4: {max: 0.061488, rms: 0.018066}
        J5: {max: 1.691320, rms: 0.789477}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 0.973792, rms: 0.283575}
        Y: {max: 0.297393, rms: 0.080920}
        Z: {max: 5.720976, rms: 2.646738}
    hfnc:
      cycle: 1
      channels:
        J1: {max: 10.906930, rms: 3.451358}
        J2: {max: 2.140625, rms: 1.222573}
        J3: {max: 1.236923, rms: 0.346989}
        J4: {max: 2.821840, rms: 1.417850}
        J5: {max: 4.717394, rms: 2.104152}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 20.945447, rms: 8.345240}
        Y: {max: 11.023305, rms: 3.223087}
        Z: {max: 29.972482, rms: 13.471500}
    pid:
      cycle: 1
      channels:
        J1: {max: 1.956617, rms: 0.925839}
        J2: {max: 1.034375, rms: 0.497837}
        J3: {max: 0.668077, rms: 0.326125}
        J4: {max: 1.054140, rms: 0.509399}
        J5: {max: 1.860095, rms: 0.954759}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 6.698130, rms: 2.637012}
        Y: {max: 7.045441, rms: 2.973114}
        Z: {max: 5.567473, rms: 2.586138}
    sfrbfnc:
      cycle: 1
      channels:
        J1: {max: 0.774321, rms: 0.280882}
        J2: {max: 0.163319, rms: 0.070648}
        J3: {max: 0.031611, rms: 0.015269}
        J4: {max: 0.266516, rms: 0.130109}
        J5: {max: 0.699121, rms: 0.326321}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 1.707388, rms: 0.586850}
        Y: {max: 1.053194, rms: 0.307968}
        Z: {max: 3.048296, rms: 1.303086}
    sofc:
      cycle: 1
      channels:
        J1: {max: 0.926734, rms: 0.295199}
        J2: {max: 0.162500, rms: 0.076680}
        J3: {max: 0.037946, rms: 0.015619}
        J4: {max: 1.608990, rms: 0.632629}
        J5: {max: 1.377719, rms: 0.565374}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 1.806597, rms: 0.656894}
        Y: {max: 1.682570, rms: 0.704711}
        Z: {max: 14.061863, rms: 5.571731}
  case3:
    flc:
      cycle: 1
      channels:
        J1: {max: 0.904785, rms: 0.263327}
        J2: {max: 0.037187, rms: 0.013521}
        J3: {max: 0.016900, rms: 0.006004}
        J4: {max: 0.050014, rms: 0.016069}
        J5: {max: 1.194827, rms: 0.533578}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 0.953444, rms: 0.272866}
        Y: {max: 0.176064, rms: 0.065752}
        Z: {max: 4.039472, rms: 1.796061}
    hfnc:
      cycle: 1
      channels:
        J1: {max: 13.856956, rms: 3.718675}
        J2: {max: 2.223625, rms: 1.298584}
        J3: {max: 1.352241, rms: 0.420567}
        J4: {max: 2.705349, rms: 1.425747}
        J5: {max: 4.352860, rms: 1.723582}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 21.105126, rms: 8.268388}
        Y: {max: 16.597078, rms: 7.251319}
        Z: {max: 34.834289, rms: 14.046045}
    pid:
      cycle: 1
      channels:
        J1: {max: 0.707226, rms: 0.359169}
        J2: {max: 0.387402, rms: 0.179584}
        J3: {max: 1.231879, rms: 0.579588}
        J4: {max: 0.856842, rms: 0.358007}
        J5: {max: 0.909890, rms: 0.337191}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 3.438333, rms: 1.722108}
        Y: {max: 1.728196, rms: 0.688154}
        Z: {max: 6.362599, rms: 2.872393}
    sfrbfnc:
      cycle: 1
      channels:
        J1: {max: 0.953331, rms: 0.263044}
        J2: {max: 0.172330, rms: 0.075998}
        J3: {max: 0.036193, rms: 0.014110}
        J4: {max: 0.243066, rms: 0.121775}
        J5: {max: 0.603003, rms: 0.182241}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 1.650026, rms: 0.654226}
        Y: {max: 0.883665, rms: 0.328479}
        Z: {max: 2.607916, rms: 0.937668}
    sofc:
      cycle: 1
      channels:
        J1: {max: 0.917178, rms: 0.256526}
        J2: {max: 0.190812, rms: 0.102226}
        J3: {max: 0.034055, rms: 0.015074}
        J4: {max: 0.439883, rms: 0.173133}
        J5: {max: 0.579960, rms: 0.170980}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 1.642036, rms: 0.718870}
        Y: {max: 1.624456, rms: 0.663888}
        Z: {max: 2.892717, rms: 1.041329}
