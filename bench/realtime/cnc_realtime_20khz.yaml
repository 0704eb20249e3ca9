# The 20 kHz loop (bench/run_realtime_together.sh, BENCHMARKS.md "Real time"): the
# 3-axis CNC plant with backlash stepped on an absolute deadline every 50 us under
# SCHED_FIFO 80, no controller link, for 10 minutes, beside cyclictest -i 50 on the
# other CPU. The plant file's 1 ms period is replaced by the scenario's 50 us (one
# RK4 step per period); the torques and the square-wave cutting forces keep every
# axis moving back and forth, so the backlash contact opens and closes throughout.
plant: ../../scenarios/cnc/cnc_3axis_backlash.yaml
description: CNC plant stepped in real time at 50 us (20 kHz), no link (latency benchmark)
seed: 1
solver: {step: 0.00005, substeps: 1}
clock: {mode: realtime, priority: 80, overrun: skip}
inputs: {torque_x: 3.0, torque_y: 5.0, torque_z: 10.0}   # N m
disturbances:                                           # N, against each table
  cut_x: {source: pulse, amplitude: 3600, period: 0.5, duty: 0.5, start: 0}
  cut_y: {source: pulse, amplitude: 6000, period: 0.4, duty: 0.5, start: 0}
  cut_z: {source: pulse, amplitude: 7000, period: 0.6, duty: 0.5, start: 0}
duration: 600
