# Held-out set 7 of phrasings of the paper's two hardware trials (format fleet-phrasings/1):
# the cross-modal inspection of two points of interest by Spot-IR and Spot-RGB, and the leapfrog
# advance of two Spots in parallel lanes. Each item gives the task graph its instruction means.
#
# items: a list; each item has
#   id        unique string (h7-001 .. h7-150)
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
# Sealed: held-out set 7, written by hand without reading the parser, its source, its tests, its
# documentation, git history or any other corpus or phrasing file (only FORMAT.txt, the paper, the
# two team files and a format checker that never runs the parser were read), and never run through
# the parser; to be measured once on finished code. Its styles lean toward field operators and
# non-native speakers (radio/chat shorthand, tickets, abbreviations, typos, places and robots named
# by what they look like or where they are: the paper's heat pad under a traffic cone is at POI 1,
# its bucket of ice at POI 2).
# First reading, at 98a6751: 70 correct, 65 refused, 14 misread and reported, 1 silent misread.
# Every item was kept only if a careful human reader would agree on its single graph (or, for
# leapfrog without a named first robot, the pair of graphs).
#
# shapes: task graphs shared by several items (YAML anchors).
# Cross-modal: t1/v1 thermal/visual at poi_1, t2/v2 at poi_2; "nearer"/"farther" POI is measured
# from home, where both robots start (poi_1 is 12.6 m away, poi_2 20.9 m). Shape names: full (all
# four tasks), p1/p2 (both sensors at one POI), therm/vis (one sensor at both POIs), tv/vt
# (thermal before visual at each POI, or the reverse), p1first/p2first (one POI wholly before the
# other), tall/vall (every thermal task before every visual one, or the reverse); suffix _x
# exclusive, _s sharing allowed / no limit stated.
# Leapfrog: spot_a advances in the left lane (y = 1.5), spot_b in the right lane (y = -1.5), both
# from x = 0; aK/bK is a robot's K-th segment, ending at x = K * segment length (the 12 m points
# are the team locations a_4 and b_4); the lane is 12 m long, so "the end of the lane" is x = 12
# and "half the lane" is x = 6. Alternating: a robot's segment starts only after the other
# robot's previous segment finished, which chains all segments (a1 < b1 < a2 < ... when spot_a
# starts). Shape names: lf_<lane length>_<segment length>_<first robot> ("free": no alternation;
# "a"/"b": the robot that moves first in an alternation). A list of the _a and _b graphs is given
# when an alternation names no first robot. In shape names "p" is a decimal point (1p5 = 1.5 m).
# Further cross-modal shapes: <keys>_only (one task), t1v2/t2v1 (two tasks of different POIs and
# sensors), no_<key> (three tasks, the named one left out), therm_12/therm_21 and vis_12/vis_21
# (one sensor at both POIs, in the given POI order), p1_tv/p2_tv/p2_vt (one POI with an order),
# chain (t1, v1, t2, v2 strictly in sequence), t1first (t1 before all other tasks), full_<a><b>
# (all four tasks, the single pair a before b), _ord (the two tasks in the given order).
# Format check: check_trials.py expects ids h6-...; check_trials7.py is the same checker with the
# id prefix h7- (nothing else changed).
format: fleet-phrasings/1

shapes:
  full_x: &full_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
  full_s: &full_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  tv_x: &tv_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t1, v1], [t2, v2]]
  tv_s: &tv_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, v1], [t2, v2]]
  vt_x: &vt_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[v1, t1], [v2, t2]]
  vt_s: &vt_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v1, t1], [v2, t2]]
  p1first_x: &p1first_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t1, t2], [t1, v2], [v1, t2], [v1, v2]]
  p1first_s: &p1first_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, t2], [t1, v2], [v1, t2], [v1, v2]]
  p2first_s: &p2first_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t2, t1], [t2, v1], [v2, t1], [v2, v1]]
  tall_x: &tall_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t1, v1], [t1, v2], [t2, v1], [t2, v2]]
  tall_s: &tall_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, v1], [t1, v2], [t2, v1], [t2, v2]]
  vall_x: &vall_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[v1, t1], [v1, t2], [v2, t1], [v2, t2]]
  vall_s: &vall_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v1, t1], [v1, t2], [v2, t1], [v2, t2]]
  chain_s: &chain_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, v1], [v1, t2], [t2, v2]]
  t1first_s: &t1first_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, v1], [t1, t2], [t1, v2]]
  full_t1v2_s: &full_t1v2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, v2]]
  full_t2v1_s: &full_t2v1_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t2, v1]]
  full_t1v1_s: &full_t1v1_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, v1]]
  full_v2t2_s: &full_v2t2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v2, t2]]
  p1_x: &p1_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
    exclusive: true
    order: []
  p1_s: &p1_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
    exclusive: false
    order: []
  p2_x: &p2_x
    tasks:
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
  p2_s: &p2_s
    tasks:
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  p1_tv_s: &p1_tv_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
    exclusive: false
    order: [[t1, v1]]
  p2_tv_x: &p2_tv_x
    tasks:
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t2, v2]]
  p2_vt_x: &p2_vt_x
    tasks:
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[v2, t2]]
  therm_s: &therm_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: []
  therm_x: &therm_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: []
  therm_12_s: &therm_12_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: [[t1, t2]]
  therm_21_x: &therm_21_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: [[t2, t1]]
  vis_s: &vis_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  vis_12_s: &vis_12_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v1, v2]]
  vis_21_s: &vis_21_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v2, v1]]
  t1_only: &t1_only
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
    exclusive: false
    order: []
  t2_only: &t2_only
    tasks:
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: []
  v1_only: &v1_only
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
    exclusive: false
    order: []
  v2_only: &v2_only
    tasks:
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  t1v2_s: &t1v2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  t2v1_s: &t2v1_s
    tasks:
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v1, requires: [visual_qa], location: poi_1}
    exclusive: false
    order: []
  t1v2_ord_s: &t1v2_ord_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, v2]]
  v1t2_ord_x: &v1t2_ord_x
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: [[v1, t2]]
  no_v1_s: &no_v1_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  no_t1_x: &no_t1_x
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
  no_t2_s: &no_t2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  no_v2_x: &no_v2_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: []
  no_v2_tall_s: &no_v2_tall_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: [[t1, v1], [t2, v1]]
  no_v2_t1v1_s: &no_v2_t1v1_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: [[t1, v1]]
  no_v1_chain_s: &no_v1_chain_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, t2], [t2, v2]]
  no_v1_tall_x: &no_v1_tall_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t1, v2], [t2, v2]]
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
  lf_6_3_free: &lf_6_3_free
    tasks:
      - {key: a1, requires: [navigate], at: [3, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, a2], [b1, b2]]
  lf_8_2_a: &lf_8_2_a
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
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4]]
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
  lf_8_4_b: &lf_8_4_b
    tasks:
      - {key: a1, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [8, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [8, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]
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
  lf_10_2p5_free: &lf_10_2p5_free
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
    order: [[a1, a2], [a2, a3], [a3, a4], [b1, b2], [b2, b3], [b3, b4]]
  lf_10_5_a: &lf_10_5_a
    tasks:
      - {key: a1, requires: [navigate], at: [5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [10, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [10, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2]]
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
  lf_12_6_free: &lf_12_6_free
    tasks:
      - {key: a1, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[a1, a2], [b1, b2]]
  lf_12_12_a: &lf_12_12_a
    tasks:
      - {key: a1, requires: [navigate], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [navigate], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[a1, b1]]

items:
  - id: h7-001
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Request: thermal + visual characterisation of both POIs. One robot per POI at any time."
    expect: *full_x
  - id: h7-002
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Task = IR survey and RGB survey of poi_1 and poi_2. No constraints."
    expect: *full_s
  - id: h7-003
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Needed today: thermal inspection of POI 2 and visual inspection of POI 2, nothing else."
    expect: *p2_s
  - id: h7-004
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Objective: thermal characterisation of point 1 and of point 2 (no visual required this time)."
    expect: *therm_s
  - id: h7-005
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Completion of the visual assessment of both points of interest is required before the start of any thermal assessment of them."
    expect: *vall_s
  - id: h7-006
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "heat reading + photo of each poi pls. both dogs on the same poi at once is ok"
    expect: *full_s
  - id: h7-007
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Ticket #4471 -- Scope: visual characterisation, POI-1 only. Priority: low."
    expect: *v1_only
  - id: h7-008
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Mission: dual-modality characterisation (IR and RGB) of the two points of interest, with exclusive access to each point."
    expect: *full_x
  - id: h7-009
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Thermal check of POI 1, followed by a visual check of the same POI."
    expect: *p1_tv_s
  - id: h7-010
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "For today the work is: the thermal analysis at both points, the visual analysis at both points, and the occupation of a point by one robot only."
    expect: *full_x
  - id: h7-011
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Thermal imaging at poi_2, visual imaging at poi_1. That is the whole job."
    expect: *t2v1_s
  - id: h7-012
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Request for characterization, visual and thermal, of the two POIs; concurrent presence of both robots at a POI is acceptable."
    expect: *full_s
  - id: h7-013
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Deliverables: (a) IR readout POI 1, (b) IR readout POI 2, (c) RGB/VLM description POI 1, (d) RGB/VLM description POI 2. Single occupancy at each POI."
    expect: *full_x
  - id: h7-014
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "the visual+thermal look at point one has to be finished before the visual+thermal look at point two begins"
    expect: *p1first_s
  - id: h7-015
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Execution of thermal QA at poi_1 and poi_2, and of visual QA at poi_2 only."
    expect: *no_v1_s
  - id: h7-016
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Goal: characterisation of both POIs in both modalities. Weather fine, wind low, no rush."
    expect: *full_s
  - id: h7-017
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Thermal inspection at each POI, and at each POI a visual inspection after the thermal one; single-robot occupancy per POI."
    expect: *tv_x
  - id: h7-018
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Use the IR camera and the RGB camera on both POIs."
    expect: *full_s
  - id: h7-019
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Put the thermal camera on poi_1 and poi_2. No RGB needed."
    expect: *therm_s
  - id: h7-020
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Point the VLM at both points of interest and ask it what it sees there. Leave the IR out of it."
    expect: *vis_s
  - id: h7-021
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Spot-IR: thermal @ POI 1 + POI 2. Spot-RGB: visual @ POI 1 + POI 2. Only 1 dog per POI at a time."
    expect: *full_x
  - id: h7-022
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "infrared on point 2 only, and the colour camera also on point 2"
    expect: *p2_s
  - id: h7-023
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Send the heat-sensing robot to both points, and the one with the vision model to both points as well."
    expect: *full_s
  - id: h7-024
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Both sensors at both POIs. At each POI the IR goes first, the RGB after."
    expect: *tv_s
  - id: h7-025
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "I only need the vision-language model's description of the nearer POI and the IR reading of the farther one."
    expect: *t2v1_s
  - id: h7-026
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Both cameras, both POIs, please. The IR cam and the RGB cam must never be at the same POI together."
    expect: *full_x
  - id: h7-027
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "can u run the thermal cam at the first POI and the normal camera at the first POI too"
    expect: *p1_s
  - id: h7-028
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Infrared camera only, point of interest 1 only."
    expect: *t1_only
  - id: h7-029
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "robot with IR makes heat checks on both pois, robot with RGB makes the picture checks on both pois, no limits"
    expect: *full_s
  - id: h7-030
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Take IR and RGB at every POI, with the RGB before the IR at each one."
    expect: *vt_s
  - id: h7-031
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Thermal imager to POI 2; VQA camera to POI 1 and POI 2. One robot per POI at a time."
    expect: *no_t1_x
  - id: h7-032
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "the IR spot checks how hot things are at both places, and the RGB spot checks how they look, also at both places"
    expect: *full_s
  - id: h7-033
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Grab IR and visible-light data from poi_1 and poi_2. Never two robots on one POI."
    expect: *full_x
  - id: h7-034
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "All the IR work first, then all the RGB work. Both POIs, both sensors."
    expect: *tall_s
  - id: h7-035
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Characterize each POI both thermally and visually."
    expect: *full_s
  - id: h7-036
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Every point of interest gets a thermal check and a visual check; at most one robot per point at any moment."
    expect: *full_x
  - id: h7-037
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Do the thermal check at both POIs, and the visual at just one of them: POI 2."
    expect: *no_v1_s
  - id: h7-038
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Only the first POI, all sensors."
    expect: *p1_s
  - id: h7-039
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Neither POI needs a visual check. Thermal on both."
    expect: *therm_s
  - id: h7-040
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "All four inspections (2 POIs x 2 sensors), and no more than one robot at a POI."
    expect: *full_x
  - id: h7-041
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "At each of the two POIs: visual first, then thermal."
    expect: *vt_s
  - id: h7-042
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "just one thing: thermal on the second poi"
    expect: *t2_only
  - id: h7-043
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Both modalities at POI 1, one robot at a time there. Leave POI 2 alone."
    expect: *p1_x
  - id: h7-044
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Visual at both points, thermal at none."
    expect: *vis_s
  - id: h7-045
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Every thermal inspection must be done before any visual inspection starts; all POIs, all sensors."
    expect: *tall_s
  - id: h7-046
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Each robot visits each POI once and uses its own sensor there."
    expect: *full_s
  - id: h7-047
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "thermal + visual for the whole set of POIs (there are two), and no POI ever has both robots on it"
    expect: *full_x
  - id: h7-048
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Two POIs, two sensors each, and the second POI only after both tasks at the first one are done."
    expect: *p1first_s
  - id: h7-049
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "For every POI: thermal before visual. For every POI: one robot at a time."
    expect: *tv_x
  - id: h7-050
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Visual at each point of interest, thermal at the first one only."
    expect: *no_t2_s
  - id: h7-051
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "None of the thermal checks may begin until both visual checks are done. All four checks needed, and only one robot at a POI at a time."
    expect: *vall_x
  - id: h7-052
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual on both POIs. Single-server constraint on each POI."
    expect: *full_x
  - id: h7-053
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "IR and RGB at both points of interest. It's fine if both dogs are at the same point."
    expect: *full_s
  - id: h7-054
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both POIs; don't let the two robots crowd a POI, one at a time."
    expect: *full_x
  - id: h7-055
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Please look at both POIs with both cameras. There is plenty of room at each point, they can work side by side."
    expect: *full_s
  - id: h7-056
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Check POI 1 thermally and visually. Only one robot should be at POI 1 at any given time."
    expect: *p1_x
  - id: h7-057
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "POI2: thermal+visual. Mutual exclusion on POI2."
    expect: *p2_x
  - id: h7-058
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Both POIs, both sensors, no occupancy limits."
    expect: *full_s
  - id: h7-059
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Both POI both modality. The point is small so never 2 robot on same point together."
    expect: *full_x
  - id: h7-060
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "thermal both pois, visual both pois, no two robots at one poi simultaneously, order doesnt matter"
    expect: *full_x
  - id: h7-061
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Characterize both points visually and thermally. Robots may share a POI."
    expect: *full_s
  - id: h7-062
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Do thermal and visual at both POIs. Safety officer says: each POI is a one-robot zone."
    expect: *full_x
  - id: h7-063
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "The thermal reading and the visual reading at the first POI, with one robot at that POI at a time, plus a thermal reading at the second POI."
    expect: *no_v2_x
  - id: h7-064
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Inspect both POIs visually and with IR. Whether they overlap at a POI doesn't matter to me."
    expect: *full_s
  - id: h7-065
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Please make thermal and visual on both POI. Is not allowed that two robots stay on one POI in the same time."
    expect: *full_x
  - id: h7-066
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Do both sensors at POI 1 and POI 2, and keep the two robots from ever occupying the same POI at the same moment, they could collide."
    expect: *full_x
  - id: h7-067
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Only thermal, at both POIs; one robot per POI at a time."
    expect: *therm_x
  - id: h7-068
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visual and thermal characterization of both POIs. No exclusivity needed."
    expect: *full_s
  - id: h7-069
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "At each POI, thermal before visual. Both sensors, both POIs."
    expect: *tv_s
  - id: h7-070
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Do POI 1 completely (IR and RGB) before anyone starts on POI 2."
    expect: *p1first_s
  - id: h7-071
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Finish the far POI with both sensors before starting on the near one, which also needs both."
    expect: *p2first_s
  - id: h7-072
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal at both points has to be all done before the RGB robot begins any visual work; the visual at both points comes after."
    expect: *tall_s
  - id: h7-073
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "visual at both pois first, thermal at both pois after, one robot per poi"
    expect: *vall_x
  - id: h7-074
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual at both POIs. Only ordering rule: the visual at POI 2 waits for the thermal at POI 1."
    expect: *full_t1v2_s
  - id: h7-075
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Both POIs, both sensors, any order."
    expect: *full_s
  - id: h7-076
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "RGB look first, then IR, at each point of interest; one robot on a point at a time."
    expect: *vt_x
  - id: h7-077
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "First thermal at POI 1, then thermal at POI 2. No visual."
    expect: *therm_12_s
  - id: h7-078
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Visual at POI 2 and after that visual at POI 1, nothing thermal."
    expect: *vis_21_s
  - id: h7-079
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "All four tasks. The thermal at POI 2 must be done before the visual at POI 1; otherwise no constraints."
    expect: *full_t2v1_s
  - id: h7-080
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Start POI 2 only once POI 1 is fully done. Thermal and visual at both. One robot per POI."
    expect: *p1first_x
  - id: h7-081
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "POI 1: thermal, then visual. Then POI 2: thermal, then visual. Strictly in that sequence, one task after the other."
    expect: *chain_s
  - id: h7-082
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal at poi_1, visual at poi_2, in that order."
    expect: *t1v2_ord_s
  - id: h7-083
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Do all four checks. The visual check of POI 1 must come after the thermal check of POI 1; the rest can happen whenever."
    expect: *full_t1v1_s
  - id: h7-084
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Both POIs, both sensors. Before the RGB dog looks at either POI, the IR dog must have finished both, and never two dogs on one POI."
    expect: *tall_x
  - id: h7-085
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Both sensors at both POIs. At POI 2 do visual before thermal; at POI 1 the order is free."
    expect: *full_v2t2_s
  - id: h7-086
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "IR at both POIs, in any order, and after both of those, RGB at POI 1 only."
    expect: *no_v2_tall_s
  - id: h7-087
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Have the thermal dog and the camera dog check out the traffic cone, both heat and looks."
    expect: *p1_s
  - id: h7-088
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "IR + RGB at the ice bucket only."
    expect: *p2_s
  - id: h7-089
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual at the cone and at the ice bucket, only one robot at each of them at a time."
    expect: *full_x
  - id: h7-090
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Check the point at (12, 4) with both sensors."
    expect: *p1_s
  - id: h7-091
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermal on the farther point of interest and visual on the closer one."
    expect: *t2v1_s
  - id: h7-092
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "spot_ir -> poi_1, poi_2 (thermal). spot_rgb -> poi_1, poi_2 (visual)."
    expect: *full_s
  - id: h7-093
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Send the infrared Spot to the point that's about 21 m out, and nowhere else."
    expect: *t2_only
  - id: h7-094
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Both POIs, both modalities: the warm one (heat pad under the cone) and the cold one (bucket of ice)."
    expect: *full_s
  - id: h7-095
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Let the IR robot and the VLM robot each do their thing at point one and point two; only one of them on a point at a time."
    expect: *full_x
  - id: h7-096
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Visual check of the point out at (20, -6), please."
    expect: *v2_only
  - id: h7-097
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The first point of interest gets thermal, the second one gets thermal and visual."
    expect: *no_v1_s
  - id: h7-098
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Cone first, bucket second. Both sensors at each, and don't start on the bucket till the cone is all done."
    expect: *p1first_s
  - id: h7-099
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Heat pad location: IR only. Ice bucket: RGB only."
    expect: *t1v2_s
  - id: h7-100
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Use Spot-IR and Spot-RGB on the closest POI, one robot there at a time."
    expect: *p1_x
  - id: h7-101
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "the two places marked on the map (poi_1, poi_2): thermal and colour images at both"
    expect: *full_s
  - id: h7-102
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The hot target and the cold target: check both with both robots, one robot per target at a time."
    expect: *full_x
  - id: h7-103
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Have the robot that can't see heat look at the farther POI, and the robot that only sees heat look at the nearer one."
    expect: *t1v2_s
  - id: h7-104
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "pls IR+RGB at cone & ice bucket, IR first at each, 1 robot per poi max"
    expect: *tv_x
  - id: h7-105
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Ticket FLD-221. Scope: near POI (both sensors), then far POI (both sensors). Constraint: exclusive POI access. Notes: battery ok, sky clear."
    expect: *p1first_x
  - id: h7-106
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "As a scientist I'd like to compare the thermal signatures of both targets before we look at them visually, so: all the IR readings first, then the RGB pictures of both, and because the points are tight, only one robot at a point at a time."
    expect: *tall_x
  - id: h7-107
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Only the ice bucket: camera robot first, then the infrared robot, they can't both be there at once."
    expect: *p2_vt_x
  - id: h7-108
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Thermal: cone, bucket. Visual: cone only, after the cone's thermal. No occupancy rule."
    expect: *no_v2_t1v1_s
  - id: h7-109
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Hi team, could you have the two Spots characterize both POIs in both modalities? Sharing a POI is fine, but the RGB look at the far one should wait until the IR dog has done the near one."
    expect: *full_t1v2_s
  - id: h7-110
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Manager here. I need temperature and appearance for the farther POI first, and only after that the nearer POI, both modalities. Dogs can share."
    expect: *p2first_s
  - id: h7-111
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Visual of POI 1, then thermal of POI 2. Single robot per POI."
    expect: *v1t2_ord_x
  - id: h7-112
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "thermal dog does poi1 then poi2; rgb dog only poi2, after the thermal at poi2"
    expect: *no_v1_chain_s
  - id: h7-113
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "At both points, first the look with the colour camera, then the look with the heat camera; the two robots should never stand at the same point together."
    expect: *vt_x
  - id: h7-114
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Check the near POI with IR, check the far POI with IR, and when both IR checks are finished the RGB robot checks the far one. One robot per POI."
    expect: *no_v1_tall_x
  - id: h7-115
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Both robot go to the two POI and make their measure, thermal is before visual on the same POI, robots can be together on POI no problem."
    expect: *tv_s
  - id: h7-116
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Checklist: [ ] IR @ POI 1  [ ] RGB @ POI 1  [ ] IR @ POI 2  [ ] RGB @ POI 2. Do them in exactly this order, each one only after the previous is done."
    expect: *chain_s
  - id: h7-117
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "We only care about POI 2 today. IR then RGB, and please don't stack both dogs on it."
    expect: *p2_tv_x
  - id: h7-118
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Could the camera robot check both targets visually, the near one first? The IR robot does nothing today."
    expect: *vis_12_s
  - id: h7-119
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "thermal at both pois, poi 2 before poi 1, one robot per poi"
    expect: *therm_21_x
  - id: h7-120
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Because the heat pad cools down, do the thermal at the cone before anything else; after that the visual at the cone and both sensors at the ice bucket, in any order."
    expect: *t1first_s
  - id: h7-121
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog the two Spots down the lane, 3 m bounds, all the way to the end."
    expect: [*lf_12_3_a, *lf_12_3_b]
  - id: h7-122
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Spot A first. Alternate 3 m moves until 12 m."
    expect: *lf_12_3_a
  - id: h7-123
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 12m in 4m segments, alternating, B starts."
    expect: *lf_12_4_b
  - id: h7-124
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Both dogs to the end of the lane in 3 m steps, same time, no need to take turns."
    expect: *lf_12_3_free
  - id: h7-125
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Bounding overwatch to 6 m, 2 m bounds: one dog moves while the other holds, then swap. Left dog moves first."
    expect: *lf_6_2_a
  - id: h7-126
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Half the lane, 3 m at a time, alternating."
    expect: [*lf_6_3_a, *lf_6_3_b]
  - id: h7-127
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "spot_b go first, then spot_a, then spot_b again and so on, 2 m each move, until 12 m"
    expect: *lf_12_2_b
  - id: h7-128
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Move both robots 9 m down their lanes in 3 m increments, in parallel."
    expect: *lf_9_3_free
  - id: h7-129
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Right-lane robot leads off; take turns advancing 6 m at a time to the end of the lane."
    expect: *lf_12_6_b
  - id: h7-130
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog 8 m, 2 m per hop."
    expect: [*lf_8_2_a, *lf_8_2_b]
  - id: h7-131
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Spot Alpha, Spot Bravo: leapfrog in 4 m bounds to 12 m. Alpha moves first. Over."
    expect: *lf_12_4_a
  - id: h7-132
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "advance 12 m in 1.5 m segments, alternating, left one first"
    expect: *lf_12_1p5_a
  - id: h7-133
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Each robot does 3 segments of 4 m, alternating with the other; no preference who starts."
    expect: [*lf_12_4_a, *lf_12_4_b]
  - id: h7-134
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Go to the end of the lane in one go each, one after the other, spot_a first."
    expect: *lf_12_12_a
  - id: h7-135
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Both Spots advance to 10 m in 2.5 m segments; they don't have to wait for each other."
    expect: *lf_10_2p5_free
  - id: h7-136
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Ticket LF-07. Maneuver: leapfrog. Distance: 12 m. Segment: 3 m. First mover: spot_b."
    expect: *lf_12_3_b
  - id: h7-137
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "The two robot must advance until the middle of lane, every step 2 m, one robot and then the other robot, who begin is not important."
    expect: [*lf_6_2_a, *lf_6_2_b]
  - id: h7-138
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance the left and right Spots 12 m, 6 m per segment, simultaneously."
    expect: *lf_12_6_free
  - id: h7-139
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Could you take the robots down the lane 4 m at a time, taking turns, and stop at 8 m? The one in the right lane should move first because it has the better view."
    expect: *lf_8_4_b
  - id: h7-140
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "one moves 3m, other moves 3m, repeat until both at 9m"
    expect: [*lf_9_3_a, *lf_9_3_b]
  - id: h7-141
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog down the lane in 2 m segments, starting with the robot on the left."
    expect: *lf_12_2_a
  - id: h7-142
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Both robots to 4 m, 1 m at a time, taking turns; spot_a goes first."
    expect: *lf_4_1_a
  - id: h7-143
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "I want each Spot to do four 3 m legs, alternating between them."
    expect: [*lf_12_3_a, *lf_12_3_b]
  - id: h7-144
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance down the lane in 3 m segments."
    expect: *lf_12_3_free
  - id: h7-145
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Get both dogs to the 6 m mark, 3 m steps, no turn-taking needed. Weather's fine, ground is dry."
    expect: *lf_6_3_free
  - id: h7-146
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog to the end, 6 m hops, whichever robot goes first."
    expect: [*lf_12_6_a, *lf_12_6_b]
  - id: h7-147
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "sopt b first pls, leapfrog 2m, up to 8m"
    expect: *lf_8_2_b
  - id: h7-148
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Alternate the two quadrupeds in 5 m bounds out to 10 m, the left one starting."
    expect: *lf_10_5_a
  - id: h7-149
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 12 m. Segment length 4 m. Robots move independently."
    expect: *lf_12_4_free
  - id: h7-150
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "The right-lane Spot and the left-lane Spot should leapfrog each other, 1.5 m at a time, until they reach the end of the lane. Start with the right-lane one, the left lane has a puddle near the start."
    expect: *lf_12_1p5_b
