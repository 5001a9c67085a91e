# Held-out set 5 of phrasings of the paper's two hardware trials (format fleet-phrasings/1):
# the cross-modal inspection of two points of interest by Spot-IR and Spot-RGB, and the leapfrog
# advance of two Spots in parallel lanes. Each item gives the task graph its instruction means.
#
# items: a list; each item has
#   id        unique string (h5-001 .. h5-150)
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
# Sealed: written by hand without reading the parser, its tests, its documentation, its results
# or any other phrasing corpus (only the format header of held-out set 4, the paper and the two
# team files were read), and never run through the parser; checked for format only (by
# check_trials.py, which never runs the parser); to be measured once on finished code.
# Every item was kept only if a careful human reader would agree on its single graph (or, for
# leapfrog without a named first robot, the pair of graphs).
#
# shapes: task graphs shared by several items (YAML anchors).
# Cross-modal: t1/v1 thermal/visual at poi_1, t2/v2 at poi_2; "nearer"/"closer" and "farther" POI
# are measured from home, where both robots start (poi_1 is 12.6 m away, poi_2 20.9 m).
# xm_<order>_<x|f>: all four tasks; x = exclusive (one robot per POI at a time), f = not;
# order: none; tv = thermal before visual at each POI; vt = visual before thermal at each POI;
# p1 = everything at poi_1 before anything at poi_2 (p2 the reverse); T = every thermal task
# before every visual task (V the reverse).
# Leapfrog: spot_a advances in the left lane (y = 1.5), spot_b in the right lane (y = -1.5), both
# from x = 0; aK/bK is a robot's K-th segment, ending at x = K * segment length (the 12 m points
# are the team locations a_4 and b_4); the lane is 12 m long, so "the end of the lane" is x = 12
# and "half the lane" is x = 6. Alternating: a robot's segment starts only after the other
# robot's previous segment finished, which chains all segments (a1 < b1 < a2 < ... when spot_a
# starts). Shape names: lf_<advance length>_<segment length>_<first robot> ("free": no
# alternation, the robots advance independently).
format: fleet-phrasings/1
shapes:
  xm_T_f: &xm_T_f
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, v1], [t1, v2], [t2, v1], [t2, v2]]
  xm_T_x: &xm_T_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t1, v1], [t1, v2], [t2, v1], [t2, v2]]
  xm_V_f: &xm_V_f
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v1, t1], [v1, t2], [v2, t1], [v2, t2]]
  xm_none_f: &xm_none_f
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  xm_none_x: &xm_none_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
  xm_p1_f: &xm_p1_f
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, t2], [t1, v2], [v1, t2], [v1, v2]]
  xm_p1_x: &xm_p1_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t1, t2], [t1, v2], [v1, t2], [v1, v2]]
  xm_p2_f: &xm_p2_f
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t2, t1], [t2, v1], [v2, t1], [v2, v1]]
  xm_p2_x: &xm_p2_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t2, t1], [t2, v1], [v2, t1], [v2, v1]]
  xm_tv_f: &xm_tv_f
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, v1], [t2, v2]]
  xm_tv_x: &xm_tv_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t1, v1], [t2, v2]]
  xm_vt_f: &xm_vt_f
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v1, t1], [v2, t2]]
  xm_vt_x: &xm_vt_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[v1, t1], [v2, t2]]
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
items:
  - id: h5-001
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual characterization of both points of interest, with no more than one robot at any point of interest at a time."
    expect: *xm_none_x
  - id: h5-002
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Use the IR camera on both POIs and the RGB camera on both POIs."
    expect: *xm_none_f
  - id: h5-003
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Inspect every point of interest both thermally and visually."
    expect: *xm_none_f
  - id: h5-004
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally inspect poi_1 and poi_2. Don't let the two Spots work the same POI at the same time."
    expect: *xm_none_x
  - id: h5-005
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Inspect poi_1 thermally and visually, then do the same at poi_2. One robot at a POI at a time."
    expect: *xm_p1_x
  - id: h5-006
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Go to poi_1 and take a thermal reading. Then get a visual reading there too."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
      exclusive: false
      order: [[t1, v1]]
  - id: h5-007
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Spot-IR: thermal scan of poi_1, then poi_2. Spot-RGB: visual scan of both, each only after Spot-IR has finished at that POI. One robot per POI at a time."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: true
      order: [[t1, t2], [t1, v1], [t2, v2]]
  - id: h5-008
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog the two Spots down the lane in 3 m bounds."
    expect: [*lf_12_3_a, *lf_12_3_b]
  - id: h5-009
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Mission: an IR survey of poi_1 and poi_2 plus an RGB survey of the same two sites."
    expect: *xm_none_f
  - id: h5-010
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Send spot_ir to waypoints poi_1 and poi_2 for thermal readings, and spot_rgb to the same two waypoints for pictures."
    expect: *xm_none_f
  - id: h5-011
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Each POI gets a thermal and a visual check; at most one robot per POI at a time."
    expect: *xm_none_x
  - id: h5-012
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual inspection of both POIs; the robots may work side by side at a POI."
    expect: *xm_none_f
  - id: h5-013
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal scans of both POIs first; only after both are finished should the visual inspections start."
    expect: *xm_T_f
  - id: h5-014
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Inspect POI 2 thermally, and do the same at POI 1; the order doesn't matter."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
      exclusive: false
      order: []
  - id: h5-015
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "pls do IR + RGB on both POIs, thermal first at each, and never have both bots on the same POI"
    expect: *xm_tv_x
  - id: h5-016
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 12 m in 3 m segments, alternating between the robots, with spot_a moving first."
    expect: *lf_12_3_a
  - id: h5-017
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Requested: heat readings at POI 1 and POI 2, and a visual description of each."
    expect: *xm_none_f
  - id: h5-018
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Point the thermal imager at POI 2 and nothing else."
    expect:
      tasks:
        - {key: t2, requires: [thermal_qa], location: poi_2}
      exclusive: false
      order: []
  - id: h5-019
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Thermally inspect all POIs."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
      exclusive: false
      order: []
  - id: h5-020
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Inspect both POIs with IR and RGB. Single-server rule: a POI serves one robot at a time."
    expect: *xm_none_x
  - id: h5-021
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "At each POI, the visual check must come after the thermal check. Inspect both POIs in both modalities."
    expect: *xm_tv_f
  - id: h5-022
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "There are two POIs, poi_1 and poi_2. Scan each of them with the IR camera and with the RGB camera. Only one robot may be at either of them at a time."
    expect: *xm_none_x
  - id: h5-023
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Lab note, run 3: visual + thermal characterization of POI-1 & POI-2, POI-2 first in its entirety, single occupancy enforced."
    expect: *xm_p2_x
  - id: h5-024
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Bounding overwatch down the lane: 4 m bounds, Spot B bounds first while Spot A covers."
    expect: *lf_12_4_b
  - id: h5-025
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Objective — full thermal + visual characterisation of poi_1 and poi_2. Constraint: single occupancy at each POI."
    expect: *xm_none_x
  - id: h5-026
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Get the VLM-equipped Spot to describe what's at poi_1 and poi_2."
    expect:
      tasks:
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: []
  - id: h5-027
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Only the second POI needs inspecting, and only visually."
    expect:
      tasks:
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: []
  - id: h5-028
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Check both points of interest thermally and visually — it is fine if both robots are at a POI together."
    expect: *xm_none_f
  - id: h5-029
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermally and visually inspect both POIs, visual first at each POI."
    expect: *xm_vt_f
  - id: h5-030
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermally inspect poi_1. Once that's finished, have the other robot inspect it visually."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
      exclusive: false
      order: [[t1, v1]]
  - id: h5-031
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Could you have the thermal Spot survey both points of interest and, once it's completely done, have the RGB Spot photograph both of them? Sharing a POI is okay."
    expect: *xm_T_f
  - id: h5-032
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Take turns moving forward 3 m at a time until you reach the end of the lane; the right-lane robot starts."
    expect: *lf_12_3_b
  - id: h5-033
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Need a thermal assessment of point of interest 2 only."
    expect:
      tasks:
        - {key: t2, requires: [thermal_qa], location: poi_2}
      exclusive: false
      order: []
  - id: h5-034
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Spot-IR: scan poi_1 and poi_2. Spot-RGB: scan poi_1 and poi_2. Never two robots on one POI simultaneously."
    expect: *xm_none_x
  - id: h5-035
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Both POIs, both modalities."
    expect: *xm_none_f
  - id: h5-036
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Inspect poi_1 and poi_2 with both sensors, and keep each POI exclusive to one robot at a time."
    expect: *xm_none_x
  - id: h5-037
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Start with POI 2: inspect it thermally and visually, and move on to POI 1 (thermal and visual) only once POI 2 is complete."
    expect: *xm_p2_f
  - id: h5-038
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Check POI 1 with both sensors. Afterwards, check the other POI the same way."
    expect: *xm_p1_f
  - id: h5-039
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Both POIs, both sensors; the closer POI first; one robot per POI at a time."
    expect: *xm_p1_x
  - id: h5-040
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Both robots advance to the end of the lane in 3 m steps at the same time — no need to alternate."
    expect: *lf_12_3_free
  - id: h5-041
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Today's job is the visual inspection of poi_1 followed by its thermal inspection."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
      exclusive: false
      order: [[v1, t1]]
  - id: h5-042
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Have the infrared Spot take temperature readings at both POIs."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
      exclusive: false
      order: []
  - id: h5-043
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Check each of the two points of interest with each of the two robots."
    expect: *xm_none_f
  - id: h5-044
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal + visual on both POIs, mutual exclusion at each POI."
    expect: *xm_none_x
  - id: h5-045
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Photograph both POIs, and once all the photos are taken, do the thermal scans of both."
    expect: *xm_V_f
  - id: h5-046
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Spot-RGB, look at poi_2. Spot-IR, you look at it too, but only after Spot-RGB has finished."
    expect:
      tasks:
        - {key: v2, requires: [visual_qa], location: poi_2}
        - {key: t2, requires: [thermal_qa], location: poi_2}
      exclusive: false
      order: [[v2, t2]]
  - id: h5-047
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Only the thermal camera is needed at poi_1, but poi_2 needs a thermal and then a visual inspection. Keep the robots from sharing a POI."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: true
      order: [[t2, v2]]
  - id: h5-048
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Alternate advancing in 6 m legs down the whole lane."
    expect: [*lf_12_6_a, *lf_12_6_b]
  - id: h5-049
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Collection of colour imagery and of infrared imagery at both points of interest; occupancy of a POI is limited to one robot."
    expect: *xm_none_x
  - id: h5-050
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Using the colour camera, photograph poi_1; using the heat camera, check poi_2."
    expect:
      tasks:
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
      exclusive: false
      order: []
  - id: h5-051
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Do a thermal and a visual inspection at the first POI only."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
      exclusive: false
      order: []
  - id: h5-052
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermally and visually assess both POIs. There's no restriction on how many robots can be at a POI."
    expect: *xm_none_f
  - id: h5-053
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Do the thermal inspection of poi_1 before the visual inspection of poi_2. No other inspections needed."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[t1, v2]]
  - id: h5-054
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Take a thermal image of POI 1 and of POI 2, and a visual image of the latter as well."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: []
  - id: h5-055
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Tasks: thermal @ poi_1; thermal @ poi_2; visual @ poi_1 (after the thermal there); no POI sharing."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v1, requires: [visual_qa], location: poi_1}
      exclusive: true
      order: [[t1, v1]]
  - id: h5-056
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Move up half the lane, 3 m per bound, alternating, with spot_b leading off."
    expect: *lf_6_3_b
  - id: h5-057
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "A thermal check of POI 1, a thermal check of POI 2, a visual check of POI 1 and a visual check of POI 2 — no sharing of a POI between robots."
    expect: *xm_none_x
  - id: h5-058
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Run the FLIR over poi_1 and poi_2, and the RGB + VLM pipeline over them too; only one robot may be at a POI at once."
    expect: *xm_none_x
  - id: h5-059
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "All four inspections — thermal and visual at each of poi_1 and poi_2 — with no two robots ever sharing a POI."
    expect: *xm_none_x
  - id: h5-060
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Both POIs need IR and RGB inspection. Whichever robot arrives second at a POI must wait until the first has left."
    expect: *xm_none_x
  - id: h5-061
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Visually inspect POI 1, then thermally inspect POI 2."
    expect:
      tasks:
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
      exclusive: false
      order: [[v1, t2]]
  - id: h5-062
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermally and visually inspect poi_1 and poi_2. Neither of them should host both robots at once."
    expect: *xm_none_x
  - id: h5-063
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Inspect both POIs thermally and visually. At POI 1 do visual before thermal; at POI 2, thermal before visual. Robots can share a POI."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[v1, t1], [t2, v2]]
  - id: h5-064
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "spot_a, spot_b: leapfrog 2 m at a time to 12 m. spot_a first."
    expect: *lf_12_2_a
  - id: h5-065
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Temperature survey of both POIs first; visual inspection of both only on completion of that survey."
    expect: *xm_T_f
  - id: h5-066
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "With the thermal sensor, characterise POI 1; with the visual sensor, characterise POI 1 and POI 2."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: []
  - id: h5-067
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Every POI needs to be seen by both robots, though never by both at the same time."
    expect: *xm_none_x
  - id: h5-068
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Survey both POIs in both modalities; if one Spot is at a POI, the other must stay away from that POI until it's done."
    expect: *xm_none_x
  - id: h5-069
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Inspect both POIs thermally and visually. At each POI the IR scan has to finish before the RGB scan begins, and only one robot may be at a POI at a time."
    expect: *xm_tv_x
  - id: h5-070
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The heat pad is at POI 1 and the ice bucket at POI 2. Characterise both of them thermally and visually."
    expect: *xm_none_f
  - id: h5-071
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Need heat + colour data from both targets (poi_1, poi_2). Spot-RGB goes first at each target, and the two should never be at a target together."
    expect: *xm_vt_x
  - id: h5-072
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 9 m by alternating 3 m moves."
    expect: [*lf_9_3_a, *lf_9_3_b]
  - id: h5-073
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Photographic documentation of poi_2, please."
    expect:
      tasks:
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: []
  - id: h5-074
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "spot_rgb should run visual QA at both points of interest; spot_ir should run thermal QA at both."
    expect: *xm_none_f
  - id: h5-075
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Thermal readings at both points of interest, and a visual reading at the second one."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: []
  - id: h5-076
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Get thermal and visual data for POI 1 and POI 2. Simultaneous inspections of the same POI are allowed."
    expect: *xm_none_f
  - id: h5-077
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal check at poi_2 first, after that a visual check at poi_2."
    expect:
      tasks:
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[t2, v2]]
  - id: h5-078
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Visually inspect the POI at (20, -6). After that, inspect it thermally."
    expect:
      tasks:
        - {key: v2, requires: [visual_qa], location: poi_2}
        - {key: t2, requires: [thermal_qa], location: poi_2}
      exclusive: false
      order: [[v2, t2]]
  - id: h5-079
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Thermally inspect the farther POI, then visually inspect the nearer one and then the farther one; one robot per POI at a time."
    expect:
      tasks:
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: true
      order: [[t2, v1], [v1, v2]]
  - id: h5-080
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Each Spot moves down its own lane to the 12 m mark in 4 m segments; they can move simultaneously."
    expect: *lf_12_4_free
  - id: h5-081
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Tasking: dual-modality inspection (IR and RGB) of the two POIs."
    expect: *xm_none_f
  - id: h5-082
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Image both POIs in the infrared and in the visible spectrum."
    expect: *xm_none_f
  - id: h5-083
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Inspect the two POIs in both modes."
    expect: *xm_none_f
  - id: h5-084
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Inspect both POIs thermally and visually, avoiding any overlap of the two robots at a POI."
    expect: *xm_none_x
  - id: h5-085
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Inspect both points of interest with both sensors, in any order you like."
    expect: *xm_none_f
  - id: h5-086
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Scan the first POI with IR. The second one gets the RGB treatment."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: []
  - id: h5-087
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Requested by ops: IR characterisation of both POIs, then RGB characterisation of POI 1 only, with exclusive use of each POI."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v1, requires: [visual_qa], location: poi_1}
      exclusive: true
      order: [[t1, v1], [t2, v1]]
  - id: h5-088
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog advance, 3 m segments, 12 m total, the left robot goes first."
    expect: *lf_12_3_a
  - id: h5-089
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "What I need is an infrared look at poi_1 and a visual look at poi_2."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: []
  - id: h5-090
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Let the thermal robot inspect poi_2 and the RGB robot inspect poi_1."
    expect:
      tasks:
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v1, requires: [visual_qa], location: poi_1}
      exclusive: false
      order: []
  - id: h5-091
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Do not leave either POI without a thermal scan and a visual scan."
    expect: *xm_none_f
  - id: h5-092
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermally and visually characterise POI 1 only, one robot there at a time."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
      exclusive: true
      order: []
  - id: h5-093
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Begin with a thermal scan of POI 1. When that's done, scan POI 2 thermally. Finally, take visual images of POI 2."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[t1, t2], [t2, v2]]
  - id: h5-094
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Send spot_ir to both POIs. Send spot_rgb to the same places, but have it wait at each one until spot_ir is done there."
    expect: *xm_tv_f
  - id: h5-095
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Spot-IR and Spot-RGB should each inspect both POIs with their own sensors, POI 1 completely before POI 2, visual before thermal at each, one robot at a POI at a time."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: true
      order: [[v1, t1], [t1, v2], [v2, t2]]
  - id: h5-096
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Please have the two robots leapfrog each other down the lane, three metres per leg."
    expect: [*lf_12_3_a, *lf_12_3_b]
  - id: h5-097
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Thermal imaging and visual QA at both POIs, one robot per POI at any given moment."
    expect: *xm_none_x
  - id: h5-098
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "I'd like Spot-IR to give me thermal readouts of both POIs and Spot-RGB to give me visual readouts of both, taking turns so they're never at the same POI together."
    expect: *xm_none_x
  - id: h5-099
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Each robot should inspect every POI with its own sensor; a POI can host only one robot at a time."
    expect: *xm_none_x
  - id: h5-100
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Characterise both points of interest with heat and colour imaging. No POI may be occupied by more than one robot at once."
    expect: *xm_none_x
  - id: h5-101
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Inspect the nearer POI with both sensors before touching the farther one, which also needs both sensors."
    expect: *xm_p1_f
  - id: h5-102
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "POI 1 and POI 2 both need thermal and visual checks. The former should be completely finished before anything starts at the latter."
    expect: *xm_p1_f
  - id: h5-103
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Inspect both POIs with both cameras. At a POI the two robots can work together, but the thermal work everywhere has to be finished before any visual work starts."
    expect: *xm_T_f
  - id: h5-104
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Cover the lane in alternating bounds of 4 m; let the robot on the right lead."
    expect: *lf_12_4_b
  - id: h5-105
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Inspection of both points of interest in both modalities, thermal and visual."
    expect: *xm_none_f
  - id: h5-106
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Thermal cam on POI 1, visual cam on POI 1, thermal cam on POI 2, visual cam on POI 2."
    expect: *xm_none_f
  - id: h5-107
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Take a visual look at each of poi_1 and poi_2."
    expect:
      tasks:
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: []
  - id: h5-108
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual passes at poi_1 and poi_2; the robots don't need to take turns at a POI."
    expect: *xm_none_f
  - id: h5-109
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Visual inspection of poi_2 has to wait until the thermal inspection of poi_1 is done; both POIs need both inspections."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[t1, v2]]
  - id: h5-110
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Inspect poi_2 visually. Then inspect it thermally, and after that do both inspections at poi_1, in either order."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[v2, t2], [t2, t1], [t2, v1]]
  - id: h5-111
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Visually check poi_1 and thermally check poi_2, in that order, without letting the robots share a POI."
    expect:
      tasks:
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
      exclusive: true
      order: [[v1, t2]]
  - id: h5-112
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "One robot moves 3 m while the other holds, then they swap, until both have advanced 6 m. Spot A moves first."
    expect: *lf_6_3_a
  - id: h5-113
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Heat signature capture at POI 1 and POI 2; visual confirmation at POI 1 as well."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v1, requires: [visual_qa], location: poi_1}
      exclusive: false
      order: []
  - id: h5-114
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Ask the VLM robot what it sees at poi_2 and the IR robot how hot poi_2 is."
    expect:
      tasks:
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: []
  - id: h5-115
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Both robots to both POIs for their respective checks; sharing a POI is fine."
    expect: *xm_none_f
  - id: h5-116
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermally and visually inspect both POIs — the capacity of each POI is one robot."
    expect: *xm_none_x
  - id: h5-117
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual inspections at both POIs; the visual inspections of both POIs precede all of the thermal ones."
    expect: *xm_V_f
  - id: h5-118
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Get the thermal robot to poi_1. When it's done with its scan, the visual robot inspects the same POI, and then the visual robot moves on to poi_2."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[t1, v1], [v1, v2]]
  - id: h5-119
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Field order: POI 2 thermal, then POI 2 visual, then POI 1 thermal; skip POI 1 visual. Single robot per POI."
    expect:
      tasks:
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
        - {key: t1, requires: [thermal_qa], location: poi_1}
      exclusive: true
      order: [[t2, v2], [v2, t1]]
  - id: h5-120
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance by bounds: each robot covers 12 m in four equal bounds, the two robots bounding alternately, spot_b first."
    expect: *lf_12_3_b
  - id: h5-121
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Requirement: visual and thermal analysis of POI 1 and POI 2, with exclusive access to each POI."
    expect: *xm_none_x
  - id: h5-122
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Spot-IR alone: thermal sweep of both points of interest."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
      exclusive: false
      order: []
  - id: h5-123
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Run the thermal check at every POI and the visual check at every POI, one robot per POI at a time."
    expect: *xm_none_x
  - id: h5-124
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Inspect both POIs visually and thermally, and don't worry about the robots crowding each other at a POI."
    expect: *xm_none_f
  - id: h5-125
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "First, thermal at POI 1 and POI 2 (either order). Second, visual at POI 1 and POI 2 (either order). Never two robots at one POI."
    expect: *xm_T_x
  - id: h5-126
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Two targets: poi_1 and poi_2. Both need IR and RGB inspection. Keep each target to one robot at a time."
    expect: *xm_none_x
  - id: h5-127
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Alternating 3 m advances down the lane."
    expect: [*lf_12_3_a, *lf_12_3_b]
  - id: h5-128
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Characterisation of poi_1 and poi_2 by thermal camera and by RGB camera."
    expect: *xm_none_f
  - id: h5-129
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Use both sensors, IR and RGB, at each of the two POIs; one robot at a time per POI."
    expect: *xm_none_x
  - id: h5-130
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Cover the pair of POIs with both the IR and the RGB passes."
    expect: *xm_none_f
  - id: h5-131
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "IR and RGB inspection of poi_1 and poi_2, never both Spots at one POI simultaneously."
    expect: *xm_none_x
  - id: h5-132
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Do POI 2 before POI 1, with both sensors at each, and at each POI run the thermal check before the visual one."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[t2, v2], [v2, t1], [t1, v1]]
  - id: h5-133
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog to the end of the lane in 6 m jumps, Spot B first."
    expect: *lf_12_6_b
  - id: h5-134
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Robots advance independently down their lanes to 12 m in 3 m increments (no turn-taking)."
    expect: *lf_12_3_free
  - id: h5-135
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Take turns advancing in 2 m hops until you've each gone 6 m."
    expect: [*lf_6_2_a, *lf_6_2_b]
  - id: h5-136
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Overwatch drill: spot_a bounds 3 m, then spot_b bounds 3 m, and so on for the full 12 m lane."
    expect: *lf_12_3_a
  - id: h5-137
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Move both Spots forward 12 m, one 4 m segment at a time, alternating robots."
    expect: [*lf_12_4_a, *lf_12_4_b]
  - id: h5-138
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Bounding overwatch for 9 m with 3 m bounds; the right-lane Spot moves first."
    expect: *lf_9_3_b
  - id: h5-139
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance the team down the lane leapfrog-style, 3 m per segment, starting with spot_b."
    expect: *lf_12_3_b
  - id: h5-140
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Each of the two robots should advance 6 m in 3 m legs; they can go in parallel."
    expect: *lf_6_3_free
  - id: h5-141
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Lab run 7: leapfrog, 12 m lane, 4 m segments, A leads."
    expect: *lf_12_4_a
  - id: h5-142
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Alternate: left robot 6 m, right robot 6 m, left robot on to the 12 m point, right robot on to the 12 m point."
    expect: *lf_12_6_a
  - id: h5-143
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "I want the two Spots to take turns advancing 3 m at a time over the full length of the lane."
    expect: [*lf_12_3_a, *lf_12_3_b]
  - id: h5-144
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 12 m in 2 m segments, alternating between the two robots."
    expect: [*lf_12_2_a, *lf_12_2_b]
  - id: h5-145
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Push both robots to the end of the lane in 6 m segments, moving at the same time."
    expect: *lf_12_6_free
  - id: h5-146
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Move forward by segments of 3 m, the robots taking turns, Spot A first, until each has moved 9 m."
    expect: *lf_9_3_a
  - id: h5-147
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog 12 m with 3 m bounds. Spot B holds while Spot A makes the first bound."
    expect: *lf_12_3_a
  - id: h5-148
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Have spot_b and spot_a alternate 4 m moves down their lanes, beginning with spot_a."
    expect: *lf_12_4_a
  - id: h5-149
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Do a bounding advance down the lane in half-lane bounds, alternating robots."
    expect: [*lf_12_6_a, *lf_12_6_b]
  - id: h5-150
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance down the lane in 3 m segments: spot_b moves, then spot_a, then spot_b, and so on, to the end."
    expect: *lf_12_3_b
