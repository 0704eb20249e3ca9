# The real-time benchmark at a period of 0.1 ms (10 kHz) (bench/run_realtime.sh,
# BENCHMARKS.md "Real time"): the 3-axis CNC plant with backlash stepped on an
# absolute deadline every period under SCHED_FIFO 80, no controller link, for
# 60 s. Its wake-up latency is held against cyclictest -p 80 -i 100 -l 600000.
# The torques and the square-wave cutting forces keep every axis moving back
# and forth, so the backlash contact opens and closes throughout the run.
plant: cnc_3axis_backlash_10khz.yaml
description: CNC plant stepped in real time at 0.1 ms (10 kHz), no link (latency benchmark)
seed: 1
clock: {mode: realtime, priority: 80, overrun: skip}
inputs: {torque_x: 3.0, torque_y: 5.0, torque_z: 10.0}   # N m
disturbances:                                           # N, against each table
  cut_x: {source: pulse, amplitude: 3600, period: 0.5, duty: 0.5, start: 0}
  cut_y: {source: pulse, amplitude: 6000, period: 0.4, duty: 0.5, start: 0}
  cut_z: {source: pulse, amplitude: 7000, period: 0.6, duty: 0.5, start: 0}
duration: 60
