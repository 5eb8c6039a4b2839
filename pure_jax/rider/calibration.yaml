format: pure-jax calibration 1
constants:
  preferred_speed: {value: 0.70}
  reaction_delay: {value: 0.25}
  brake_judgement: {value: 0.85}
  steering_gain: {value: 1.00}
  preview: {value: 1.00}
  jitter: {value: 0.40}
  decel: {value: 0.40}
  lat_accel: {value: 0.35}
  torso_wn: {value: 3.50}
  torso_wn_min: {value: 3.00}
  torso_wn_max: {value: 3.50}
  feedback_gain: {value: 0.30}
  yaw_gain: {value: 2.50}
  compliance: {value: 0.40}
  anticipation: {value: 0.70}
  heading_lead: {value: 0.50}
  room_time: {value: 0.09}
  lateral_gain: {value: 0.50}
  yaw_damping: {value: 0.60}
