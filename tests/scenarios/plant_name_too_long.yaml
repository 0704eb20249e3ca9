# A scenario whose plant's name is too long for the cache's folder name: refused by
# `run --check` at the plant file's line (tests/integration/scenario_bad.sh).
plant: ../plantdef/bad/40_plant_name_too_long.yaml
duration: 1
