# MoveIt Setup Assistant style
---
default_velocity_scaling_factor: 0.5
default_acceleration_scaling_factor: 0.25   # comment after a value
joint_limits:
  shoulder_pan_joint:
    has_velocity_limits: true
    max_velocity: 1.5
    has_acceleration_limits: true
    max_acceleration: 3
  shoulder_lift_joint:
    has_velocity_limits: false
    max_velocity: 0
    has_acceleration_limits: true
    max_acceleration: 2.5
    has_position_limits: false
  elbow_joint: {}
