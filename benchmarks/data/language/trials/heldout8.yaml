# Held-out set 8 of phrasings of the paper's two hardware trials (format fleet-phrasings/1):
# the cross-modal inspection of two points of interest by Spot-IR and Spot-RGB, and the leapfrog
# advance of two Spots in parallel lanes. Each item gives the task graph its instruction means.
#
# items: a list; each item has
#   id        unique string (h8-001 .. h8-150)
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
# SEALED. Written by hand without reading the parser, its tests, its documentation, the git
# history or any other corpus or phrasing file (only the author brief, the format header in
# FORMAT.txt, the paper, the two team files and a format checker that never runs the parser were
# read), and never run through the parser; to be measured once on finished code. Do not show
# these phrasings to anyone, and do not tune anything on them.
# Measured once, sealed, at bff604c: 66 correct, 54 refused, 27 misread and reported, 3 silent misreads.
# Every item was kept only if a careful human reader would agree on its single graph (or, for
# leapfrog without a named first robot, the pair of graphs). This set leans towards scientists,
# lab managers and new users (polite emails, reasons given for constraints, checklists and
# numbered procedures, questions, hedged requests, constraints restated in other words), with
# operators' chat, tickets, non-native English and typos mixed in.
#
# shapes: task graphs shared by several items (YAML anchors).
# Cross-modal: t1/v1 thermal/visual at poi_1, t2/v2 at poi_2; "nearer"/"farther" POI is measured
# from home, where both robots start (poi_1 is 12.6 m away, poi_2 20.9 m); in the paper POI 1 has
# the heat pad under a traffic cone and POI 2 the bucket of ice. Shape names: full (all four
# tasks), p1/p2 (both sensors at one POI), therm/vis (one sensor at both POIs), tv/vt (thermal
# before visual at each POI, or the reverse), p1first/p2first (one POI wholly before the other),
# tall/vall (every thermal task before every visual one, or the reverse), p1tv/p1vt/p2tv (one POI,
# one order), therm12 (thermal at poi_1, then at poi_2); suffix _x exclusive, _s sharing allowed /
# no limit stated. Graphs used by one item only are written out in the item.
# Leapfrog: spot_a advances in the left lane (y = 1.5), spot_b in the right lane (y = -1.5), both
# from x = 0; aK/bK is a robot's K-th segment, ending at x = K * segment length (the 12 m points
# are the team locations a_4 and b_4); the lane is 12 m long, so "the end of the lane" is x = 12
# and "half the lane" / "the middle of the lane" is x = 6. Alternating: a robot's segment starts
# only after the other robot's previous segment finished, which chains all segments (a1 < b1 <
# a2 < ... when spot_a starts). Shape names: lf_<lane length>_<segment length>_<first robot>
# ("free": no alternation; each robot's own segments in sequence, no order between the robots);
# a decimal point in a length is written "p" (lf_6_1p5_b: 6 m in 1.5 m segments, spot_b first).
format: fleet-phrasings/1
shapes:
  # cross-modal task entries
  task_t1: &T1 {key: t1, requires: [thermal_qa], location: poi_1}
  task_v1: &V1 {key: v1, requires: [visual_qa], location: poi_1}
  task_t2: &T2 {key: t2, requires: [thermal_qa], location: poi_2}
  task_v2: &V2 {key: v2, requires: [visual_qa], location: poi_2}
  full_s: &full_s
    tasks: [*T1, *V1, *T2, *V2]
    exclusive: false
    order: []
  full_x: &full_x
    tasks: [*T1, *V1, *T2, *V2]
    exclusive: true
    order: []
  tv_s: &tv_s
    tasks: [*T1, *V1, *T2, *V2]
    exclusive: false
    order: [[t1, v1], [t2, v2]]
  tv_x: &tv_x
    tasks: [*T1, *V1, *T2, *V2]
    exclusive: true
    order: [[t1, v1], [t2, v2]]
  vt_s: &vt_s
    tasks: [*T1, *V1, *T2, *V2]
    exclusive: false
    order: [[v1, t1], [v2, t2]]
  vt_x: &vt_x
    tasks: [*T1, *V1, *T2, *V2]
    exclusive: true
    order: [[v1, t1], [v2, t2]]
  p1first_s: &p1first_s
    tasks: [*T1, *V1, *T2, *V2]
    exclusive: false
    order: [[t1, t2], [t1, v2], [v1, t2], [v1, v2]]
  p1first_x: &p1first_x
    tasks: [*T1, *V1, *T2, *V2]
    exclusive: true
    order: [[t1, t2], [t1, v2], [v1, t2], [v1, v2]]
  p2first_s: &p2first_s
    tasks: [*T1, *V1, *T2, *V2]
    exclusive: false
    order: [[t2, t1], [t2, v1], [v2, t1], [v2, v1]]
  p2first_x: &p2first_x
    tasks: [*T1, *V1, *T2, *V2]
    exclusive: true
    order: [[t2, t1], [t2, v1], [v2, t1], [v2, v1]]
  tall_s: &tall_s
    tasks: [*T1, *V1, *T2, *V2]
    exclusive: false
    order: [[t1, v1], [t1, v2], [t2, v1], [t2, v2]]
  tall_x: &tall_x
    tasks: [*T1, *V1, *T2, *V2]
    exclusive: true
    order: [[t1, v1], [t1, v2], [t2, v1], [t2, v2]]
  vall_s: &vall_s
    tasks: [*T1, *V1, *T2, *V2]
    exclusive: false
    order: [[v1, t1], [v1, t2], [v2, t1], [v2, t2]]
  vall_x: &vall_x
    tasks: [*T1, *V1, *T2, *V2]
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
  p1tv_s: &p1tv_s
    tasks: [*T1, *V1]
    exclusive: false
    order: [[t1, v1]]
  p1tv_x: &p1tv_x
    tasks: [*T1, *V1]
    exclusive: true
    order: [[t1, v1]]
  p1vt_s: &p1vt_s
    tasks: [*T1, *V1]
    exclusive: false
    order: [[v1, t1]]
  p1vt_x: &p1vt_x
    tasks: [*T1, *V1]
    exclusive: true
    order: [[v1, t1]]
  p2tv_s: &p2tv_s
    tasks: [*T2, *V2]
    exclusive: false
    order: [[t2, v2]]
  p2tv_x: &p2tv_x
    tasks: [*T2, *V2]
    exclusive: true
    order: [[t2, v2]]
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
  vis_x: &vis_x
    tasks: [*V1, *V2]
    exclusive: true
    order: []
  therm12_s: &therm12_s
    tasks: [*T1, *T2]
    exclusive: false
    order: [[t1, t2]]
  therm12_x: &therm12_x
    tasks: [*T1, *T2]
    exclusive: true
    order: [[t1, t2]]
  # leapfrog
  lf_12_3_a: &lf_12_3_a
    tasks:
      - {key: a1, requires: [], at: [3, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], at: [6, 1.5], robots: [spot_a]}
      - {key: a3, requires: [], at: [9, 1.5], robots: [spot_a]}
      - {key: a4, requires: [], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [], at: [3, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], at: [6, -1.5], robots: [spot_b]}
      - {key: b3, requires: [], at: [9, -1.5], robots: [spot_b]}
      - {key: b4, requires: [], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4]]
  lf_12_3_b: &lf_12_3_b
    tasks:
      - {key: a1, requires: [], at: [3, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], at: [6, 1.5], robots: [spot_a]}
      - {key: a3, requires: [], at: [9, 1.5], robots: [spot_a]}
      - {key: a4, requires: [], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [], at: [3, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], at: [6, -1.5], robots: [spot_b]}
      - {key: b3, requires: [], at: [9, -1.5], robots: [spot_b]}
      - {key: b4, requires: [], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4]]
  lf_12_3_free: &lf_12_3_free
    tasks:
      - {key: a1, requires: [], at: [3, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], at: [6, 1.5], robots: [spot_a]}
      - {key: a3, requires: [], at: [9, 1.5], robots: [spot_a]}
      - {key: a4, requires: [], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [], at: [3, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], at: [6, -1.5], robots: [spot_b]}
      - {key: b3, requires: [], at: [9, -1.5], robots: [spot_b]}
      - {key: b4, requires: [], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[a1, a2], [a2, a3], [a3, a4], [b1, b2], [b2, b3], [b3, b4]]
  lf_12_4_a: &lf_12_4_a
    tasks:
      - {key: a1, requires: [], at: [4, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], at: [8, 1.5], robots: [spot_a]}
      - {key: a3, requires: [], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [], at: [4, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], at: [8, -1.5], robots: [spot_b]}
      - {key: b3, requires: [], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3]]
  lf_12_4_b: &lf_12_4_b
    tasks:
      - {key: a1, requires: [], at: [4, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], at: [8, 1.5], robots: [spot_a]}
      - {key: a3, requires: [], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [], at: [4, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], at: [8, -1.5], robots: [spot_b]}
      - {key: b3, requires: [], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]
  lf_12_4_free: &lf_12_4_free
    tasks:
      - {key: a1, requires: [], at: [4, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], at: [8, 1.5], robots: [spot_a]}
      - {key: a3, requires: [], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [], at: [4, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], at: [8, -1.5], robots: [spot_b]}
      - {key: b3, requires: [], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[a1, a2], [a2, a3], [b1, b2], [b2, b3]]
  lf_12_6_a: &lf_12_6_a
    tasks:
      - {key: a1, requires: [], at: [6, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [], at: [6, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2]]
  lf_12_6_b: &lf_12_6_b
    tasks:
      - {key: a1, requires: [], at: [6, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [], at: [6, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]
  lf_12_2_a: &lf_12_2_a
    tasks:
      - {key: a1, requires: [], at: [2, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], at: [4, 1.5], robots: [spot_a]}
      - {key: a3, requires: [], at: [6, 1.5], robots: [spot_a]}
      - {key: a4, requires: [], at: [8, 1.5], robots: [spot_a]}
      - {key: a5, requires: [], at: [10, 1.5], robots: [spot_a]}
      - {key: a6, requires: [], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [], at: [2, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], at: [4, -1.5], robots: [spot_b]}
      - {key: b3, requires: [], at: [6, -1.5], robots: [spot_b]}
      - {key: b4, requires: [], at: [8, -1.5], robots: [spot_b]}
      - {key: b5, requires: [], at: [10, -1.5], robots: [spot_b]}
      - {key: b6, requires: [], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4], [b4, a5], [a5, b5], [b5, a6], [a6, b6]]
  lf_12_2_b: &lf_12_2_b
    tasks:
      - {key: a1, requires: [], at: [2, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], at: [4, 1.5], robots: [spot_a]}
      - {key: a3, requires: [], at: [6, 1.5], robots: [spot_a]}
      - {key: a4, requires: [], at: [8, 1.5], robots: [spot_a]}
      - {key: a5, requires: [], at: [10, 1.5], robots: [spot_a]}
      - {key: a6, requires: [], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [], at: [2, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], at: [4, -1.5], robots: [spot_b]}
      - {key: b3, requires: [], at: [6, -1.5], robots: [spot_b]}
      - {key: b4, requires: [], at: [8, -1.5], robots: [spot_b]}
      - {key: b5, requires: [], at: [10, -1.5], robots: [spot_b]}
      - {key: b6, requires: [], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4], [a4, b5], [b5, a5], [a5, b6], [b6, a6]]
  lf_12_12_a: &lf_12_12_a
    tasks:
      - {key: a1, requires: [], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[a1, b1]]
  lf_6_2_a: &lf_6_2_a
    tasks:
      - {key: a1, requires: [], at: [2, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], at: [4, 1.5], robots: [spot_a]}
      - {key: a3, requires: [], at: [6, 1.5], robots: [spot_a]}
      - {key: b1, requires: [], at: [2, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], at: [4, -1.5], robots: [spot_b]}
      - {key: b3, requires: [], at: [6, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3]]
  lf_6_2_free: &lf_6_2_free
    tasks:
      - {key: a1, requires: [], at: [2, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], at: [4, 1.5], robots: [spot_a]}
      - {key: a3, requires: [], at: [6, 1.5], robots: [spot_a]}
      - {key: b1, requires: [], at: [2, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], at: [4, -1.5], robots: [spot_b]}
      - {key: b3, requires: [], at: [6, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, a2], [a2, a3], [b1, b2], [b2, b3]]
  lf_6_3_free: &lf_6_3_free
    tasks:
      - {key: a1, requires: [], at: [3, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], at: [6, 1.5], robots: [spot_a]}
      - {key: b1, requires: [], at: [3, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], at: [6, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, a2], [b1, b2]]
  lf_6_1p5_b: &lf_6_1p5_b
    tasks:
      - {key: a1, requires: [], at: [1.5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], at: [3, 1.5], robots: [spot_a]}
      - {key: a3, requires: [], at: [4.5, 1.5], robots: [spot_a]}
      - {key: a4, requires: [], at: [6, 1.5], robots: [spot_a]}
      - {key: b1, requires: [], at: [1.5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], at: [3, -1.5], robots: [spot_b]}
      - {key: b3, requires: [], at: [4.5, -1.5], robots: [spot_b]}
      - {key: b4, requires: [], at: [6, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4]]
  lf_8_2_a: &lf_8_2_a
    tasks:
      - {key: a1, requires: [], at: [2, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], at: [4, 1.5], robots: [spot_a]}
      - {key: a3, requires: [], at: [6, 1.5], robots: [spot_a]}
      - {key: a4, requires: [], at: [8, 1.5], robots: [spot_a]}
      - {key: b1, requires: [], at: [2, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], at: [4, -1.5], robots: [spot_b]}
      - {key: b3, requires: [], at: [6, -1.5], robots: [spot_b]}
      - {key: b4, requires: [], at: [8, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4]]
  lf_8_2_b: &lf_8_2_b
    tasks:
      - {key: a1, requires: [], at: [2, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], at: [4, 1.5], robots: [spot_a]}
      - {key: a3, requires: [], at: [6, 1.5], robots: [spot_a]}
      - {key: a4, requires: [], at: [8, 1.5], robots: [spot_a]}
      - {key: b1, requires: [], at: [2, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], at: [4, -1.5], robots: [spot_b]}
      - {key: b3, requires: [], at: [6, -1.5], robots: [spot_b]}
      - {key: b4, requires: [], at: [8, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4]]
  lf_8_4_a: &lf_8_4_a
    tasks:
      - {key: a1, requires: [], at: [4, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], at: [8, 1.5], robots: [spot_a]}
      - {key: b1, requires: [], at: [4, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], at: [8, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2]]
  lf_8_4_free: &lf_8_4_free
    tasks:
      - {key: a1, requires: [], at: [4, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], at: [8, 1.5], robots: [spot_a]}
      - {key: b1, requires: [], at: [4, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], at: [8, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, a2], [b1, b2]]
  lf_9_3_a: &lf_9_3_a
    tasks:
      - {key: a1, requires: [], at: [3, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], at: [6, 1.5], robots: [spot_a]}
      - {key: a3, requires: [], at: [9, 1.5], robots: [spot_a]}
      - {key: b1, requires: [], at: [3, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], at: [6, -1.5], robots: [spot_b]}
      - {key: b3, requires: [], at: [9, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3]]
  lf_9_3_b: &lf_9_3_b
    tasks:
      - {key: a1, requires: [], at: [3, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], at: [6, 1.5], robots: [spot_a]}
      - {key: a3, requires: [], at: [9, 1.5], robots: [spot_a]}
      - {key: b1, requires: [], at: [3, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], at: [6, -1.5], robots: [spot_b]}
      - {key: b3, requires: [], at: [9, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]
  lf_10_5_a: &lf_10_5_a
    tasks:
      - {key: a1, requires: [], at: [5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], at: [10, 1.5], robots: [spot_a]}
      - {key: b1, requires: [], at: [5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], at: [10, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2]]
  lf_10_5_b: &lf_10_5_b
    tasks:
      - {key: a1, requires: [], at: [5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], at: [10, 1.5], robots: [spot_a]}
      - {key: b1, requires: [], at: [5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], at: [10, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]
  lf_10_2p5_a: &lf_10_2p5_a
    tasks:
      - {key: a1, requires: [], at: [2.5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], at: [5, 1.5], robots: [spot_a]}
      - {key: a3, requires: [], at: [7.5, 1.5], robots: [spot_a]}
      - {key: a4, requires: [], at: [10, 1.5], robots: [spot_a]}
      - {key: b1, requires: [], at: [2.5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], at: [5, -1.5], robots: [spot_b]}
      - {key: b3, requires: [], at: [7.5, -1.5], robots: [spot_b]}
      - {key: b4, requires: [], at: [10, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4]]
  lf_4_2_a: &lf_4_2_a
    tasks:
      - {key: a1, requires: [], at: [2, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], at: [4, 1.5], robots: [spot_a]}
      - {key: b1, requires: [], at: [2, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], at: [4, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2]]
  lf_4_2_b: &lf_4_2_b
    tasks:
      - {key: a1, requires: [], at: [2, 1.5], robots: [spot_a]}
      - {key: a2, requires: [], at: [4, 1.5], robots: [spot_a]}
      - {key: b1, requires: [], at: [2, -1.5], robots: [spot_b]}
      - {key: b2, requires: [], at: [4, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]
items:
  # ---------------------------------------------------------------- nominalisation
  - id: h8-001
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      Dear robotics team,

      For tomorrow's session we will need a thermal characterization and a visual characterization of both points of interest. We also ask for single occupancy at each POI, i.e. no more than one robot at a POI at any one time, since the two Spots came uncomfortably close to each other last week.

      Many thanks,
      Dr. Okafor
    expect: *full_x
  - id: h8-002
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      Request type: IR + RGB characterisation
      Scope: POI 1 and POI 2
      Co-location of robots: permitted
    expect: *full_s
  - id: h8-003
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      Thermal imaging of poi_2, followed by visual inspection of poi_2. Nothing at poi_1 this time.
    expect: *p2tv_s
  - id: h8-004
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      What I need today is a visual assessment of poi_1 and nothing else, thanks.
    expect:
      tasks: [*V1]
      exclusive: false
      order: []
  - id: h8-005
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      Completion of thermal surveys at both POIs is today's priority. Visual work is not required for this run.
    expect: *therm_s
  - id: h8-006
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      Objective: heat-signature measurement and visual documentation at POI 1 and at POI 2, with the measurement preceding the documentation at each of the two points.
    expect: *tv_s
  - id: h8-007
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      Hi, I'm new to this system so sorry if this isn't the right format. I'd like an analysis of both POIs, both the thermal kind and the visual kind. Is it ok to just ask for it like this?
    expect: *full_s
  - id: h8-008
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      For the calibration study we require visual characterisation of POI 1 and POI 2, as well as thermal characterisation of the same two points. Because the IR readings are sensitive to the body heat of a robot standing close by, we also require exclusive access at each point: no two robots at one POI at the same time.
    expect: *full_x
  - id: h8-009
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      - thermal reading @ poi_1
      - visual reading @ poi_1
      - thermal reading @ poi_2
      - visual reading @ poi_2
      - occupancy: max. one robot per POI
    expect: *full_x
  - id: h8-010
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      The completion of the visual inspection at poi_1 is a precondition for the start of the thermal inspection at poi_1. No other tasks are part of this mission.
    expect: *p1vt_s
  - id: h8-011
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      Need the thermal and the visual characterization for point of interest 2 only, the point 1 is not needed in this time.
    expect: *p2_s
  - id: h8-012
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      Thermal characterisation of both POIs, followed by visual characterisation of both.
    expect: *tall_s
  - id: h8-013
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      Deliverables for this run: (a) a thermal profile of POI 1; (b) an RGB description of POI 2. Sharing of locations between the robots is acceptable.
    expect:
      tasks: [*T1, *V2]
      exclusive: false
      order: []
  - id: h8-014
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      Characterization of both POIs, visual as well as thermal, under a one-robot-per-POI-at-a-time rule.
    expect: *full_x
  - id: h8-015
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      An inspection of POI 1 in both modalities, and then the same inspection of POI 2.
    expect: *p1first_s
  - id: h8-016
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      I think what we'd want, if it's not too much trouble, is a thermal check and a visual check at each of the two POIs, in no particular order. The robots being at the same POI together would be fine.
    expect: *full_s
  - id: h8-017
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      Tasks: thermal analysis at poi_1 and poi_2; visual analysis at poi_1 and poi_2.
      Requirement: completion of the thermal analysis at poi_2 before the start of the visual analysis at poi_1.
    expect:
      tasks: [*T1, *V1, *T2, *V2]
      exclusive: false
      order: [[t2, v1]]
  # ---------------------------------------------------------------- instrument
  - id: h8-018
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      Use Spot-IR to take thermal readings at both POIs and Spot-RGB to take visual readings at both POIs.
    expect: *full_s
  - id: h8-019
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      Send the infrared Spot to poi_1 and poi_2 for thermal QA. The RGB robot stays at home today.
    expect: *therm_s
  - id: h8-020
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      Could you please have the RGB/VLM Spot look at both points of interest with its camera, and the IR Spot do the same with its thermal camera? Please make sure they never stand at the same POI together, as the space around each cone is quite tight.
    expect: *full_x
  - id: h8-021
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      With the thermal camera, check POI 1. With the colour camera, check POI 1 as well. That's all.
    expect: *p1_s
  - id: h8-022
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      point the IR sensor at POI 2 and the VLM at POI 1
    expect:
      tasks: [*V1, *T2]
      exclusive: false
      order: []
  - id: h8-023
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      Spot-RGB: visual QA at poi_1, poi_2.
      Spot-IR: thermal QA at poi_1, poi_2.
      One dog per POI at any moment.
    expect: *full_x
  - id: h8-024
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      Could the robots use their IR and RGB cameras on both POIs, with the IR camera going first at each one?
    expect: *tv_s
  - id: h8-025
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      Only the visual robot is needed: have it describe both POIs. Spot-IR can sit this one out.
    expect: *vis_s
  - id: h8-026
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      Have the VLM answer a visual question about each point of interest, and have the thermal camera measure the temperature at each point of interest.
    expect: *full_s
  - id: h8-027
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      We will be using both sensors: the infrared camera on Spot-IR and the RGB camera with the vision-language model on Spot-RGB. Each sensor needs to see both POIs. The reason for the next point is that the IR camera picks up reflections from the other robot's body, so Spot-IR and Spot-RGB must not be at the same POI at the same time.
    expect: *full_x
  - id: h8-028
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      ir -> poi1, poi2. rgb -> poi1.
    expect:
      tasks: [*T1, *V1, *T2]
      exclusive: false
      order: []
  - id: h8-029
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      Spot-IR: thermal scan at the POI 2 only. spot_rgb: visual scan at the POI 2 only.
    expect: *p2_s
  - id: h8-030
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      let the thermal dog do poi_1 and then poi_2, the other dog isnt needed
    expect: *therm12_s
  - id: h8-031
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      Both robots cover both POIs with their own sensors. At POI 1 the IR camera should look before the RGB camera does; at POI 2 there is no such requirement.
    expect:
      tasks: [*T1, *V1, *T2, *V2]
      exclusive: false
      order: [[t1, v1]]
  - id: h8-032
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      Use spot_rgb for the visual question answering at both points and spot_ir for the thermal part at both points, and please keep it to one robot per point at a time.
    expect: *full_x
  - id: h8-033
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      I have two robots, one with a thermal camera and one with a normal camera. By the end I want both cameras to have looked at POI 2. The robots can be near each other, that's no problem.
    expect: *p2_s
  - id: h8-034
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      Visual QA via spot_rgb at poi_2; thermal QA via spot_ir at poi_1. The RGB one should only start after the IR one is done.
    expect:
      tasks: [*T1, *V2]
      exclusive: false
      order: [[t1, v2]]
  # ---------------------------------------------------------------- quantifier
  - id: h8-035
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      Inspect every POI with every sensor.
    expect: *full_s
  - id: h8-036
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      both POIs, both modalites. go
    expect: *full_s
  - id: h8-037
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      Please get thermal data for each of the two POIs, and visual data for just one of them, the first one.
    expect:
      tasks: [*T1, *V1, *T2]
      exclusive: false
      order: []
  - id: h8-038
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      All four measurements (thermal and visual at POI 1 and POI 2), with no more than a single robot at any given POI.
    expect: *full_x
  - id: h8-039
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      Each POI needs to be looked at twice: once thermally and once visually.
    expect: *full_s
  - id: h8-040
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      Neither POI may have more than one robot at it at any time. Thermal and visual inspections at each.
    expect: *full_x
  - id: h8-041
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      Take a thermal image at both points; a visual image is needed at neither.
    expect: *therm_s
  - id: h8-042
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      For each point of interest, the thermal check has to come before the visual check.
    expect: *tv_s
  - id: h8-043
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      Hi all, just a quick one: could the robots do the full set of inspections, i.e. both kinds at both places? Nothing special about the order. Thanks!
    expect: *full_s
  - id: h8-044
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      Visual at all POIs, thermal at none.
    expect: *vis_s
  - id: h8-045
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      Inspections needed: thermal and visual at both POIs. Every inspection at POI 1 must finish before any inspection at POI 2 begins.
    expect: *p1first_s
  - id: h8-046
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      2 POIs x 2 sensors = 4 tasks. Run all of them, at most one robot per POI at once.
    expect: *full_x
  - id: h8-047
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      Each robot should visit each POI once and do whatever kind of inspection it is capable of there.
    expect: *full_s
  - id: h8-048
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      Only POI 1, but with both sensors; at most one robot there at a time.
    expect: *p1_x
  - id: h8-049
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      All the thermal readings first, then all the visual readings. Both POIs.
    expect: *tall_s
  - id: h8-050
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      I'd like a couple of thermal readings, one at each POI, and a single visual reading at the second POI, if that works for everyone.
    expect:
      tasks: [*T1, *T2, *V2]
      exclusive: false
      order: []
  - id: h8-051
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      No POI should ever host both robots at once. Each of the two POIs needs full coverage, thermal as well as visual.
    expect: *full_x
  # ---------------------------------------------------------------- constraint
  - id: h8-052
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      Dear colleagues,

      Please schedule thermal and visual QA at both POIs. One request: only one robot per POI at a time. The reason is that the POIs are small taped-off squares, and two Spots inside the same square would risk bumping into each other.

      Best regards,
      Henrik
    expect: *full_x
  - id: h8-053
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      Visually and thermally characterize both POIs. The robots are allowed to share a POI.
    expect: *full_s
  - id: h8-054
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      Thermal and visual at both points of interest. It's OK if both dogs are at the same POI simultaneously.
    expect: *full_s
  - id: h8-055
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      thermal+visual, poi1+poi2, no sharing of POIs
    expect: *full_x
  - id: h8-056
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      Please inspect POI 1 and POI 2 with both robots. Rule: a POI may be occupied by one robot at most. Put differently, if one robot is already at a POI, the other has to wait until it has left before going there.
    expect: *full_x
  - id: h8-057
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      Survey both POIs thermally and visually. There is no restriction on how many robots can be at a POI.
    expect: *full_s
  - id: h8-058
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      Is it possible for the two Spots to characterise both POIs, visually and thermally, while never occupying the same POI at the same time?
    expect: *full_x
  - id: h8-059
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      Both POIs, both modalities. Exclusive access at each POI.
    expect: *full_x
  - id: h8-060
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      A note for the new students on why we have this constraint: last time the RGB robot's shadow fell on the heat pad while the IR robot was reading it, which spoiled the data. So this time only one robot may be present at a POI at any given moment. The tasks are a thermal and a visual inspection of POI 1 and of POI 2.
    expect: *full_x
  - id: h8-061
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      Thermal at POI 1 and POI 2 only. No need to keep the robots apart, since only one of them is involved anyway.
    expect: *therm_s
  - id: h8-062
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      visual + thermal at poi_2. they can overlap there, no problem
    expect: *p2_s
  - id: h8-063
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      Characterize POI 1 both ways (IR and RGB). Never more than one robot in the POI 1 area at once.
    expect: *p1_x
  - id: h8-064
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      I would prefer the robots not to be at the same point of interest simultaneously, and please treat that as a firm rule rather than a preference. Do the thermal and visual checks at both points.
    expect: *full_x
  - id: h8-065
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      Inspect both POIs with IR and RGB. The robots can work in parallel, including at the same POI.
    expect: *full_s
  - id: h8-066
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      Please the two robots make thermal and visual inspection in both POI. Is forbidden that two robots are in same POI in same time.
    expect: *full_x
  - id: h8-067
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      Do thermal and visual checks at POI 1 and 2. A mutual-exclusion rule applies per POI (capacity of one robot).
    expect: *full_x
  - id: h8-068
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      Thermal and visual at both POIs. Sharing a POI is permitted. The weather is fine and the floor is dry, so no extra precautions are needed today.
    expect: *full_s
  # ---------------------------------------------------------------- ordering
  - id: h8-069
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      At each POI, thermal first, then visual.
    expect: *tv_s
  - id: h8-070
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Do POI 2 completely before starting on POI 1. Both sensors at both POIs.
    expect: *p2first_s
  - id: h8-071
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Procedure:
      1. Spot-IR takes thermal readings at POI 1 and POI 2.
      2. Once both thermal readings are done, Spot-RGB takes visual readings at POI 1 and POI 2.
    expect: *tall_s
  - id: h8-072
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Visual before thermal at each point of interest. The reason is that the VLM needs to confirm the target is in place before the thermal reading is worth taking. Both POIs, both kinds of reading.
    expect: *vt_s
  - id: h8-073
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Thermal and visual at both POIs, in whatever order you like.
    expect: *full_s
  - id: h8-074
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Cover both POIs with both sensors. The visual inspection of POI 2 must wait until the thermal inspection of POI 1 is complete; apart from that there is no ordering.
    expect:
      tasks: [*T1, *V1, *T2, *V2]
      exclusive: false
      order: [[t1, v2]]
  - id: h8-075
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Could we finish everything at POI 1 before moving on to POI 2? Thermal and visual at both, please.
    expect: *p1first_s
  - id: h8-076
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      All visual tasks should come before all thermal tasks (two POIs, both sensors).
    expect: *vall_s
  - id: h8-077
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Do the thermal at POI 1 and then the visual at POI 1. At POI 2 do it the other way round: visual first, then thermal.
    expect:
      tasks: [*T1, *V1, *T2, *V2]
      exclusive: false
      order: [[t1, v1], [v2, t2]]
  - id: h8-078
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Thermal and visual at both POIs. Spot-RGB should visit POI 2 first and then POI 1; Spot-IR can go in any order.
    expect:
      tasks: [*T1, *V1, *T2, *V2]
      exclusive: false
      order: [[v2, v1]]
  - id: h8-079
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      We only need POI 2 today, thermal and visual. Could the thermal reading there be taken before the visual one? It has to be in that order because the robot with the RGB camera gives off some heat when it stands next to the target.
    expect: *p2tv_s
  - id: h8-080
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      visual checks: poi1 then poi2
      thermal checks: poi1 then poi2
    expect:
      tasks: [*T1, *V1, *T2, *V2]
      exclusive: false
      order: [[v1, v2], [t1, t2]]
  - id: h8-081
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Sequence: POI 1 (thermal, then visual), then POI 2 (thermal, then visual).
    expect:
      tasks: [*T1, *V1, *T2, *V2]
      exclusive: false
      order: [[t1, v1], [v1, t2], [t2, v2]]
  - id: h8-082
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Both POIs with both sensors. The thermal readings at both POIs have to be done before the visual reading at POI 1; the visual reading at POI 2 can happen whenever.
    expect:
      tasks: [*T1, *V1, *T2, *V2]
      exclusive: false
      order: [[t1, v1], [t2, v1]]
  - id: h8-083
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Thermal and visual at both POIs. Each robot should do the farther POI before the nearer one.
    expect:
      tasks: [*T1, *V1, *T2, *V2]
      exclusive: false
      order: [[t2, t1], [v2, v1]]
  - id: h8-084
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Tasks: thermal and visual at poi_1 and poi_2. Please finish the thermal survey at poi_1 before anything at all happens at poi_2.
    expect:
      tasks: [*T1, *V1, *T2, *V2]
      exclusive: false
      order: [[t1, t2], [t1, v2]]
  - id: h8-085
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      There are no ordering constraints between the tasks at all; just thermal and visual at the two POIs, with one robot per POI at a time.
    expect: *full_x
  # ---------------------------------------------------------------- reference
  - id: h8-086
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      Check the nearer POI with both cameras.
    expect: *p1_s
  - id: h8-087
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      Thermal and visual at the point of interest that's farther from home.
    expect: *p2_s
  - id: h8-088
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      Inspect the point at (12, 4) and the point at (20, -6), thermal and visual at each.
    expect: *full_s
  - id: h8-089
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      Send the thermal dog to the first point of interest and the colour-camera dog to the second point of interest.
    expect:
      tasks: [*T1, *V2]
      exclusive: false
      order: []
  - id: h8-090
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      The cone at POI 1 is sitting on a heat pad and there's a bucket of ice at POI 2. Get the IR robot to read both of them and the RGB robot to describe both of them. Only one of the two robots at either location at a time, please.
    expect: *full_x
  - id: h8-091
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      Go to the closer POI with the IR Spot for a thermal reading, then take it on to the other one for a thermal reading as well.
    expect: *therm12_s
  - id: h8-092
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      Look at poi_2 thermally. Then look at it visually too.
    expect: *p2tv_s
  - id: h8-093
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      The POI roughly 21 m from home needs a thermal reading; the one about 12.6 m out needs a visual reading.
    expect:
      tasks: [*V1, *T2]
      exclusive: false
      order: []
  - id: h8-094
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      Hi,

      re: today's run, the second of the two points is the only one we care about. Could the IR Spot and the RGB Spot each check it? It's fine for them to be there together.

      Cheers, Priya
    expect: *p2_s
  - id: h8-095
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      Let's call poi_1 "A" and poi_2 "B". B: thermal and visual. A: thermal only.
    expect:
      tasks: [*T1, *T2, *V2]
      exclusive: false
      order: []
  - id: h8-096
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      Have Spot-IR and Spot-RGB do their respective checks at both points. The former must never be at a POI while the latter is there.
    expect: *full_x
  - id: h8-097
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      the one w/ the heat pad under the cone (poi 1) - thermal only. the other one - visual only
    expect:
      tasks: [*T1, *V2]
      exclusive: false
      order: []
  - id: h8-098
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      Both points, both kinds of check. At the near one the thermal check goes first; at the far one nothing is fixed.
    expect:
      tasks: [*T1, *V1, *T2, *V2]
      exclusive: false
      order: [[t1, v1]]
  - id: h8-099
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      Take the infrared robot to point of interest number two and the VLM robot to point of interest number one, each doing its own kind of inspection.
    expect:
      tasks: [*V1, *T2]
      exclusive: false
      order: []
  - id: h8-100
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      Thermal then visual at the POI closest to home. Don't go to the other one.
    expect: *p1tv_s
  - id: h8-101
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      At both locations (the two POIs, not home) do thermal and visual QA. The robots shouldn't share a location while working.
    expect: *full_x
  - id: h8-102
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      spot_ir -> the far POI
      spot_rgb -> the near POI and the far POI
    expect:
      tasks: [*V1, *T2, *V2]
      exclusive: false
      order: []
  # ---------------------------------------------------------------- combined
  - id: h8-103
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      Dear team,

      For Thursday, please have the thermal Spot and the RGB Spot characterise POI 1 and POI 2. There are two constraints, and here is why:
      (1) At each POI the thermal reading comes first, because the RGB robot's motors warm up the area around the target.
      (2) Only one robot at a POI at a time, because the areas are small.

      Thanks a lot,
      Maria
    expect: *tv_x
  - id: h8-104
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      1. Finish both checks (IR and RGB) at the far POI.
      2. Then do both checks at the near POI.
      3. Robots may share a POI.
    expect: *p2first_s
  - id: h8-105
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      All thermal before all visual, one robot per POI at a time, both POIs.
    expect: *tall_x
  - id: h8-106
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      Could the IR robot check the nearer POI and the RGB robot check the farther one, with the RGB check waiting until the IR one has finished?
    expect:
      tasks: [*T1, *V2]
      exclusive: false
      order: [[t1, v2]]
  - id: h8-107
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      [ ] visual @ POI 2
      [ ] thermal @ POI 2
      [ ] visual @ POI 1
      Order: visual @ POI 2 before thermal @ POI 2.
      No two robots at one POI at once.
    expect:
      tasks: [*V1, *T2, *V2]
      exclusive: true
      order: [[v2, t2]]
  - id: h8-108
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      Perhaps we could do POI 1 entirely first and then POI 2, with thermal before visual at each of them? Sharing a POI is fine.
    expect:
      tasks: [*T1, *V1, *T2, *V2]
      exclusive: false
      order: [[t1, v1], [v1, t2], [t2, v2]]
  - id: h8-109
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      need: IR at poi2, RGB at poi2 and poi1. RGB do poi1 after poi2. one robot per poi
    expect:
      tasks: [*V1, *T2, *V2]
      exclusive: true
      order: [[v2, v1]]
  - id: h8-110
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      Protocol for both POIs: visual before thermal at each POI (the VLM first verifies that the target is present), and exclusive POI access (a robot standing nearby biases the IR reading).
    expect: *vt_x
  - id: h8-111
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      Thermal only, at the nearer POI and then the farther POI. The RGB Spot isn't needed.
    expect: *therm12_s
  - id: h8-112
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      Just POI 2: thermal, then visual, and one robot at a time there.
    expect:
      tasks: [*T2, *V2]
      exclusive: true
      order: [[t2, v2]]
  - id: h8-113
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      Visual characterisation of both POIs must be complete before thermal characterisation of either begins. The POIs are single-occupancy.
    expect: *vall_x
  - id: h8-114
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      TICKET-4411 | Priority: normal | Summary: cross-modal check of the first POI (IR + RGB), IR first. Robots may be co-located.
    expect: *p1tv_s
  - id: h8-115
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      New users, please note the procedure:
      - Spot-IR images POI 1 and POI 2.
      - Spot-RGB images POI 1 and POI 2.
      - Spot-RGB may not begin at a POI until Spot-IR has finished there.
      - Never put both robots at one POI at the same time.
    expect: *tv_x
  - id: h8-116
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      Please do the thermal at the far POI and the visual at the near POI, and the thermal has to be finished first.
    expect:
      tasks: [*V1, *T2]
      exclusive: false
      order: [[t2, v1]]
  - id: h8-117
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      Could the robots work through POI 2 before POI 1, covering each POI with both sensors, and making sure they are never together at a POI?
    expect: *p2first_x
  - id: h8-118
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      Both POIs need IR and RGB. Do all the IR work first. They can share POIs.
    expect: *tall_s
  - id: h8-119
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      Thermal at poi_1 and poi_2 (poi_2 first); visual at poi_1 only, and only after both thermal readings are in. One robot per POI at a time.
    expect:
      tasks: [*T1, *V1, *T2]
      exclusive: true
      order: [[t2, t1], [t1, v1]]
  # ---------------------------------------------------------------- leapfrog
  - id: h8-120
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Leapfrog down the lane in 3 m segments, Spot A first.
    expect: *lf_12_3_a
  - id: h8-121
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Hi, could the two Spots advance 12 m in 3 m bounds, taking turns? We don't mind which one goes first.
    expect: [*lf_12_3_a, *lf_12_3_b]
  - id: h8-122
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      1. Spot B moves 4 m forward in its lane.
      2. Spot A moves 4 m forward in its lane.
      3. Repeat, alternating, until both have reached the end of the lane.
    expect: *lf_12_4_b
  - id: h8-123
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Both robots walk to the end of their lanes in 3 m steps, independently of each other. No turn-taking.
    expect: *lf_12_3_free
  - id: h8-124
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Leapfrog to halfway down the lane, 2 m per hop, left robot first.
    expect: *lf_6_2_a
  - id: h8-125
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      bounding overwatch, 6 m bounds, full lane, spot_b leads
    expect: *lf_12_6_b
  - id: h8-126
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      For the gait study, each Spot should cover 8 m of its lane in 2 m segments. They must alternate, one moving while the other stands still, so that the stationary robot can film the moving one. Either of them may start.
    expect: [*lf_8_2_a, *lf_8_2_b]
  - id: h8-127
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Advance 9 m in 3 m segments, alternating; spot_a goes first.
    expect: *lf_9_3_a
  - id: h8-128
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Two robot go forward 12 meter, each step 4 meter, they change the turn after each step, the right one begin.
    expect: *lf_12_4_b
  - id: h8-129
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Could the robots leapfrog to the end of the lane in 6 m jumps?
    expect: [*lf_12_6_a, *lf_12_6_b]
  - id: h8-130
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Move both Spots 6 m up their lanes in 3 m increments. They can move at the same time; there's no need for either to wait.
    expect: *lf_6_3_free
  - id: h8-131
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Leapfrog 10 m, 5 m per move, starting with the robot in the left lane.
    expect: *lf_10_5_a
  - id: h8-132
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      - distance: whole lane (12 m)
      - segment length: 2 m
      - alternate: yes
      - first mover: spot_b
    expect: *lf_12_2_b
  - id: h8-133
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Take turns moving 3 m at a time until you have both gone 12 m.
    expect: [*lf_12_3_a, *lf_12_3_b]
  - id: h8-134
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      I think it would be best if the robots leapfrogged, 4 m at a time, to the end of the lane. Spot A should go first, since it's the one nearer the door.
    expect: *lf_12_4_a
  - id: h8-135
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Each robot independently advances 8 m in two 4 m legs; they don't need to coordinate.
    expect: *lf_8_4_free
  - id: h8-136
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      spot_a then spot_b, alternating 2.5 m segments, 10 m total
    expect: *lf_10_2p5_a
  - id: h8-137
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Leapfrog half the lane in 1.5 m steps, B first.
    expect: *lf_6_1p5_b
  - id: h8-138
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Reminder of the leapfrog procedure: the robot in the right lane moves one 3 m segment and stops, then the left-lane robot moves one 3 m segment, and so on, until both have covered 9 m. The reason for taking turns is that the stationary robot keeps watch while the other one moves.
    expect: *lf_9_3_b
  - id: h8-139
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Go to the end of the lane in 4 m segments. No alternation neded, the robots can just go.
    expect: *lf_12_4_free
  - id: h8-140
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Let the two Spots leapfrog each other down the 12 m lane, 6 m at a time, starting with spot_a.
    expect: *lf_12_6_a
  - id: h8-141
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Both dogs: the full 12 m in one go each, one after the other, left dog first.
    expect: *lf_12_12_a
  - id: h8-142
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      advance 4 m by 2 m leapfrogs. whichever robot you like can start
    expect: [*lf_4_2_a, *lf_4_2_b]
  - id: h8-143
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Move both robots to the 8 m mark in 2 m segments, alternating, with spot_b first.
    expect: *lf_8_2_b
  - id: h8-144
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Hello! I'm trying out the leapfrog demo for the first time. Could you have the robots go down the lane 3 m at a time, taking turns, with the left one starting? Thank you so much.
    expect: *lf_12_3_a
  - id: h8-145
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Segments of 2 m, 6 m in total, each robot on its own. Neither needs to wait for the other.
    expect: *lf_6_2_free
  - id: h8-146
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Leapfrog 12 m with 2 m segments; either robot may start.
    expect: [*lf_12_2_a, *lf_12_2_b]
  - id: h8-147
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Spot-B should lead off. Alternate 3 m moves all the way to x = 12.
    expect: *lf_12_3_b
  - id: h8-148
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      The robots should advance in parallel to the middle of the lane, 3 m at a time, each at its own pace and without waiting for the other.
    expect: *lf_6_3_free
  - id: h8-149
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Dear all,

      Tomorrow's demo is the leapfrog. Each Spot advances 8 m in 4 m segments. They alternate, so that only one robot is ever moving, because the floor tracking system can follow just one moving robot at a time. Spot A starts. The weather is supposed to be fine, so we will set up outdoors.

      Best, Tom
    expect: *lf_8_4_a
  - id: h8-150
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Alternate 5 m segments until each robot is 10 m down its lane; nobody cares who moves first.
    expect: [*lf_10_5_a, *lf_10_5_b]
