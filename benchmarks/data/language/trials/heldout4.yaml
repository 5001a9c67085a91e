# Held-out set 4 of phrasings of the paper's two hardware trials (format fleet-phrasings/1):
# the cross-modal inspection of two points of interest by Spot-IR and Spot-RGB, and the leapfrog
# advance of two Spots in parallel lanes. Each item gives the task graph its instruction means.
#
# items: a list; each item has
#   id        unique string (h4-001 .. h4-150)
#   category  the part of the phrasing that is varied: nominalisation, instrument, quantifier,
#             constraint, ordering, reference, leapfrog, combined (several parts at once)
#   team      the team file (repository-relative) the instruction is given with
#   text      the instruction, exactly as a user would type it
#   expect    the task graph it means; a mapping, or a list of mappings when any of several graphs
#             is right (leapfrog without a named first robot: either robot may start):
#     tasks:     one entry per task, matched one-to-one with the mission's tasks:
#                  key       a name for the task, used in `order`
#                  requires  capabilities the task needs (those every robot has are ignored when
#                            comparing)
#                  location  a location id of the team, or
#                  at        [x, y] of the task's location (for places the team file does not name)
#                  robots    (optional) the eligible robots; default: every robot with `requires`
#     exclusive: true  -> every task with a location holds a capacity-1 resource; two tasks exclude
#                         each other exactly when they are at the same location;
#                false -> nothing excludes anything (the instruction states no such limit, or
#                         allows sharing)
#     order:     [[a, b], ...] a finishes before b starts; compared as transitive closures
#
# Sealed: written by hand without reading the parser, its tests, its documentation or the other
# corpus files (only the format header of held-out set 3, the paper and the two team files were
# read), and never run through the parser; to be measured once on finished code.
# Every item was kept only if a careful human reader would agree on its single graph (or, for
# leapfrog without a named first robot, the pair of graphs).
#
# shapes: task graphs shared by several items (YAML anchors).
# Cross-modal: t1/v1 thermal/visual at poi_1, t2/v2 at poi_2; "nearer"/"farther" POI is measured
# from home, where both robots start (poi_1 is 12.6 m away, poi_2 20.9 m).
# Leapfrog: spot_a advances in the left lane (y = 1.5), spot_b in the right lane (y = -1.5), both
# from x = 0; aK/bK is a robot's K-th segment, ending at x = K * segment length (the 12 m points
# are the team locations a_4 and b_4); the lane is 12 m long, so "the end of the lane" is x = 12
# and "half the lane" is x = 6. Alternating: a robot's segment starts only after the other
# robot's previous segment finished, which chains all segments (a1 < b1 < a2 < ... when spot_a
# starts). Shape names: lf_<lane length>_<segment length>_<first robot> ("free": no alternation).
format: fleet-phrasings/1

shapes:
  xm_all_x: &xm_all_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
  xm_t2_f: &xm_t2_f
    tasks:
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: []
  xm_v1t2_f: &xm_v1t2_f
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: []
  xm_t1t2_f: &xm_t1t2_f
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: []
  xm_v1v2_f: &xm_v1v2_f
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  xm_t2v2_x: &xm_t2v2_x
    tasks:
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
  xm_all_f: &xm_all_f
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  xm_t1v1_f: &xm_t1v1_f
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
    exclusive: false
    order: []
  xm_v2v1_f_o_v2v1: &xm_v2v1_f_o_v2v1
    tasks:
      - {key: v2, requires: [visual_qa], location: poi_2}
      - {key: v1, requires: [visual_qa], location: poi_1}
    exclusive: false
    order: [[v2, v1]]
  xm_t1v2_f: &xm_t1v2_f
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  xm_t1t2v1_f: &xm_t1t2v1_f
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v1, requires: [visual_qa], location: poi_1}
    exclusive: false
    order: []
  xm_v1v2t2_f: &xm_v1v2t2_f
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: []
  xm_t2v2_f: &xm_t2v2_f
    tasks:
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  xm_all_f_o_t1v1_t2v2: &xm_all_f_o_t1v1_t2v2
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, v1], [t2, v2]]
  xm_all_f_o_t1t2_t1v2_v1t2_v1v2: &xm_all_f_o_t1t2_t1v2_v1t2_v1v2
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, t2], [t1, v2], [v1, t2], [v1, v2]]
  xm_t1v2_f_o_t1v2: &xm_t1v2_f_o_t1v2
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, v2]]
  xm_t1t2v1_f_o_t1v1_t2v1: &xm_t1t2v1_f_o_t1v1_t2v1
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v1, requires: [visual_qa], location: poi_1}
    exclusive: false
    order: [[t1, v1], [t2, v1]]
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
  lf_6_3_a: &lf_6_3_a
    tasks:
      - {key: a1, requires: [navigate], at: [3, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2]]
  lf_6_3_b: &lf_6_3_b
    tasks:
      - {key: a1, requires: [navigate], at: [3, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]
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
  lf_12_6_b: &lf_12_6_b
    tasks:
      - {key: a1, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], location: b_4, robots: [spot_b]}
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
  lf_10_2p5_b: &lf_10_2p5_b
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
  lf_9_3_b: &lf_9_3_b
    tasks:
      - {key: a1, requires: [navigate], at: [3, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [9, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [9, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]
  lf_10_5_a: &lf_10_5_a
    tasks:
      - {key: a1, requires: [navigate], at: [5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [10, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [10, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2]]
  lf_10_5_b: &lf_10_5_b
    tasks:
      - {key: a1, requires: [navigate], at: [5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [10, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [10, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]
  lf_12_1p5_a: &lf_12_1p5_a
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
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4], [b4, a5], [a5, b5], [b5, a6], [a6, b6], [b6, a7], [a7, b7], [b7, a8], [a8, b8]]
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
  lf_12_6_a: &lf_12_6_a
    tasks:
      - {key: a1, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2]]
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

items:
  - id: h4-001
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual characterization of both points of interest, with a limit of one robot per point of interest at any given time."
    expect: *xm_all_x
  - id: h4-002
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Requested: IR inspection of poi_1 and poi_2, plus visual inspection of the same two POIs. Single occupancy at each POI."
    expect: *xm_all_x
  - id: h4-003
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Need a thermal assessment of POI 2."
    expect: *xm_t2_f
  - id: h4-004
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Tasking for today: visual characterisation of poi_1, thermal characterisation of poi_2."
    expect: *xm_v1t2_f
  - id: h4-005
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Objective: complete thermal + visual coverage of both POIs.\nConstraint: no simultaneous occupancy of a POI."
    expect: *xm_all_x
  - id: h4-006
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Could we get a heat signature check and a visual once-over of point of interest 1? Not both robots there at the same time please."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
      exclusive: true
      order: []
  - id: h4-007
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Thermal survey of both POIs."
    expect: *xm_t1t2_f
  - id: h4-008
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Visual QA at poi_1 and poi_2 is what's needed; no thermal this time."
    expect: *xm_v1v2_f
  - id: h4-009
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "The goal is the visual and thermal characterization of poi_2, with exclusive access to the POI for whichever robot is analysing it."
    expect: *xm_t2v2_x
  - id: h4-010
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Completion of an infrared scan and a visual inspection at each of the two POIs."
    expect: *xm_all_f
  - id: h4-011
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Mission: dual-modality characterization (thermal, visual) of POI 1 and POI 2. One-robot-per-POI rule applies."
    expect: *xm_all_x
  - id: h4-012
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Please arrange a temperature reading at poi_1 and a visual check at poi_1 as well."
    expect: *xm_t1v1_f
  - id: h4-013
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Inspection of poi_2 with the visual system, followed by inspection of poi_1 with the visual system."
    expect: *xm_v2v1_f_o_v2v1
  - id: h4-014
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "A thermal look at poi_1 and a visual look at poi_2, concurrently if possible."
    expect: *xm_t1v2_f
  - id: h4-015
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Full characterisation (IR and RGB) of both points of interest; analysis of any POI by more than one robot at once is not allowed."
    expect: *xm_all_x
  - id: h4-016
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Thermal imaging of poi_1 and poi_2 and visual question answering at poi_1 only."
    expect: *xm_t1t2v1_f
  - id: h4-017
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "What I need from the team: a visual assessment of both POIs and a thermal assessment of poi_2."
    expect: *xm_v1v2t2_f
  - id: h4-018
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Use the IR camera on poi_1 and poi_2, and the RGB camera on both as well. Only one robot at a POI at a time."
    expect: *xm_all_x
  - id: h4-019
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Point the infrared sensor at POI 2."
    expect: *xm_t2_f
  - id: h4-020
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Have spot_ir do thermal at both POIs and spot_rgb do visual at both POIs."
    expect: *xm_all_f
  - id: h4-021
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Get thermal imagery of poi_1 with the FLIR Spot and colour photos of poi_1 with the other Spot."
    expect: *xm_t1v1_f
  - id: h4-022
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Run the VLM on poi_2 and the thermal camera on poi_1."
    expect: *xm_t1v2_f
  - id: h4-023
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Take a look at both points of interest with the RGB camera and ask the vision model what's there."
    expect: *xm_v1v2_f
  - id: h4-024
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "heat camera on both POIs, regular camera on both POIs, don't double up at a POI"
    expect: *xm_all_x
  - id: h4-025
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Using only the infrared Spot, check poi_1 and poi_2 for heat."
    expect: *xm_t1t2_f
  - id: h4-026
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Send spot_rgb to poi_1 to answer visual questions about what it sees there."
    expect:
      tasks:
        - {key: v1, requires: [visual_qa], location: poi_1}
      exclusive: false
      order: []
  - id: h4-027
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "With the thermal camera, scan poi_2; with the vision-language model, describe poi_2."
    expect: *xm_t2v2_f
  - id: h4-028
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "I want both sensors (IR and RGB) used on both POIs, one robot per POI at any moment."
    expect: *xm_all_x
  - id: h4-029
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Spot-IR: POI 1. Spot-RGB: POI 2."
    expect: *xm_t1v2_f
  - id: h4-030
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Can the thermal robot take readings at both points, and the camera robot photograph POI 1?"
    expect: *xm_t1t2v1_f
  - id: h4-031
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Image poi_1 in infrared and in visible light."
    expect: *xm_t1v1_f
  - id: h4-032
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "- IR: poi_1, poi_2\n- RGB/VLM: poi_1, poi_2\n- never both robots on one POI simultaneously"
    expect: *xm_all_x
  - id: h4-033
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "thermal cam -> poi_2, RGB/VLM -> poi_1 and poi_2"
    expect: *xm_v1v2t2_f
  - id: h4-034
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Get the IR Spot and the RGB Spot to both characterise poi_2, each with its own sensor."
    expect: *xm_t2v2_f
  - id: h4-035
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize every point of interest."
    expect: *xm_all_f
  - id: h4-036
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Check all POIs thermally."
    expect: *xm_t1t2_f
  - id: h4-037
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Each POI needs a visual and a thermal inspection; at most one robot per POI at a time."
    expect: *xm_all_x
  - id: h4-038
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Both POIs, both modalities."
    expect: *xm_all_f
  - id: h4-039
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Do a thermal check of each of the two points of interest and a visual check of just the first one."
    expect: *xm_t1t2v1_f
  - id: h4-040
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Every POI should get looked at by every robot, each with its own sensor."
    expect: *xm_all_f
  - id: h4-041
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Only poi_2: visual and thermal, please."
    expect: *xm_t2v2_f
  - id: h4-042
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Inspect all the points of interest visually. Thermal isn't needed."
    expect: *xm_v1v2_f
  - id: h4-043
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Both robots should characterize both POIs, but never two robots at the same POI."
    expect: *xm_all_x
  - id: h4-044
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "thermal on all POIs, visual on none"
    expect: *xm_t1t2_f
  - id: h4-045
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Each of the POIs gets one thermal pass; poi_1 also gets a visual pass."
    expect: *xm_t1t2v1_f
  - id: h4-046
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Run every available sensing modality at poi_1."
    expect: *xm_t1v1_f
  - id: h4-047
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "No POI may host more than one robot at once. Characterize all of them visually and thermally."
    expect: *xm_all_x
  - id: h4-048
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "thermal and visual at the two POIs, one robot per POI at a time"
    expect: *xm_all_x
  - id: h4-049
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Visual inspection of both POIs and thermal inspection of neither."
    expect: *xm_v1v2_f
  - id: h4-050
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Have all robots inspect poi_1 with whatever sensor they carry."
    expect: *xm_t1v1_f
  - id: h4-051
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Each robot visits each POI once and runs its sensor there."
    expect: *xm_all_f
  - id: h4-052
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Characterize both POIs visually and thermally. While a robot is analysing a POI, the other robot has to stay away from that POI."
    expect: *xm_all_x
  - id: h4-053
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual on both POIs. The robots can be at the same POI together, that's fine."
    expect: *xm_all_f
  - id: h4-054
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Characterise both POIs with both sensors. Keep the robots from sharing a POI: one at a time."
    expect: *xm_all_x
  - id: h4-055
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal + visual, POI 1 and POI 2. No exclusivity needed at the POIs."
    expect: *xm_all_f
  - id: h4-056
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Inspect both points of interest visually and thermally. The POIs are tight spaces, so a robot must wait until the other one has left a POI before it starts working there."
    expect: *xm_all_x
  - id: h4-057
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Do thermal and visual at poi_1. Both Spots may work there simultaneously."
    expect: *xm_t1v1_f
  - id: h4-058
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual at poi_2, but the robots must not be at poi_2 at the same time."
    expect: *xm_t2v2_x
  - id: h4-059
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Get IR and RGB data from both POIs. Single-server rule: each POI serves one robot at a time."
    expect: *xm_all_x
  - id: h4-060
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Both POIs need thermal and visual characterization, with no restriction on how many robots are at a POI."
    expect: *xm_all_f
  - id: h4-061
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Please have the robots inspect both POIs with their sensors, taking turns at each POI rather than crowding it."
    expect: *xm_all_x
  - id: h4-062
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visual and thermal at both POIs. Overlap at a POI is allowed."
    expect: *xm_all_f
  - id: h4-063
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual on poi_1 and poi_2; mutual exclusion per POI."
    expect: *xm_all_x
  - id: h4-064
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Characterize both points of interest thermally and visually. No other constraints."
    expect: *xm_all_f
  - id: h4-065
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Inspect poi_1 and poi_2 with IR and RGB. A POI can only be analysed by one robot at a time, otherwise they get in each other's way."
    expect: *xm_all_x
  - id: h4-066
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal check at poi_1 and visual check at poi_2; one robot per POI at a time."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: true
      order: []
  - id: h4-067
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visual and thermal of both POIs. Co-location at a POI is okay, they won't collide."
    expect: *xm_all_f
  - id: h4-068
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "The two robots must never occupy the same point of interest simultaneously. Characterize both points, visual and thermal."
    expect: *xm_all_x
  - id: h4-069
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "At each POI, thermal first, then visual."
    expect: *xm_all_f_o_t1v1_t2v2
  - id: h4-070
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both POIs, finishing poi_1 completely before starting poi_2."
    expect: *xm_all_f_o_t1t2_t1v2_v1t2_v1v2
  - id: h4-071
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal scans of both POIs first; only after both are done should the visual inspections of the two POIs start."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[t1, v1], [t1, v2], [t2, v1], [t2, v2]]
  - id: h4-072
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Visual check of poi_2, then thermal check of poi_2."
    expect:
      tasks:
        - {key: v2, requires: [visual_qa], location: poi_2}
        - {key: t2, requires: [thermal_qa], location: poi_2}
      exclusive: false
      order: [[v2, t2]]
  - id: h4-073
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Start with poi_2, thermal and visual, and move on to poi_1 (both modalities) once poi_2 is finished. One robot at a POI at a time."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: true
      order: [[t2, t1], [t2, v1], [v2, t1], [v2, v1]]
  - id: h4-074
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Do the visual inspection at poi_1 only after the thermal inspection at poi_2 is complete. Also thermal at poi_1 and visual at poi_2, in any order."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[t2, v1]]
  - id: h4-075
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Spot-IR should scan poi_1 and then poi_2; Spot-RGB should inspect both POIs in whatever order it likes."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[t1, t2]]
  - id: h4-076
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "First thermal at POI 1, then visual at POI 1, then thermal at POI 2, then visual at POI 2."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[t1, v1], [v1, t2], [t2, v2]]
  - id: h4-077
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal at both POIs and visual at both POIs; at each POI the visual must come before the thermal."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[v1, t1], [v2, t2]]
  - id: h4-078
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Inspect both POIs visually and thermally, and get the visuals done before any thermal work begins."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[v1, t1], [v1, t2], [v2, t1], [v2, t2]]
  - id: h4-079
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal at poi_1, and once that's done, visual at poi_2."
    expect: *xm_t1v2_f_o_t1v2
  - id: h4-080
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Both POIs, thermal and visual. The visual at each POI has to wait for that POI's thermal result, since the RGB robot needs to know where the hot spot is."
    expect: *xm_all_f_o_t1v1_t2v2
  - id: h4-081
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Spot-RGB: poi_2, then poi_1. Spot-IR: poi_1, then poi_2."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[v2, v1], [t1, t2]]
  - id: h4-082
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal at poi_1 and poi_2 in parallel, then visual at poi_1 after both thermal scans are in."
    expect: *xm_t1t2v1_f_o_t1v1_t2v1
  - id: h4-083
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Inspect poi_1 thermally. After that, inspect poi_2 thermally. Finally, inspect both visually."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[t1, t2], [t2, v1], [t2, v2]]
  - id: h4-084
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "No ordering between the POIs, but at poi_2 the thermal scan must precede the visual scan. Characterize both POIs with both sensors."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[t2, v2]]
  - id: h4-085
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual at each POI, only one robot at a POI at a time, and nobody starts at poi_2 until all work at poi_1 is done."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: true
      order: [[t1, t2], [t1, v2], [v1, t2], [v1, v2]]
  - id: h4-086
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermally inspect poi_1 and poi_2, and have the other robot do the same visually."
    expect: *xm_all_f
  - id: h4-087
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "poi_1 (the cone over the heat pad) needs a thermal check. Give the cone a visual check too."
    expect: *xm_t1v1_f
  - id: h4-088
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Check POI 2 with the IR camera. Do it with the RGB camera as well."
    expect: *xm_t2v2_f
  - id: h4-089
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "We've got two points of interest out in the field, poi_1 at (12, 4) and poi_2 at (20, -6); I'd like the thermal Spot to check the first of those and the RGB Spot to check the second."
    expect: *xm_t1v2_f
  - id: h4-090
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Send the thermal robot to poi_2. The other one should look at that same spot with its camera."
    expect: *xm_t2v2_f
  - id: h4-091
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The point at (12, 4) needs a visual and a thermal look."
    expect: *xm_t1v1_f
  - id: h4-092
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Visually characterise poi_1 and poi_2. The IR robot should cover the latter as well."
    expect: *xm_v1v2t2_f
  - id: h4-093
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermal on poi_1. Same for the other POI. Visual on both of them too. Don't let them share a POI."
    expect: *xm_all_x
  - id: h4-094
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Inspect the point of interest at (20, -6) thermally, and the other one visually."
    expect: *xm_v1t2_f
  - id: h4-095
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "spot_rgb, check poi_2. spot_ir, you take the same point."
    expect: *xm_t2v2_f
  - id: h4-096
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Visual and thermal inspection of poi_1; repeat the same at the other POI."
    expect: *xm_all_f
  - id: h4-097
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The POI closest to home needs a thermal scan."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
      exclusive: false
      order: []
  - id: h4-098
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Look at poi_2 with the VLM. Afterwards, the same robot should also check poi_1."
    expect: *xm_v2v1_f_o_v2v1
  - id: h4-099
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Both POIs need checking. Spot-IR takes care of them thermally, Spot-RGB takes care of them visually, and neither POI may have both robots at it at once."
    expect: *xm_all_x
  - id: h4-100
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "poi_2 is the ice bucket. Thermal and visual on the ice bucket, please."
    expect: *xm_t2v2_f
  - id: h4-101
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Get thermal readings at poi_1. The RGB Spot should then inspect it visually, once the thermal reading is done."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
      exclusive: false
      order: [[t1, v1]]
  - id: h4-102
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermal scan of poi_1 and poi_2; visual scan of whichever of the two is farther from home."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: []
  - id: h4-103
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog the Spots down their lanes to the far end; each bound is 3 m."
    expect: [*lf_12_3_a, *lf_12_3_b]
  - id: h4-104
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 12 m in 4 m segments, alternating between the two robots, spot_a first."
    expect: *lf_12_4_a
  - id: h4-105
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "spot_b moves first. Alternate 2 m hops until you're 8 m down the lane."
    expect:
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
  - id: h4-106
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Bounding overwatch, 6 m total, 3 m bounds. One robot moves while the other holds, then they swap."
    expect: [*lf_6_3_a, *lf_6_3_b]
  - id: h4-107
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Take turns moving forward 1.5 m at a time, covering 6 m."
    expect: [*lf_6_1p5_a, *lf_6_1p5_b]
  - id: h4-108
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog 9 m in 3 m legs; spot_a leads off."
    expect: *lf_9_3_a
  - id: h4-109
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Alternating advance to the end of the lane, 6 m per move, starting with spot_b."
    expect: *lf_12_6_b
  - id: h4-110
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 10 m in 2.5 m segments, one robot at a time, alternating."
    expect: [*lf_10_2p5_a, *lf_10_2p5_b]
  - id: h4-111
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "leap-frog forward 4 m, 2 m each move, left robot first"
    expect:
      tasks:
        - {key: a1, requires: [navigate], at: [2, 1.5], robots: [spot_a]}
        - {key: a2, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
        - {key: b1, requires: [navigate], at: [2, -1.5], robots: [spot_b]}
        - {key: b2, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
      exclusive: false
      order: [[a1, b1], [b1, a2], [a2, b2]]
  - id: h4-112
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Move the team 12 m down range using 2 m bounds; the two Spots alternate and spot_b goes first."
    expect:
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
  - id: h4-113
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Please leapfrog the two robots forward 8 m, 4 m per leg."
    expect: [*lf_8_4_a, *lf_8_4_b]
  - id: h4-114
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance down the whole lane in four alternating bounds per robot, spot_a starting."
    expect: *lf_12_3_a
  - id: h4-115
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Each robot advances in its own lane, 3 m at a time, 9 m total, and a robot only moves once the other has finished its last move. Right lane goes first."
    expect: *lf_9_3_b
  - id: h4-116
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Alternate the robots in 5 m segments over 10 m."
    expect: [*lf_10_5_a, *lf_10_5_b]
  - id: h4-117
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "leapfrog, 12 m, 1.5 m steps"
    expect: [*lf_12_1p5_a, *lf_12_1p5_b]
  - id: h4-118
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Independent advance, no alternation: each Spot goes 6 m down its own lane in 2 m steps without waiting for the other."
    expect:
      tasks:
        - {key: a1, requires: [navigate], at: [2, 1.5], robots: [spot_a]}
        - {key: a2, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
        - {key: a3, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
        - {key: b1, requires: [navigate], at: [2, -1.5], robots: [spot_b]}
        - {key: b2, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
        - {key: b3, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
      exclusive: false
      order: [[a1, a2], [a2, a3], [b1, b2], [b2, b3]]
  - id: h4-119
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Only spot_b: move forward 9 m in 3 m increments. spot_a stays where it is."
    expect:
      tasks:
        - {key: b1, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
        - {key: b2, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
        - {key: b3, requires: [navigate], at: [9, -1.5], robots: [spot_b]}
      exclusive: false
      order: [[b1, b2], [b2, b3]]
  - id: h4-120
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog 7.5 m in 2.5 m segments, spot_b first."
    expect:
      tasks:
        - {key: a1, requires: [navigate], at: [2.5, 1.5], robots: [spot_a]}
        - {key: a2, requires: [navigate], at: [5, 1.5], robots: [spot_a]}
        - {key: a3, requires: [navigate], at: [7.5, 1.5], robots: [spot_a]}
        - {key: b1, requires: [navigate], at: [2.5, -1.5], robots: [spot_b]}
        - {key: b2, requires: [navigate], at: [5, -1.5], robots: [spot_b]}
        - {key: b3, requires: [navigate], at: [7.5, -1.5], robots: [spot_b]}
      exclusive: false
      order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]
  - id: h4-121
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Have the pair bound forward alternately, 3 m per bound, until they reach the 6 m mark."
    expect: [*lf_6_3_a, *lf_6_3_b]
  - id: h4-122
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "spot_a goes first; then the two of them take turns, 3 m a turn, until each has done 12 m."
    expect: *lf_12_3_a
  - id: h4-123
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "spot_b, you've got the first bound. After that you and spot_a alternate 3 m bounds until you both reach the end of the lane."
    expect: *lf_12_3_b
  - id: h4-124
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog 8 m in two segments per robot."
    expect: [*lf_8_4_a, *lf_8_4_b]
  - id: h4-125
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Step the robots down the lane alternately, 4 m a step, to the 8 m line, spot_a first."
    expect: *lf_8_4_a
  - id: h4-126
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Both robots go down their lanes independently of each other, in 4 m segments over the full 12 m lane; they don't need to wait for one another."
    expect:
      tasks:
        - {key: a1, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
        - {key: a2, requires: [navigate], at: [8, 1.5], robots: [spot_a]}
        - {key: a3, requires: [navigate], location: a_4, robots: [spot_a]}
        - {key: b1, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
        - {key: b2, requires: [navigate], at: [8, -1.5], robots: [spot_b]}
        - {key: b3, requires: [navigate], location: b_4, robots: [spot_b]}
      exclusive: false
      order: [[a1, a2], [a2, a3], [b1, b2], [b2, b3]]
  - id: h4-127
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Go 2 m at a time, taking turns, for a total of 10 m. Left-lane Spot starts."
    expect:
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
  - id: h4-128
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog to the far end of the lane (12 m), one robot moving at a time, 6 m legs."
    expect: [*lf_12_6_a, *lf_12_6_b]
  - id: h4-129
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Alternating bounds of 1 m, 4 m total, spot_b first."
    expect:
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
      order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4]]
  - id: h4-130
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "The robots should take turns advancing down the lane in 3 m moves; stop at 9 m."
    expect: [*lf_9_3_a, *lf_9_3_b]
  - id: h4-131
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog forward 6 m in 1.5 m hops with spot_a moving first."
    expect: *lf_6_1p5_a
  - id: h4-132
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance to the end of the lane in 4 m segments, alternating."
    expect: [*lf_12_4_a, *lf_12_4_b]
  - id: h4-133
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Have the IR Spot check both POIs first; once it's done with both, the RGB Spot should do them too. One robot per POI at any time."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: true
      order: [[t1, v1], [t1, v2], [t2, v1], [t2, v2]]
  - id: h4-134
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Infrared imaging of every POI first, and after that a VLM pass over the same points; in each pass, poi_2 comes before poi_1."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[t2, t1], [t1, v2], [v2, v1]]
  - id: h4-135
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Spot-RGB: photograph both POIs. Spot-IR: thermal of the first POI only, and not while the RGB robot is there."
    expect:
      tasks:
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: v2, requires: [visual_qa], location: poi_2}
        - {key: t1, requires: [thermal_qa], location: poi_1}
      exclusive: true
      order: []
  - id: h4-136
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Each point needs both the heat camera and the regular camera; do the heat camera first at every point, and never have two robots at one point."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: true
      order: [[t1, v1], [t2, v2]]
  - id: h4-137
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "poi_1 = cone on the heat pad, poi_2 = ice bucket. Thermal on both; visual on the ice bucket only, after its thermal is done."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[t2, v2]]
  - id: h4-138
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "I'd like both robots to characterise both POIs with their own sensors, with the IR one starting only after the RGB one has finished everything, and one robot per POI at a time."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: true
      order: [[v1, t1], [v1, t2], [v2, t1], [v2, t2]]
  - id: h4-139
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Thermal at the nearer POI, visual at the farther one, visual only after thermal."
    expect: *xm_t1v2_f_o_t1v2
  - id: h4-140
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "All four inspections (IR+RGB at poi_1 and poi_2); POIs are single-occupancy; poi_2's visual must wait for poi_1's thermal."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: true
      order: [[t1, v2]]
  - id: h4-141
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Use the vision model on every POI, and the thermal camera on poi_1; the thermal job goes last, after both visual jobs."
    expect:
      tasks:
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: v2, requires: [visual_qa], location: poi_2}
        - {key: t1, requires: [thermal_qa], location: poi_1}
      exclusive: false
      order: [[v1, t1], [v2, t1]]
  - id: h4-142
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Can you have spot_ir look at POI 2 and then POI 1, and spot_rgb look at them in the opposite order, with no two robots at the same POI simultaneously?"
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: true
      order: [[t2, t1], [v1, v2]]
  - id: h4-143
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Thermally and visually characterize both points, with all of poi_1 done before anything starts at poi_2; sharing a POI is fine."
    expect: *xm_all_f_o_t1t2_t1v2_v1t2_v1v2
  - id: h4-144
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Inspect the point at (20, -6) with both cameras, thermal first, one robot there at a time."
    expect:
      tasks:
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: true
      order: [[t2, v2]]
  - id: h4-145
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Every POI: IR scan. POI 1 also: RGB, but only after every IR scan is in."
    expect: *xm_t1t2v1_f_o_t1v1_t2v1
  - id: h4-146
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Characterise both POIs thermally and visually. For each POI, the visual goes after that POI's thermal; apart from that, no ordering and no occupancy limits."
    expect: *xm_all_f_o_t1v1_t2v2
  - id: h4-147
    category: combined
    team: examples/teams/leapfrog.yaml
    text: "The right-lane Spot leads. Leapfrog down half the lane in 2 m bounds."
    expect:
      tasks:
        - {key: a1, requires: [navigate], at: [2, 1.5], robots: [spot_a]}
        - {key: a2, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
        - {key: a3, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
        - {key: b1, requires: [navigate], at: [2, -1.5], robots: [spot_b]}
        - {key: b2, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
        - {key: b3, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
      exclusive: false
      order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]
  - id: h4-148
    category: combined
    team: examples/teams/leapfrog.yaml
    text: "Advance both robots the full lane by thirds, taking turns, left-lane robot first."
    expect: *lf_12_4_a
  - id: h4-149
    category: combined
    team: examples/teams/leapfrog.yaml
    text: "Bounding movement up to the a_4/b_4 line, 6 m per bound, alternating; spot_b moves first."
    expect: *lf_12_6_b
  - id: h4-150
    category: combined
    team: examples/teams/leapfrog.yaml
    text: "Take turns advancing 3 m at a time until both robots are at the end of the lane; whichever robot you like can move first."
    expect: [*lf_12_3_a, *lf_12_3_b]
