,ehicia4]
  arm_length.5:2 0
