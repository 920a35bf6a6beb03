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
        J1: {max: 128.703554, rms: 72.451240}
        J2: {max: 0.058907, rms: 0.010945}
        J3: {max: 0.777449, rms: 0.369474}
        J4: {max: 0.107082, rms: 0.040181}
        J5: {max: 2.769565, rms: 1.460779}
        J6: {max: 0.001000, rms: 0.001000}
    hfnc:
      cycle: 5
      channels:
        J1: {max: 162.419574, rms: 94.968416}
        J2: {max: 4.061947, rms: 1.420034}
        J3: {max: 2.874122, rms: 0.806132}
        J4: {max: 5.028983, rms: 1.697375}
        J5: {max: 5.388218, rms: 1.918516}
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
        J1: {max: 127.963818, rms: 72.698996}
        J2: {max: 0.086359, rms: 0.023962}
        J3: {max: 1.043683, rms: 0.459172}
        J4: {max: 0.165089, rms: 0.059143}
        J5: {max: 2.027975, rms: 0.901636}
        J6: {max: 0.001000, rms: 0.001000}
    sofc:
      cycle: 5
      channels:
        J1: {max: 124.374404, rms: 71.252389}
        J2: {max: 0.099474, rms: 0.027179}
        J3: {max: 1.559736, rms: 0.786148}
        J4: {max: 0.169404, rms: 0.058707}
        J5: {max: 0.332161, rms: 0.115250}
        J6: {max: 0.001000, rms: 0.001000}
  case2:
    flc:
      cycle: 1
      channels:
        J1: {max: 119.347500, rms: 64.021584}
        J2: {max: 0.060141, rms: 0.015209}
        J3: {max: 0.701396, rms: 0.309920}
        J4: {max: 0.114206, rms: 0.027203}
        J5: {max: 2.897231, rms: 1.415080}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 119.373663, rms: 64.039056}
        Y: {max: 2.982220, rms: 1.100721}
        Z: {max: 13.839914, rms: 5.620401}
    hfnc:
      cycle: 1
      channels:
        J1: {max: 146.692500, rms: 85.086200}
        J2: {max: 4.113215, rms: 1.136588}
        J3: {max: 3.152398, rms: 0.852362}
        J4: {max: 5.109286, rms: 1.850101}
        J5: {max: 4.553965, rms: 1.570898}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 158.530488, rms: 87.832743}
        Y: {max: 29.228292, rms: 5.783308}
        Z: {max: 29.744894, rms: 9.097436}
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
        J1: {max: 120.423750, rms: 64.182574}
        J2: {max: 0.094687, rms: 0.026192}
        J3: {max: 0.766795, rms: 0.374352}
        J4: {max: 0.174811, rms: 0.047651}
        J5: {max: 1.308073, rms: 0.400554}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 120.423750, rms: 64.199975}
        Y: {max: 2.938689, rms: 1.434476}
        Z: {max: 8.481396, rms: 3.627750}
    sofc:
      cycle: 1
      channels:
        J1: {max: 120.603750, rms: 67.188255}
        J2: {max: 0.091270, rms: 0.022341}
        J3: {max: 1.654787, rms: 0.877585}
        J4: {max: 0.180748, rms: 0.041902}
        J5: {max: 0.419196, rms: 0.110356}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 120.629984, rms: 67.208738}
        Y: {max: 7.904514, rms: 3.724266}
        Z: {max: 15.110111, rms: 7.572087}
  case3:
    flc:
      cycle: 1
      channels:
        J1: {max: 145.629583, rms: 80.317730}
        J2: {max: 0.055855, rms: 0.009875}
        J3: {max: 0.743860, rms: 0.309806}
        J4: {max: 0.138310, rms: 0.028801}
        J5: {max: 2.478082, rms: 1.220142}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 146.048907, rms: 80.337318}
        Y: {max: 1.539090, rms: 0.480481}
        Z: {max: 13.120871, rms: 4.990305}
    hfnc:
      cycle: 1
      channels:
        J1: {max: 181.182378, rms: 101.670192}
        J2: {max: 5.197938, rms: 1.263459}
        J3: {max: 2.953129, rms: 0.770109}
        J4: {max: 4.643764, rms: 1.311814}
        J5: {max: 4.811915, rms: 1.691849}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 193.464667, rms: 105.085103}
        Y: {max: 27.379354, rms: 6.156556}
        Z: {max: 28.995824, rms: 8.237748}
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
        J1: {max: 147.773838, rms: 80.886631}
        J2: {max: 0.112254, rms: 0.021519}
        J3: {max: 1.128592, rms: 0.449644}
        J4: {max: 0.146282, rms: 0.030963}
        J5: {max: 0.474613, rms: 0.083297}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 147.261625, rms: 80.932897}
        Y: {max: 2.022442, rms: 0.724185}
        Z: {max: 9.616658, rms: 3.864639}
    sofc:
      cycle: 1
      channels:
        J1: {max: 144.717216, rms: 80.601305}
        J2: {max: 0.132081, rms: 0.021681}
        J3: {max: 2.055221, rms: 0.992677}
        J4: {max: 0.130161, rms: 0.036111}
        J5: {max: 0.285677, rms: 0.065996}
        J6: {max: 0.001000, rms: 0.001000}
        X: {max: 144.349272, rms: 80.640756}
        Y: {max: 3.872625, rms: 1.658992}
        Z: {max: 18.898748, rms: 8.447070}
