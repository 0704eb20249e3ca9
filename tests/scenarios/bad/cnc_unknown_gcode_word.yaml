# expect: 5:3: disturbance 'x_ref': cnc_unknown_word.ngc:3:1: unknown G-code word 'M3'; this reader knows G0 G1 G2 G3 G17 G21 G90, X Y Z I J F, N
plant: ../../../scenarios/cnc/cnc_3axis.yaml
duration: 1
disturbances:
  x_ref: {source: gcode, file: cnc_unknown_word.ngc, axis: x}
