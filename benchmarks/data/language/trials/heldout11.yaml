# Held-out set 11 of phrasings of the FLEET paper's two hardware trials (format fleet-phrasings/1):
# the cross-modal inspection of two points of interest by Spot-IR and Spot-RGB/VLM, and the
# leapfrog advance of two Spots in parallel lanes. Each item gives the task graph its instruction
# means, as a careful human reader would take it.
#
# How it was written: by hand, from the paper's description of the two trials, the two team files
# (examples/teams/cross_modal.yaml, examples/teams/leapfrog.yaml), the brief, FORMAT.txt and the
# format checker (which never runs the parser). The parser, its tests, its documentation, the
# benchmarks, every other corpus or phrasing file and the git history were not read, and no item
# was ever run through the parser or through `fleet`. A small throwaway formatting script laid out
# the shapes and the YAML; every text and every intended meaning was chosen by hand.
# The imagined cast for this set: field technicians on a radio-style chat (call signs, "over",
# "copy"), a safety officer, a PhD student writing an experiment protocol, a project manager filing
# tickets and checklists, people typing on a phone with typos and dropped letters, non-native
# speakers, and a few who write in long flowing paragraphs with reasons and asides that are not
# work. Meanings vary: all four tasks or a subset (one POI, one sensor, mixed), exclusive / sharing
# allowed / not mentioned (not mentioned = exclusive: false), orders per POI, one POI before the
# other, all of one sensor before the other, a single pair, chains, or none; leapfrog distances from
# 4 m to the 12 m lane, segment lengths from 1 m to 12 m, a named first robot or none (then both
# alternations are listed), and no turn-taking (each robot's own segments still in sequence).
# Every item was kept only if a careful reader would agree on its single graph (or, for leapfrog
# without a named first robot, the pair of graphs).
#
# Measured once, sealed, at afb269f: 98 correct, 31 refused, 16 misread and reported, 5 silent misreads.
#
# Conventions. Cross-modal: t1/v1 are the thermal/visual tasks at poi_1 (the heat pad under the
# traffic cone, 12.6 m from home, "the nearer", "the warm one"), t2/v2 at poi_2 (the ice bucket,
# 20.9 m, "the farther", "the cold one"). Shapes: full (all four), p1/p2 (both sensors at one POI),
# therm/vis (one sensor at both POIs), tv/vt (thermal before visual at each POI, or the reverse),
# p1first/p2first (one POI wholly before the other), tall/vall (every thermal before every visual,
# or the reverse), chain (t1 < v1 < t2 < v2), single tasks and mixed pairs by key; suffix _x
# exclusive (one robot per POI at a time), _s sharing allowed or no limit stated.
# Leapfrog: spot_a in the left lane (y = 1.5), spot_b in the right lane (y = -1.5), both from x = 0;
# aK/bK is a robot's K-th segment ending at x = K * segment length (x = 12 is a_4 / b_4). Shape
# lf_<distance>_<segment>_<first>, with p for a decimal point; first = a / b (alternating, that
# robot starts: a1 < b1 < a2 < ...) or free (no turn-taking; only each robot's own segments in
# sequence).
#
format: fleet-phrasings/1

shapes:
  chain_s: &chain_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, v1], [v1, t2], [t2, v2]]
  chain_x: &chain_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t1, v1], [v1, t2], [t2, v2]]
  full_s: &full_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  full_x: &full_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
  p1_s: &p1_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
    exclusive: false
    order: []
  p1_x: &p1_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
    exclusive: true
    order: []
  p1first_s: &p1first_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, t2], [t1, v2], [v1, t2], [v1, v2]]
  p1first_x: &p1first_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t1, t2], [t1, v2], [v1, t2], [v1, v2]]
  p1tv_s: &p1tv_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
    exclusive: false
    order: [[t1, v1]]
  p1vt_x: &p1vt_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
    exclusive: true
    order: [[v1, t1]]
  p2_s: &p2_s
    tasks:
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  p2_x: &p2_x
    tasks:
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
  p2first_s: &p2first_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t2, t1], [t2, v1], [v2, t1], [v2, v1]]
  p2first_x: &p2first_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t2, t1], [t2, v1], [v2, t1], [v2, v1]]
  p2tv_s: &p2tv_s
    tasks:
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t2, v2]]
  p2tv_x: &p2tv_x
    tasks:
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t2, v2]]
  p2vt_s: &p2vt_s
    tasks:
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v2, t2]]
  t1_s: &t1_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
    exclusive: false
    order: []
  t1v2_s: &t1v2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  t2_s: &t2_s
    tasks:
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: []
  tall_s: &tall_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, v1], [t1, v2], [t2, v1], [t2, v2]]
  tall_x: &tall_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t1, v1], [t1, v2], [t2, v1], [t2, v2]]
  therm12_s: &therm12_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: [[t1, t2]]
  therm21_s: &therm21_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: [[t2, t1]]
  therm_s: &therm_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: []
  tv_s: &tv_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, v1], [t2, v2]]
  tv_x: &tv_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t1, v1], [t2, v2]]
  v1_s: &v1_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
    exclusive: false
    order: []
  v1t2_s: &v1t2_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: []
  vall_s: &vall_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v1, t1], [v1, t2], [v2, t1], [v2, t2]]
  vall_x: &vall_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[v1, t1], [v1, t2], [v2, t1], [v2, t2]]
  vis21_s: &vis21_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v2, v1]]
  vis_s: &vis_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  vt_s: &vt_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v1, t1], [v2, t2]]
  vt_x: &vt_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[v1, t1], [v2, t2]]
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
  lf_10_5_b: &lf_10_5_b
    tasks:
      - {key: a1, requires: [navigate], at: [5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [10, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [10, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]
  lf_12_12_a: &lf_12_12_a
    tasks:
      - {key: a1, requires: [navigate], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [navigate], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[a1, b1]]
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
  lf_4_1_free: &lf_4_1_free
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
    order: [[a1, a2], [a2, a3], [a3, a4], [b1, b2], [b2, b3], [b3, b4]]
  lf_4_2_a: &lf_4_2_a
    tasks:
      - {key: a1, requires: [navigate], at: [2, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [2, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2]]
  lf_4_2_b: &lf_4_2_b
    tasks:
      - {key: a1, requires: [navigate], at: [2, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [2, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]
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
  lf_8_4_free: &lf_8_4_free
    tasks:
      - {key: a1, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [8, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [8, -1.5], robots: [spot_b]}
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
  lf_9_4p5_free: &lf_9_4p5_free
    tasks:
      - {key: a1, requires: [navigate], at: [4.5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [9, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [4.5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [9, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, a2], [b1, b2]]

items:
  - id: h11-001
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual characterisation of both points of interest."
    expect: *full_s
  - id: h11-002
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Request: IR inspection plus RGB inspection of POI 1 and POI 2, with single occupancy of each POI during the inspections."
    expect: *full_x
  - id: h11-003
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Visual assessment of poi_2, followed by its thermal assessment. Nothing at poi_1."
    expect: *p2vt_s
  - id: h11-004
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "goal for this run = completion of the thermal imaging at both POIs. no visual work needed"
    expect: *therm_s
  - id: h11-005
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Checklist item 4: thermal check and visual check of POI 1. Item 5 (POI 2) is deferred to next week."
    expect: *p1_s
  - id: h11-006
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Objective: full characterisation (IR + RGB) of poi_1 and poi_2, with the IR analysis of each site preceding the RGB analysis of that site."
    expect: *tv_s
  - id: h11-007
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "What we need from the team today is a thermal reading of POI 2 and a visual description of POI 1, nothing more."
    expect: *v1t2_s
  - id: h11-008
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "The protocol for this session consists of two phases. Phase one is the thermal characterisation of each of the two points of interest; phase two, which begins only once every thermal measurement has been collected, is the visual characterisation of each point of interest. The order of the points within a phase is left to the scheduler."
    expect: *tall_s
  - id: h11-009
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Completion of the visual survey of POI 1 and POI 2 is the only deliverable for this sortie."
    expect: *vis_s
  - id: h11-010
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "FLT-212 | Inspection (thermal + visual) of point of interest 2 | Acceptance criterion: no simultaneous presence of two robots at the POI."
    expect: *p2_x
  - id: h11-011
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Visual inspection of POI 1, and after its completion, visual inspection of POI 2."
    expect:
      tasks:
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[v1, v2]]
  - id: h11-012
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Thermal QA at POI 1, visual QA at POI 1, thermal QA at POI 2, visual QA at POI 2. No particular order, and sharing a POI is fine."
    expect: *full_s
  - id: h11-013
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Inspection of the nearer POI with both modalities, then inspection of the farther POI with both modalities."
    expect: *p1first_s
  - id: h11-014
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Required: a heat-signature check at poi_1. That's the whole job."
    expect: *t1_s
  - id: h11-015
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Performance of a dual-modality survey across the two POIs, with exclusive access to each POI for the duration of any analysis there."
    expect: *full_x
  - id: h11-016
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "visual analysis of both POIs prior to any thermal analysis"
    expect: *vall_s
  - id: h11-017
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "A thermal survey of POI 2, and upon its completion a thermal survey of POI 1."
    expect: *therm21_s
  - id: h11-018
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Use the IR camera and the RGB camera on both POIs."
    expect: *full_s
  - id: h11-019
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Point the infrared sensor at POI 1 and at POI 2. No RGB needed today."
    expect: *therm_s
  - id: h11-020
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "only the rgb cam this time, at both points of interest"
    expect: *vis_s
  - id: h11-021
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Get the thermal camera on poi_1 and the colour camera on poi_2."
    expect: *t1v2_s
  - id: h11-022
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "run the VLM on poi 1 and poi 2 and the IR as well, IR first at each one"
    expect: *tv_s
  - id: h11-023
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Use the heat camera on POI 1 first, then the normal camera on POI 1."
    expect: *p1tv_s
  - id: h11-024
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Spot-IR: scan both POIs. Spot-RGB: scan both POIs. Only one of you at a POI at any moment."
    expect: *full_x
  - id: h11-025
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "thermal imager to poi_2 only"
    expect: *t2_s
  - id: h11-026
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Let the vision-language model describe both points of interest first; once both descriptions are in, the IR camera measures both."
    expect: *vall_s
  - id: h11-027
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "I'd like infrared readings and RGB images of POI 1, and that's all."
    expect: *p1_s
  - id: h11-028
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Put the FLIR on each POI and the RGB camera on each POI, but never both cameras at the same POI at once."
    expect: *full_x
  - id: h11-029
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Thermal camera, then RGB camera, POI 2 only."
    expect: *p2tv_s
  - id: h11-030
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "we need IR on POI 2 and VLM on POI 1 thx"
    expect: *v1t2_s
  - id: h11-031
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Use the infrared camera for both POIs and the RGB camera for both POIs, with the infrared camera finished at both before the RGB camera starts at either."
    expect: *tall_s
  - id: h11-032
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Send the IR unit and the RGB/VLM unit to POI 1 and POI 2. They may work a POI side by side."
    expect: *full_s
  - id: h11-033
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Colour camera on the first POI. Nothing else."
    expect: *v1_s
  - id: h11-034
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "IR cam + RGB cam at poi_1 and poi_2, with poi_2 completely finished before anyone starts on poi_1."
    expect: *p2first_s
  - id: h11-035
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Inspect every POI with every sensor."
    expect: *full_s
  - id: h11-036
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Both robots to both POIs, each doing the one kind of analysis it can do."
    expect: *full_s
  - id: h11-037
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Each of the two POIs gets a thermal check; neither gets a visual one."
    expect: *therm_s
  - id: h11-038
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Do all four checks (thermal and visual, at each of the two points), with one robot per point at a time."
    expect: *full_x
  - id: h11-039
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Just one POI, poi_2, but both kinds of analysis there."
    expect: *p2_s
  - id: h11-040
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Every POI needs both modalities, and at every POI the thermal comes before the visual."
    expect: *tv_s
  - id: h11-041
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "No thermal work at all; a visual check at each point of interest."
    expect: *vis_s
  - id: h11-042
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Both sensors on POI 1, none on POI 2."
    expect: *p1_s
  - id: h11-043
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "All of the thermal checks first, then all of the visual ones, across both POIs."
    expect: *tall_s
  - id: h11-044
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "each poi: ir + rgb. at most 1 robot per poi at once"
    expect: *full_x
  - id: h11-045
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "A single task only: the visual one at poi_1."
    expect: *v1_s
  - id: h11-046
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Run both analyses at each of the two locations, and at no location may more than one robot be analysing at the same time."
    expect: *full_x
  - id: h11-047
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Thermal at both POIs, visual at just one of them, POI 2."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: []
  - id: h11-048
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Two points, two sensors, four readings in total. Nobody shares a point."
    expect: *full_x
  - id: h11-049
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "All visual tasks done before any thermal task, both POIs, both types."
    expect: *vall_s
  - id: h11-050
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "At each of the two POIs, either order is fine, but both analyses must happen."
    expect: *full_s
  - id: h11-051
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "At both POIs the visual pass comes before the thermal pass, and no POI ever hosts two robots at once."
    expect: *vt_x
  - id: h11-052
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Check both POIs visually and thermally, never two robots at one POI simultaneously."
    expect: *full_x
  - id: h11-053
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual at both POIs. The robots may share a POI, no problem."
    expect: *full_s
  - id: h11-054
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "From a safety standpoint I need the dogs kept apart at the inspection sites: no POI may have both Spots working on it at the same moment. Within that rule, do the thermal and the visual at both POIs."
    expect: *full_x
  - id: h11-055
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "do IR and RGB at POI 1 and 2, its fine if tehy overlap at a poi"
    expect: *full_s
  - id: h11-056
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Both POIs, both sensors. Exclusive access per POI."
    expect: *full_x
  - id: h11-057
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual QA at poi_1 only, one robot at a time on that POI."
    expect: *p1_x
  - id: h11-058
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Please inspect POI 2 with both robots; they're allowed to be there together."
    expect: *p2_s
  - id: h11-059
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Do thermal and visual checks at both POIs. Each POI is a single-server station."
    expect: *full_x
  - id: h11-060
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Four QA tasks (thermal/visual x POI 1/POI 2). No exclusivity requirement."
    expect: *full_s
  - id: h11-061
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Treat each point of interest as a one-robot zone while work is going on there. Thermal and visual at both."
    expect: *full_x
  - id: h11-062
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visual at poi_1 and poi_2, thermal at poi_1 only; the two robots mustn't overlap at a POI."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: true
      order: []
  - id: h11-063
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Both analyses at POI 2, but don't crowd it: one dog in the zone at a time."
    expect: *p2_x
  - id: h11-064
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal at poi_1 and poi_2, visual at poi_1 and poi_2. The robots have to take turns at each POI."
    expect: *full_x
  - id: h11-065
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "both pois, both modalities. co-location fine"
    expect: *full_s
  - id: h11-066
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "IR and RGB on both POIs. The two robots can't both be working at the same POI at once, though they can work at different POIs simultaneously."
    expect: *full_x
  - id: h11-067
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal at both POIs and visual at POI 2 only. Robots can be at the same POI together, that's OK."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: []
  - id: h11-068
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Could you get thermal and visual on POI 1 and POI 2? Mutual exclusion at each POI, please."
    expect: *full_x
  - id: h11-069
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "At each POI, thermal first, then visual."
    expect: *tv_s
  - id: h11-070
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Do POI 1 completely before POI 2, thermal and visual at both."
    expect: *p1first_s
  - id: h11-071
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Visual before thermal at both POIs."
    expect: *vt_s
  - id: h11-072
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Finish POI 2 (both analyses) before starting on POI 1."
    expect: *p2first_s
  - id: h11-073
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "All thermal analysis first, visual afterwards, at both POIs."
    expect: *tall_s
  - id: h11-074
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Both POIs, both modalities; the visual work everywhere has to be done before the thermal work anywhere."
    expect: *vall_s
  - id: h11-075
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual at both POIs, in whatever order suits the scheduler."
    expect: *full_s
  - id: h11-076
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual at both POIs. The thermal at poi_1 must finish before the visual at poi_2 begins; there is no other ordering."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[t1, v2]]
  - id: h11-077
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "All four tasks. The only ordering requirement: the RGB look at POI 2 happens after the IR look at POI 2."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[t2, v2]]
  - id: h11-078
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal at POI 1, then thermal at POI 2. No visual."
    expect: *therm12_s
  - id: h11-079
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "visual of poi 2 first, then visual of poi 1"
    expect: *vis21_s
  - id: h11-080
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "IR POI 1 -> RGB POI 1 -> IR POI 2 -> RGB POI 2"
    expect: *chain_s
  - id: h11-081
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Do thermal on both POIs and visual on both POIs; the visual inspection of POI 1 should happen before the thermal inspection of POI 2."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[v1, t2]]
  - id: h11-082
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "At POI 1 do the visual first and then the thermal; at POI 2 it's the other way round, thermal first."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[v1, t1], [t2, v2]]
  - id: h11-083
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: |-
      Sequence:
      1. both sensors on POI 1
      2. both sensors on POI 2
      Within a POI the order doesn't matter.
    expect: *p1first_s
  - id: h11-084
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal then visual, POI 1 only."
    expect: *p1tv_s
  - id: h11-085
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "First get the visual at poi_2, after that the thermal at poi_1. Those two tasks only."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[v2, t1]]
  - id: h11-086
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual at both POIs. The two thermal checks can happen whenever, but both visual checks have to wait until the thermal at POI 1 is done."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[t1, v1], [t1, v2]]
  - id: h11-087
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Check the cone and the ice bucket, thermal and visual."
    expect: *full_s
  - id: h11-088
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermal scan of the cold one only."
    expect: *t2_s
  - id: h11-089
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Visual and thermal at the nearer point of interest."
    expect: *p1_s
  - id: h11-090
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The farther POI: both sensors. The nearer one: just the IR."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: []
  - id: h11-091
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Have the IR dog look at the heat pad and the camera dog look at the bucket of ice."
    expect: *t1v2_s
  - id: h11-092
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Take the thermal Spot and the RGB Spot to the point about 21 m out and have them both do their thing there."
    expect: *p2_s
  - id: h11-093
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Spot-IR and Spot-RGB/VLM, please inspect the warm target and the cold target."
    expect: *full_s
  - id: h11-094
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Inspect the point at (12, 4) with both cameras."
    expect: *p1_s
  - id: h11-095
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Send spot_rgb to the traffic cone and spot_ir to the ice."
    expect: *v1t2_s
  - id: h11-096
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The first point of interest and the second one: visual + thermal for each."
    expect: *full_s
  - id: h11-097
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "teh close one first then the far one, both sensers each time"
    expect: *p1first_s
  - id: h11-098
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Get a heat reading off the ice bucket, then one off the traffic cone."
    expect: *therm21_s
  - id: h11-099
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Have the infrared robot and the vision robot each cover the POI that's closer to home."
    expect: *p1_s
  - id: h11-100
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The point with the heat pad: only the RGB robot goes there. The one with the ice: only the IR robot."
    expect: *v1t2_s
  - id: h11-101
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Both POIs (cone + ice), with the IR robot and the VLM robot, one at a time at either point."
    expect: *full_x
  - id: h11-102
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "visual of POI #2 and thermal of POI #1"
    expect: *t1v2_s
  - id: h11-103
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Look at the hot one and the cold one with everything we have."
    expect: *full_s
  - id: h11-104
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "I'm writing this up as the range safety officer, so bear with me. Both points of interest need a thermal and a visual look, and at each of them I want the IR Spot to finish before the RGB Spot walks in; I also don't want two robots on the same point at any time, because the pads are small and the dogs have bumped each other before."
    expect: *tv_x
  - id: h11-105
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "POI 1 before POI 2, both cams, no two robots on a POI at once"
    expect: *p1first_x
  - id: h11-106
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "IR unit, RGB unit, copy. Work the cone first, IR then RGB, and nobody touches the ice bucket till the cone is done. At the bucket, IR then RGB again. One unit per point at a time. Over."
    expect: *chain_x
  - id: h11-107
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "all thermal first, then visual; one robot per POI"
    expect: *tall_x
  - id: h11-108
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Only POI 2, visual before thermal, shared access is fine."
    expect: *p2vt_s
  - id: h11-109
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "pls do thermal n visual at poi2 only, ir frst, 1 robot at a time there"
    expect: *p2tv_x
  - id: h11-110
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Farther POI first, then the nearer one; both modalities at each; single occupancy."
    expect: *p2first_x
  - id: h11-111
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Visual of both POIs before any thermal of either, and keep it to one robot per POI at a time."
    expect: *vall_x
  - id: h11-112
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "The nearer POI gets thermal only. The farther one gets visual, then thermal."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v2, requires: [visual_qa], location: poi_2}
        - {key: t2, requires: [thermal_qa], location: poi_2}
      exclusive: false
      order: [[v2, t2]]
  - id: h11-113
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Thermal at both, near one before far one, no visual, no sharing of a POI."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
      exclusive: true
      order: [[t1, t2]]
  - id: h11-114
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "RGB first at each POI, one robot per POI at a time. Both POIs, both sensors."
    expect: *vt_x
  - id: h11-115
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Experimental procedure, session B. (i) Point of interest 1 (heat pad) is characterised thermally and then visually. (ii) Only after both measurements at point of interest 1 are complete does point of interest 2 (ice) get characterised, again thermally first and visually second. (iii) Throughout, at most one platform occupies a point of interest, to avoid contaminating the thermal readings with body heat from a second robot."
    expect: *chain_x
  - id: h11-116
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "IR at the cone then RGB at the cone, plus RGB at the bucket; don't put two robots at the same spot."
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: true
      order: [[t1, v1]]
  - id: h11-117
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "everything at both POIs. thermal before visual at poi_1 only, POIs can be shared"
    expect:
      tasks:
        - {key: t1, requires: [thermal_qa], location: poi_1}
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: false
      order: [[t1, v1]]
  - id: h11-118
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Ice bucket first (both sensors), then cone (both sensors), and the robots may be at the same POI together."
    expect: *p2first_s
  - id: h11-119
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Check the warm target with both sensors, RGB going first, and keep it to one robot at a time there."
    expect: *p1vt_x
  - id: h11-120
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |-
      Ticket FLEET-88
      Scope: visual QA at both POIs, thermal QA at POI 2.
      Dependency: visual at POI 2 waits on thermal at POI 2.
      Constraint: exclusive access per POI.
    expect:
      tasks:
        - {key: v1, requires: [visual_qa], location: poi_1}
        - {key: t2, requires: [thermal_qa], location: poi_2}
        - {key: v2, requires: [visual_qa], location: poi_2}
      exclusive: true
      order: [[t2, v2]]
  - id: h11-121
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog down the lane in 3 m segments, Spot A first."
    expect: *lf_12_3_a
  - id: h11-122
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 12 m in 4 m bounds, alternating, spot_b leads."
    expect: *lf_12_4_b
  - id: h11-123
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "leapfrog to the end of the lane, 6 m hops"
    expect: [*lf_12_6_a, *lf_12_6_b]
  - id: h11-124
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Both Spots move up 12 m in 3 m segments at the same time; no need to wait on each other."
    expect: *lf_12_3_free
  - id: h11-125
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Spot Alpha, Spot Bravo, this is base. Alternate bounds of 2 m up to the 6 m mark. Alpha moves first. Over."
    expect: *lf_6_2_a
  - id: h11-126
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "For safety only one robot should be moving at any time, so they take turns advancing 3 m, starting with the right-lane robot, until both reach the end of the lane."
    expect: *lf_12_3_b
  - id: h11-127
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Protocol: the two quadrupeds advance 9 m along their respective lanes in 3 m increments, alternating strictly, beginning with spot_a."
    expect: *lf_9_3_a
  - id: h11-128
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "half the lane, 3 m segments, leapfrog, B first"
    expect: *lf_6_3_b
  - id: h11-129
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "leapfrog 12m in 2m steps pls, doesnt matter who goes frist"
    expect: [*lf_12_2_a, *lf_12_2_b]
  - id: h11-130
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Move both robots 8 m in 4 m segments, each at its own pace, no turn-taking."
    expect: *lf_8_4_free
  - id: h11-131
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Take turns advancing in 2 m segments for 8 m total; the left-lane Spot goes first."
    expect: *lf_8_2_a
  - id: h11-132
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 10 m, 5 m at a time, alternating, spot_b first."
    expect: *lf_10_5_b
  - id: h11-133
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Alternate 2.5 m moves until both have covered 10 m, starting with Spot A."
    expect: *lf_10_2p5_a
  - id: h11-134
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog 4 m in 2 m segments."
    expect: [*lf_4_2_a, *lf_4_2_b]
  - id: h11-135
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "So the idea is that the two dogs cover the whole lane, all 12 m of it, but not both at once: one moves 4 m while the other holds still and watches, then they swap, and so on until both are at the far end. I'd like B to make the first move, since it's on the side nearest the door and we can see it better from the control room."
    expect: *lf_12_4_b
  - id: h11-136
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Both robots: advance to the 6 m mark in 1.5 m segments, alternating, right lane starts."
    expect: *lf_6_1p5_b
  - id: h11-137
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: |-
      Task: leapfrog manoeuvre
      Distance: full lane (12 m)
      Segment: 3 m
      First mover: spot_b
    expect: *lf_12_3_b
  - id: h11-138
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Can the two Spots leapfrog three quarters of the lane in 3 m legs? Either one can start."
    expect: [*lf_9_3_a, *lf_9_3_b]
  - id: h11-139
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 12 m in 4 m segments, alternating between the two robots."
    expect: [*lf_12_4_a, *lf_12_4_b]
  - id: h11-140
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Both Spots go 12 m in 6 m segments, simultaneously; they don't have to alternate."
    expect: *lf_12_6_free
  - id: h11-141
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "A moves 3 m, then B moves 3 m, and so on, until they're both 12 m down the lane."
    expect: *lf_12_3_a
  - id: h11-142
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "B hops 2 m, then A hops 2 m, repeat until both are at 6 m."
    expect: *lf_6_2_b
  - id: h11-143
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Each robot makes a single 12 m run to the end of its lane. Spot A goes, and Spot B only starts once A has arrived."
    expect: *lf_12_12_a
  - id: h11-144
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Weather's fine, ground is dry, batteries at 90%. Leapfrog to the end of the lane in 2 m segments, spot_a first."
    expect: *lf_12_2_a
  - id: h11-145
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Please the two robots go forward 8 meter, every time 2 meter, one after the other, begin with robot B."
    expect: *lf_8_2_b
  - id: h11-146
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance both robots 9 m in 4.5 m segments, in parallel, no alternation."
    expect: *lf_9_4p5_free
  - id: h11-147
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog half the lane in 2 m segments, left robot first."
    expect: *lf_6_2_a
  - id: h11-148
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Bound down to x = 12 in 3 m segments, alternating. I don't mind which robot starts."
    expect: [*lf_12_3_a, *lf_12_3_b]
  - id: h11-149
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Both Spots advance 4 m in 1 m segments, at once and independently of each other."
    expect: *lf_4_1_free
  - id: h11-150
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Alternating advance of 6 m in 3 m segments, with spot_a moving first."
    expect: *lf_6_3_a
