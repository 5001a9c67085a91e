# Held-out set 9 of phrasings of the paper's two hardware trials (format fleet-phrasings/1):
# the cross-modal inspection of two points of interest by Spot-IR and Spot-RGB, and the leapfrog
# advance of two Spots in parallel lanes. Each item gives the task graph its instruction means.
#
# items: a list; each item has
#   id        unique string (h9-001 .. h9-150)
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
# Held-out set 9, sealed: written by hand without reading the parser, its tests, its
# documentation or the other corpus files (only the author brief, the format header of held-out
# set 6, the paper, the two team files and a format checker that never runs the parser were
# read), and never run through the parser; to be measured once on finished code.
# Measured once, sealed, at c2eb6e0: 52 correct, 57 refused, 38 misread and reported, 3 silent misreads.
# Every item was kept only if a careful human reader would agree on its single graph (or, for
# leapfrog without a named first robot, the pair of graphs).
# This set leans toward people who have never used a robot (homeowners, students, journalists,
# safety officers, roboticists from other labs): long run-on messages, requests mixed with
# questions or background, instructions told as a story, constraints given through their reasons
# or consequences, and lists with parentheses and slashes, beside the usual operator styles.
#
# shapes: task graphs shared by several items (YAML anchors).
# Cross-modal: t1/v1 thermal/visual at poi_1, t2/v2 at poi_2 (task anchors tk_t1 .. tk_v2);
# "nearer"/"farther" POI is measured from home, where both robots start (poi_1 is 12.6 m away,
# poi_2 20.9 m); the paper puts a heat pad under a traffic cone at poi_1 ("the hot one") and a
# bucket of ice at poi_2 ("the cold one"). Shape names: full (all four tasks), p1/p2 (both
# sensors at one POI), therm/vis (one sensor at both POIs), tv/vt (thermal before visual at each
# POI, or the reverse), p1first/p2first (one POI wholly before the other), tall/vall (every
# thermal task before every visual one, or the reverse), p1tv/p2tv (both sensors at one POI,
# thermal first); suffix _x exclusive, _s sharing allowed / no limit stated. Graphs used once are
# written inline.
# Leapfrog: spot_a advances in the left lane (y = 1.5), spot_b in the right lane (y = -1.5), both
# from x = 0; aK/bK is a robot's K-th segment, ending at x = K * segment length (the 12 m points
# are the team locations a_4 and b_4); the lane is 12 m long, so "the end of the lane" is x = 12
# and "half the lane" is x = 6. Alternating: a robot's segment starts only after the other
# robot's previous segment finished, which chains all segments (a1 < b1 < a2 < ... when spot_a
# starts). Shape names: lf_<lane length>_<segment length>_<first robot> ("free": no alternation;
# each robot's own segments are still in sequence, with no order between the two robots; "a" or
# "b": alternating, with spot_a or spot_b moving first; a decimal point in a length is written
# "p", as in lf_10_2p5_a, because YAML anchors cannot contain one).

format: fleet-phrasings/1

shapes:
  tasks_xm:
    - &tk_t1 {key: t1, requires: [thermal_qa], location: poi_1}
    - &tk_v1 {key: v1, requires: [visual_qa], location: poi_1}
    - &tk_t2 {key: t2, requires: [thermal_qa], location: poi_2}
    - &tk_v2 {key: v2, requires: [visual_qa], location: poi_2}
  full_x: &full_x
    tasks: [*tk_t1, *tk_v1, *tk_t2, *tk_v2]
    exclusive: true
    order: []
  full_s: &full_s
    tasks: [*tk_t1, *tk_v1, *tk_t2, *tk_v2]
    exclusive: false
    order: []
  tv_x: &tv_x
    tasks: [*tk_t1, *tk_v1, *tk_t2, *tk_v2]
    exclusive: true
    order: [[t1, v1], [t2, v2]]
  tv_s: &tv_s
    tasks: [*tk_t1, *tk_v1, *tk_t2, *tk_v2]
    exclusive: false
    order: [[t1, v1], [t2, v2]]
  vt_x: &vt_x
    tasks: [*tk_t1, *tk_v1, *tk_t2, *tk_v2]
    exclusive: true
    order: [[v1, t1], [v2, t2]]
  vt_s: &vt_s
    tasks: [*tk_t1, *tk_v1, *tk_t2, *tk_v2]
    exclusive: false
    order: [[v1, t1], [v2, t2]]
  p1first_x: &p1first_x
    tasks: [*tk_t1, *tk_v1, *tk_t2, *tk_v2]
    exclusive: true
    order: [[t1, t2], [t1, v2], [v1, t2], [v1, v2]]
  p1first_s: &p1first_s
    tasks: [*tk_t1, *tk_v1, *tk_t2, *tk_v2]
    exclusive: false
    order: [[t1, t2], [t1, v2], [v1, t2], [v1, v2]]
  p2first_x: &p2first_x
    tasks: [*tk_t1, *tk_v1, *tk_t2, *tk_v2]
    exclusive: true
    order: [[t2, t1], [t2, v1], [v2, t1], [v2, v1]]
  p2first_s: &p2first_s
    tasks: [*tk_t1, *tk_v1, *tk_t2, *tk_v2]
    exclusive: false
    order: [[t2, t1], [t2, v1], [v2, t1], [v2, v1]]
  tall_x: &tall_x
    tasks: [*tk_t1, *tk_v1, *tk_t2, *tk_v2]
    exclusive: true
    order: [[t1, v1], [t1, v2], [t2, v1], [t2, v2]]
  tall_s: &tall_s
    tasks: [*tk_t1, *tk_v1, *tk_t2, *tk_v2]
    exclusive: false
    order: [[t1, v1], [t1, v2], [t2, v1], [t2, v2]]
  vall_x: &vall_x
    tasks: [*tk_t1, *tk_v1, *tk_t2, *tk_v2]
    exclusive: true
    order: [[v1, t1], [v2, t1], [v1, t2], [v2, t2]]
  vall_s: &vall_s
    tasks: [*tk_t1, *tk_v1, *tk_t2, *tk_v2]
    exclusive: false
    order: [[v1, t1], [v2, t1], [v1, t2], [v2, t2]]
  p1_x: &p1_x
    tasks: [*tk_t1, *tk_v1]
    exclusive: true
    order: []
  p1_s: &p1_s
    tasks: [*tk_t1, *tk_v1]
    exclusive: false
    order: []
  p2_x: &p2_x
    tasks: [*tk_t2, *tk_v2]
    exclusive: true
    order: []
  p2_s: &p2_s
    tasks: [*tk_t2, *tk_v2]
    exclusive: false
    order: []
  p1tv_x: &p1tv_x
    tasks: [*tk_t1, *tk_v1]
    exclusive: true
    order: [[t1, v1]]
  p1tv_s: &p1tv_s
    tasks: [*tk_t1, *tk_v1]
    exclusive: false
    order: [[t1, v1]]
  p2tv_x: &p2tv_x
    tasks: [*tk_t2, *tk_v2]
    exclusive: true
    order: [[t2, v2]]
  p2tv_s: &p2tv_s
    tasks: [*tk_t2, *tk_v2]
    exclusive: false
    order: [[t2, v2]]
  therm_x: &therm_x
    tasks: [*tk_t1, *tk_t2]
    exclusive: true
    order: []
  therm_s: &therm_s
    tasks: [*tk_t1, *tk_t2]
    exclusive: false
    order: []
  vis_x: &vis_x
    tasks: [*tk_v1, *tk_v2]
    exclusive: true
    order: []
  vis_s: &vis_s
    tasks: [*tk_v1, *tk_v2]
    exclusive: false
    order: []
  lf_12_3_a: &lf_12_3_a
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}
      - {key: a4, requires: [navigate], robots: [spot_a], location: a_4}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}
      - {key: b4, requires: [navigate], robots: [spot_b], location: b_4}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4]]
  lf_12_3_b: &lf_12_3_b
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}
      - {key: a4, requires: [navigate], robots: [spot_a], location: a_4}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}
      - {key: b4, requires: [navigate], robots: [spot_b], location: b_4}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4]]
  lf_12_3_free: &lf_12_3_free
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}
      - {key: a4, requires: [navigate], robots: [spot_a], location: a_4}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}
      - {key: b4, requires: [navigate], robots: [spot_b], location: b_4}
    exclusive: false
    order: [[a1, a2], [a2, a3], [a3, a4], [b1, b2], [b2, b3], [b3, b4]]
  lf_12_4_a: &lf_12_4_a
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [8, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], location: a_4}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [8, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], location: b_4}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3]]
  lf_12_4_b: &lf_12_4_b
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [8, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], location: a_4}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [8, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], location: b_4}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]
  lf_12_4_free: &lf_12_4_free
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [8, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], location: a_4}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [8, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], location: b_4}
    exclusive: false
    order: [[a1, a2], [a2, a3], [b1, b2], [b2, b3]]
  lf_12_2_a: &lf_12_2_a
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: a4, requires: [navigate], robots: [spot_a], at: [8, 1.5]}
      - {key: a5, requires: [navigate], robots: [spot_a], at: [10, 1.5]}
      - {key: a6, requires: [navigate], robots: [spot_a], location: a_4}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
      - {key: b4, requires: [navigate], robots: [spot_b], at: [8, -1.5]}
      - {key: b5, requires: [navigate], robots: [spot_b], at: [10, -1.5]}
      - {key: b6, requires: [navigate], robots: [spot_b], location: b_4}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4], [b4, a5], [a5, b5], [b5, a6], [a6, b6]]
  lf_12_2_b: &lf_12_2_b
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: a4, requires: [navigate], robots: [spot_a], at: [8, 1.5]}
      - {key: a5, requires: [navigate], robots: [spot_a], at: [10, 1.5]}
      - {key: a6, requires: [navigate], robots: [spot_a], location: a_4}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
      - {key: b4, requires: [navigate], robots: [spot_b], at: [8, -1.5]}
      - {key: b5, requires: [navigate], robots: [spot_b], at: [10, -1.5]}
      - {key: b6, requires: [navigate], robots: [spot_b], location: b_4}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4], [a4, b5], [b5, a5], [a5, b6], [b6, a6]]
  lf_12_2_free: &lf_12_2_free
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: a4, requires: [navigate], robots: [spot_a], at: [8, 1.5]}
      - {key: a5, requires: [navigate], robots: [spot_a], at: [10, 1.5]}
      - {key: a6, requires: [navigate], robots: [spot_a], location: a_4}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
      - {key: b4, requires: [navigate], robots: [spot_b], at: [8, -1.5]}
      - {key: b5, requires: [navigate], robots: [spot_b], at: [10, -1.5]}
      - {key: b6, requires: [navigate], robots: [spot_b], location: b_4}
    exclusive: false
    order: [[a1, a2], [a2, a3], [a3, a4], [a4, a5], [a5, a6], [b1, b2], [b2, b3], [b3, b4], [b4, b5], [b5, b6]]
  lf_12_6_a: &lf_12_6_a
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], location: a_4}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], location: b_4}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2]]
  lf_12_6_b: &lf_12_6_b
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], location: a_4}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], location: b_4}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]
  lf_12_6_free: &lf_12_6_free
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], location: a_4}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], location: b_4}
    exclusive: false
    order: [[a1, a2], [b1, b2]]
  lf_12_12_a: &lf_12_12_a
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], location: a_4}
      - {key: b1, requires: [navigate], robots: [spot_b], location: b_4}
    exclusive: false
    order: [[a1, b1]]
  lf_12_12_b: &lf_12_12_b
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], location: a_4}
      - {key: b1, requires: [navigate], robots: [spot_b], location: b_4}
    exclusive: false
    order: [[b1, a1]]
  lf_12_12_free: &lf_12_12_free
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], location: a_4}
      - {key: b1, requires: [navigate], robots: [spot_b], location: b_4}
    exclusive: false
    order: []
  lf_9_3_a: &lf_9_3_a
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3]]
  lf_9_3_b: &lf_9_3_b
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]
  lf_9_3_free: &lf_9_3_free
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}
    exclusive: false
    order: [[a1, a2], [a2, a3], [b1, b2], [b2, b3]]
  lf_6_2_a: &lf_6_2_a
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3]]
  lf_6_2_b: &lf_6_2_b
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]
  lf_6_2_free: &lf_6_2_free
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    exclusive: false
    order: [[a1, a2], [a2, a3], [b1, b2], [b2, b3]]
  lf_6_3_a: &lf_6_3_a
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2]]
  lf_6_3_b: &lf_6_3_b
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]
  lf_6_3_free: &lf_6_3_free
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    exclusive: false
    order: [[a1, a2], [b1, b2]]
  lf_6_1p5_a: &lf_6_1p5_a
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [1.5, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [3, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], at: [4.5, 1.5]}
      - {key: a4, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [1.5, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [3, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], at: [4.5, -1.5]}
      - {key: b4, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4]]
  lf_6_1p5_b: &lf_6_1p5_b
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [1.5, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [3, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], at: [4.5, 1.5]}
      - {key: a4, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [1.5, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [3, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], at: [4.5, -1.5]}
      - {key: b4, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4]]
  lf_6_1p5_free: &lf_6_1p5_free
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [1.5, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [3, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], at: [4.5, 1.5]}
      - {key: a4, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [1.5, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [3, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], at: [4.5, -1.5]}
      - {key: b4, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    exclusive: false
    order: [[a1, a2], [a2, a3], [a3, a4], [b1, b2], [b2, b3], [b3, b4]]
  lf_8_2_a: &lf_8_2_a
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: a4, requires: [navigate], robots: [spot_a], at: [8, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
      - {key: b4, requires: [navigate], robots: [spot_b], at: [8, -1.5]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4]]
  lf_8_2_b: &lf_8_2_b
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: a4, requires: [navigate], robots: [spot_a], at: [8, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
      - {key: b4, requires: [navigate], robots: [spot_b], at: [8, -1.5]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4]]
  lf_8_2_free: &lf_8_2_free
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
      - {key: a4, requires: [navigate], robots: [spot_a], at: [8, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
      - {key: b4, requires: [navigate], robots: [spot_b], at: [8, -1.5]}
    exclusive: false
    order: [[a1, a2], [a2, a3], [a3, a4], [b1, b2], [b2, b3], [b3, b4]]
  lf_8_4_a: &lf_8_4_a
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [8, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [8, -1.5]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2]]
  lf_8_4_b: &lf_8_4_b
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [8, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [8, -1.5]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]
  lf_8_4_free: &lf_8_4_free
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [8, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [8, -1.5]}
    exclusive: false
    order: [[a1, a2], [b1, b2]]
  lf_10_2p5_a: &lf_10_2p5_a
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [2.5, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [5, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], at: [7.5, 1.5]}
      - {key: a4, requires: [navigate], robots: [spot_a], at: [10, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [2.5, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [5, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], at: [7.5, -1.5]}
      - {key: b4, requires: [navigate], robots: [spot_b], at: [10, -1.5]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4]]
  lf_10_2p5_b: &lf_10_2p5_b
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [2.5, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [5, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], at: [7.5, 1.5]}
      - {key: a4, requires: [navigate], robots: [spot_a], at: [10, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [2.5, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [5, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], at: [7.5, -1.5]}
      - {key: b4, requires: [navigate], robots: [spot_b], at: [10, -1.5]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4]]
  lf_10_2p5_free: &lf_10_2p5_free
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [2.5, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [5, 1.5]}
      - {key: a3, requires: [navigate], robots: [spot_a], at: [7.5, 1.5]}
      - {key: a4, requires: [navigate], robots: [spot_a], at: [10, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [2.5, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [5, -1.5]}
      - {key: b3, requires: [navigate], robots: [spot_b], at: [7.5, -1.5]}
      - {key: b4, requires: [navigate], robots: [spot_b], at: [10, -1.5]}
    exclusive: false
    order: [[a1, a2], [a2, a3], [a3, a4], [b1, b2], [b2, b3], [b3, b4]]
  lf_10_5_a: &lf_10_5_a
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [5, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [10, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [5, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [10, -1.5]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2]]
  lf_10_5_b: &lf_10_5_b
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [5, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [10, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [5, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [10, -1.5]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]
  lf_10_5_free: &lf_10_5_free
    tasks:
      - {key: a1, requires: [navigate], robots: [spot_a], at: [5, 1.5]}
      - {key: a2, requires: [navigate], robots: [spot_a], at: [10, 1.5]}
      - {key: b1, requires: [navigate], robots: [spot_b], at: [5, -1.5]}
      - {key: b2, requires: [navigate], robots: [spot_b], at: [10, -1.5]}
    exclusive: false
    order: [[a1, a2], [b1, b2]]

items:
  - id: h9-001
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      Hi, so what I need from the two robot dogs today is a thermal characterization plus a visual characterization of both points of interest, my neighbour says the heat pad under the cone might still be plugged in which is kind of why I'm asking, also is it normal that they make that whirring noise when they stand up?
    expect: *full_s
  - id: h9-002
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      TICKET #4471
      Request: thermal + visual assessment of POI 1 and POI 2
      Constraint: single occupancy per POI (one robot at a time)
      Priority: normal
    expect: *full_x
  - id: h9-003
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      for my lab report I need the completion of a heat reading at each of the two points followed by a photo / visual check of that same point, so at every point its the thermal first and then the visual. thank you so much!!
    expect: *tv_s
  - id: h9-004
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      I'm writing a piece on the trial, and the organisers told me today's goal is an inspection of the first point of interest only, meaning both its temperature and its appearance. Could your team carry that out while I watch? And roughly how long do they normally take?
    expect: *p1_s
  - id: h9-005
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      Work order 12-B. Scope: infrared survey of both POIs, followed by a visual survey of both POIs once the entire infrared survey is complete. Occupancy of any POI is restricted to one unit at a time for collision avoidance.
    expect: *tall_x
  - id: h9-006
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      thermal char. + visual char. of POI2, one bot per POI at a time
    expect: *p2_x
  - id: h9-007
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      Please make the thermal analyse of both point of interest. The visual analyse is not need today.
    expect: *therm_s
  - id: h9-008
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      What I want to see by end of day is a visual assessment of each POI. Thermal is out of scope for this one, we'll do it next sprint.
    expect: *vis_s
  - id: h9-009
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      Our group would like a repeat of your cross-modal run: thermal and visual characterisation at both POIs, with exclusive access at each POI (in our model a POI is a single-server resource, capacity one). No precedence imposed beyond that.
    expect: *full_x
  - id: h9-010
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      Scope: thermal and visual inspection of POI 1 and of POI 2. The visual inspection of each POI is to begin only upon completion of the thermal inspection at that same POI. Simultaneous presence of both units at a POI is permitted.
    expect: *tv_s
  - id: h9-011
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      Request for a heat check and a look-over of the ice bucket point, and afterwards the same two checks for the cone point; once both robots are finished at the bucket they can move on to the cone.
    expect: *p2first_s
  - id: h9-012
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      Deliverables: (1) IR reading of POI 1, (2) RGB/VLM description of POI 2. That's everything.
    expect: {tasks: [*tk_t1, *tk_v2], exclusive: false, order: []}
  - id: h9-013
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      The priority is a temperature measurement at the far POI; a visual description of the near POI would also be nice. Only one robot on a POI at any time, please.
    expect: {tasks: [*tk_t2, *tk_v1], exclusive: true, order: []}
  - id: h9-014
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      first comes the visual look at POI 1 and at POI 2, and then, once both of those looks are finished, the thermal scans of the two of them
    expect: *vall_s
  - id: h9-015
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      Need: full characterisation (thermal & visual) of both points of interest, with the visual characterisation of each point done before the thermal one at that point. Reason: the VLM's description tells us where on the object the IR reading should be taken.
    expect: *vt_s
  - id: h9-016
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      Inspection request – POI_1 and POI_2, thermal and visual, no simultaneous occupancy of a POI. The POI_1 inspection in its entirety precedes any work at POI_2.
    expect: *p1first_x
  - id: h9-017
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: |-
      Could we get a heat measurement at point of interest 2 and a camera look at the same point, with the heat measurement first? Nothing is needed at point 1 this time.
    expect: *p2tv_s
  - id: h9-018
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      Use the infrared camera on both POIs and the RGB camera + VLM on both POIs.
    expect: *full_s
  - id: h9-019
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      ok so the robot with the heat-seeing camera (the IR one I think?) should point it at both of the spots, and the one with the regular camera should take pictures of both spots too, and please dont have them standing on the same spot at the same time because last time they nearly knocked the cone over
    expect: *full_x
  - id: h9-020
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      FLIR only – scan POI 1 and POI 2. Leave the RGB unit at home.
    expect: *therm_s
  - id: h9-021
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      Just the VLM camera please, on the first point of interest. Oh and is that the robot with the red stripe on it?
    expect: {tasks: [*tk_v1], exclusive: false, order: []}
  - id: h9-022
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      Grab a thermal image and an RGB image of POI 2 - thermal image first, colour image afterwards.
    expect: *p2tv_s
  - id: h9-023
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      I'm trying to compare what an infrared sensor sees with what a normal camera sees, so could both dogs use their cameras (IR / RGB) at both points, with the IR going first at each point so the other dog's body heat doesn't mess up the reading?
    expect: *tv_s
  - id: h9-024
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      The thermal imager goes to both POIs and the RGB camera goes to both POIs. The thermal imager must have completed both of its scans before the RGB camera starts on either. Single occupancy at each POI.
    expect: *tall_x
  - id: h9-025
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      with the visual question-answering model, check whether the cone is still upright and whether the bucket still has ice in it; with the IR, check how warm the heat pad under the cone is
    expect: {tasks: [*tk_v1, *tk_v2, *tk_t1], exclusive: false, order: []}
  - id: h9-026
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      IR cam @ poi_1, poi_2; RGB cam @ poi_1, poi_2; rgb only after ir at each poi; 1 robot/poi
    expect: *tv_x
  - id: h9-027
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      The robot with thermal camera make measure on point 1 and point 2, and the robot with normal camera make photo on point 1 and point 2. Both robot can be on same point together, is no problem.
    expect: *full_s
  - id: h9-028
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      Point the RGB camera at both points of interest first; when the RGB camera is done with both, bring the IR camera to both.
    expect: *vall_s
  - id: h9-029
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      Can the thermal camera go to POI 2 and the RGB camera go to POI 1? They can run at the same time.
    expect: {tasks: [*tk_t2, *tk_v1], exclusive: false, order: []}
  - id: h9-030
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      We're benchmarking your VLM against our own, so mainly we need RGB frames + VLM answers at both POIs; the IR readings at both are a bonus but please do include them. No exclusivity needed, in our lab they run shoulder to shoulder all the time.
    expect: *full_s
  - id: h9-031
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      Use infrared then RGB on POI 1 only. Only one robot at POI 1 at a time.
    expect: *p1tv_x
  - id: h9-032
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      heat cam + photo cam on the bucket of ice (POI 2), nothing else
    expect: *p2_s
  - id: h9-033
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      IR and RGB on both POIs. At each POI the RGB pass has to come before the IR pass (the RGB check confirms the object hasn't been moved, otherwise the IR number means nothing), and keep the two robots from sharing a POI.
    expect: *vt_x
  - id: h9-034
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: |-
      Thermal camera on POI 1 and the visual camera on POI 2, the thermal one first and the visual one only after it has finished.
    expect: {tasks: [*tk_t1, *tk_v2], exclusive: false, order: [[t1, v2]]}
  - id: h9-035
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      Have each robot inspect each point of interest with its own sensor.
    expect: *full_s
  - id: h9-036
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      Both robots, both POIs, one robot per POI at a time.
    expect: *full_x
  - id: h9-037
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      All four readings please (thermal and visual, at each of the two POIs).
    expect: *full_s
  - id: h9-038
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      Every point of interest needs a thermal reading. None of them needs a visual one.
    expect: *therm_s
  - id: h9-039
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      Only one of the POIs matters today (POI 2), but it needs both kinds of analysis.
    expect: *p2_s
  - id: h9-040
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      Both sensors on POI 1, neither on POI 2.
    expect: *p1_s
  - id: h9-041
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      Every POI gets a visual check; no POI gets a thermal check.
    expect: *vis_s
  - id: h9-042
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      at each of the two POIs: thermal first, then visual. never more than one robot at any POI.
    expect: *tv_x
  - id: h9-043
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      Do all of the thermal work at every POI before any of the visual work at any POI.
    expect: *tall_s
  - id: h9-044
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      Each POI, both modalities; and whichever POI it is, the two robots must never both be there at once.
    expect: *full_x
  - id: h9-045
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      I have two little spots that need checking, the cone and the bucket, and I'd like both of your robots to look at both of them, each in its own way, and honestly I don't mind if they crowd round together, they're robots after all
    expect: *full_s
  - id: h9-046
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      Both POIs, thermal only, one dog per POI max.
    expect: *therm_x
  - id: h9-047
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      One thermal reading and one visual reading at every point of interest; no point may ever have two robots on it, and at each point the visual reading comes first.
    expect: *vt_x
  - id: h9-048
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      Just one reading in total: a thermal reading at POI 1.
    expect: {tasks: [*tk_t1], exclusive: false, order: []}
  - id: h9-049
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      Two visual checks (one per POI) plus a single thermal check, that one at POI 2.
    expect: {tasks: [*tk_v1, *tk_v2, *tk_t2], exclusive: false, order: []}
  - id: h9-050
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      Both points of interest, all sensors, and the entire POI 2 job gets done before either robot starts on POI 1.
    expect: *p2first_s
  - id: h9-051
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: |-
      All of POI 1 (both sensors) and half of POI 2 - just the visual side.
    expect: {tasks: [*tk_t1, *tk_v1, *tk_v2], exclusive: false, order: []}
  - id: h9-052
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      Both robots should look at both points (thermal and visual). The space around each point is only big enough for one of them, so if they both go in at once they'll collide.
    expect: *full_x
  - id: h9-053
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      Thermal and visual on both POIs. Sharing a POI is fine, the areas are big.
    expect: *full_s
  - id: h9-054
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      From a safety standpoint I have to insist that at no time are two robots inside the same point-of-interest area, because our risk assessment assumes a single machine per cell; within that restriction, please collect IR and RGB data at POI 1 and at POI 2.
    expect: *full_x
  - id: h9-055
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      thermal+visual at both POIs. they CAN be at the same POI together, no restriction
    expect: *full_s
  - id: h9-056
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      Characterize both POIs thermally and visually, only one dog allowed at a POI at once.
    expect: *full_x
  - id: h9-057
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      If Spot-RGB walks up while Spot-IR is still at a point, the IR picks up the RGB robot's motor heat and the reading is ruined, so never let the two of them share a point. Apart from that just get thermal and visual at both points.
    expect: *full_x
  - id: h9-058
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      Heat + visual at POI 1 only. Doesn't matter if both robots are there together.
    expect: *p1_s
  - id: h9-059
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      Heat + visual at POI 2 only; one robot at a time at that POI, because the bucket sits on a narrow ledge and two of them would knock it off.
    expect: *p2_x
  - id: h9-060
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      I was told they're not allowed to stand at the same spot at the same time, which is fine by me, please keep that rule. I just want to film both robots doing their heat and camera checks at both spots. Can I stand behind the tape line?
    expect: *full_x
  - id: h9-061
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      Send both to both POIs (thermal/visual). There's no rule about sharing today; last week's one-robot-per-POI restriction has been lifted.
    expect: *full_s
  - id: h9-062
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      Please make sure the dogs never crowd the same point of interest (one at a time!) while they do the IR and the RGB/VLM analysis of POI 1 and POI 2. Also thermal before visual at each.
    expect: *tv_x
  - id: h9-063
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      In our lab POIs are modeled as capacity-1 resources, please enforce that here too: thermal QA at poi_1 and poi_2, nothing visual.
    expect: *therm_x
  - id: h9-064
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      Run both sensors at both points of interest. The robots would block each other's view if they were at a point together, so only one per point at any moment.
    expect: *full_x
  - id: h9-065
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      Thermal and visual of both POIs, and it's totally OK for the two robots to be at one POI simultaneously - it'll save time.
    expect: *full_s
  - id: h9-066
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      visual at poi1 + poi2, thermal at poi1 + poi2; a POI can only host one robot at a time (tight space) and its visual before thermal at each POI
    expect: *vt_x
  - id: h9-067
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      my garage is tiny so please only ever have one of the dogs at a given spot, the first spot is by the water heater and the second spot is by the freezer, I need heat readings and pictures of both
    expect: *full_x
  - id: h9-068
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: |-
      No exclusivity constraint: thermal + visual at POI 1, thermal at POI 2.
    expect: {tasks: [*tk_t1, *tk_v1, *tk_t2], exclusive: false, order: []}
  - id: h9-069
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      first the hot one (the heat pad under the cone) gets looked at by both robots, heat camera and normal camera, and only when they're both done there do they go over to the ice bucket and do the same thing
    expect: *p1first_s
  - id: h9-070
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Both POIs, both sensors. At each POI the thermal reading must be completed before the visual reading starts.
    expect: *tv_s
  - id: h9-071
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Both robots at both POIs, visual before thermal at each POI please.
    expect: *vt_s
  - id: h9-072
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Do all the IR work first (both POIs), then all the RGB work (both POIs).
    expect: *tall_s
  - id: h9-073
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Both POIs, both sensors, and start with POI 2: nothing happens at POI 1 until POI 2 is completely done.
    expect: *p2first_s
  - id: h9-074
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Both sensors at both POIs; the only sequencing requirement is that the thermal reading at POI 2 comes before the visual reading at POI 2.
    expect: {tasks: [*tk_t1, *tk_v1, *tk_t2, *tk_v2], exclusive: false, order: [[t2, v2]]}
  - id: h9-075
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Thermal on POI 1, then thermal on POI 2. No visual needed.
    expect: {tasks: [*tk_t1, *tk_t2], exclusive: false, order: [[t1, t2]]}
  - id: h9-076
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      The way I picture it: the RGB dog goes out and photographs both spots, and once it's done with both, the IR dog heads out and takes heat readings at both spots.
    expect: *vall_s
  - id: h9-077
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Thermal + visual at both POIs in any order, no sequencing needed.
    expect: *full_s
  - id: h9-078
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Check POI 1 (both sensors) before POI 2 (both sensors), and one robot per POI.
    expect: *p1first_x
  - id: h9-079
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      visual @ POI 1 must wait for thermal @ POI 1; at POI 2 there's no order. both sensors at both.
    expect: {tasks: [*tk_t1, *tk_v1, *tk_t2, *tk_v2], exclusive: false, order: [[t1, v1]]}
  - id: h9-080
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Take the IR reading at the far POI before the RGB look at the near POI; also do IR at the near POI and RGB at the far POI, in whatever order.
    expect: {tasks: [*tk_t1, *tk_v1, *tk_t2, *tk_v2], exclusive: false, order: [[t2, v1]]}
  - id: h9-081
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Photos of both points, then heat readings of both points, with the photos all done before any heat reading. Only one robot at a point at a time.
    expect: *vall_x
  - id: h9-082
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      At POI 2 the visual goes first and the thermal afterwards; same thing at POI 1.
    expect: *vt_s
  - id: h9-083
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Nothing fancy about sequencing - run the thermal and visual analysis of POI 1 and POI 2 in parallel wherever possible.
    expect: *full_s
  - id: h9-084
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      So I read that an IR reading goes bad if someone has just been standing next to the object (body heat), which I assume applies to robots too, so at each spot let the heat camera go first and the regular camera after it, and do both spots please. Also, are the readings saved somewhere I can download?
    expect: *tv_s
  - id: h9-085
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Ice bucket first, then the cone: visual + thermal at each, everything at the bucket finished before anything at the cone, one dog at a time per spot.
    expect: *p2first_x
  - id: h9-086
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      RGB at POI 1, then thermal at POI 1, then RGB at POI 2, then thermal at POI 2, strictly in that sequence.
    expect: {tasks: [*tk_t1, *tk_v1, *tk_t2, *tk_v2], exclusive: false, order: [[v1, t1], [t1, v2], [v2, t2]]}
  - id: h9-087
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      spot_ir: thermal at poi_1 and poi_2. spot_rgb: visual at poi_1 and poi_2.
    expect: *full_s
  - id: h9-088
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      Have the thermal Spot take the temperature of the nearer point of interest and the RGB Spot photograph the farther one.
    expect: {tasks: [*tk_t1, *tk_v2], exclusive: false, order: []}
  - id: h9-089
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      the heat-pad/cone spot and the ice-bucket spot both need IR + RGB; only one robot per spot at a time
    expect: *full_x
  - id: h9-090
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      The farther POI (the ~21 m one) needs a thermal reading and a visual reading.
    expect: *p2_s
  - id: h9-091
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      Point of interest #1: both sensors. Point of interest #2: skip.
    expect: *p1_s
  - id: h9-092
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      Have Spot-IR check the cone, and have Spot-RGB/VLM check the cone and the bucket.
    expect: {tasks: [*tk_t1, *tk_v1, *tk_v2], exclusive: false, order: []}
  - id: h9-093
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      Send the IR dog to the POI at (20, -6) and the camera dog to the POI at (12, 4).
    expect: {tasks: [*tk_t2, *tk_v1], exclusive: false, order: []}
  - id: h9-094
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      the closer of the two points: the thermal robot first, then the visual robot. the further point: nothing.
    expect: *p1tv_s
  - id: h9-095
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      Both POIs (the one 12.6 m out and the one 20.9 m out), both robots, never two robots at the same one.
    expect: *full_x
  - id: h9-096
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      first point of interest -> IR + VLM
      second point of interest -> IR + VLM
      the first point of interest entirely before the second
    expect: *p1first_s
  - id: h9-097
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      Ask the infrared Spot to check both the warm one and the cold one; the RGB Spot only needs to do the cold one.
    expect: {tasks: [*tk_t1, *tk_t2, *tk_v2], exclusive: false, order: []}
  - id: h9-098
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      Spot-RGB, please look at POI 1 and POI 2. Spot-IR stays home today.
    expect: *vis_s
  - id: h9-099
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      the bucket of ice: thermal then visual. the cone with the heat pad: visual then thermal.
    expect: {tasks: [*tk_t1, *tk_v1, *tk_t2, *tk_v2], exclusive: false, order: [[t2, v2], [v1, t1]]}
  - id: h9-100
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      poi 2 and poi 1 both need heat + visual. spot ir goes first at each poi, spot rgb after it.
    expect: *tv_s
  - id: h9-101
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      Have both dogs do their thing at POI-1 and POI-2. The dog with the IR cam should be done at both before the other dog begins.
    expect: *tall_s
  - id: h9-102
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      The near point only: the heat-camera robot and the colour-camera robot, one at a time there.
    expect: *p1_x
  - id: h9-103
    category: reference
    team: examples/teams/cross_modal.yaml
    text: |-
      Send the thermal unit to the far POI, nothing else.
    expect: {tasks: [*tk_t2], exclusive: false, order: []}
  - id: h9-104
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      Hi, I'm the reporter from the local paper, the press office said I could send a request directly, so what I'd love to see is the infrared robot checking the traffic cone and the ice bucket first, and then when it's completely finished the camera robot going to both of them too, and I was told there's a rule that they can't both be at the same spot at once, which is fine, and could someone tell me afterwards how far apart the spots actually are?
    expect: *tall_x
  - id: h9-105
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      ok so the plan for my project: first the hot one gets its temperature taken, then the regular camera takes a look at it, and after all that the same thing happens at the cold one (temperature first, then camera). the robots can share a spot if its faster.
    expect: {tasks: [*tk_t1, *tk_v1, *tk_t2, *tk_v2], exclusive: false, order: [[t1, v1], [v1, t2], [t2, v2]]}
  - id: h9-106
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      Pre-task checklist for today's robot run:
      - IR scan: POI 1 / POI 2
      - RGB/VLM check: POI 1 only
      - max one robot inside a POI zone at any time (zones are fenced, 2 m wide)
      - IR at POI 1 completed before RGB enters POI 1
    expect: {tasks: [*tk_t1, *tk_t2, *tk_v1], exclusive: true, order: [[t1, v1]]}
  - id: h9-107
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      We'd like to reproduce your experiment with a twist: the visual side first at each POI (VLM, then IR), and without the single-server constraint, i.e. let the robots share a POI. Same two POIs, all four measurements.
    expect: *vt_s
  - id: h9-108
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      There's two spots I'm worried about (the one by the door, which is POI 1, and the one round the back, POI 2) - could the heat-camera dog check POI 2 first and then POI 1, and the picture dog just do POI 1 after the heat dog has been there? I don't want them bumping into each other, so one at a time per spot please.
    expect: {tasks: [*tk_t1, *tk_t2, *tk_v1], exclusive: true, order: [[t2, t1], [t1, v1]]}
  - id: h9-109
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      Manager here. Quick one: visual and thermal on the far POI, visual only on the near POI. The far POI thermal has to be finished before anyone does any visual work anywhere. Sharing is allowed.
    expect: {tasks: [*tk_t2, *tk_v2, *tk_v1], exclusive: false, order: [[t2, v2], [t2, v1]]}
  - id: h9-110
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      Please the IR robot measure POI_2 and after that the RGB robot see POI_2, and also the RGB robot see POI_1 but this one has no order. Only one robot in same POI in same time.
    expect: {tasks: [*tk_t2, *tk_v2, *tk_v1], exclusive: true, order: [[t2, v2]]}
  - id: h9-111
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      ir -> poi1, poi2 ; rgb -> poi2 only ; rgb waits for ir at poi2 ; no sharing
    expect: {tasks: [*tk_t1, *tk_t2, *tk_v2], exclusive: true, order: [[t2, v2]]}
  - id: h9-112
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      REQ: cone (POI 1) + bucket (POI 2) / IR + RGB at each / order: bucket before cone (all of it) / sharing: allowed
    expect: *p2first_s
  - id: h9-113
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      so the thing is we only have the big room for an hour and I don't care about pictures of the first spot, I just need the temperature of both spots and a picture of the second one, and the picture of the second spot can only be taken once that spot's temperature has been recorded, otherwise the VLM has nothing to compare against, and yes the two robots can be in the same place at once
    expect: {tasks: [*tk_t1, *tk_t2, *tk_v2], exclusive: false, order: [[t2, v2]]}
  - id: h9-114
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      The story of the run as I'd like it: the RGB dog walks out to the cone first and looks at it; once it's done, the IR dog comes over and checks the cone's heat; nobody touches the bucket until both are done at the cone; at the bucket it's the same, RGB first and IR second. Never two dogs at one spot.
    expect: {tasks: [*tk_t1, *tk_v1, *tk_t2, *tk_v2], exclusive: true, order: [[v1, t1], [t1, v2], [v2, t2]]}
  - id: h9-115
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      Can you have the thermal robot scan both POIs while the RGB robot scans POI 2? Order doesn't matter and they can share. Also, what's the battery life like on these?
    expect: {tasks: [*tk_t1, *tk_t2, *tk_v2], exclusive: false, order: []}
  - id: h9-116
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      Please plan: IR at the hot spot and the cold spot, then (after both IR readings are in) RGB at the cold spot only; one robot per spot.
    expect: {tasks: [*tk_t1, *tk_t2, *tk_v2], exclusive: true, order: [[t1, v2], [t2, v2]]}
  - id: h9-117
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      The heat pad equilibrates slowly, so the IR measurement at POI 1 should be the very last thing: both visual checks and the IR at POI 2 first, then the IR at POI 1. Don't worry about crowding, they can share.
    expect: {tasks: [*tk_t1, *tk_v1, *tk_t2, *tk_v2], exclusive: false, order: [[v1, t1], [v2, t1], [t2, t1]]}
  - id: h9-118
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      both dogs -> the near POI first (heat + photo, one dog at a time there), then both -> the far POI (heat + photo, one dog at a time)
    expect: *p1first_x
  - id: h9-119
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      Tasks:
      1) thermal @ POI 2
      2) visual @ POI 2 (after 1)
      3) visual @ POI 1 (after 2)
      no thermal at POI 1. sharing ok.
    expect: {tasks: [*tk_t2, *tk_v2, *tk_v1], exclusive: false, order: [[t2, v2], [v2, v1]]}
  - id: h9-120
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      Roboticist from the lab next door here - we're evaluating your planner and would like a run where Spot-IR covers both POIs and Spot-RGB covers both POIs, with the thermal pass at each POI preceding the visual pass there, plus POI 1 fully wrapped up before POI 2 starts, under the one-robot-per-POI rule.
    expect: {tasks: [*tk_t1, *tk_v1, *tk_t2, *tk_v2], exclusive: true, order: [[t1, v1], [v1, t2], [t2, v2]]}
  - id: h9-121
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      can the two dogs take turns hopping forward 3 metres at a time until they get to the end of the lane? the left one should go first
    expect: *lf_12_3_a
  - id: h9-122
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Leapfrog down the full lane in 4 m bounds, Spot B leads.
    expect: *lf_12_4_b
  - id: h9-123
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Advance both robots 12 m in 3 m segments, simultaneously, no turn-taking.
    expect: *lf_12_3_free
  - id: h9-124
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      For my video I need the robots to move 6 metres down the lane, 2 metres per move, taking turns (I don't care who starts).
    expect: [*lf_6_2_a, *lf_6_2_b]
  - id: h9-125
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Bounding overwatch: one robot moves while the other remains stationary, alternating, 3 m per bound, to the end of the 12 m lane. spot_a moves first.
    expect: *lf_12_3_a
  - id: h9-126
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      leap frog to the end of the lane, three meter hops
    expect: [*lf_12_3_a, *lf_12_3_b]
  - id: h9-127
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Each robot walks its lane in 2 m steps to the 8 m mark, no need to alternate, they can go together.
    expect: *lf_8_2_free
  - id: h9-128
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      The organisers told me the second trial is the 'leapfrog' thing and I'd like to film it: the robots taking turns advancing 4 m at a time down the whole 12 m lane, starting with the one in the right lane. Is the lane indoors or outdoors, by the way?
    expect: *lf_12_4_b
  - id: h9-129
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Move 9 m in 3 m segments alternating; spot_b first.
    expect: *lf_9_3_b
  - id: h9-130
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Advance halfway down the lane, alternating, in 3 m segments; whichever robot starts is fine.
    expect: [*lf_6_3_a, *lf_6_3_b]
  - id: h9-131
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Robot A and robot B go forward 10 meter, each step 2.5 meter, one after other, robot A is first.
    expect: *lf_10_2p5_a
  - id: h9-132
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Move both dogs to the end of the lane in two 6 m legs each, in parallel.
    expect: *lf_12_6_free
  - id: h9-133
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      so the left dog goes 3 m and stops, then the right dog goes 3 m and stops, then the left one again, and so on until theyre both at the end of the lane
    expect: *lf_12_3_a
  - id: h9-134
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Leapfrog 8 m in 4 m segments, spot_b starts.
    expect: *lf_8_4_b
  - id: h9-135
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      We'd like to see the alternating advance with 2 m segments over the full 12 m; starting robot unconstrained.
    expect: [*lf_12_2_a, *lf_12_2_b]
  - id: h9-136
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      The floor tracking system can only follow one moving robot at a time, so they have to take turns: 3 m per move, 9 m in total, the left-lane robot first.
    expect: *lf_9_3_a
  - id: h9-137
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Both robots go 6 m down their lanes in 3 m steps; they're in separate lanes so there's no reason for either to wait on the other.
    expect: *lf_6_3_free
  - id: h9-138
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      bounding advance, 5 m bounds, 10 m, right lane first
    expect: *lf_10_5_b
  - id: h9-139
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Task: advance 12 m / segment: 3 m / alternation: yes / lead robot: Spot B
    expect: *lf_12_3_b
  - id: h9-140
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Take turns moving down the lane 1.5 m at a time, up to the halfway point. Start with spot_a.
    expect: *lf_6_1p5_a
  - id: h9-141
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Get both Spots to the 12 m line. Any pace, they don't need to coordinate, but have each of them stop every 4 m.
    expect: *lf_12_4_free
  - id: h9-142
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      How does the leapfrog thing work exactly? I'd like to try it: 2 m jumps, 6 m total, with the right-hand robot starting. Are they always this loud?
    expect: *lf_6_2_b
  - id: h9-143
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      my kid wants to see the robot dogs play leapfrog, so can they take turns going down the hallway, about 3 metres per turn, for the whole 12 metres, it doesn't matter which one goes first, she just wants to see them take turns
    expect: [*lf_12_3_a, *lf_12_3_b]
  - id: h9-144
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Spot A and Spot B: advance 9 m each in 3 m moves. They may move at the same time.
    expect: *lf_9_3_free
  - id: h9-145
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Advance the full 12 m in a single bound each, Spot B goes first, then Spot A.
    expect: *lf_12_12_b
  - id: h9-146
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      To keep one robot stationary as an anchor for the other one's localisation, the two must alternate their moves; 2 m per move, up to the 8 m marker. Either can go first.
    expect: [*lf_8_2_a, *lf_8_2_b]
  - id: h9-147
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Advance 10 m in two equal bounds each, alternating, left robot first.
    expect: *lf_10_5_a
  - id: h9-148
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      they both just walk to the end of the lane, pausing at the 3, 6 and 9 m marks; no taking turns
    expect: *lf_12_3_free
  - id: h9-149
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Alternating 6 m advance in 2 m segments, left-lane Spot leads.
    expect: *lf_6_2_a
  - id: h9-150
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Demo steps:
      - lane: full length (12 m)
      - step size: 4 m
      - turn taking: yes (A, then B, then A ...)
    expect: *lf_12_4_a
