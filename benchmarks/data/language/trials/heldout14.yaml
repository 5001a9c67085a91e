# Sealed held-out set 14 of phrasings (150 items) for the fleet language front-end.
#
# How it was written: every item was written by hand from AUTHOR_BRIEF.md, FORMAT.txt,
# conventions.txt, shapes_template.yaml, the two team files (examples/teams/cross_modal.yaml,
# examples/teams/leapfrog.yaml) and the hardware-trial section of the paper. The parser source,
# its tests, docs, benchmarks (data, results, scripts), other phrasing corpora, earlier sealed
# sets and the git history were NOT read. No item was run through the parser, `fleet plan`,
# `fleet bench` or any fleet code; only the format checker of the brief was run on the file.
# A small helper script in this folder turns the hand-written item list into this YAML and
# generates the extra leap-frog/cross-modal shapes from their names (names follow the template).
#
# Cast of voices: farmer; sports coach (half-time, relay); museum curator; ship's officer of the
# watch; military five-paragraph order / bounding overwatch; gamer; teenager with emoji;
# nurse's shift handover; archaeologist's dig notes; grandmother (talking and letter-style);
# data scientist (half-JSON, pseudo-code, arrows); project manager (bullets, action items);
# kindergarten teacher; tour guide; insurance assessor; weather-radio bulletin / forecast;
# lab notebook; tweet threads; haiku; bedtime story; "what would you do if" hypotheticals;
# DJ; sommelier; Australian, South African, Indian, Nigerian, Filipino and Welsh English;
# over-literal English of French, Spanish, Russian (no articles), Turkish, Korean and
# Portuguese speakers.
#
# Measured once, sealed, at 49f5850: 30 correct, 78 refused, 41 misread and reported, 1 silent misread.
#
# Conventions (copied from conventions.txt):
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
  # --- shapes added for set 14 (same naming) ---
  full_t12_s: &full_t12_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, t2]]
  full_v21_t12_s: &full_v21_t12_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v2, v1], [t1, t2]]
  full_v2first_s: &full_v2first_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v2, t1], [v2, v1]]
  lf_10_2_free: &lf_10_2_free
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
    order: [[a1, a2], [a2, a3], [a3, a4], [a4, a5], [b1, b2], [b2, b3], [b3, b4], [b4, b5]]
  lf_12_12_b: &lf_12_12_b
    tasks:
      - {key: a1, requires: [navigate], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [navigate], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[b1, a1]]
  lf_12_1_b: &lf_12_1_b
    tasks:
      - {key: a1, requires: [navigate], at: [1, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [2, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [3, 1.5], robots: [spot_a]}
      - {key: a4, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
      - {key: a5, requires: [navigate], at: [5, 1.5], robots: [spot_a]}
      - {key: a6, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: a7, requires: [navigate], at: [7, 1.5], robots: [spot_a]}
      - {key: a8, requires: [navigate], at: [8, 1.5], robots: [spot_a]}
      - {key: a9, requires: [navigate], at: [9, 1.5], robots: [spot_a]}
      - {key: a10, requires: [navigate], at: [10, 1.5], robots: [spot_a]}
      - {key: a11, requires: [navigate], at: [11, 1.5], robots: [spot_a]}
      - {key: a12, requires: [navigate], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [1, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [2, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
      - {key: b4, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
      - {key: b5, requires: [navigate], at: [5, -1.5], robots: [spot_b]}
      - {key: b6, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
      - {key: b7, requires: [navigate], at: [7, -1.5], robots: [spot_b]}
      - {key: b8, requires: [navigate], at: [8, -1.5], robots: [spot_b]}
      - {key: b9, requires: [navigate], at: [9, -1.5], robots: [spot_b]}
      - {key: b10, requires: [navigate], at: [10, -1.5], robots: [spot_b]}
      - {key: b11, requires: [navigate], at: [11, -1.5], robots: [spot_b]}
      - {key: b12, requires: [navigate], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4], [a4, b5], [b5, a5], [a5, b6], [b6, a6], [a6, b7], [b7, a7], [a7, b8], [b8, a8], [a8, b9], [b9, a9], [a9, b10], [b10, a10], [a10, b11], [b11, a11], [a11, b12], [b12, a12]]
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
  lf_4_1_b: &lf_4_1_b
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
  lf_5_2p5_b: &lf_5_2p5_b
    tasks:
      - {key: a1, requires: [navigate], at: [2.5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [5, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [2.5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [5, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]
  lf_7_3p5_a: &lf_7_3p5_a
    tasks:
      - {key: a1, requires: [navigate], at: [3.5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [7, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [3.5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [7, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2]]
  p1tv_then_v2_x: &p1tv_then_v2_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t1, v1], [t1, v2], [v1, v2]]
  p1tv_v2_x: &p1tv_v2_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t1, v1]]
  p1tv_x: &p1tv_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
    exclusive: true
    order: [[t1, v1]]
  p1vt_s: &p1vt_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
    exclusive: false
    order: [[v1, t1]]
  p1vt_t2_x: &p1vt_t2_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: [[v1, t1], [v1, t2], [t1, t2]]
  p2first_v1_s: &p2first_v1_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t2, v1], [v2, v1]]
  p2first_v1_x: &p2first_v1_x
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t2, v1], [v2, v1]]
  p2first_vt_x: &p2first_vt_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[v2, t2], [v1, t1], [t2, t1], [t2, v1], [v2, t1], [v2, v1]]
  p2tv_then_v1_x: &p2tv_then_v1_x
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t2, v2], [t2, v1], [v2, v1]]
  seq_t1t2v2_s: &seq_t1t2v2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, t2], [t2, v2]]
  seq_t2v2t1v1_s: &seq_t2v2t1v1_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t2, v2], [v2, t1], [t1, v1]]
  seq_v1t1v2t2_s: &seq_v1t1v2t2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v1, t1], [t1, v2], [v2, t2]]
  seq_v1v2t1t2_s: &seq_v1v2t1t2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v1, v2], [v2, t1], [t1, t2]]
  seq_v1v2t2_s: &seq_v1v2t2_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v1, v2], [v2, t2]]
  t1_before_p2_s: &t1_before_p2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, t2], [t1, v2]]
  t1_then_v2_s: &t1_then_v2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, v2]]
  t1first_p2tv_s: &t1first_p2tv_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, t2], [t1, v2], [t2, v2]]
  t1p2tv_s: &t1p2tv_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t2, v2]]
  t1t2v2_s: &t1t2v2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  t1v1t2_s: &t1v1t2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: []
  t1v1t2_x: &t1v1t2_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: []
  t1v1v2_s: &t1v1v2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  t1v1v2_v12_s: &t1v1v2_v12_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v1, v2]]
  t2_then_v1_s: &t2_then_v1_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: [[t2, v1]]
  t2first_t1v1_s: &t2first_t1v1_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: [[t2, t1], [t1, v1], [t2, v1]]
  v1p2vt_s: &v1p2vt_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v2, t2]]
  v1t2_x: &v1t2_x
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: []
  v2_then_t1_s: &v2_then_t1_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v2, t1]]
  vis12_s: &vis12_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v1, v2]]
  vis_x: &vis_x
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
items:
  - id: h14-001
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Ja, so the plan is: both cameras on the cone - the IR and the normal one, IR first. The ice bucket we're not worrying about today, it's melting anyway. Only one oke at the cone at a time, hey. Cheers bru."
    expect: *p1tv_x
    note: "voice: South African English"
  - id: h14-002
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Okay friends! We are going to visit the orange cone. One robot takes a warm-picture with the heat camera and one robot takes a normal picture. We are NOT going to the ice bucket today!"
    expect: *p1_s
    note: "voice: kindergarten teacher"
  - id: h14-003
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "The thermal analysis of the first point, the visual analysis of the first point, the thermal analysis of the second point and the visual analysis of the second point are requested. The analyses of the first point must be finished before the analyses of the second point are beginning."
    expect: *p1first_s
    note: "voice: over-literal Turkish speaker"
  - id: h14-004
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The cold one first, mind, both cameras on it, and then the warm one, both cameras on that too. Only one robot at each at a time though."
    expect: *p2first_x
    note: "voice: Welsh English"
  - id: h14-005
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Make the two robot waka 4 metres, 2 metres per step, one after the other, the left one go first."
    expect: *lf_4_2_a
    note: "voice: Nigerian English"
  - id: h14-006
    category: base
    team: examples/teams/cross_modal.yaml
    text: "...THIS IS THE YARD TASKING BULLETIN... FIRST PHOTOGRAPH BOTH POINTS OF INTEREST WITH THE VISUAL CAMERA... THEN AND ONLY THEN SCAN BOTH POINTS WITH THE INFRARED... NO MORE THAN ONE ROBOT AT EITHER POINT AT ANY ONE TIME... WINDS LIGHT AND VARIABLE... END OF BULLETIN..."
    expect: *vall_x
    note: "voice: weather-radio bulletin"
  - id: h14-007
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "...CONDITIONS AT THE POINTS OF INTEREST PERMIT SINGLE OCCUPANCY ONLY... ONE ROBOT AT A TIME AT EACH POINT... INFRARED AND VISUAL PASSES REQUIRED AT BOTH POINTS... COMPLETE BOTH PASSES AT THE ICE BUCKET BEFORE EITHER PASS AT THE CONE..."
    expect: *p2first_x
    note: "voice: weather-radio bulletin"
  - id: h14-008
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "tasks = [thermal(poi_1), visual(poi_1), thermal(poi_2), visual(poi_2)]\nconstraints = {\"max_robots_per_poi\": 1}\ndeps = [(visual(poi_1), thermal(poi_1)), (visual(poi_2), thermal(poi_2))]  # (before, after)"
    expect: *vt_x
    note: "voice: data scientist, pseudo-code"
  - id: h14-009
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "leapfrog thread 🐸\n1/ distance: the whole 12 m lane\n2/ 1 m per hop\n3/ they alternate, B starts"
    expect: *lf_12_1_b
    note: "voice: tweet thread"
  - id: h14-010
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Please go to POI 2. Take thermal images there. Take visual images there also. Afterwards proceed to POI 1 and take only visual images there."
    expect: *p2first_v1_s
    note: "voice: Indian English"
  - id: h14-011
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "leapfrog(distance_m=6, segment_m=1.5, alternate=True, first=\"spot_b\")"
    expect: *lf_6_1p5_b
    note: "voice: data scientist, pseudo-code"
  - id: h14-012
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "The two robots will process along the gallery lanes for 12 metres in 2-metre stages, alternating, the left-lane robot leading off."
    expect: *lf_12_2_a
    note: "voice: museum curator"
  - id: h14-013
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Hi po, advance 6 meters po, 2 meters per segment, alternating, and spot_a first po. Salamat!"
    expect: *lf_6_2_a
    note: "voice: Filipino English"
  - id: h14-014
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "14:02 - plan for run 7. Modalities: IR + RGB. Sites: POI 1, POI 2. Constraint: at most one platform per site at a time (single-server). Order: complete POI 2 (both modalities) before POI 1; within each site, RGB before IR. Note: heat pad at POI 1 switched on at 13:40."
    expect: *p2first_vt_x
    note: "voice: lab notebook"
  - id: h14-015
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "They can both be at the cone together, that's fine by me, no need to be taking turns. Thermal and photo at the cone, then thermal and photo at the bucket."
    expect: *p1first_s
    note: "voice: Welsh English"
  - id: h14-016
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "ok squad here's the route. we're doing the ice bucket (cold objective) first, full clear - thermal + RGB - and only after that's done do we touch the cone. at the cone only the RGB matters, skip the IR there. no doubling on one objective btw, one bot at a time on each. gl hf"
    expect: *p2first_v1_x
    note: "voice: gamer"
  - id: h14-017
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Please have the colour camera photograph the ice bucket, and once that is done, have the thermal camera take its reading of it. Please leave the cone exhibit untouched."
    expect: *p2vt_s
    note: "voice: museum curator"
  - id: h14-018
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "One robot one POI at one time, please keep. Thermal of warm point, then visual of warm point, then thermal of cold point, then visual of cold point."
    expect: *chain_x
    note: "voice: over-literal Korean speaker"
  - id: h14-019
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermal obs on the cone first. Visual obs at the same spot afterwards. Nothing at the bucket. Only one of you at that bedside at a time."
    expect: *p1tv_x
    note: "voice: nurse"
  - id: h14-020
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Mornin. Go walk both spots in the bottom paddock, the cone and the ice bucket, and give each of em a look with the normal camera and a once-over with the heat camera. Grounds a bit soft after the rain so mind yourselves"
    expect: *full_s
    note: "voice: farmer"
  - id: h14-021
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Both spots, both sensors, one dog per spot at a time, no doubling up, yeah?"
    expect: *full_x
    note: "voice: Australian"
  - id: h14-022
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "All four observations at both stations, thermal and visual. Standing order: no two units alongside the same station simultaneously."
    expect: *full_x
    note: "voice: ship's officer of the watch"
  - id: h14-023
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Move them 6 metres, 3 metres at a time, take turns now, the one on the right going first, is it."
    expect: *lf_6_3_b
    note: "voice: Welsh English"
  - id: h14-024
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Let's play leapfrog! Each robot hops 1 metre at a time, all the way to 4 metres. They take turns, and it doesn't matter who goes first!"
    expect: [*lf_4_1_a, *lf_4_1_b]
    note: "voice: kindergarten teacher"
  - id: h14-025
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Subject: robot run Thursday\n\nHi all,\n- Scope: both POIs, thermal + visual\n- Sequence: all thermal first (either POI order), then all visual\n- Constraint: max 1 robot per POI at a time\n- Batteries: charged overnight\n\nAction: go when ready. Thx"
    expect: *tall_x
    note: "voice: project manager's email"
  - id: h14-026
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Relay style: 12 metres, 4 metre legs, B kicks off, then A, then B, and so on to the end."
    expect: *lf_12_4_b
    note: "voice: sports coach"
  - id: h14-027
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "both dogs just go 8m in 4m chunks, no need to take turns, they can both go whenever 🐕🐕"
    expect: *lf_8_4_free
    note: "voice: teenager"
  - id: h14-028
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Walk them two dogs 6 metres up the row, 2 metres a go, taking turns, the right-hand one starts."
    expect: *lf_6_2_b
    note: "voice: farmer"
  - id: h14-029
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Welcome, everyone! Our first stop is the cone - it hides a heat pad. Our thermal robot will look at it first, then our colour robot. After that we stroll over to the ice bucket, the colder of our two attractions, where the same two robots do the same two looks in the same order. Only one robot at each attraction at any time, please - they're shy."
    expect: *chain_x
    note: "voice: tour guide"
  - id: h14-030
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Both spots get the heat camera. Only the cone gets the ordinary camera."
    expect: *t1v1t2_s
    note: "voice: farmer"
  - id: h14-031
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "- Distance: 9 m\n- Segment: 4.5 m\n- Turn-taking: not required (robots move independently)"
    expect: *lf_9_4p5_free
    note: "voice: project manager's bullets"
  - id: h14-032
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Kindly photograph both exhibits - the cone with its heat pad, and the ice bucket - in ordinary colour light. No infrared this time; the conservators already have what they need."
    expect: *vis_s
    note: "voice: museum curator"
  - id: h14-033
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Once upon a time, two robot dogs wanted to reach the end of their lanes, twelve metres away. They hopped four metres at a time, taking turns, and the left-lane dog, spot_a, always went first."
    expect: *lf_12_4_a
    note: "voice: bedtime story"
  - id: h14-034
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Use the RGB dog on both the cone and the bucket, and the heat-seeing one on the cone only."
    expect: *t1v1v2_s
    note: "voice: farmer"
  - id: h14-035
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Scope of works: visual inspection of the near site and of the far site. Thermographic inspection of neither."
    expect: *vis_s
    note: "voice: insurance assessor"
  - id: h14-036
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "get the one with the thermal gadget to have a look at both of them things, the cone and the bucket, and the other one with the ordinary camera to do the same, but not both dogs at one thing at once, theyll only trip over each other"
    expect: *full_x
    note: "voice: grandmother"
  - id: h14-037
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Neither of our two 'patients' (the cone and the ice bucket) needs visual obs today. Just the thermal on the warm one; the cold one's fine as it is."
    expect: *t1_s
    note: "voice: nurse"
  - id: h14-038
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "There are two points: the point with the cone and the point with the ice. On the former, do only the photo; on the latter, do the photo and the thermography, the photo before."
    expect: *v1p2vt_s
    note: "voice: over-literal French speaker"
  - id: h14-039
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Two robots move 5 m, each segment 2.5 m, alternate, B first."
    expect: *lf_5_2p5_b
    note: "voice: over-literal Korean speaker"
  - id: h14-040
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Two sites po: the cone is the first, the ice bucket is the second. Thermal on the second one only po, and visual on the first one only."
    expect: *v1t2_s
    note: "voice: Filipino English"
  - id: h14-041
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "And on your left, ladies and gentlemen, the heat pad under the cone, which will be getting an infrared survey and a colour photo session, and over there the ice bucket, which gets the very same treatment. Do stay together... well, not the robots, they may share a spot if they like."
    expect: *full_s
    note: "voice: tour guide"
  - id: h14-042
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Make the IR robot check both POI, and make the RGB robot check both POI. The two of them fit share one spot, no wahala."
    expect: *full_s
    note: "voice: Nigerian English"
  - id: h14-043
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Transect walk: advance 3 m along the lane in 1 m steps, the two units alternating, unit A to begin."
    expect: *lf_3_1_a
    note: "voice: archaeologist's dig notes"
  - id: h14-044
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Head to the ice bucket first. While you're there, get both the thermal and the photo. Then do the same at the cone."
    expect: *p2first_s
    note: "voice: Australian"
  - id: h14-045
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Mobilise both dogs along the lane right to the end (12 m) in 6 m stages, taking turns, the left-lane dog first."
    expect: *lf_12_6_a
    note: "voice: nurse"
  - id: h14-046
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Sequence: 1) thermal POI 1  2) thermal POI 2. Visual of both POIs can happen whenever."
    expect: *full_t12_s
    note: "voice: project manager"
  - id: h14-047
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Righto team, bit of a windy one out there. Here's the go: the RGB dog does the bucket, then the cone. The IR dog does the cone, then the bucket. No rules about sharing a spot, go for your lives. Oh and don't touch the charging dock."
    expect: *full_v21_t12_s
    note: "voice: Australian"
  - id: h14-048
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Handover. The cone, bed 1: thermal obs due, visual obs due. The ice bucket, bed 2: thermal obs due, visual obs due. Only one of you at a bedside at a time please."
    expect: *full_x
    note: "voice: nurse's handover"
  - id: h14-049
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Every spot, both cameras. Every single one. There's two spots out there so I want four looks. Come on!"
    expect: *full_s
    note: "voice: sports coach at half-time"
  - id: h14-050
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "The robots need to advance 7 metres in segments of 3.5 metres, one robot each time, alternating, starting with the robot A."
    expect: *lf_7_3p5_a
    note: "voice: over-literal Portuguese speaker"
  - id: h14-051
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Now then, could you be taking the RGB one over to the cone for a look, and the IR one over to the bucket, there's lovely. Nothing else, mind."
    expect: *v1t2_s
    note: "voice: Welsh English"
  - id: h14-052
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Commence with the optical pass of the near contact; on completion, optical pass of the far contact; after that, a thermal pass of the far contact. No thermal pass of the near contact this watch."
    expect: *seq_v1v2t2_s
    note: "voice: ship's officer of the watch"
  - id: h14-053
    category: base
    team: examples/teams/cross_modal.yaml
    text: "G'day, quick one - check the temp on the cone with the IR and grab a pic of the ice bucket with the RGB. That's it, cheers legend"
    expect: *t1v2_s
    note: "voice: Australian"
  - id: h14-054
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "pls point the FLIR at the ice bucket 🧊 and the colour cam at the cone 🔺 thats literally it lol no cap"
    expect: *v1t2_s
    note: "voice: teenager"
  - id: h14-055
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "leapfrog speedrun: full lane (12m), 4m hops, alternate turns. doesn't matter who goes first"
    expect: [*lf_12_4_a, *lf_12_4_b]
    note: "voice: gamer"
  - id: h14-056
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Howzit. Need an IR check of the cone, an IR check of the bucket and a visual check of the bucket. The cone's visual isn't needed today. Lekker, thanks."
    expect: *t1t2v2_s
    note: "voice: South African English"
  - id: h14-057
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Suppose the RGB dog got to the cone - what would it do there? Take a photo of it, I hope, because that's what I want. And after that, the IR dog should check it with the heat camera. That's all."
    expect: *p1vt_s
    note: "voice: 'what would you do if' hypothetical"
  - id: h14-058
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "1/ today's robot to-do: heat readings from the ice bucket 🧊\n2/ then colour footage of the ice bucket\n3/ that's the whole list. the cone gets a day off"
    expect: *p2tv_s
    note: "voice: tweet thread"
  - id: h14-059
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "The robots will advance 10 metres with segments of 5 metres. First the robot of the right lane moves, after the robot of the left lane, and like this alternately."
    expect: *lf_10_5_b
    note: "voice: over-literal Turkish speaker"
  - id: h14-060
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Hi team,\n\nAction items for today:\n- IR survey of POI 1 (owner: spot_ir)\n- RGB capture of POI 2 (owner: spot_rgb)\n\nOut of scope: visual of POI 1, thermal of POI 2.\n\nThanks,\nDana"
    expect: *t1v2_s
    note: "voice: project manager's email"
  - id: h14-061
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Claim ref 4471. Please attend and document all four items: thermal reading at POI 1, visual at POI 1, thermal at POI 2, visual at POI 2. Only one assessor on a site at a time, per policy."
    expect: *full_x
    note: "voice: insurance assessor"
  - id: h14-062
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Get the bucket done ahead of the cone - both cameras at each. Simple as."
    expect: *p2first_s
    note: "voice: sports coach"
  - id: h14-063
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance of 12 metres by segments of 2 metres, with alternation between the two robots, the robot B commencing."
    expect: *lf_12_2_b
    note: "voice: over-literal French speaker"
  - id: h14-064
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "- Visual: all POIs\n- Thermal: none of them\n- Order: POI 2 before POI 1"
    expect: *vis21_s
    note: "voice: project manager's bullets"
  - id: h14-065
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "the two of them (cone + bucket) need both cams each 📸🌡️ but only one bot per spot at once ok??"
    expect: *full_x
    note: "voice: teenager"
  - id: h14-066
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance both units to the lane's end, 12 metres, in a single 12 metre leg each - the starboard unit (right lane) first, then the port unit."
    expect: *lf_12_12_b
    note: "voice: ship's officer of the watch"
  - id: h14-067
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Spot IR, get to the cone and heat-scan it. Once you're done with it, RGB, you go photograph it. Bucket's not in the plan."
    expect: *p1tv_s
    note: "voice: sports coach"
  - id: h14-068
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "The robot with the rainbow eyes (that's the colour camera!) looks at the cone, and the robot with the warm eyes (that's the heat camera!) looks at the cone and at the bucket."
    expect: *t1v1t2_s
    note: "voice: kindergarten teacher"
  - id: h14-069
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "n = 2 sites x 2 modalities = 4 acquisitions. All of them. Order irrelevant. Co-location of units at a site: permitted."
    expect: *full_s
    note: "voice: lab notebook"
  - id: h14-070
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Each of two points - thermal and visual. At each point, visual first, thermal after."
    expect: *vt_s
    note: "voice: Russian speaker, no articles"
  - id: h14-071
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Dem fit work side by side for the same point, e no matter. Just do thermal for both points, no visual."
    expect: *therm_s
    note: "voice: Nigerian English"
  - id: h14-072
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Request: thermal data collection of cold point (ice bucket), and visual data collection of cold point. Warm point no need. Thank you for your hard work."
    expect: *p2_s
    note: "voice: over-literal Korean speaker"
  - id: h14-073
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "1. SITUATION: two POIs, the cone and the ice bucket. 2. MISSION: thermal and visual recon of both POIs. 3. EXECUTION: any sequence. 4. SERVICE SUPPORT: batteries at 80%. 5. COMMAND AND SIGNAL: deconflict - one asset per POI at any time."
    expect: *full_x
    note: "voice: military five-paragraph order"
  - id: h14-074
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Both POIs po, thermal and visual for each, and all the visual ones first before any thermal po."
    expect: *vall_s
    note: "voice: Filipino English"
  - id: h14-075
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Do not begin the thermal acquisition at POI 1 until the visual at POI 1 is logged. Same rule at POI 2. Both POIs, both modalities."
    expect: *vt_s
    note: "voice: lab notebook"
  - id: h14-076
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "1. SITUATION: heat pad under the cone at POI 1; ice bucket at POI 2. Weather fair. 2. MISSION: Spot-IR and Spot-RGB conduct thermal and visual characterisation of both POIs. 3. EXECUTION: at each POI the thermal precedes the visual. One robot per POI at any time. 4. SUSTAINMENT: batteries swapped at 0800. 5. COMMAND AND SIGNAL: report on completion."
    expect: *tv_x
    note: "voice: military five-paragraph order"
  - id: h14-077
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "left dog leaps first,\nright dog next, turn about -\nthree metres, to six"
    expect: *lf_6_3_a
    note: "voice: haiku"
  - id: h14-078
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Hello love, hope the weather's kinder where you are. Now, here's what I'd like. The warm cone first - just the heat camera on it, nothing fancy. Then after that the bucket of ice, and that wants the heat camera and a proper photograph, the photograph after the heat. Don't bother photographing the cone. And it doesn't matter if the two of them end up at the same place together, they're only machines. Lots of love, Nan x"
    expect: *t1first_p2tv_s
    note: "voice: grandmother's letter-style message"
  - id: h14-079
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Do the two thermals first, hey - both of them, before any of the photos. Then the photos of both."
    expect: *tall_s
    note: "voice: South African English"
  - id: h14-080
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "We need the realization of a thermal inspection of the point of interest number one and the realization of a visual inspection of the same point, first the visual and after the thermal."
    expect: *p1vt_s
    note: "voice: over-literal Spanish speaker"
  - id: h14-081
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Alright, leapfrog drill: 12 metres down the lane in 3 metre bursts. A goes first, then B, then A again - you alternate all the way to the end."
    expect: *lf_12_3_a
    note: "voice: sports coach"
  - id: h14-082
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Heat camera on the cone, then camera on the cone, then heat camera on the bucket, then camera on the bucket - one after the other, shot."
    expect: *chain_s
    note: "voice: South African English"
  - id: h14-083
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Move forward 10 meters, segment 2.5 meters, robots alternate, robot A begins."
    expect: *lf_10_2p5_a
    note: "voice: Russian speaker, no articles"
  - id: h14-084
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Good afternoon. I need that the robot of the thermal camera visits the two points, first the point of the ice and after the point of the cone, and that the robot of the normal camera photographs only the point of the cone, but only when the thermal robot has finished all. Is permitted that two robots are in a same point."
    expect: *t2first_t1v1_s
    note: "voice: over-literal Spanish speaker"
  - id: h14-085
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Kindly do the needful: capture visual images of POI 1 and POI 2 and also thermal images of POI 1 and POI 2. Please revert once done."
    expect: *full_s
    note: "voice: Indian English"
  - id: h14-086
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Bounding overwatch. Distance 9 m. Bounds of 3 m. Spot_b bounds first while spot_a covers, then alternate."
    expect: *lf_9_3_b
    note: "voice: military"
  - id: h14-087
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Go to ice bucket. Make thermal measurement and make photo with RGB camera. After, go to cone, make same. Only one robot at point at same time, please."
    expect: *p2first_x
    note: "voice: Russian speaker, no articles"
  - id: h14-088
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Bring the heat camera to bear on the near contact, then train the optical on her. Far contact: optical only. One unit per contact at a time."
    expect: *p1tv_v2_x
    note: "voice: ship's officer of the watch"
  - id: h14-089
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "The two robots can be in the same point at the same time, no problem. Make the thermal and the visual of the point two."
    expect: *p2_s
    note: "voice: over-literal Spanish speaker"
  - id: h14-090
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Spot-IR, you're on the heat pad. Spot-RGB, you're marking the bucket. That's the whole play, go!"
    expect: *t1v2_s
    note: "voice: sports coach"
  - id: h14-091
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "See the cone? That one wants a heat picture. And the bucket? Same for that one, and a photo of it too. Do the cone before you start on the bucket."
    expect: *t1_before_p2_s
    note: "voice: farmer"
  - id: h14-092
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "What if we had them leapfrog 6 metres in 3 metre goes, alternating, without caring who starts? Let's do exactly that."
    expect: [*lf_6_3_a, *lf_6_3_b]
    note: "voice: 'what would you do if' hypothetical"
  - id: h14-093
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "When the robot thermal finishes the point one, the robot visual can start the point one. In the point two, the same thing: first thermal, after visual."
    expect: *tv_s
    note: "voice: over-literal Portuguese speaker"
  - id: h14-094
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog 'em down 8 metres, 2 metre hops, taking turns, whichever one you reckon should go first."
    expect: [*lf_8_2_a, *lf_8_2_b]
    note: "voice: Australian"
  - id: h14-095
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Can you get the infrared camera on the cone and on the ice bucket - treat them like two patients - and the regular camera on both once the infrared's finished with both. Ta."
    expect: *tall_s
    note: "voice: nurse"
  - id: h14-096
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "It is necessary the realisation of a thermography of the two points of interest, and, after the totality of the thermographies, a photography of the two points."
    expect: *tall_s
    note: "voice: over-literal French speaker"
  - id: h14-097
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "After having made the photographs of the two points, you make the thermographies of the two points."
    expect: *vall_s
    note: "voice: over-literal French speaker"
  - id: h14-098
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Okes, leapfrog to 9 m in 3 m jumps, alternate, and I don't mind who starts."
    expect: [*lf_9_3_a, *lf_9_3_b]
    note: "voice: South African English"
  - id: h14-099
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "and its alright if both of them go to the same one together, i dont mind, as long as the cone and the bucket both get their photo and their heat picture"
    expect: *full_s
    note: "voice: grandmother"
  - id: h14-100
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The bucket with the ice in it, take its temperature with the heat camera, and the cone, do that one too, and then when youve done them both take a photo of them both"
    expect: *tall_s
    note: "voice: grandmother"
  - id: h14-101
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Good morning sir. Please the two robots should go to both POI and do the thermal and the visual for each one. But make sure say the visual for POI 2 come before anything at POI 1. Two robots fit stand for one POI, no problem. Thank you sir."
    expect: *full_v2first_s
    note: "voice: Nigerian English"
  - id: h14-102
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "{\"jobs\": [\"thermal_capture@poi_1\", \"visual_capture@poi_1\", \"thermal_capture@poi_2\"], \"max_robots_per_poi\": 1}  # no visual capture at poi_2"
    expect: *t1v1t2_x
    note: "voice: data scientist, half-JSON"
  - id: h14-103
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "only one of the two sites needs doing today: the ice bucket. thermal only. that's it 🙏"
    expect: *t2_s
    note: "voice: tweet"
  - id: h14-104
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Re: the two items noted. Item A (the cone with heat pad): thermal only. Item B (the ice bucket): as for Item A, plus a visual."
    expect: *t1t2v2_s
    note: "voice: insurance assessor"
  - id: h14-105
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermographic inspection of the far site is to be completed prior to visual inspection of the near site. No other inspections are instructed."
    expect: *t2_then_v1_s
    note: "voice: insurance assessor"
  - id: h14-106
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "In this order, please: 1. Photograph the cone. 2. Take the cone's thermal reading. 3. Photograph the ice bucket. 4. Take the ice bucket's thermal reading."
    expect: *seq_v1t1v2t2_s
    note: "voice: museum curator"
  - id: h14-107
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Sir, as discussed in morning meeting: thermal of POI 1 and POI 2 both required; visual only for POI 2. Thermal of POI 2 should be done before visual of POI 2. Also thermal of POI 1 before thermal of POI 2. Sharing of POI is allowed, no issue. Kindly confirm."
    expect: *seq_t1t2v2_s
    note: "voice: Indian English"
  - id: h14-108
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Yo crew, here's the set: IR on the bucket, RGB on the bucket, IR on the cone, RGB on the cone. Spin 'em in any order you like, and sharing the floor is cool - two dogs at one spot is fine."
    expect: *full_s
    note: "voice: DJ"
  - id: h14-109
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "...and before the sun went down, the colour robot had to take a picture of the ice bucket, and only when it had could the heat robot look at the cone. Nothing else happened that day."
    expect: *v2_then_t1_s
    note: "voice: bedtime story"
  - id: h14-110
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Before the visual of the second point, do the visual of the first point. Only visual, no thermal."
    expect: *vis12_s
    note: "voice: over-literal Turkish speaker"
  - id: h14-111
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Hi po! Pakicheck naman po the POI 1 using the infrared, then after that po the RGB also at POI 1. POI 2 is not needed po. Thank you po!"
    expect: *p1tv_s
    note: "voice: Filipino English"
  - id: h14-112
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "now the two of them dogs, theyre to go along to the end of that lane, twelve metres is it, in two lots of six, and they neednt wait for each other"
    expect: *lf_12_6_free
    note: "voice: grandmother"
  - id: h14-113
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "All four readings. Per feature: IR, then photo. Both features."
    expect: *tv_s
    note: "voice: archaeologist's dig notes"
  - id: h14-114
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "...LEAPFROG ADVISORY FOR THE LANE... ADVANCE TEN METRES IN TWO-METRE SEGMENTS... NO TURN-TAKING IN EFFECT... EACH ROBOT PROCEEDS INDEPENDENTLY..."
    expect: *lf_10_2_free
    note: "voice: weather-radio bulletin"
  - id: h14-115
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Each exhibit is to receive a thermal examination; neither requires photography."
    expect: *therm_s
    note: "voice: museum curator"
  - id: h14-116
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "All points, visual check. No thermal check for any point."
    expect: *vis_s
    note: "voice: over-literal Korean speaker"
  - id: h14-117
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Evening handover. Two patients. Bed 1 (the cone, the warm one): needs visual obs, then thermal obs. Bed 2 (the ice bucket): thermal obs only, and that can only start once bed 1 is fully done. Visitors: one at a time at each bedside. Any questions, bleep me."
    expect: *p1vt_t2_x
    note: "voice: nurse's shift handover"
  - id: h14-118
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Tonight's flight: a thermal reading of the warm one, a thermal reading of the cold one, and a visual appraisal of each. Single pour per table - one robot per point at a time, please."
    expect: *full_x
    note: "voice: sommelier"
  - id: h14-119
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Use the camera of infrared in the two points, and use the camera normal in the two points also. Is not permitted two robots in the same point at the same time."
    expect: *full_x
    note: "voice: over-literal Portuguese speaker"
  - id: h14-120
    category: base
    team: examples/teams/cross_modal.yaml
    text: "thermal and colour\nfor the cone and the ice bucket\nall four, in any order"
    expect: *full_s
    note: "voice: haiku"
  - id: h14-121
    category: base
    team: examples/teams/cross_modal.yaml
    text: "now dear take the heat camera over to that bucket of ice and then to the cone with the warm pad under it, bucket first mind, thats how your grandad always did things, and thats all, no pictures needed"
    expect: *therm21_s
    note: "voice: grandmother"
  - id: h14-122
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Take the thermal camera to the cone, is it, and the RGB to the cone as well, and then the RGB on to the bucket once it's done the cone. No IR on the bucket, mind."
    expect: *t1v1v2_v12_s
    note: "voice: Welsh English"
  - id: h14-123
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "pipeline: IR@poi_2 -> RGB@poi_2 -> IR@poi_1 -> RGB@poi_1"
    expect: *seq_t2v2t1v1_s
    note: "voice: data scientist"
  - id: h14-124
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Day 3. Required before backfill: thermal survey of Feature 1 (cone / heat pad, POI 1); photographic record of same; thermal survey of Feature 2 (ice bucket, POI 2); photographic record of same. The photographic record of each feature is to follow its thermal survey."
    expect: *tv_s
    note: "voice: archaeologist's dig notes"
  - id: h14-125
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Abeg, go and check the cold one, the ice bucket, with the thermal camera. Just that one thing o, nothing more. Thank you well well."
    expect: *t2_s
    note: "voice: Nigerian English"
  - id: h14-126
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Both POIs po, thermal and visual. Pero po, finish everything at POI 1 first before going to POI 2, and one robot lang po per POI at a time."
    expect: *p1first_x
    note: "voice: Filipino English"
  - id: h14-127
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Officer of the watch to deck party: proceed to point of interest two, the ice bucket, and examine it both thermally and visually. Point of interest one is not to be visited this watch. Carry on."
    expect: *p2_s
    note: "voice: ship's officer of the watch"
  - id: h14-128
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Once upon a time, the little infrared robot trotted to the cold ice bucket and looked at it with its heat eyes. When it was done, the little colour robot trotted to the very same bucket and took its picture, because only one little robot could stand by the bucket at a time. And that was all they did. The end."
    expect: *p2tv_x
    note: "voice: bedtime story"
  - id: h14-129
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "FYI no exclusivity needed - bots can overlap at a POI. Scope: thermal + visual @ POI 1, thermal + visual @ POI 2, all thermals first."
    expect: *tall_s
    note: "voice: project manager"
  - id: h14-130
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "for poi in [poi_2, poi_1]:\n    spot_rgb.photo(poi)   # one after the other, poi_2 first\n# spot_ir sits this one out"
    expect: *vis21_s
    note: "voice: data scientist, pseudo-code"
  - id: h14-131
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Please use the EO camera on POI 1 and the LWIR on POI 1 itself, thermal first then EO. POI 2 not required."
    expect: *p1tv_s
    note: "voice: Indian English"
  - id: h14-132
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "normal cam on the warm one pls, and heat cam on the other one 🙏 nothing else"
    expect: *v1t2_s
    note: "voice: teenager"
  - id: h14-133
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Spacing, people! Never two of you on the same spot. IR on the bucket, camera on the bucket. Let's go."
    expect: *p2_x
    note: "voice: sports coach"
  - id: h14-134
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Two objects are on display: the heated cone and the ice bucket. Photograph the latter only, and give the former a thermal examination."
    expect: *t1v2_s
    note: "voice: museum curator"
  - id: h14-135
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Order of play: (a) RGB on the cone, (b) RGB on the bucket, (c) IR on the cone, (d) IR on the bucket. Stick to that exactly, one after the other."
    expect: *seq_v1v2t1t2_s
    note: "voice: Australian"
  - id: h14-136
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "For the first point only, the two cameras; for the second point, nothing."
    expect: *p1_s
    note: "voice: over-literal French speaker"
  - id: h14-137
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Our sites are small, so one visitor per site at a time, please. The robots will visit both the cone and the ice bucket, the colour camera first at each and the heat camera after."
    expect: *vt_x
    note: "voice: tour guide"
  - id: h14-138
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "ok speedrun strat: IR dog aggros the cone first then the bucket, RGB dog just chills at spawn this run. gg"
    expect: *therm12_s
    note: "voice: gamer"
  - id: h14-139
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The warm one - heat cam. The cold one - heat cam, and the RGB on it after the heat cam's done with it."
    expect: *t1p2tv_s
    note: "voice: sports coach"
  - id: h14-140
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "robot thread 🧵\n1/ IR scan of the cone, and the same with the RGB\n2/ repeat both of those at the bucket\n3/ any order is fine but one bot per spot at a time pls"
    expect: *full_x
    note: "voice: tweet thread"
  - id: h14-141
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "omg ok so 🧊 bucket = heat cam AND normal cam, 🔺 cone = just the normal cam. do the bucket stuff first (heat cam then normal cam) and THEN the cone. and NO two bots at the same spot at once or they bonk 💀 ty ily"
    expect: *p2tv_then_v1_x
    note: "voice: teenager"
  - id: h14-142
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Visual obs on bed 2 (the ice bucket) only after the thermal obs on bed 1 (the cone) is done. Those two only."
    expect: *t1_then_v2_s
    note: "voice: nurse"
  - id: h14-143
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Hello. Today mission is below.\n1) warm point: thermal check and visual check. Visual check must be after thermal check.\n2) cold point: only visual check.\n3) cold point visual check is after all warm point work.\nOne robot per point at one time is rule."
    expect: *p1tv_then_v2_x
    note: "voice: over-literal Korean speaker"
  - id: h14-144
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Exp 14b. Protocol: (i) acquisition of LWIR frames of POI 2; (ii) acquisition of LWIR frames of POI 1. (i) prior to (ii). No RGB acquisition required."
    expect: *therm21_s
    note: "voice: lab notebook"
  - id: h14-145
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "What would you do if I told you only one robot's allowed at a site at a time? Well, that's the case, so do it that way: photos of both sites, nothing thermal."
    expect: *vis_x
    note: "voice: 'what would you do if' hypothetical"
  - id: h14-146
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Kindly ensure that at no point of time two robots are present at a single POI. Tasks: thermal and visual at both POIs, thermal before visual at each POI."
    expect: *tv_x
    note: "voice: Indian English"
  - id: h14-147
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "It is forbidden that two robots are at the same point of interest in the same time. Take the visual of point one and the thermal of point two."
    expect: *v1t2_x
    note: "voice: over-literal Turkish speaker"
  - id: h14-148
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "no stacking on objectives - one bot per POI at a time. run IR + RGB on POI 1 only"
    expect: *p1_x
    note: "voice: gamer"
  - id: h14-149
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Kindly advance both robots 12 m in 3 m segments. No alternation is required; both may move simultaneously."
    expect: *lf_12_3_free
    note: "voice: Indian English"
  - id: h14-150
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Forecast for the yard: infrared coverage of point of interest one this morning, followed by optical coverage of point of interest two. Nothing further expected."
    expect: *t1_then_v2_s
    note: "voice: weather forecaster"
