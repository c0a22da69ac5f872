name: Fanuc M-10iA
source: "OPW parameters of JeroenDM/wip_fanuc_opw_parameters, kinematics_m10ia.yaml (extracted from the ROS-Industrial fanuc package's URDF with urdf_to_opw_kinematics; its readme says they were checked by hand in rviz for the m10ia): a1 = 0.15, a2 = -0.20, b = 0, c1 = 0.45, c2 = 0.60, c3 = 0.64, c4 = 0.10 m, offsets [0, 0, -pi/2, 0, 0, pi], sign corrections [1, 1, -1, -1, -1, -1]. Written as standard DH by the OPW model (as in opw_kinematics' forward(): q_opw = sign q - offset; DH theta = q_opw + (0, -pi/2, pi/2, 0, 0, 0)), so a sign correction of -1 is a flipped joint. Joint limits are not part of the OPW parameters: +-180 deg here for every joint, a placeholder, not Fanuc's."
description: Six-joint Fanuc M-10iA; shoulder offset a1 = 0.15 m, elbow offset 0.2 m, spherical wrist; joints 3 to 6 turn the other way (flip).
convention: standard
joints:
  - {type: revolute, a: 0.15,  alpha: -pi/2, d: 0.45, offset: 0,     limits: [-pi, pi]}
  - {type: revolute, a: 0.60,  alpha: 0,     d: 0,    offset: -pi/2, limits: [-pi, pi]}
  - {type: revolute, a: -0.20, alpha: pi/2,  d: 0,    offset: pi,    flip: true, limits: [-pi, pi]}
  - {type: revolute, a: 0,     alpha: -pi/2, d: 0.64, offset: 0,     flip: true, limits: [-pi, pi]}
  - {type: revolute, a: 0,     alpha: pi/2,  d: 0,    offset: 0,     flip: true, limits: [-pi, pi]}
  - {type: revolute, a: 0,     alpha: 0,     d: 0.10, offset: -pi,   flip: true, limits: [-pi, pi]}
