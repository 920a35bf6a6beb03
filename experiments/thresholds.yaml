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
        J1: {max: 131.870369, rms: 77.493618}
        J2: {max: 16.239056, rms: 8.649354}
        J3: {max: 9.905223, rms: 4.592179}
        J4: {max: 8.276080, rms: 4.875474}
        J5: {max: 8.415813, rms: 4.449917}
        J6: {max: 0.001000, rms: 0.001000}
    hfnc:
      cycle: 5
      channels:
        J1: {max: 121.005018, rms: 66.159062}
        J2: {max: 19.729513, rms: 8.904575}
        J3: {max: 12.038235, rms: 5.114232}
        J4: {max: 11.303910, rms: 5.292598}
        J5: {max: 8.880493, rms: 4.172237}
        J6: {max: 0.001000, rms: 0.001000}
    pid:
      cycle: 1
      channels:
        J1: {max: 1.339464, rms: 0.531488}
        J2: {max: 1.640410, rms: 0.890688}
        J3: {max: 2.578077, rms: 1.396939}
        J4: {max: 1.296175, rms: 0.671161}
        J5: {max: 2.445899, rms: 1.215052}
        J6: {max: 0.001000, rms: 0.001000}
    sfrbfnc:
      cycle: 2
      channels:
        J1: {max: 130.627326, rms: 76.615035}
        J2: {max: 17.013339, rms: 8.896625}
        J3: {max: 10.652925, rms: 4.985919}
        J4: {max: 17.838085, rms: 9.808062}
        J5: {max: 8.908956, rms: 4.632278}
        J6: {max: 0.001000, rms: 0.001000}
    sofc:
      cycle: 5
      channels:
        J1: {max: 135.188189, rms: 76.453045}
        J2: {max: 16.145531, rms: 8.758834}
        J3: {max: 9.965492, rms: 4.883205}
        J4: {max: 18.132796, rms: 9.555889}
        J5: {max: 8.620763, rms: 4.547544}
        J6: {max: 0.001000, rms: 0.001000}
  case2:
    flc:
      cycle: 1
      channels:
        J1: {max: 129.390000, rms: 75.778583}
        J2: {max: 14.057291, rms: 8.100218}
        J3: {max: 8.444357, rms: 4.862463}
        J4: {max: 8.045699, rms: 4.651128}
        J5: {max: 8.752848, rms: 4.311006}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 215.256544, rms: 95.592113}
        Y: {max: 88.564530, rms: 27.138691}
        Z: {max: 103.339370, rms: 39.584678}
    hfnc:
      cycle: 1
      channels:
        J1: {max: 110.411250, rms: 58.734082}
        J2: {max: 21.634630, rms: 9.355364}
        J3: {max: 11.690775, rms: 5.062219}
        J4: {max: 18.546385, rms: 9.474049}
        J5: {max: 11.209040, rms: 4.718148}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 163.839187, rms: 69.978315}
        Y: {max: 149.403820, rms: 42.655393}
        Z: {max: 162.522223, rms: 65.128695}
    pid:
      cycle: 1
      channels:
        J1: {max: 2.351250, rms: 1.070280}
        J2: {max: 1.143750, rms: 0.618673}
        J3: {max: 1.165957, rms: 0.541836}
        J4: {max: 1.190275, rms: 0.673128}
        J5: {max: 1.929590, rms: 1.028504}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 8.141368, rms: 3.419584}
        Y: {max: 8.652635, rms: 3.826208}
        Z: {max: 10.523267, rms: 5.061559}
    sfrbfnc:
      cycle: 1
      channels:
        J1: {max: 169.929430, rms: 80.940220}
        J2: {max: 16.350000, rms: 8.815741}
        J3: {max: 9.927883, rms: 4.985461}
        J4: {max: 18.516220, rms: 9.572656}
        J5: {max: 9.926086, rms: 4.541884}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 194.685292, rms: 96.691261}
        Y: {max: 126.346605, rms: 39.192135}
        Z: {max: 173.961525, rms: 72.744671}
    sofc:
      cycle: 1
      channels:
        J1: {max: 162.413776, rms: 82.085154}
        J2: {max: 16.252590, rms: 8.511719}
        J3: {max: 10.117258, rms: 5.181996}
        J4: {max: 17.757939, rms: 9.473440}
        J5: {max: 9.526881, rms: 4.611540}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 215.860661, rms: 99.780282}
        Y: {max: 107.265531, rms: 34.776689}
        Z: {max: 178.836311, rms: 78.062451}
  case3:
    flc:
      cycle: 1
      channels:
        J1: {max: 147.510739, rms: 81.075368}
        J2: {max: 14.702041, rms: 8.604620}
        J3: {max: 9.074891, rms: 4.919837}
        J4: {max: 8.959906, rms: 5.274160}
        J5: {max: 7.517403, rms: 4.173827}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 215.207874, rms: 103.405431}
        Y: {max: 90.426779, rms: 37.401585}
        Z: {max: 139.087599, rms: 56.349989}
    hfnc:
      cycle: 1
      channels:
        J1: {max: 123.581567, rms: 66.910954}
        J2: {max: 17.375135, rms: 9.094451}
        J3: {max: 14.740237, rms: 5.515689}
        J4: {max: 22.681657, rms: 10.053945}
        J5: {max: 8.230813, rms: 4.222412}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 145.789626, rms: 67.234963}
        Y: {max: 91.048361, rms: 40.588248}
        Z: {max: 186.407923, rms: 65.927130}
    pid:
      cycle: 1
      channels:
        J1: {max: 1.441667, rms: 0.484462}
        J2: {max: 0.421777, rms: 0.243678}
        J3: {max: 1.462504, rms: 0.702003}
        J4: {max: 1.072616, rms: 0.449559}
        J5: {max: 1.232077, rms: 0.423341}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 4.291488, rms: 2.214709}
        Y: {max: 2.100386, rms: 0.834213}
        Z: {max: 7.494445, rms: 3.627490}
    sfrbfnc:
      cycle: 1
      channels:
        J1: {max: 137.332110, rms: 81.978896}
        J2: {max: 14.474211, rms: 8.780974}
        J3: {max: 9.271207, rms: 5.089273}
        J4: {max: 20.901997, rms: 10.529103}
        J5: {max: 7.291560, rms: 4.402882}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 223.204069, rms: 101.634150}
        Y: {max: 98.993691, rms: 46.587821}
        Z: {max: 157.378953, rms: 75.052680}
    sofc:
      cycle: 1
      channels:
        J1: {max: 135.988446, rms: 81.017673}
        J2: {max: 14.499179, rms: 8.779949}
        J3: {max: 9.651011, rms: 5.162325}
        J4: {max: 20.472502, rms: 10.471859}
        J5: {max: 7.492196, rms: 4.349324}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 226.925837, rms: 102.229993}
        Y: {max: 99.462134, rms: 41.534130}
        Z: {max: 167.004234, rms: 75.652481}
