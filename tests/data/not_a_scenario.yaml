name: broken
plantt:
  type: planar_arm
