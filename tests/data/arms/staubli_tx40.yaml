name: Staubli TX40
source: "OPW parameters of ROS-Industrial opw_kinematics (Apache-2.0), include/opw_kinematics/opw_parameters_examples.h, makeStaubliTX40 (marked UN-TESTED there, and its joint offsets [0, 0, -pi/2, 0, 0, 0] are called a guess): a1 = 0, a2 = 0, b = 0.035, c1 = 0.320, c2 = 0.225, c3 = 0.225, c4 = 0.065 m. Written as standard DH by the OPW model (opw_kinematics' forward(): q_opw = q - offset; DH theta = q_opw + (0, -pi/2, pi/2, 0, 0, 0)). Joint limits are not part of the OPW parameters: +-180 deg here for every joint, a placeholder, not Staubli's."
description: Six-joint Staubli TX40; no shoulder offset, a lateral offset b = 35 mm, spherical wrist.
convention: standard
joints:
  - {type: revolute, a: 0,     alpha: -pi/2, d: 0.320, offset: 0,     limits: [-pi, pi]}
  - {type: revolute, a: 0.225, alpha: 0,     d: 0.035, offset: -pi/2, limits: [-pi, pi]}
  - {type: revolute, a: 0,     alpha: pi/2,  d: 0,     offset: pi,    limits: [-pi, pi]}
  - {type: revolute, a: 0,     alpha: -pi/2, d: 0.225, offset: 0,     limits: [-pi, pi]}
  - {type: revolute, a: 0,     alpha: pi/2,  d: 0,     offset: 0,     limits: [-pi, pi]}
  - {type: revolute, a: 0,     alpha: 0,     d: 0.065, offset: 0,     limits: [-pi, pi]}
