# Muscle force against contraction at the measured pressures for both force models (seed
# figure 42), drawn over the DMSP-20 measurements of Martens and Boblan (2017); each model is
# also refitted with its in-sample and leave-one-pressure-out errors.
schema_version: 1
name: muscle_force_map
description: Festo DMSP-20 force maps, Tondu-Lopez (eq. 40) and Sarosi, against measured data.
task: muscle_force_map
robot: robots/robot5.yaml
muscle_force_map:
  data: data/festo_dmsp20_force_map.csv    # relative to this file
  muscle_type: dmsp20
  nominal_length: 300 mm
