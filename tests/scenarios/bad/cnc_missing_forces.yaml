# expect: 5:3: disturbance 'fcut_x': float32 file 'forces/absent_Fx.dat': cannot read (No such file or directory), found 0 samples; make it with: cadmus cutting-forces --load heavy --name absent --out-dir forces
plant: ../../../scenarios/cnc/cnc_3axis.yaml
duration: 1
disturbances:
  fcut_x: {source: float32, file: forces/absent_Fx.dat,
           made_by: "cadmus cutting-forces --load heavy --name absent --out-dir forces"}
