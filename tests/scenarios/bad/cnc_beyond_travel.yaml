# expect: 5:3: disturbance 'y_ref': cnc_beyond_travel.ngc:4: this move takes Y to 120 mm, 20 mm beyond the axis's travel [-100, 100] mm
plant: ../../../scenarios/cnc/cnc_3axis.yaml
duration: 1
disturbances:
  y_ref: {source: gcode, file: cnc_beyond_travel.ngc, axis: y, travel_min: -0.1, travel_max: 0.1}
