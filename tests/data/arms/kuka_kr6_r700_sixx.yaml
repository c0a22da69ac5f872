name: KUKA KR 6 R700 sixx
source: "OPW parameters of ROS-Industrial opw_kinematics (Apache-2.0), include/opw_kinematics/opw_parameters_examples.h, makeKukaKR6_R700_sixx: a1 = 0.025, a2 = -0.035, b = 0, c1 = 0.400, c2 = 0.315, c3 = 0.365, c4 = 0.080 m, offsets [0, -pi/2, 0, 0, 0, 0], sign corrections [-1, 1, 1, -1, 1, -1] (its tests check the forward kinematics at q = 0.2 rad against MoveIt, a pose pinned in tests/test_published_arms.py). Written as standard DH by the OPW model (opw_kinematics' forward(): q_opw = sign q - offset; DH theta = q_opw + (0, -pi/2, pi/2, 0, 0, 0)), so a sign correction of -1 is a flipped joint. Joint limits as the KUKA KR AGILUS sixx data sheet gives them in these joint angles: A1 +-170, A2 -190..+45, A3 -120..+156, A4 +-185, A5 +-120, A6 +-350 deg."
description: Six-joint KUKA KR 6 R700 sixx (KR AGILUS); shoulder offset a1 = 25 mm, elbow offset 35 mm, spherical wrist; joints 1, 4 and 6 turn the other way (flip).
convention: standard
joints:
  - {type: revolute, a: 0.025,  alpha: -pi/2, d: 0.400, offset: 0,    flip: true, limits: ["-170*pi/180", "170*pi/180"]}
  - {type: revolute, a: 0.315,  alpha: 0,     d: 0,     offset: 0,    limits: ["-190*pi/180", "45*pi/180"]}
  - {type: revolute, a: -0.035, alpha: pi/2,  d: 0,     offset: pi/2, limits: ["-120*pi/180", "156*pi/180"]}
  - {type: revolute, a: 0,      alpha: -pi/2, d: 0.365, offset: 0,    flip: true, limits: ["-185*pi/180", "185*pi/180"]}
  - {type: revolute, a: 0,      alpha: pi/2,  d: 0,     offset: 0,    limits: ["-120*pi/180", "120*pi/180"]}
  - {type: revolute, a: 0,      alpha: 0,     d: 0.080, offset: 0,    flip: true, limits: ["-350*pi/180", "350*pi/180"]}
