# Draco2 under wblc_fixed swings its CoM laterally (paper 4.1.2 without the push):
# stand up as in draco2_stand.yaml, then from t = 10 s a sinusoid of 0.03 m at 0.5 Hz
# along y is added to the CoM target, for 22 s. Pass: no fall; the summary reports the
# CoM tracking RMS over [10, 32] s (aim <= 10 mm).
description: Draco2 wblc_fixed - CoM sinusoid 0.03 m, 0.5 Hz, lateral, 22 s
robot: ../robots/draco2/draco2.urdf
controller_config: ../robots/draco2/wblc.yaml
controller_configs: {wblc_adaptive: ../robots/draco2/wblc_adaptive.yaml}   # wblc.yaml + the adaptation section
controller:
  reference:
    com:
      move: {start: 6.0, duration: 3.0, shape: min_jerk}
      sinusoid: {amplitude: 0.03, frequency: 0.5, axis: y, start: 10.0}
duration: 32.0
initial:
  base_position: [0, 0, 0.8402]
  base_orientation: [1, 0, 0, 0]
  q: {lHipPitch: -0.87, lKnee: 1.4565, lAnkle: 1.0,
      rHipPitch: -0.87, rKnee: 1.4565, rAnkle: 1.0}
harness:
  enabled: true
  release_time: 6.0
physics:
  control_period: 0.001
  stepper: world
contacts:
  frames: [lFootFront, lFootBack, rFootFront, rFootBack]
termination:
  min_base_height: 0.5
  non_foot_contact: true
  end_on_fall: true
metrics:
  window: [10.0, 32.0]
  rms_window: [10.0, 32.0]
