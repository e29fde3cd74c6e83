# The seed's actuator test rig (section 5.2.2, figures 43 and 46): one Festo muscle lifting a
# 10 lb mass. The inlet valve is commanded open at t = 0 with the outlet closed; the muscle fills
# from a regulator at each pressure and shortens. Length and pressure against time.
schema_version: 1
name: actuator_test_rig
description: One DMSP-20 muscle lifting 10 lb at four supply pressures (seed figure 46).
task: actuator_test_rig
robot: robots/robot5.yaml
pneumatics:
  force_model: sarosi        # the better of the two fits to the DMSP-20 data (see README)
  substep: 0.1 ms
actuator_test_rig:
  muscle_type: dmsp20
  # ASSUMPTION: the seed does not give the rig muscle's length; a 300 mm DMSP-20 as in the
  # Martens and Boblan measurements.
  nominal_length: 300 mm
  load: 10 lb
  supply_pressures_gauge: {unit: psi, values: [30, 50, 70, 90]}
  damping: 400 kg/s          # ASSUMPTION: viscous losses of muscle and rig
  duration: 1 s
  sample: 1 ms
