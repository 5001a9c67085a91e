# Held-out set 10 of phrasings of the paper's two hardware trials (format fleet-phrasings/1):
# the cross-modal inspection of two points of interest by Spot-IR and Spot-RGB, and the leapfrog
# advance of two Spots in parallel lanes. Each item gives the task graph its instruction means.
#
# This set is a balanced mix of five kinds of user, in roughly equal shares and with no single
# dominant voice: field operators (radio/chat shorthand, tickets), scientists and lab managers
# (reasons, procedures), people who have never used a robot (stories, questions mixed with
# requests), non-native speakers (dropped articles, unusual word order, small grammar slips) and
# terse power users.
#
# Sealed: written by hand without reading the parser, its tests, its documentation or other corpus
# files (only the paper, the two team files, the author brief, FORMAT.txt and the format checker
# of this folder, which never runs the parser, were read), and never run through the parser; to be
# measured once on finished code.
# Measured once, sealed, at 917029c: 63 correct, 63 refused, 20 misread and reported, 4 silent misreads.
# (The leapfrog shape graphs below were laid out by a small script of the author's own from the
# conventions above, not from any fleet code; every phrasing and every other graph is by hand.)
# Every item was kept only if a careful human reader would agree on its single graph (or, for
# leapfrog without a named first robot, the pair of graphs).
#
# Conventions (as in FORMAT.txt): t1/v1 thermal/visual at poi_1, t2/v2 at poi_2; poi_1 is the
# nearer POI (12.6 m from home), poi_2 the farther (20.9 m). exclusive: true when the instruction
# limits a POI to one robot at a time; false when it allows sharing or does not mention it.
# Shapes: full (all four tasks), p1/p2 (both sensors at one POI), therm/vis (one sensor at both
# POIs), tv/vt (thermal before visual at each POI, or the reverse), p1first/p2first (one POI wholly
# before the other), tall/vall (every thermal task before every visual one, or the reverse);
# suffix _x exclusive, _s sharing allowed / no limit stated.
# Leapfrog: spot_a in the left lane (y = 1.5), spot_b in the right lane (y = -1.5), both from
# x = 0; aK/bK is a robot's K-th segment, ending at x = K * segment length (12 m = a_4 / b_4).
# lf_<distance>_<segment>_<first robot> (p = decimal point); "free": no alternation, each robot's
# own segments in sequence and no order between the robots. "The end of the lane" is x = 12,
# "half the lane" x = 6. Leapfrogging / bounding overwatch / taking turns = alternation.
format: fleet-phrasings/1
shapes:
  full_s: &full_s
    tasks: &four
      - &T1 {key: t1, requires: [thermal_qa], location: poi_1}
      - &V1 {key: v1, requires: [visual_qa], location: poi_1}
      - &T2 {key: t2, requires: [thermal_qa], location: poi_2}
      - &V2 {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  full_x: &full_x
    tasks: *four
    exclusive: true
    order: []
  tv_s: &tv_s
    tasks: *four
    exclusive: false
    order: [[t1, v1], [t2, v2]]
  tv_x: &tv_x
    tasks: *four
    exclusive: true
    order: [[t1, v1], [t2, v2]]
  vt_s: &vt_s
    tasks: *four
    exclusive: false
    order: [[v1, t1], [v2, t2]]
  vt_x: &vt_x
    tasks: *four
    exclusive: true
    order: [[v1, t1], [v2, t2]]
  p1first_s: &p1first_s
    tasks: *four
    exclusive: false
    order: [[t1, t2], [t1, v2], [v1, t2], [v1, v2]]
  p1first_x: &p1first_x
    tasks: *four
    exclusive: true
    order: [[t1, t2], [t1, v2], [v1, t2], [v1, v2]]
  p2first_s: &p2first_s
    tasks: *four
    exclusive: false
    order: [[t2, t1], [t2, v1], [v2, t1], [v2, v1]]
  p2first_x: &p2first_x
    tasks: *four
    exclusive: true
    order: [[t2, t1], [t2, v1], [v2, t1], [v2, v1]]
  tall_s: &tall_s
    tasks: *four
    exclusive: false
    order: [[t1, v1], [t1, v2], [t2, v1], [t2, v2]]
  tall_x: &tall_x
    tasks: *four
    exclusive: true
    order: [[t1, v1], [t1, v2], [t2, v1], [t2, v2]]
  vall_s: &vall_s
    tasks: *four
    exclusive: false
    order: [[v1, t1], [v1, t2], [v2, t1], [v2, t2]]
  vall_x: &vall_x
    tasks: *four
    exclusive: true
    order: [[v1, t1], [v1, t2], [v2, t1], [v2, t2]]
  p1_s: &p1_s
    tasks: [*T1, *V1]
    exclusive: false
    order: []
  p1_x: &p1_x
    tasks: [*T1, *V1]
    exclusive: true
    order: []
  p2_s: &p2_s
    tasks: [*T2, *V2]
    exclusive: false
    order: []
  p2_x: &p2_x
    tasks: [*T2, *V2]
    exclusive: true
    order: []
  therm_s: &therm_s
    tasks: [*T1, *T2]
    exclusive: false
    order: []
  therm_x: &therm_x
    tasks: [*T1, *T2]
    exclusive: true
    order: []
  vis_s: &vis_s
    tasks: [*V1, *V2]
    exclusive: false
    order: []
  lf_12_3_a: &lf_12_3_a
    tasks:
      - {key: a1, requires: [navigate], at: [3, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [9, 1.5], robots: [spot_a]}
      - {key: a4, requires: [navigate], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [9, -1.5], robots: [spot_b]}
      - {key: b4, requires: [navigate], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4]]
  lf_12_3_b: &lf_12_3_b
    tasks:
      - {key: a1, requires: [navigate], at: [3, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [9, 1.5], robots: [spot_a]}
      - {key: a4, requires: [navigate], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [9, -1.5], robots: [spot_b]}
      - {key: b4, requires: [navigate], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4]]
  lf_12_3_free: &lf_12_3_free
    tasks:
      - {key: a1, requires: [navigate], at: [3, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [9, 1.5], robots: [spot_a]}
      - {key: a4, requires: [navigate], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [9, -1.5], robots: [spot_b]}
      - {key: b4, requires: [navigate], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[a1, a2], [a2, a3], [a3, a4], [b1, b2], [b2, b3], [b3, b4]]
  lf_12_4_a: &lf_12_4_a
    tasks:
      - {key: a1, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [8, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [8, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3]]
  lf_12_4_b: &lf_12_4_b
    tasks:
      - {key: a1, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [8, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [8, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]
  lf_12_4_free: &lf_12_4_free
    tasks:
      - {key: a1, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [8, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [8, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[a1, a2], [a2, a3], [b1, b2], [b2, b3]]
  lf_12_6_a: &lf_12_6_a
    tasks:
      - {key: a1, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2]]
  lf_12_6_b: &lf_12_6_b
    tasks:
      - {key: a1, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]
  lf_12_2_a: &lf_12_2_a
    tasks:
      - {key: a1, requires: [navigate], at: [2, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: a4, requires: [navigate], at: [8, 1.5], robots: [spot_a]}
      - {key: a5, requires: [navigate], at: [10, 1.5], robots: [spot_a]}
      - {key: a6, requires: [navigate], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [2, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
      - {key: b4, requires: [navigate], at: [8, -1.5], robots: [spot_b]}
      - {key: b5, requires: [navigate], at: [10, -1.5], robots: [spot_b]}
      - {key: b6, requires: [navigate], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4], [b4, a5], [a5, b5], [b5, a6], [a6, b6]]
  lf_12_2_b: &lf_12_2_b
    tasks:
      - {key: a1, requires: [navigate], at: [2, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: a4, requires: [navigate], at: [8, 1.5], robots: [spot_a]}
      - {key: a5, requires: [navigate], at: [10, 1.5], robots: [spot_a]}
      - {key: a6, requires: [navigate], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [2, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
      - {key: b4, requires: [navigate], at: [8, -1.5], robots: [spot_b]}
      - {key: b5, requires: [navigate], at: [10, -1.5], robots: [spot_b]}
      - {key: b6, requires: [navigate], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4], [a4, b5], [b5, a5], [a5, b6], [b6, a6]]
  lf_12_2_free: &lf_12_2_free
    tasks:
      - {key: a1, requires: [navigate], at: [2, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: a4, requires: [navigate], at: [8, 1.5], robots: [spot_a]}
      - {key: a5, requires: [navigate], at: [10, 1.5], robots: [spot_a]}
      - {key: a6, requires: [navigate], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [2, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
      - {key: b4, requires: [navigate], at: [8, -1.5], robots: [spot_b]}
      - {key: b5, requires: [navigate], at: [10, -1.5], robots: [spot_b]}
      - {key: b6, requires: [navigate], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[a1, a2], [a2, a3], [a3, a4], [a4, a5], [a5, a6], [b1, b2], [b2, b3], [b3, b4], [b4, b5], [b5, b6]]
  lf_6_2_a: &lf_6_2_a
    tasks:
      - {key: a1, requires: [navigate], at: [2, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [2, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3]]
  lf_6_2_b: &lf_6_2_b
    tasks:
      - {key: a1, requires: [navigate], at: [2, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [2, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]
  lf_6_3_b: &lf_6_3_b
    tasks:
      - {key: a1, requires: [navigate], at: [3, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]
  lf_6_3_free: &lf_6_3_free
    tasks:
      - {key: a1, requires: [navigate], at: [3, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, a2], [b1, b2]]
  lf_6_1p5_a: &lf_6_1p5_a
    tasks:
      - {key: a1, requires: [navigate], at: [1.5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [3, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [4.5, 1.5], robots: [spot_a]}
      - {key: a4, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [1.5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [4.5, -1.5], robots: [spot_b]}
      - {key: b4, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4]]
  lf_6_1p5_b: &lf_6_1p5_b
    tasks:
      - {key: a1, requires: [navigate], at: [1.5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [3, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [4.5, 1.5], robots: [spot_a]}
      - {key: a4, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [1.5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [4.5, -1.5], robots: [spot_b]}
      - {key: b4, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4]]
  lf_9_3_a: &lf_9_3_a
    tasks:
      - {key: a1, requires: [navigate], at: [3, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [9, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [9, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3]]
  lf_9_3_free: &lf_9_3_free
    tasks:
      - {key: a1, requires: [navigate], at: [3, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [9, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [9, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, a2], [a2, a3], [b1, b2], [b2, b3]]
  lf_8_2_b: &lf_8_2_b
    tasks:
      - {key: a1, requires: [navigate], at: [2, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: a4, requires: [navigate], at: [8, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [2, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
      - {key: b4, requires: [navigate], at: [8, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4]]
  lf_8_4_a: &lf_8_4_a
    tasks:
      - {key: a1, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [8, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [8, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2]]
  lf_8_4_b: &lf_8_4_b
    tasks:
      - {key: a1, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [8, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [8, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]
  lf_10_2p5_a: &lf_10_2p5_a
    tasks:
      - {key: a1, requires: [navigate], at: [2.5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [5, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [7.5, 1.5], robots: [spot_a]}
      - {key: a4, requires: [navigate], at: [10, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [2.5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [5, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [7.5, -1.5], robots: [spot_b]}
      - {key: b4, requires: [navigate], at: [10, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4]]
  lf_10_5_free: &lf_10_5_free
    tasks:
      - {key: a1, requires: [navigate], at: [5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [10, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [10, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, a2], [b1, b2]]
  lf_12_1p5_b: &lf_12_1p5_b
    tasks:
      - {key: a1, requires: [navigate], at: [1.5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [3, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [4.5, 1.5], robots: [spot_a]}
      - {key: a4, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: a5, requires: [navigate], at: [7.5, 1.5], robots: [spot_a]}
      - {key: a6, requires: [navigate], at: [9, 1.5], robots: [spot_a]}
      - {key: a7, requires: [navigate], at: [10.5, 1.5], robots: [spot_a]}
      - {key: a8, requires: [navigate], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [1.5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [4.5, -1.5], robots: [spot_b]}
      - {key: b4, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
      - {key: b5, requires: [navigate], at: [7.5, -1.5], robots: [spot_b]}
      - {key: b6, requires: [navigate], at: [9, -1.5], robots: [spot_b]}
      - {key: b7, requires: [navigate], at: [10.5, -1.5], robots: [spot_b]}
      - {key: b8, requires: [navigate], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4], [a4, b5], [b5, a5], [a5, b6], [b6, a6], [a6, b7], [b7, a7], [a7, b8], [b8, a8]]
  lf_4_1_a: &lf_4_1_a
    tasks:
      - {key: a1, requires: [navigate], at: [1, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [2, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [3, 1.5], robots: [spot_a]}
      - {key: a4, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [1, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [2, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
      - {key: b4, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4]]
  lf_9_1p5_b: &lf_9_1p5_b
    tasks:
      - {key: a1, requires: [navigate], at: [1.5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [3, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [4.5, 1.5], robots: [spot_a]}
      - {key: a4, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: a5, requires: [navigate], at: [7.5, 1.5], robots: [spot_a]}
      - {key: a6, requires: [navigate], at: [9, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [1.5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [4.5, -1.5], robots: [spot_b]}
      - {key: b4, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
      - {key: b5, requires: [navigate], at: [7.5, -1.5], robots: [spot_b]}
      - {key: b6, requires: [navigate], at: [9, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4], [a4, b5], [b5, a5], [a5, b6], [b6, a6]]
  lf_3_1_a: &lf_3_1_a
    tasks:
      - {key: a1, requires: [navigate], at: [1, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [2, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [3, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [1, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [2, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3]]
  lf_3_1_b: &lf_3_1_b
    tasks:
      - {key: a1, requires: [navigate], at: [1, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [2, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [3, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [1, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [2, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]
  lf_10_2_a: &lf_10_2_a
    tasks:
      - {key: a1, requires: [navigate], at: [2, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: a4, requires: [navigate], at: [8, 1.5], robots: [spot_a]}
      - {key: a5, requires: [navigate], at: [10, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [2, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
      - {key: b4, requires: [navigate], at: [8, -1.5], robots: [spot_b]}
      - {key: b5, requires: [navigate], at: [10, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4], [b4, a5], [a5, b5]]
  lf_10_2_b: &lf_10_2_b
    tasks:
      - {key: a1, requires: [navigate], at: [2, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: a4, requires: [navigate], at: [8, 1.5], robots: [spot_a]}
      - {key: a5, requires: [navigate], at: [10, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [2, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
      - {key: b4, requires: [navigate], at: [8, -1.5], robots: [spot_b]}
      - {key: b5, requires: [navigate], at: [10, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4], [a4, b5], [b5, a5]]
  lf_7p5_2p5_b: &lf_7p5_2p5_b
    tasks:
      - {key: a1, requires: [navigate], at: [2.5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [5, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [7.5, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [2.5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [5, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [7.5, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]
items:
  - id: h10-001
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Tasking: thermal and visual characterization of poi_1 and poi_2. One robot per POI at a time. Over."
    expect: *full_x
  - id: h10-002
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "What I need today is a thermal characterisation of both points of interest, followed at each point by a visual characterisation once the thermal reading there is complete. The visual data are only interpretable against the heat map of the same point."
    expect: *tv_s
  - id: h10-003
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Hi! My boss asked me for \"an inspection of the two marked points, heat and picture\". I've never used these robots before, could they do that? Whatever order is fine."
    expect: *full_s
  - id: h10-004
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Need thermal inspection of point of interest 2 only, no visual one needed."
    expect:
      tasks: [*T2]
      exclusive: false
      order: []
  - id: h10-005
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "visual + thermal characterization, both POIs, exclusive access per POI"
    expect: *full_x
  - id: h10-006
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      Ticket #4471
      Request: visual survey of POI-1 and POI-2.
      Thermal survey not required this cycle.
    expect: *vis_s
  - id: h10-007
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Measurements required: a thermal measurement at POI 1 and a visual measurement at POI 2. Completion of the former must precede commencement of the latter, per the lab's standard procedure."
    expect:
      tasks: [*T1, *V2]
      exclusive: false
      order: [[t1, v2]]
  - id: h10-008
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "so apparently there's a heat pad and a bucket of ice out there lol. anyway I'd like a picture-and-temperature check-up of the closer point. just that one for now"
    expect: *p1_s
  - id: h10-009
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Please make the thermal analyse and the visual analyse of both POI, and on each POI the thermal one must be finish before the visual one is starting."
    expect: *tv_s
  - id: h10-010
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "thermal char. poi_1 + poi_2, no concurrency at a POI"
    expect: *therm_x
  - id: h10-011
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Job order: complete IR and RGB characterization of point of interest 2 first, then the same for point of interest 1. Usual one-dog-per-POI rule applies."
    expect: *p2first_x
  - id: h10-012
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "For the calibration study we require a visual inspection at both sites, and a thermal inspection at the first site only. The heat pad at that site is our reference source."
    expect:
      tasks: [*T1, *V1, *V2]
      exclusive: false
      order: []
  - id: h10-013
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Is it possible to get a full inspection (heat and visual) of both points? Also my colleague says the robots shouldn't stand at the same point together, something about the cameras interfering with each other."
    expect: *full_x
  - id: h10-014
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Request: the visual characterisation of point 1, and after it the thermal characterisation of point 1. Only point 1, nothing for the point 2."
    expect:
      tasks: [*T1, *V1]
      exclusive: false
      order: [[v1, t1]]
  - id: h10-015
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "IR+vis survey of both pois. sharing a poi ok."
    expect: *full_s
  - id: h10-016
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Copy, requesting completion of all thermal imaging at both POIs prior to commencement of any visual imaging. Out."
    expect: *tall_s
  - id: h10-017
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Deliverables: (1) a thermal profile of POI 2; (2) a visual record of POI 2. The two robots may occupy the POI simultaneously, as there is no interference between the sensors."
    expect: *p2_s
  - id: h10-018
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Can the robot with the heat camera look at both points of interest? And the one with the normal camera too, please."
    expect: *full_s
  - id: h10-019
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Use infrared camera on POI 1 and on POI 2. Colour camera is not needed today."
    expect: *therm_s
  - id: h10-020
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "IR @ poi_2, RGB @ poi_1"
    expect:
      tasks: [*T2, *V1]
      exclusive: false
      order: []
  - id: h10-021
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Send the thermal dog to both POIs. Also send the VLM dog to both. Only one dog at a POI at a time, how copy."
    expect: *full_x
  - id: h10-022
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "We need the infrared camera readings at each point of interest, and at each point the VLM should answer the visual questions only after the IR reading at that same point is in."
    expect: *tv_s
  - id: h10-023
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "I don't really know the right words, sorry. I want the temperature robot and the photo robot to check the first point. And nothing at the second point."
    expect: *p1_s
  - id: h10-024
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "With the RGB camera make the looking at POI 2, and with IR camera also at POI 2. They not both at the POI in same moment please."
    expect: *p2_x
  - id: h10-025
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "vqa both pois, tqa both pois, no ordering"
    expect: *full_s
  - id: h10-026
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Thermal cam only. POI 1 only."
    expect:
      tasks: [*T1]
      exclusive: false
      order: []
  - id: h10-027
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "The vision-language model should characterise the second point of interest; infrared is not required anywhere."
    expect:
      tasks: [*V2]
      exclusive: false
      order: []
  - id: h10-028
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "My friend told me one of the robots sees heat like a snake does, ha. Could that one check both places, and then, after it's done with both, the other one with the regular camera checks both?"
    expect: *tall_s
  - id: h10-029
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Thermal camera robot go to point 2 and measure. RGB camera robot look at point 1, and after that the same robot look at point 2."
    expect:
      tasks: [*T2, *V1, *V2]
      exclusive: false
      order: [[v1, v2]]
  - id: h10-030
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "thermal+visual QA @ poi_1 & poi_2; IR first at each"
    expect: *tv_s
  - id: h10-031
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Need heat signatures off both POIs and RGB stills off POI 2. Don't double up on a POI."
    expect:
      tasks: [*T1, *T2, *V2]
      exclusive: true
      order: []
  - id: h10-032
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Please acquire visible-spectrum imagery and infrared imagery of both points of interest. The infrared work at a given point must be done before the visible imagery at that point, because the RGB robot's lamps warm the surface; and only one robot should stand at a point at any time."
    expect: *tv_x
  - id: h10-033
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Which of the robots has the infrared thing? Whichever it is, please have it check point of interest 1. That's all I need today."
    expect:
      tasks: [*T1]
      exclusive: false
      order: []
  - id: h10-034
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "The VLM robot must do the visual of both points, and the IR robot the thermal of both, but on every point the visual must be before the thermal."
    expect: *vt_s
  - id: h10-035
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "every POI x every modality"
    expect: *full_s
  - id: h10-036
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Each POI gets both sensors. Max one robot per POI at any time."
    expect: *full_x
  - id: h10-037
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Neither point of interest requires a visual inspection this week; both require a thermal inspection."
    expect: *therm_s
  - id: h10-038
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Could all the robots check all the places? There are two places I think, and two robots, one for heat and one for pictures."
    expect: *full_s
  - id: h10-039
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Both robots go to both POI and do each one its own measurement there."
    expect: *full_s
  - id: h10-040
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "both modalities, POI 2 only, one bot at a time there"
    expect: *p2_x
  - id: h10-041
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "All four readings: IR and RGB at poi 1, IR and RGB at poi 2. Every thermal reading done before any RGB reading starts."
    expect: *tall_s
  - id: h10-042
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "For each of the two points, first a thermal and then a visual measurement; at no point may both robots be present simultaneously."
    expect: *tv_x
  - id: h10-043
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "I only need one of the two points checked, the first one, but with both kinds of camera. Is that a weird request?"
    expect: *p1_s
  - id: h10-044
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Every point of interest must be looked by each of the two cameras, and one robot per point in the same time."
    expect: *full_x
  - id: h10-045
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "vis on all pois, thermal on none"
    expect: *vis_s
  - id: h10-046
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Both sensors at each POI. Wrap up POI 2 completely before anything starts at POI 1."
    expect: *p2first_s
  - id: h10-047
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Each of the two sensors should be used exactly once, at the second point of interest."
    expect: *p2_s
  - id: h10-048
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Does every robot need to go everywhere? If so, fine, do that. But two robots can't fit at one point at the same time, it's really tight in there."
    expect: *full_x
  - id: h10-049
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "For all POIs the thermal first and the visual after, this for every POI."
    expect: *tv_s
  - id: h10-050
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "all thermal before any visual, both pois, excl per poi"
    expect: *tall_x
  - id: h10-051
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Only one sensor needed at each POI: thermal at POI 1, visual at POI 2."
    expect:
      tasks: [*T1, *V2]
      exclusive: false
      order: []
  - id: h10-052
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Characterise both points of interest thermally and visually. Because the floor area at each point is small, it can accommodate only a single robot at a time."
    expect: *full_x
  - id: h10-053
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Please check both points with both robots. Is it ok if they're both at the same point at once? I think it is, it's a big room."
    expect: *full_s
  - id: h10-054
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual on both POI. Is not allowed two robot at one POI together."
    expect: *full_x
  - id: h10-055
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "full thermal+visual sweep, mutex per poi"
    expect: *full_x
  - id: h10-056
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Both POIs, both sensors. Dogs can share a POI, no deconfliction needed."
    expect: *full_s
  - id: h10-057
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Inspect point of interest 1 thermally and visually; the two robots must never be at that point together."
    expect: *p1_x
  - id: h10-058
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "I'd like both points looked at with heat and with the camera. I don't care about anything else, just get it done before lunch."
    expect: *full_s
  - id: h10-059
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Please, thermal and visual of POI 1 and POI 2, but with the single-server rule: one robot on a POI at time."
    expect: *full_x
  - id: h10-060
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "t+v poi_1,poi_2; cap 1 robot per poi; IR before RGB at each"
    expect: *tv_x
  - id: h10-061
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "POI 2, thermal and visual. Both dogs on site together is fine."
    expect: *p2_s
  - id: h10-062
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Run the full cross-modal inspection of both points. There is no single-occupancy restriction in this hall, so the robots may work at the same point concurrently."
    expect: *full_s
  - id: h10-063
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Hello, can the two robots check the far point, heat and picture? My manager said don't let them bump into each other, so only one at that point at a time."
    expect: *p2_x
  - id: h10-064
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visual of both POI. The thermal robot is not needed. Also the POI can have two robot in same time, no problem."
    expect: *vis_s
  - id: h10-065
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "therm+vis, both POIs, no occupancy limit"
    expect: *full_s
  - id: h10-066
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Both sensors on both POIs, one asset per POI at a time, visual before thermal at each."
    expect: *vt_x
  - id: h10-067
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Please collect thermal and visual data at both points of interest. Occupancy of each point is limited to one robot at any moment, as in the published trial."
    expect: *full_x
  - id: h10-068
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Can they inspect the place nearer to where they start, with heat and camera? They're allowed to be at the same place together, my supervisor checked with safety."
    expect: *p1_s
  - id: h10-069
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "poi_1 fully before poi_2, all sensors"
    expect: *p1first_s
  - id: h10-070
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Order of ops: POI 1 IR, then POI 1 RGB, then POI 2 IR, then POI 2 RGB. Strictly one after the other."
    expect:
      tasks: *four
      exclusive: false
      order: [[t1, v1], [v1, t2], [t2, v2]]
  - id: h10-071
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "At each point of interest the visual inspection must precede the thermal one; the order between the two points does not matter."
    expect: *vt_s
  - id: h10-072
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "I read that robots can do things in a set order. Could the heat robot do both points, and only after that the camera robot starts on its two points?"
    expect: *tall_s
  - id: h10-073
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "First all visual on both POI, after this all thermal on both POI."
    expect: *vall_s
  - id: h10-074
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "IR poi_2 then RGB poi_1, nothing else"
    expect:
      tasks: [*T2, *V1]
      exclusive: false
      order: [[t2, v1]]
  - id: h10-075
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Hit POI 2 with both sensors and finish there before anyone touches POI 1, which also gets both."
    expect: *p2first_s
  - id: h10-076
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual at both points, in any order whatsoever; the schedule is unconstrained."
    expect: *full_s
  - id: h10-077
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Can the robots look at both points, heat and camera, but the heat one should always go before the camera one at the same point? The camera robot warms things up, I guess."
    expect: *tv_s
  - id: h10-078
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Both POI, thermal and visual. Visual of POI 1 must be before thermal of POI 2. For the others no order."
    expect:
      tasks: *four
      exclusive: false
      order: [[v1, t2]]
  - id: h10-079
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "full inspection, thermal-first per POI, POI 2 before POI 1"
    expect:
      tasks: *four
      exclusive: false
      order: [[t2, v2], [v2, t1], [t1, v1]]
  - id: h10-080
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Sequence at each POI: RGB pass, then IR pass. One dog per POI. Start at whichever POI you like."
    expect: *vt_x
  - id: h10-081
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Only the thermal measurements at the two points are needed, and the one at the farther point must be taken first, since the ice there melts."
    expect:
      tasks: [*T1, *T2]
      exclusive: false
      order: [[t2, t1]]
  - id: h10-082
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "ok so I want the camera robot to look at point 1 and then point 2, in that order. the heat robot isn't needed, it can stay home"
    expect:
      tasks: [*V1, *V2]
      exclusive: false
      order: [[v1, v2]]
  - id: h10-083
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Make thermal on both POI first, visual on both POI after, and one robot per POI only."
    expect: *tall_x
  - id: h10-084
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "all RGB work before any IR work, both POIs"
    expect: *vall_s
  - id: h10-085
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Start at POI 1: IR and RGB there, then move on to POI 2 for IR and RGB. Don't start POI 2 till POI 1 is finished."
    expect: *p1first_s
  - id: h10-086
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermally and visually characterise the point of interest nearer to home."
    expect: *p1_s
  - id: h10-087
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The point that's further away from where the robots start, can both robots check it out? Heat and camera."
    expect: *p2_s
  - id: h10-088
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Spot-IR to the POI at (12, 4) for thermal, Spot-RGB to the POI at (20, -6) for visual."
    expect:
      tasks: [*T1, *V2]
      exclusive: false
      order: []
  - id: h10-089
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "spot_ir: poi_1, poi_2. spot_rgb: poi_1."
    expect:
      tasks: [*T1, *T2, *V1]
      exclusive: false
      order: []
  - id: h10-090
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "IR Spot: first POI, and after that the second POI. RGB Spot: second POI only."
    expect:
      tasks: [*T1, *T2, *V2]
      exclusive: false
      order: [[t1, t2]]
  - id: h10-091
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Both the point 12.6 m out and the one 20.9 m out require thermal and visual characterisation; at most one robot may occupy a given point at any moment."
    expect: *full_x
  - id: h10-092
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "There are two robots, I think one is called Spot-IR and the other Spot-RGB? I'd like the first one to check the closer point, and the second one to check that same closer point."
    expect: *p1_s
  - id: h10-093
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The dog with infrared, send him to second point of interest. The dog with colour camera, send to the second point also, but after the infrared dog finish."
    expect:
      tasks: [*T2, *V2]
      exclusive: false
      order: [[t2, v2]]
  - id: h10-094
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "POI#2 then POI#1, both sensors each"
    expect: *p2first_s
  - id: h10-095
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermal Spot to near POI, RGB Spot to far POI, simultaneous is fine."
    expect:
      tasks: [*T1, *V2]
      exclusive: false
      order: []
  - id: h10-096
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "For clarity, let me call poi_2 point A and poi_1 point B. I need a visual survey at A and a thermal survey at B, with A's visual survey done first."
    expect:
      tasks: [*V2, *T1]
      exclusive: false
      order: [[v2, t1]]
  - id: h10-097
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Can the robot that sees heat go to the place about 21 meters away? Just that one place, nothing else."
    expect:
      tasks: [*T2]
      exclusive: false
      order: []
  - id: h10-098
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "RGB spot do the near POI and the far POI. IR spot do only the far POI."
    expect:
      tasks: [*V1, *V2, *T2]
      exclusive: false
      order: []
  - id: h10-099
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "spot_rgb -> POI 1, POI 2; spot_ir -> POI 1, POI 2; per-POI mutex"
    expect: *full_x
  - id: h10-100
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Both POIs today: the closer one gets IR only, the farther one gets RGB and IR."
    expect:
      tasks: [*T1, *T2, *V2]
      exclusive: false
      order: []
  - id: h10-101
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Use Spot-RGB/VLM at the second point of interest and Spot-IR at the first; in addition, the visual survey of the second point should wait until the thermal survey of the first point is complete."
    expect:
      tasks: [*T1, *V2]
      exclusive: false
      order: [[t1, v2]]
  - id: h10-102
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "the first point of interest (the closer one, I believe) needs both kinds of checks, and the other one just the heat check"
    expect:
      tasks: [*T1, *V1, *T2]
      exclusive: false
      order: []
  - id: h10-103
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Tasking for Spot-IR and Spot-RGB: IR + RGB at both POIs, one dog per POI, IR before RGB at each POI, and POI 2 first overall. Break."
    expect:
      tasks: *four
      exclusive: true
      order: [[t2, v2], [v2, t1], [t1, v1]]
  - id: h10-104
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "We'll need a thermal survey of both points and a visual survey of the nearer one only. The visual survey must come after both thermal surveys, and no point may host two robots at once."
    expect:
      tasks: [*T1, *T2, *V1]
      exclusive: true
      order: [[t1, v1], [t2, v1]]
  - id: h10-105
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Hi, first day here! The weather's nice so the big door is open, if that matters. Could the heat robot check point 2, and then the camera robot check point 2 after it? And please don't have them both at point 2 at once."
    expect:
      tasks: [*T2, *V2]
      exclusive: true
      order: [[t2, v2]]
  - id: h10-106
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Both POI with thermal and visual. Thermal of all POI before visual of any POI. Two robots at one POI together is OK."
    expect: *tall_s
  - id: h10-107
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "poi_2: RGB then IR. poi_1: IR only. no mutex."
    expect:
      tasks: [*V2, *T2, *T1]
      exclusive: false
      order: [[v2, t2]]
  - id: h10-108
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Full sweep of both POIs, sensors in any order at each, POI 1 done before POI 2, one asset per POI at a time."
    expect: *p1first_x
  - id: h10-109
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Visual characterization of both points first; then, once both are done, thermal characterization of point 1 only. Simultaneous occupancy of a point is acceptable."
    expect:
      tasks: [*V1, *V2, *T1]
      exclusive: false
      order: [[v1, t1], [v2, t1]]
  - id: h10-110
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Sorry if this is a dumb question: can the camera robot look at the far point first and then the near point, while the heat robot checks only the near point, whenever it likes? And they can be at the same point together, that's fine."
    expect:
      tasks: [*V2, *V1, *T1]
      exclusive: false
      order: [[v2, v1]]
  - id: h10-111
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Thermal at POI 1 and POI 2, visual at POI 1 and POI 2. At POI 1 the visual is first, at POI 2 the thermal is first. One robot per POI."
    expect:
      tasks: *four
      exclusive: true
      order: [[v1, t1], [t2, v2]]
  - id: h10-112
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "IR both POIs, RGB POI 2 only, IR poi_2 before RGB poi_2, exclusive POIs"
    expect:
      tasks: [*T1, *T2, *V2]
      exclusive: true
      order: [[t2, v2]]
  - id: h10-113
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      REQ-0912
      - RGB at POI 1
      - IR at POI 2
      - RGB at POI 2
      RGB POI 1 must finish before IR POI 2. No POI occupancy restriction.
    expect:
      tasks: [*V1, *T2, *V2]
      exclusive: false
      order: [[v1, t2]]
  - id: h10-114
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "All four measurements, with every visual measurement preceding every thermal one; the point-occupancy limit of one robot applies."
    expect: *vall_x
  - id: h10-115
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "I run the cafeteria, not robots, so bear with me :) They want the near point checked with both cameras, heat first and then the regular one. Nothing at the other point. One robot at a time at that point, please."
    expect:
      tasks: [*T1, *V1]
      exclusive: true
      order: [[t1, v1]]
  - id: h10-116
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Please IR robot make POI 2 and after POI 1. RGB robot make POI 1 only, but only after IR robot finish POI 1. Robots can stay on same POI together."
    expect:
      tasks: [*T2, *T1, *V1]
      exclusive: false
      order: [[t2, t1], [t1, v1]]
  - id: h10-117
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "both sensors both POIs; POI 1 first; visual first within each POI; mutex"
    expect:
      tasks: *four
      exclusive: true
      order: [[v1, t1], [t1, v2], [v2, t2]]
  - id: h10-118
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Thermal only, both POIs, far one first, one dog per POI."
    expect:
      tasks: [*T1, *T2]
      exclusive: true
      order: [[t2, t1]]
  - id: h10-119
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Please characterise point of interest 2 visually, and point of interest 1 both visually and thermally. All work at point 1 must be finished before the visual work at point 2 begins. The robots may share a point."
    expect:
      tasks: [*T1, *V1, *V2]
      exclusive: false
      order: [[t1, v2], [v1, v2]]
  - id: h10-120
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog the two Spots down the lane to the end, 3 m bounds. Spot A moves first. Over."
    expect: *lf_12_3_a
  - id: h10-121
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "The two robots should advance 12 m along their parallel lanes in 3 m segments, strictly alternating so that one of them is always stationary. Either may begin."
    expect: [*lf_12_3_a, *lf_12_3_b]
  - id: h10-122
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Can the two robot dogs walk to the end of their lanes? They don't need to take turns or anything, just go in 3 meter steps."
    expect: *lf_12_3_free
  - id: h10-123
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Two Spot advance 12 m, with segments of 4 m, alternate. Spot B begin."
    expect: *lf_12_4_b
  - id: h10-124
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "leapfrog 12m, 4m segs"
    expect: [*lf_12_4_a, *lf_12_4_b]
  - id: h10-125
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Bounding overwatch down the full lane, 6 m bounds, left-lane dog leads."
    expect: *lf_12_6_a
  - id: h10-126
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance both robots to the end of the lane in 2 m increments, taking turns: a robot moves only when the other has completed its previous increment. Which robot starts is not important."
    expect: [*lf_12_2_a, *lf_12_2_b]
  - id: h10-127
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "I'd like both robots to go all the way down the 12 meter lane, 2 meters at a time. They can move at the same time, no need to wait for each other."
    expect: *lf_12_2_free
  - id: h10-128
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Spot A first, then Spot B, then again A... like this until 6 m, with 2 m every step."
    expect: *lf_6_2_a
  - id: h10-129
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "alt advance 6m, 3m segs, spot_b first"
    expect: *lf_6_3_b
  - id: h10-130
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Half the lane, leapfrog, 1.5 m bounds. Either dog can kick off."
    expect: [*lf_6_1p5_a, *lf_6_1p5_b]
  - id: h10-131
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Please move the pair 9 m forward in 3 m segments, alternating between them, with spot_a taking the first segment."
    expect: *lf_9_3_a
  - id: h10-132
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Could both robots walk 9 meters forward in 3 meter pieces? Each one at its own pace, they don't need to coordinate with each other."
    expect: *lf_9_3_free
  - id: h10-133
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "The robot in right lane go first 2 m, then the left one 2 m, and so on, alternating, until both are at 8 m."
    expect: *lf_8_2_b
  - id: h10-134
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "leapfrog 8 m in 4 m hops"
    expect: [*lf_8_4_a, *lf_8_4_b]
  - id: h10-135
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 10 m, 2.5 m bounds, alternating, Spot A lead."
    expect: *lf_10_2p5_a
  - id: h10-136
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Both robots should advance 10 m in 5 m segments. No alternation is required; each robot simply completes its own segments in sequence."
    expect: *lf_10_5_free
  - id: h10-137
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "My nephew says these robots can \"leapfrog\"? Can they do that all the way down the lane, 1.5 meters each hop, with the one on the right going first?"
    expect: *lf_12_1p5_b
  - id: h10-138
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 12 meter, each segment 3 meter, alternating movement, first move is by spot_b."
    expect: *lf_12_3_b
  - id: h10-139
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "4m in 1m steps, alternating, spot_a first"
    expect: *lf_4_1_a
  - id: h10-140
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Both dogs push to end of lane in 4 m legs. No turn-taking, move independently."
    expect: *lf_12_4_free
  - id: h10-141
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance half the lane's length in 2 m segments, with the robots alternating; it does not matter which one moves first."
    expect: [*lf_6_2_a, *lf_6_2_b]
  - id: h10-142
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Can they take turns walking down the whole lane? Big steps, like 6 meters each time. I don't mind who starts. It's raining outside, so good thing they're indoors!"
    expect: [*lf_12_6_a, *lf_12_6_b]
  - id: h10-143
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Please the two Spots advance 9 m with 1.5 m segment, alternate, Spot B start first."
    expect: *lf_9_1p5_b
  - id: h10-144
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "leapfrog 3 m, 1 m segs"
    expect: [*lf_3_1_a, *lf_3_1_b]
  - id: h10-145
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Lane advance, 12 m, 3 m bounds, alternate, no preference on who leads. Over."
    expect: [*lf_12_3_a, *lf_12_3_b]
  - id: h10-146
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 12 m in 4 m segments in alternation, spot_a first, so that there is always one robot stationary while the other moves."
    expect: *lf_12_4_a
  - id: h10-147
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Could both robot dogs go 6 meters in 3 meter steps? They can go at the same time, it's fine."
    expect: *lf_6_3_free
  - id: h10-148
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 10 m in segment of 2 m, robots alternate. Who is first, is not important."
    expect: [*lf_10_2_a, *lf_10_2_b]
  - id: h10-149
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "end of lane, 2m bounds, alternating, spot_a leads"
    expect: *lf_12_2_a
  - id: h10-150
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Right-lane Spot leads. Alternate 2.5 m bounds out to 7.5 m."
    expect: *lf_7p5_2p5_b
