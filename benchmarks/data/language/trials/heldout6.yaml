# Held-out set 6 of phrasings of the paper's two hardware trials (format fleet-phrasings/1):
# the cross-modal inspection of two points of interest by Spot-IR and Spot-RGB, and the leapfrog
# advance of two Spots in parallel lanes. Each item gives the task graph its instruction means.
#
# items: a list; each item has
#   id        unique string (h6-001 .. h6-150)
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
# corpus files (only the format header of held-out set 4, the paper, the two team files and a
# format checker that never runs the parser were read), and never run through the parser; to be
# measured once on finished code.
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
# no suffix: either robot may start).
format: fleet-phrasings/1
shapes:
  full_x: &full_x {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
  full_s: &full_s {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
  p1_x: &p1_x {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": true, "order": []}
  p1_s: &p1_s {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": []}
  p2_x: &p2_x {"tasks": [{"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
  p2_s: &p2_s {"tasks": [{"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
  therm_s: &therm_s {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
  therm_x: &therm_x {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
  vis_s: &vis_s {"tasks": [{"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
  vis_x: &vis_x {"tasks": [{"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
  tv_x: &tv_x {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": [["t1", "v1"], ["t2", "v2"]]}
  tv_s: &tv_s {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["t1", "v1"], ["t2", "v2"]]}
  vt_x: &vt_x {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": [["v1", "t1"], ["v2", "t2"]]}
  vt_s: &vt_s {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["v1", "t1"], ["v2", "t2"]]}
  p1first_x: &p1first_x {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": [["t1", "t2"], ["t1", "v2"], ["v1", "t2"], ["v1", "v2"]]}
  p1first_s: &p1first_s {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["t1", "t2"], ["t1", "v2"], ["v1", "t2"], ["v1", "v2"]]}
  p2first_x: &p2first_x {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": [["t2", "t1"], ["v2", "t1"], ["t2", "v1"], ["v2", "v1"]]}
  p2first_s: &p2first_s {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["t2", "t1"], ["v2", "t1"], ["t2", "v1"], ["v2", "v1"]]}
  tall_x: &tall_x {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": [["t1", "v1"], ["t1", "v2"], ["t2", "v1"], ["t2", "v2"]]}
  tall_s: &tall_s {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["t1", "v1"], ["t1", "v2"], ["t2", "v1"], ["t2", "v2"]]}
  vall_x: &vall_x {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": [["v1", "t1"], ["v2", "t1"], ["v1", "t2"], ["v2", "t2"]]}
  vall_s: &vall_s {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["v1", "t1"], ["v2", "t1"], ["v1", "t2"], ["v2", "t2"]]}
  lf_12_3_a: &lf_12_3_a {"tasks": [{"key": "a1", "requires": [], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "a2", "requires": [], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "a3", "requires": [], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "a4", "requires": [], "robots": ["spot_a"], "location": "a_4"}, {"key": "b1", "requires": [], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "b2", "requires": [], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "b3", "requires": [], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "b4", "requires": [], "robots": ["spot_b"], "location": "b_4"}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"], ["b3", "a4"], ["a4", "b4"]]}
  lf_12_3_b: &lf_12_3_b {"tasks": [{"key": "a1", "requires": [], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "a2", "requires": [], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "a3", "requires": [], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "a4", "requires": [], "robots": ["spot_a"], "location": "a_4"}, {"key": "b1", "requires": [], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "b2", "requires": [], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "b3", "requires": [], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "b4", "requires": [], "robots": ["spot_b"], "location": "b_4"}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"], ["a3", "b4"], ["b4", "a4"]]}
  lf_12_3: &lf_12_3 [*lf_12_3_a, *lf_12_3_b]
  lf_12_4_a: &lf_12_4_a {"tasks": [{"key": "a1", "requires": [], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "a2", "requires": [], "robots": ["spot_a"], "at": [8, 1.5]}, {"key": "a3", "requires": [], "robots": ["spot_a"], "location": "a_4"}, {"key": "b1", "requires": [], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "b2", "requires": [], "robots": ["spot_b"], "at": [8, -1.5]}, {"key": "b3", "requires": [], "robots": ["spot_b"], "location": "b_4"}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"]]}
  lf_12_4_b: &lf_12_4_b {"tasks": [{"key": "a1", "requires": [], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "a2", "requires": [], "robots": ["spot_a"], "at": [8, 1.5]}, {"key": "a3", "requires": [], "robots": ["spot_a"], "location": "a_4"}, {"key": "b1", "requires": [], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "b2", "requires": [], "robots": ["spot_b"], "at": [8, -1.5]}, {"key": "b3", "requires": [], "robots": ["spot_b"], "location": "b_4"}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"]]}
  lf_12_4: &lf_12_4 [*lf_12_4_a, *lf_12_4_b]
  lf_12_6_a: &lf_12_6_a {"tasks": [{"key": "a1", "requires": [], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "a2", "requires": [], "robots": ["spot_a"], "location": "a_4"}, {"key": "b1", "requires": [], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "b2", "requires": [], "robots": ["spot_b"], "location": "b_4"}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"]]}
  lf_12_6_b: &lf_12_6_b {"tasks": [{"key": "a1", "requires": [], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "a2", "requires": [], "robots": ["spot_a"], "location": "a_4"}, {"key": "b1", "requires": [], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "b2", "requires": [], "robots": ["spot_b"], "location": "b_4"}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"]]}
  lf_12_6: &lf_12_6 [*lf_12_6_a, *lf_12_6_b]
  lf_12_2_a: &lf_12_2_a {"tasks": [{"key": "a1", "requires": [], "robots": ["spot_a"], "at": [2, 1.5]}, {"key": "a2", "requires": [], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "a3", "requires": [], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "a4", "requires": [], "robots": ["spot_a"], "at": [8, 1.5]}, {"key": "a5", "requires": [], "robots": ["spot_a"], "at": [10, 1.5]}, {"key": "a6", "requires": [], "robots": ["spot_a"], "location": "a_4"}, {"key": "b1", "requires": [], "robots": ["spot_b"], "at": [2, -1.5]}, {"key": "b2", "requires": [], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "b3", "requires": [], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "b4", "requires": [], "robots": ["spot_b"], "at": [8, -1.5]}, {"key": "b5", "requires": [], "robots": ["spot_b"], "at": [10, -1.5]}, {"key": "b6", "requires": [], "robots": ["spot_b"], "location": "b_4"}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"], ["b3", "a4"], ["a4", "b4"], ["b4", "a5"], ["a5", "b5"], ["b5", "a6"], ["a6", "b6"]]}
  lf_12_2_b: &lf_12_2_b {"tasks": [{"key": "a1", "requires": [], "robots": ["spot_a"], "at": [2, 1.5]}, {"key": "a2", "requires": [], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "a3", "requires": [], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "a4", "requires": [], "robots": ["spot_a"], "at": [8, 1.5]}, {"key": "a5", "requires": [], "robots": ["spot_a"], "at": [10, 1.5]}, {"key": "a6", "requires": [], "robots": ["spot_a"], "location": "a_4"}, {"key": "b1", "requires": [], "robots": ["spot_b"], "at": [2, -1.5]}, {"key": "b2", "requires": [], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "b3", "requires": [], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "b4", "requires": [], "robots": ["spot_b"], "at": [8, -1.5]}, {"key": "b5", "requires": [], "robots": ["spot_b"], "at": [10, -1.5]}, {"key": "b6", "requires": [], "robots": ["spot_b"], "location": "b_4"}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"], ["a3", "b4"], ["b4", "a4"], ["a4", "b5"], ["b5", "a5"], ["a5", "b6"], ["b6", "a6"]]}
  lf_12_2: &lf_12_2 [*lf_12_2_a, *lf_12_2_b]
  lf_9_3_a: &lf_9_3_a {"tasks": [{"key": "a1", "requires": [], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "a2", "requires": [], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "a3", "requires": [], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b1", "requires": [], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "b2", "requires": [], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "b3", "requires": [], "robots": ["spot_b"], "at": [9, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"]]}
  lf_9_3_b: &lf_9_3_b {"tasks": [{"key": "a1", "requires": [], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "a2", "requires": [], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "a3", "requires": [], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b1", "requires": [], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "b2", "requires": [], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "b3", "requires": [], "robots": ["spot_b"], "at": [9, -1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"]]}
  lf_9_3: &lf_9_3 [*lf_9_3_a, *lf_9_3_b]
  lf_8_2_a: &lf_8_2_a {"tasks": [{"key": "a1", "requires": [], "robots": ["spot_a"], "at": [2, 1.5]}, {"key": "a2", "requires": [], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "a3", "requires": [], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "a4", "requires": [], "robots": ["spot_a"], "at": [8, 1.5]}, {"key": "b1", "requires": [], "robots": ["spot_b"], "at": [2, -1.5]}, {"key": "b2", "requires": [], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "b3", "requires": [], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "b4", "requires": [], "robots": ["spot_b"], "at": [8, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"], ["b3", "a4"], ["a4", "b4"]]}
  lf_8_2_b: &lf_8_2_b {"tasks": [{"key": "a1", "requires": [], "robots": ["spot_a"], "at": [2, 1.5]}, {"key": "a2", "requires": [], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "a3", "requires": [], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "a4", "requires": [], "robots": ["spot_a"], "at": [8, 1.5]}, {"key": "b1", "requires": [], "robots": ["spot_b"], "at": [2, -1.5]}, {"key": "b2", "requires": [], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "b3", "requires": [], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "b4", "requires": [], "robots": ["spot_b"], "at": [8, -1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"], ["a3", "b4"], ["b4", "a4"]]}
  lf_8_2: &lf_8_2 [*lf_8_2_a, *lf_8_2_b]
  lf_6_3_a: &lf_6_3_a {"tasks": [{"key": "a1", "requires": [], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "a2", "requires": [], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b1", "requires": [], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "b2", "requires": [], "robots": ["spot_b"], "at": [6, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"]]}
  lf_6_3_b: &lf_6_3_b {"tasks": [{"key": "a1", "requires": [], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "a2", "requires": [], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b1", "requires": [], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "b2", "requires": [], "robots": ["spot_b"], "at": [6, -1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"]]}
  lf_6_3: &lf_6_3 [*lf_6_3_a, *lf_6_3_b]
  lf_6_2_a: &lf_6_2_a {"tasks": [{"key": "a1", "requires": [], "robots": ["spot_a"], "at": [2, 1.5]}, {"key": "a2", "requires": [], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "a3", "requires": [], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b1", "requires": [], "robots": ["spot_b"], "at": [2, -1.5]}, {"key": "b2", "requires": [], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "b3", "requires": [], "robots": ["spot_b"], "at": [6, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"]]}
  lf_6_2_b: &lf_6_2_b {"tasks": [{"key": "a1", "requires": [], "robots": ["spot_a"], "at": [2, 1.5]}, {"key": "a2", "requires": [], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "a3", "requires": [], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b1", "requires": [], "robots": ["spot_b"], "at": [2, -1.5]}, {"key": "b2", "requires": [], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "b3", "requires": [], "robots": ["spot_b"], "at": [6, -1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"]]}
  lf_6_2: &lf_6_2 [*lf_6_2_a, *lf_6_2_b]
  lf_12_3_free: &lf_12_3_free {"tasks": [{"key": "a1", "requires": [], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "a2", "requires": [], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "a3", "requires": [], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "a4", "requires": [], "robots": ["spot_a"], "location": "a_4"}, {"key": "b1", "requires": [], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "b2", "requires": [], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "b3", "requires": [], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "b4", "requires": [], "robots": ["spot_b"], "location": "b_4"}], "exclusive": false, "order": [["a1", "a2"], ["a2", "a3"], ["a3", "a4"], ["b1", "b2"], ["b2", "b3"], ["b3", "b4"]]}
  lf_12_4_free: &lf_12_4_free {"tasks": [{"key": "a1", "requires": [], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "a2", "requires": [], "robots": ["spot_a"], "at": [8, 1.5]}, {"key": "a3", "requires": [], "robots": ["spot_a"], "location": "a_4"}, {"key": "b1", "requires": [], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "b2", "requires": [], "robots": ["spot_b"], "at": [8, -1.5]}, {"key": "b3", "requires": [], "robots": ["spot_b"], "location": "b_4"}], "exclusive": false, "order": [["a1", "a2"], ["a2", "a3"], ["b1", "b2"], ["b2", "b3"]]}
  lf_12_2_free: &lf_12_2_free {"tasks": [{"key": "a1", "requires": [], "robots": ["spot_a"], "at": [2, 1.5]}, {"key": "a2", "requires": [], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "a3", "requires": [], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "a4", "requires": [], "robots": ["spot_a"], "at": [8, 1.5]}, {"key": "a5", "requires": [], "robots": ["spot_a"], "at": [10, 1.5]}, {"key": "a6", "requires": [], "robots": ["spot_a"], "location": "a_4"}, {"key": "b1", "requires": [], "robots": ["spot_b"], "at": [2, -1.5]}, {"key": "b2", "requires": [], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "b3", "requires": [], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "b4", "requires": [], "robots": ["spot_b"], "at": [8, -1.5]}, {"key": "b5", "requires": [], "robots": ["spot_b"], "at": [10, -1.5]}, {"key": "b6", "requires": [], "robots": ["spot_b"], "location": "b_4"}], "exclusive": false, "order": [["a1", "a2"], ["a2", "a3"], ["a3", "a4"], ["a4", "a5"], ["a5", "a6"], ["b1", "b2"], ["b2", "b3"], ["b3", "b4"], ["b4", "b5"], ["b5", "b6"]]}
items:
  - id: h6-001
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual characterisation of both points of interest, with no more than one robot at any POI at a time."
    expect: *full_x
  - id: h6-002
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Requesting: IR survey + RGB survey of poi_1 and poi_2. Single occupancy at each POI."
    expect: *full_x
  - id: h6-003
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Objective: complete thermal and visual assessment of POI 1 and POI 2. Constraint: one-robot-per-POI occupancy at all times."
    expect: *full_x
  - id: h6-004
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Need a heat-signature check and a camera inspection at each of the two points of interest. Sharing a point is fine."
    expect: *full_s
  - id: h6-005
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Temperature analysis and colour-image analysis of point of interest 1 only, with exclusive access to that site for whichever robot is working there."
    expect: *p1_x
  - id: h6-006
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Visual inspection of poi_2, thermal inspection of poi_2. No simultaneous presence of both robots there."
    expect: *p2_x
  - id: h6-007
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Today's task: the thermographic survey of both POIs. Nothing else."
    expect: *therm_s
  - id: h6-008
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "A visual documentation pass (RGB) of both points of interest is what I need."
    expect: *vis_s
  - id: h6-009
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Goal: dual-modality characterisation (IR and RGB) of the two POIs. Concurrent occupancy of a POI: not allowed."
    expect: *full_x
  - id: h6-010
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "thermal + visual QA at poi_1 and at poi_2, exclusive use of each poi"
    expect: *full_x
  - id: h6-011
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "A complete characterisation -- heat and appearance -- of point of interest number two, without any overlap of the robots at that point."
    expect: *p2_x
  - id: h6-012
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Mission: heat mapping of POI 1 and POI 2, plus a visual check of POI 1. Simultaneous presence of both robots at a POI is acceptable."
    expect: {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": []}
  - id: h6-013
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Please arrange the thermal examination and the visual examination of both POIs. Co-location of the two robots at a POI is permitted."
    expect: *full_s
  - id: h6-014
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Visual and infrared analysis of each point of interest; avoidance of double occupancy at any point."
    expect: *full_x
  - id: h6-015
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "The thermal reading at poi_1 and the visual reading at poi_2 -- those two only."
    expect: {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
  - id: h6-016
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Dual inspection (thermal and visual) of the nearer point of interest, with exclusive access for one robot at a time."
    expect: *p1_x
  - id: h6-017
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Required deliverables: an IR assessment and an RGB assessment for every POI. Restriction: at most one robot's presence per POI at any moment."
    expect: *full_x
  - id: h6-018
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Use the IR camera and the RGB camera on both POIs. Only one robot at a POI at once."
    expect: *full_x
  - id: h6-019
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Point the thermal imager at poi_1 and poi_2, and get the colour camera on them as well; no two robots at the same point simultaneously."
    expect: *full_x
  - id: h6-020
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "spot_ir: temperature read at POI 1 and POI 2. spot_rgb: photos + VLM description of POI 1 and POI 2. They may share a POI."
    expect: *full_s
  - id: h6-021
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Have Spot-IR scan both points of interest for heat. That's all."
    expect: *therm_s
  - id: h6-022
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Send the RGB Spot to look at point of interest 2, and the infrared Spot to look at point of interest 2 too; one robot at that spot at a time."
    expect: *p2_x
  - id: h6-023
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "I need thermal imagery and ordinary camera imagery of poi_1. Don't put both robots there at the same moment."
    expect: *p1_x
  - id: h6-024
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Check both POIs with the heat camera and with the vision model, never two robots at one POI together."
    expect: *full_x
  - id: h6-025
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Let the vision-language model tell us what POI 1 and POI 2 look like, and let the IR camera tell us how hot they are. No restriction on sharing a POI."
    expect: *full_s
  - id: h6-026
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "get IR readings of poi 2 and RGB shots of poi 1"
    expect: {"tasks": [{"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": []}
  - id: h6-027
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Measure the surface temperature at POI 1 with the infrared sensor, and run visual question answering at POI 2."
    expect: {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
  - id: h6-028
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Using both of our sensing modalities, infrared and RGB, inspect each point of interest; at most one Spot per point at any moment."
    expect: *full_x
  - id: h6-029
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Visually check poi_1 and poi_2 with the RGB robot. Exclusive access per POI."
    expect: *vis_x
  - id: h6-030
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Could the thermal robot and the camera robot each inspect both POIs? They should never be at the same POI together, please."
    expect: *full_x
  - id: h6-031
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "heat check AND eyes-on check at both POIs, one bot per POI at a time"
    expect: *full_x
  - id: h6-032
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Use the IR unit for a temperature survey of the two POIs and the RGB unit for a visual survey of the first one only; the robots can overlap at a POI."
    expect: {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": []}
  - id: h6-033
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Run thermal_qa and visual_qa at both points of interest with exclusive POI access."
    expect: *full_x
  - id: h6-034
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Take a thermogram of each point of interest and a colour photograph of each point of interest. Two robots at the same point is OK."
    expect: *full_s
  - id: h6-035
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Inspect each POI visually and thermally; at most one robot per POI at a time."
    expect: *full_x
  - id: h6-036
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Characterise all of the points of interest in both modalities, allowing no more than one robot at a POI at a time."
    expect: *full_x
  - id: h6-037
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Every point of interest needs a thermal and a visual check. Robots must not share a point of interest at the same time."
    expect: *full_x
  - id: h6-038
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Only poi_2 -- thermal and visual. Exclusive access."
    expect: *p2_x
  - id: h6-039
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Just the first point of interest, please: both a heat scan and a visual scan, with one robot at a time at it."
    expect: *p1_x
  - id: h6-040
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Thermal at both POIs, visual at neither."
    expect: *therm_s
  - id: h6-041
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Both sensors, both POIs, one robot per POI at a time."
    expect: *full_x
  - id: h6-042
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Look at the two points of interest with each of the two cameras. Sharing is allowed."
    expect: *full_s
  - id: h6-043
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "All four inspections (IR and RGB at POI 1 and at POI 2), no two of them at the same POI concurrently."
    expect: *full_x
  - id: h6-044
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Do a visual check of every POI and a thermal check of poi_1 alone."
    expect: {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
  - id: h6-045
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Each of the two POIs gets exactly one thermal and one visual inspection; don't overlap robots at a POI."
    expect: *full_x
  - id: h6-046
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Visual inspection at both points of interest; no thermal work is needed anywhere."
    expect: *vis_s
  - id: h6-047
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Inspect a single point of interest, poi_1, with both sensors. It's fine if both robots are there at once."
    expect: *p1_s
  - id: h6-048
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual data from each POI, and none of the POIs shared by two robots at the same time."
    expect: *full_x
  - id: h6-049
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Characterise both POIs with both modalities; there's no limit on how many robots can be at a POI."
    expect: *full_s
  - id: h6-050
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Examine every POI thermally and every POI visually, with only one robot working at each point at a time."
    expect: *full_x
  - id: h6-051
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Neither POI should ever host both robots at once. Collect infrared and RGB data at each of them."
    expect: *full_x
  - id: h6-052
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermally and visually inspect poi_1 and poi_2. At each POI the robots must take turns."
    expect: *full_x
  - id: h6-053
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Inspect both POIs with IR and RGB. Never let the two robots occupy the same POI simultaneously."
    expect: *full_x
  - id: h6-054
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Inspect both POIs thermally and visually, and keep the robots from crowding a POI."
    expect: *full_x
  - id: h6-055
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual inspection of both points of interest. Both robots can work at the same POI at the same time, no problem."
    expect: *full_s
  - id: h6-056
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Characterise POI 1 and POI 2 in IR and RGB. A POI is single-occupancy: if one robot is there, the other waits."
    expect: *full_x
  - id: h6-057
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Do IR and visual QA on both points of interest -- no need for the robots to wait for each other, they can share a POI."
    expect: *full_s
  - id: h6-058
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both points of interest with the additional constraint that only one robot can analyse a point of interest at a time."
    expect: *full_x
  - id: h6-059
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Inspect both POIs thermally and visually. Each POI is a one-robot zone."
    expect: *full_x
  - id: h6-060
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Scan poi_1 and poi_2 with both sensors, and don't let the robots work side by side at a POI."
    expect: *full_x
  - id: h6-061
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Inspect both POIs (IR + RGB). Spot-IR and Spot-RGB should stay apart: never at the same POI at the same time."
    expect: *full_x
  - id: h6-062
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Both POIs, both modalities. Concurrent work at a POI is allowed."
    expect: *full_s
  - id: h6-063
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "visual+thermal on both pois. mutual exclusion per poi."
    expect: *full_x
  - id: h6-064
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Characterise the two points of interest thermally and visually. Whichever robot reaches a POI second waits until the first one has left."
    expect: *full_x
  - id: h6-065
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Inspect point of interest 1 thermally and visually, one robot at a time there."
    expect: *p1_x
  - id: h6-066
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Inspect point of interest 2 with both sensors; the robots are allowed to be there together."
    expect: *p2_s
  - id: h6-067
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual characterisation of both POIs is required. There is room for only one robot at each POI."
    expect: *full_x
  - id: h6-068
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Inspect both points of interest with the IR and the RGB cameras. No exclusivity constraints apply."
    expect: *full_s
  - id: h6-069
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "At each POI, do the thermal inspection before the visual one. Both POIs. One robot per POI at a time."
    expect: *tv_x
  - id: h6-070
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Visually inspect both POIs, and thermally inspect each POI only after its visual inspection is done."
    expect: *vt_s
  - id: h6-071
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Finish everything at poi_1 (IR and RGB) before starting anything at poi_2. One robot at a time per POI."
    expect: *p1first_x
  - id: h6-072
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Start with POI 2: thermal and visual there, and once both are done, thermal and visual at POI 1. Never two robots at one POI."
    expect: *p2first_x
  - id: h6-073
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "The thermal checks of both POIs must all be finished before any visual check begins; then do the visual checks of both."
    expect: *tall_s
  - id: h6-074
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Inspect both POIs thermally and visually, in any order you like; only one robot at a POI at a time."
    expect: *full_x
  - id: h6-075
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "First the RGB pass over both POIs, then the IR pass over both POIs."
    expect: *vall_s
  - id: h6-076
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal at poi_1 has to come before visual at poi_2. Also do thermal at poi_2 and visual at poi_1, with no other ordering. Exclusive POI access."
    expect: {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": [["t1", "v2"]]}
  - id: h6-077
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Do the IR and RGB inspections of both POIs. The visual look at each POI should follow the thermal look at that same POI."
    expect: *tv_s
  - id: h6-078
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Inspect poi_1 with both sensors, IR first and RGB second, one robot at a time."
    expect: {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": true, "order": [["t1", "v1"]]}
  - id: h6-079
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "POI 2 only: before the RGB robot looks at it, the IR robot must have finished there."
    expect: {"tasks": [{"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["t2", "v2"]]}
  - id: h6-080
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "The order doesn't matter -- thermal then visual or visual then thermal -- but two robots may never be at one POI together. Cover both POIs."
    expect: *full_x
  - id: h6-081
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Leave the thermal imaging of poi_2 for last: it starts only after the visual and thermal at poi_1 and the visual at poi_2 are complete."
    expect: {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["t1", "t2"], ["v1", "t2"], ["v2", "t2"]]}
  - id: h6-082
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Get the visual done at POI 1 and POI 2 first; the thermal work at both can start after that. Keep to one robot per POI."
    expect: *vall_x
  - id: h6-083
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual inspection of both POIs, finishing the far POI before beginning the near one."
    expect: *p2first_s
  - id: h6-084
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Do POI 1 and then POI 2, each with IR and RGB, and at each POI have the IR go before the RGB."
    expect: {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["t1", "t2"], ["t1", "v2"], ["v1", "t2"], ["v1", "v2"], ["t1", "v1"], ["t2", "v2"]]}
  - id: h6-085
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "There are two points of interest. Inspect each of them thermally and visually. Only one robot at a time may be at any of them."
    expect: *full_x
  - id: h6-086
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Take a thermal reading at poi_1. Then do the same at poi_2."
    expect: {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": [["t1", "t2"]]}
  - id: h6-087
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Look at POI 1 with the RGB camera. Do the same with the IR camera. Don't have both robots there together."
    expect: *p1_x
  - id: h6-088
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Inspect poi_2 with the IR robot and with the RGB robot. The same goes for poi_1. Neither point may be shared at once."
    expect: *full_x
  - id: h6-089
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "POI 1 and POI 2 both need inspecting: the former with the IR camera only, the latter with both cameras."
    expect: {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
  - id: h6-090
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Inspect POI 2 visually. Afterwards, inspect it thermally."
    expect: {"tasks": [{"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": [["v2", "t2"]]}
  - id: h6-091
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Spot-IR should characterise both POIs. Spot-RGB should too. They must not be at the same one at the same time."
    expect: *full_x
  - id: h6-092
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Here's the job: thermal and visual at the nearer POI. After that's complete, repeat it at the other one. One robot per POI at a time."
    expect: *p1first_x
  - id: h6-093
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Scan both points of interest in infrared. Photograph each of them as well, but only after that one has been scanned."
    expect: *tv_s
  - id: h6-094
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The IR robot has one job: poi_1. The RGB robot also has one job: the same POI. Keep them from overlapping there."
    expect: *p1_x
  - id: h6-095
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Point of interest 1 needs a thermal check. So does point of interest 2. Both also need a visual check. Sharing a POI is fine."
    expect: *full_s
  - id: h6-096
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Do a visual inspection of poi_1 and poi_2. Once it's done at poi_2, run a thermal inspection there too."
    expect: {"tasks": [{"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": [["v2", "t2"]]}
  - id: h6-097
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Inspect POI 1 and POI 2 with both sensors. Don't start on the latter until the former is completely finished."
    expect: *p1first_s
  - id: h6-098
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The point at (12, 4) and the one at (20, -6): characterise both with IR and RGB. Just one robot at a time at each of these."
    expect: *full_x
  - id: h6-099
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermal inspection of poi_2 is needed. The visual one, too. Don't let the robots overlap there."
    expect: *p2_x
  - id: h6-100
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "We have two robots and two POIs. Each robot should inspect each POI with its own sensor, and a POI can only host one of them at a time."
    expect: *full_x
  - id: h6-101
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Protocol: (1) IR characterisation of POI 1 and POI 2; (2) RGB characterisation of the same two POIs, each only after the IR step at that POI; (3) at no time may two robots occupy the same POI."
    expect: *tv_x
  - id: h6-102
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "pls do the far POI first (both cams), then the near one. one robot per POI max"
    expect: *p2first_x
  - id: h6-103
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Ticket: inspect poi_2 thermally, poi_1 visually and poi_1 thermally. Acceptance: the visual at poi_1 must follow the thermal at poi_1; single occupancy per POI."
    expect: {"tasks": [{"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}], "exclusive": true, "order": [["t1", "v1"]]}
  - id: h6-104
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Hello, could you please get the IR robot to check the temperature at both points, and afterwards, only when both thermal checks are done, have the camera robot look at both points? They can share a point."
    expect: *tall_s
  - id: h6-105
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Please the robots inspect point 1 and point 2 with the thermal and with the camera, but not two robots in same point in same time, and the camera go first in every point."
    expect: *vt_x
  - id: h6-106
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "okay so both points of interest thermal and visual comma start with point one and finish it fully before point two period no two robots at a point at once"
    expect: *p1first_x
  - id: h6-107
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Only the nearer POI, thermal first then visual, and the robots can be there together."
    expect: {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": [["t1", "v1"]]}
  - id: h6-108
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Check POI 2 with both sensors and POI 1 with only the RGB camera; never two robots at one POI; POI 2's thermal check has to be done before anything happens at POI 1."
    expect: {"tasks": [{"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": true, "order": [["t2", "v1"]]}
  - id: h6-109
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Thermal + visual at each POI, any order, sharing allowed."
    expect: *full_s
  - id: h6-110
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Engineer note: spot_rgb does visual QA at poi_1, poi_2; spot_ir does thermal QA at poi_1, poi_2; all thermal QA complete before any visual QA; mutual exclusion at each POI."
    expect: *tall_x
  - id: h6-111
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "I'd like POI 1 (the heat pad under the cone) and POI 2 (the ice bucket) characterised thermally and visually. Visual before thermal at the ice bucket only. One robot at a time per POI."
    expect: {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": [["v2", "t2"]]}
  - id: h6-112
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Inspect each POI in IR and RGB, one robot per POI at a time, and don't touch POI 1 until POI 2 is totally finished."
    expect: *p2first_x
  - id: h6-113
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Visual inspection of the point about 12.6 m from home and thermal inspection of the point about 21 m from home, in that order."
    expect: {"tasks": [{"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": [["v1", "t2"]]}
  - id: h6-114
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Goal: both POIs, both modalities. Rules: a POI hosts one robot at a time; at POI 1, RGB before IR; at POI 2, IR before RGB."
    expect: {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": [["v1", "t1"], ["t2", "v2"]]}
  - id: h6-115
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Spot-IR: POI 1, then POI 2. Spot-RGB: POI 1, then POI 2. No exclusivity needed."
    expect: {"tasks": [{"key": "t1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "v1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "t2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "v2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["t1", "t2"], ["v1", "v2"]]}
  - id: h6-116
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual characterisation of the first point of interest, then the same for the second; for space reasons a POI can take only one robot at a time."
    expect: *p1first_x
  - id: h6-117
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog the two Spots to the end of the lane in 3 m bounds."
    expect: *lf_12_3
  - id: h6-118
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Bounding overwatch down the lane, 3 m per bound, spot_a moves first."
    expect: *lf_12_3_a
  - id: h6-119
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 12 m in alternating 4 m segments; spot_b leads."
    expect: *lf_12_4_b
  - id: h6-120
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Take turns moving the robots forward 6 m at a time until they reach the end of the lane."
    expect: *lf_12_6
  - id: h6-121
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Alternate the Spots down the 12 m lane, four bounds each."
    expect: *lf_12_3
  - id: h6-122
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog 9 m in 3 m hops, starting with the left-lane robot."
    expect: *lf_9_3_a
  - id: h6-123
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Move up 8 m using 2 m leapfrog segments. Spot B goes first."
    expect: *lf_8_2_b
  - id: h6-124
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Both robots advance to the 12 m mark in 3 m steps, independently -- no need to wait for each other."
    expect: *lf_12_3_free
  - id: h6-125
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Bound forward in turns, 2 m per move, all the way to the end of the lane; the right-lane Spot starts."
    expect: *lf_12_2_b
  - id: h6-126
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "spot_a covers while spot_b moves, then they swap; 3 m bounds to the end of the lane; spot_b makes the first move."
    expect: *lf_12_3_b
  - id: h6-127
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Overwatch advance over half the lane, 3 m bounds, alternating."
    expect: *lf_6_3
  - id: h6-128
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Split the lane into three equal bounds per robot and leapfrog to the end."
    expect: *lf_12_4
  - id: h6-129
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Please advance the pair down the lane by alternating moves of 4 m, with spot_a making the first move."
    expect: *lf_12_4_a
  - id: h6-130
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog 6 m in 2 m segments."
    expect: *lf_6_2
  - id: h6-131
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Alternating advance: robot A, then robot B, then A again, then B again, each move 6 m, to the end of the 12 m lane."
    expect: *lf_12_6_a
  - id: h6-132
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Each Spot goes to the end of its lane in 4 m steps; they may move at the same time."
    expect: *lf_12_4_free
  - id: h6-133
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 12 m in 3 m segments, taking turns so that only one Spot moves at a time."
    expect: *lf_12_3
  - id: h6-134
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "leapfrog 12m, 6 segments of 2m per robot, B first"
    expect: *lf_12_2_b
  - id: h6-135
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "I'd like the robots to leapfrog to the end of the lane, each bound being a quarter of the lane."
    expect: *lf_12_3
  - id: h6-136
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Move 9 m down the lane in 3 m leaps, alternating; spot_b should not be the one to start."
    expect: *lf_9_3_a
  - id: h6-137
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance the team the full lane length. Each robot should bound 3 m, wait for its partner to bound 3 m, and so on. The left robot starts."
    expect: *lf_12_3_a
  - id: h6-138
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Do a bounding overwatch to the 12 m point with two bounds per robot."
    expect: *lf_12_6
  - id: h6-139
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 12 m in 3 m segments, alternating between the two robots."
    expect: *lf_12_3
  - id: h6-140
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Alternate 2 m bounds until both Spots are 8 m down the lane, with the left-lane Spot moving first."
    expect: *lf_8_2_a
  - id: h6-141
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Let spot_b lead off; the two then alternate 4 m advances up to the 12 m line."
    expect: *lf_12_4_b
  - id: h6-142
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "One robot advances 3 m while the other holds, then they switch roles; repeat until both have covered 6 m."
    expect: *lf_6_3
  - id: h6-143
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Ticket: leapfrog maneuver, lane length 12 m, segment length 6 m, first mover spot_b."
    expect: *lf_12_6_b
  - id: h6-144
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Send both Spots down their lanes to the end in 2 m increments, each at its own pace (no turn-taking)."
    expect: *lf_12_2_free
  - id: h6-145
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog forward 3 m at a time until the end of the lane. Either robot may go first."
    expect: *lf_12_3
  - id: h6-146
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Alternating 3 m segments to the far end of the lane, starting with spot_a."
    expect: *lf_12_3_a
  - id: h6-147
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "robots leapfrog nine meters three meter segments right lane robot first"
    expect: *lf_9_3_b
  - id: h6-148
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Cover 6 m with alternating bounds, three bounds per robot."
    expect: *lf_6_2
  - id: h6-149
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog to the end of the lane. Spot B moves first, in 3 m bounds; Spot A then answers each bound with a 3 m bound of its own."
    expect: *lf_12_3_b
  - id: h6-150
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "The two robot go forward by turn, every time 4 metre, until finish the lane, first is spot_a."
    expect: *lf_12_4_a
