# joint_pd configuration for Draco2 (robots/draco2/draco2.urdf): hold the hang
# pose of the paper's reference simulator, per leg [hip yaw, hip roll, hip
# pitch, knee, ankle] = [0, 0, -0.87, 1.4565, 1.0] rad.
#   tau = kp (target - q) - kd qd      (no gravity feed-forward)
# Gains: a leg (~13 kg, ~1.2 kg m^2 about the hip) hanging with kp = 400 N m/rad
# sags by roughly m g l / kp = 13 * 9.81 * 0.3 / 400 ~ 0.1 rad at most; kd = 20
# gives a damping ratio of about 0.4 at the hip.
kp: {lHipYaw: 200, lHipRoll: 400, lHipPitch: 400, lKnee: 400, lAnkle: 50,
     rHipYaw: 200, rHipRoll: 400, rHipPitch: 400, rKnee: 400, rAnkle: 50}
kd: {lHipYaw: 10, lHipRoll: 20, lHipPitch: 20, lKnee: 20, lAnkle: 2,
     rHipYaw: 10, rHipRoll: 20, rHipPitch: 20, rKnee: 20, rAnkle: 2}
target: {lHipYaw: 0, lHipRoll: 0, lHipPitch: -0.87, lKnee: 1.4565, lAnkle: 1.0,
         rHipYaw: 0, rHipRoll: 0, rHipPitch: -0.87, rKnee: 1.4565, rAnkle: 1.0}
