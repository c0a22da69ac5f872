name: ABB IRB 2400/10
source: "OPW parameters of ROS-Industrial opw_kinematics (Apache-2.0), include/opw_kinematics/opw_parameters_examples.h, makeIrb2400_10 (tested there on random reachable poses): a1 = 0.100, a2 = -0.135, b = 0, c1 = 0.615, c2 = 0.705, c3 = 0.755, c4 = 0.085 m, offsets [0, 0, -pi/2, 0, 0, 0], no sign corrections. Written as standard DH by the OPW model (opw_kinematics' forward(): q_opw = q - offset; DH theta = q_opw + (0, -pi/2, pi/2, 0, 0, 0)). Joint limits are not part of the OPW parameters: +-180 deg here for every joint, a placeholder, not ABB's."
description: Six-joint ABB IRB 2400/10; shoulder offset a1 = 0.1 m, elbow offset 0.135 m, spherical wrist.
convention: standard
joints:
  - {type: revolute, a: 0.100,  alpha: -pi/2, d: 0.615, offset: 0,     limits: [-pi, pi]}
  - {type: revolute, a: 0.705,  alpha: 0,     d: 0,     offset: -pi/2, limits: [-pi, pi]}
  - {type: revolute, a: -0.135, alpha: pi/2,  d: 0,     offset: pi,    limits: [-pi, pi]}
  - {type: revolute, a: 0,      alpha: -pi/2, d: 0.755, offset: 0,     limits: [-pi, pi]}
  - {type: revolute, a: 0,      alpha: pi/2,  d: 0,     offset: 0,     limits: [-pi, pi]}
  - {type: revolute, a: 0,      alpha: 0,     d: 0.085, offset: 0,     limits: [-pi, pi]}
