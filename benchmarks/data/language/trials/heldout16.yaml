# Sealed held-out set 16: 150 phrasings for the fleet language front-end.
# How it was written: every item was written by hand, from the author brief, FORMAT.txt,
# conventions.txt, shapes_template.yaml, the two team files (examples/teams/cross_modal.yaml and
# examples/teams/leapfrog.yaml) and the hardware-trial section of the paper. The parser source,
# its tests, the docs, the benchmarks, other phrasing corpora and the git history were not read.
# No item was run through the parser, `fleet plan`, `fleet bench` or any other fleet code; only
# the format checker (load_corpus) was used. The shapes block was expanded with a small script
# that builds the graphs from the conventions and reproduces shapes_template.yaml exactly.
# Writers imagined: robotics researchers and PhD students, fleet operators on shift, field and
# test engineers, lab technicians, a PI in a hurry, a safety officer, an industrial inspection
# contractor, an undergraduate on the first day, a visiting researcher, and operators whose first
# language is German, Spanish, Mandarin, Hindi, Japanese, Italian, Polish, Brazilian Portuguese,
# Persian or Swahili, writing in English (consoles, chat, tickets, lab notebooks).
#
# Measured once, sealed, at c70b4a0: 113 correct, 29 refused, 6 misread and reported, 2 silent misreads.
# New anchors follow the template naming: mixed subsets by keys (t1v1t2_s, v1t2v2_x, ...),
# chain_<keys> for any stated linear sequence (chain_v1t2_s = v1 < t2), <subset>_<pairs> for a
# subset with a partial order (full_t1v1_s = all four, only t1 < v1; t1_p2tv_s = t1 plus p2tv),
# p2first_vt = POI 2 wholly first plus visual before thermal at each POI (the pairs the text states).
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
  chain_t2v1_s: &chain_t2v1_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: [[t2, v1]]
  chain_v1t1v2t2_s: &chain_v1t1v2t2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v1, t1], [t1, v2], [v2, t2]]
  chain_v1t1v2t2_x: &chain_v1t1v2t2_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[v1, t1], [t1, v2], [v2, t2]]
  chain_v1t2_s: &chain_v1t2_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: [[v1, t2]]
  chain_v1t2_x: &chain_v1t2_x
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: [[v1, t2]]
  chain_v2t2v1t1_s: &chain_v2t2v1t1_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v2, t2], [t2, v1], [v1, t1]]
  full_t1v1_s: &full_t1v1_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, v1]]
  full_t2v2_x: &full_t2v2_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t2, v2]]
  full_v2t2_s: &full_v2t2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v2, t2]]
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
  lf_12_12_free: &lf_12_12_free
    tasks:
      - {key: a1, requires: [navigate], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [navigate], location: b_4, robots: [spot_b]}
    exclusive: false
    order: []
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
  lf_5_1_b: &lf_5_1_b
    tasks:
      - {key: a1, requires: [navigate], at: [1, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [2, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [3, 1.5], robots: [spot_a]}
      - {key: a4, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
      - {key: a5, requires: [navigate], at: [5, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [1, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [2, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
      - {key: b4, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
      - {key: b5, requires: [navigate], at: [5, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4], [a4, b5], [b5, a5]]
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
  lf_6_6_b: &lf_6_6_b
    tasks:
      - {key: a1, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1]]
  lf_8_2_free: &lf_8_2_free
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
    order: [[a1, a2], [a2, a3], [a3, a4], [b1, b2], [b2, b3], [b3, b4]]
  lf_8_4_b: &lf_8_4_b
    tasks:
      - {key: a1, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [8, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [8, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]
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
  p2first_vt_x: &p2first_vt_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t2, t1], [t2, v1], [v2, t1], [v2, v1], [v1, t1], [v2, t2]]
  t1_p2tv_s: &t1_p2tv_s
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
  t1v1t2_t2v1_s: &t1v1t2_t2v1_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: [[t2, v1]]
  t1v1t2_x: &t1v1t2_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: []
  therm_x: &therm_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: []
  v1_p2vt_x: &v1_p2vt_x
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[v2, t2]]
  v1t2_x: &v1t2_x
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: []
  v1t2v2_s: &v1t2v2_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  v1t2v2_x: &v1t2v2_x
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
  v2_s: &v2_s
    tasks:
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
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
  - id: h16-001
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Check both POIs thermally and visually, one robot per POI at a time."
    expect: *full_x
    note: "writer: fleet operator on shift, terse"
  - id: h16-002
    category: base
    team: examples/teams/cross_modal.yaml
    text: "pls take thermla and visual readings at poi 1 and poi 2"
    expect: *full_s
    note: "writer: PhD student, chat shorthand"
  - id: h16-003
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Photograph the ice bucket."
    expect: *v2_s
    note: "writer: lab technician; single visual task"
  - id: h16-004
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Hi team, can you get the robots to examine the heat pad under the cone, both thermally and visually? Nothing needed at the bucket today. Thanks!"
    expect: *p1_s
    note: "writer: polite request with a NOT"
  - id: h16-005
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Thermally scan point of interest 2 and then visually inspect it."
    expect: *p2tv_s
    note: "writer: research engineer"
  - id: h16-006
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Please inspect the both POIs only thermal, the visual camera is not needed today."
    expect: *therm_s
    note: "writer: German-speaking operator"
  - id: h16-007
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Survey POI 1 visualy and POI 2 thermally."
    expect: *v1t2_s
    note: "writer: field engineer; mixed pair"
  - id: h16-008
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Look at the cone with the RGB robot and at the bucket with the IR robot. Don't send them both to the same POI at the same time."
    expect: *v1t2_x
    note: "writer: test engineer"
  - id: h16-009
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Characterise both points of interest, visual and thermal. No restriction on sharing a POI."
    expect: *full_s
    note: "writer: visiting researcher (British spelling)"
  - id: h16-010
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Run a thermal check on POI 1. That's all."
    expect: *t1_s
    note: "writer: operator; single task"
  - id: h16-011
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Inspect visually the two points of interest, please, and after that inspect them thermally."
    expect: *vall_s
    note: "writer: Spanish-speaking researcher; all visual before all thermal"
  - id: h16-012
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Examine POI 2 visually and thermally; only one robot may be at a POI at any time."
    expect: *p2_x
    note: "writer: safety-minded test engineer"
  - id: h16-013
    category: base
    team: examples/teams/cross_modal.yaml
    text: "get IR on poi1 and poi2, RGB on poi2 only"
    expect: *t1t2v2_s
    note: "writer: PI in a hurry"
  - id: h16-014
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Inspect both points of interest with both sensors. Start with POI 2 and finish it completely before going to POI 1."
    expect: *p2first_s
    note: "writer: field engineer"
  - id: h16-015
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Take a visual look at POI 1 and POI 2. No thermal this time."
    expect: *vis_s
    note: "writer: lab technician"
  - id: h16-016
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Need an IR survey of both POIs plus a visual survey of both, one robot at a POI at a time."
    expect: *full_x
    note: "writer: operator"
  - id: h16-017
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Requesting thermal data from POI 1 and RGB imagery of POI 2. Regards, K. Osei (site inspection)"
    expect: *t1v2_s
    note: "writer: industrial inspection contractor"
  - id: h16-018
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "A visual inspection of the ice bucket, followed by a thermal inspection of the same bucket."
    expect: *p2vt_s
    note: "writer: researcher"
  - id: h16-019
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Today's job: thermography of point of interest 1 and point of interest 2. No visual work."
    expect: *therm_s
    note: "writer: inspection contractor"
  - id: h16-020
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual characterisation of both POIs, with thermal capture preceding visual capture at each POI."
    expect: *tv_s
    note: "writer: PhD student writing formally"
  - id: h16-021
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Kindly arrange thermal inspection and visual inspection of POI-1 only. Only one robot at the POI at one time."
    expect: *p1_x
    note: "writer: Hindi-speaking engineer"
  - id: h16-022
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "What I need is a visual assessment of POI 2, nothing else."
    expect: *v2_s
    note: "writer: PI"
  - id: h16-023
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Full coverage please: IR and RGB at POI 1 and POI 2. Completion of the thermal pass on both sites before any visual pass begins."
    expect: *tall_s
    note: "writer: test engineer"
  - id: h16-024
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Ticket #4471: thermal + visual QA of both points of interest. Requirement: single robot per POI at any given time."
    expect: *full_x
    note: "writer: ticket"
  - id: h16-025
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "heat readings from the cone and the bucket, and a photo of the cone"
    expect: *t1v1t2_s
    note: "writer: undergrad, chat"
  - id: h16-026
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Request: IR measurement of POI 1 and POI 2, and visual check of POI 1 and POI 2. Simultaneous presence of two robots at same POI is OK."
    expect: *full_s
    note: "writer: Japanese-speaking visiting researcher"
  - id: h16-027
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "An optical inspection of point of interest 1 is the first priority; the thermal inspection of point of interest 1 comes after it."
    expect: *p1vt_s
    note: "writer: researcher"
  - id: h16-028
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Documentation of both POIs in RGB, then thermal imaging of both."
    expect: *vall_s
    note: "writer: lab notebook style"
  - id: h16-029
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Just need a thermal reading of the bucket for the log, thanks."
    expect: *t2_s
    note: "writer: lab technician"
  - id: h16-030
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Thermal analysis of POI 2 and visual analysis of POI 1, please. Robots should not be on the same POI in the same time."
    expect: *v1t2_x
    note: "writer: Polish-speaking operator"
  - id: h16-031
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Point the FLIR at the cone and at the bucket. Leave the RGB dog at home."
    expect: *therm_s
    note: "writer: field engineer; explicit NOT"
  - id: h16-032
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Use the heat camera on POI 1 and the normal camera on POI 1 too."
    expect: *p1_s
    note: "writer: undergrad, first day"
  - id: h16-033
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Send spot_ir to both POIs, and spot_rgb to both POIs as well; never two robots at one POI at the same time."
    expect: *full_x
    note: "writer: operator using robot ids"
  - id: h16-034
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Take the IR Spot to POI 2 first, then the RGB Spot to POI 2 after the IR one is finished there."
    expect: *p2tv_s
    note: "writer: test engineer"
  - id: h16-035
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "With the thermal camera, check point of interest 1. With the RGB camera, check point of interest 2."
    expect: *t1v2_s
    note: "writer: researcher"
  - id: h16-036
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Get the VLM dog to describe both POIs and have the IR dog scan both of them"
    expect: *full_s
    note: "writer: PhD student"
  - id: h16-037
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Run the LWIR camera over POI 1 and POI 2, then run the EO camera over both."
    expect: *tall_s
    note: "writer: inspection contractor jargon"
  - id: h16-038
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Can you use the thermal robot in the poi 2 and the visual robot in the poi 1? They can be in the same place at the same time no problem."
    expect: *v1t2_s
    note: "writer: Brazilian Portuguese speaker; sharing allowed"
  - id: h16-039
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "RGB cam on the bucket, that's it."
    expect: *v2_s
    note: "writer: operator, terse"
  - id: h16-040
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Use both cameras at both points of interest, but make the RGB camera go first at each one."
    expect: *vt_s
    note: "writer: researcher"
  - id: h16-041
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Put the infrared camera on both the ice bucket and the heat pad, and the colour camera on the heat pad only. Keep it to one robot per POI at any time."
    expect: *t1v1t2_x
    note: "writer: visiting researcher"
  - id: h16-042
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Please use spot_rgb to look POI 1 and POI 2, and use spot_ir to look POI 1 and POI 2. One POI only one robot at same time."
    expect: *full_x
    note: "writer: Mandarin-speaking PhD student"
  - id: h16-043
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Have the IR camera image the cone before the RGB camera does, and likewise at the bucket."
    expect: *tv_s
    note: "writer: researcher"
  - id: h16-044
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Only the thermal camera is needed, and only at POI 1."
    expect: *t1_s
    note: "writer: PI"
  - id: h16-045
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "use the optical payload on poi 1 and poi 2 and the thermal payload on poi 2. exclusive POI access required."
    expect: *v1t2v2_x
    note: "writer: inspection contractor"
  - id: h16-046
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Both POIs, both sensors."
    expect: *full_s
    note: "writer: PI in a hurry"
  - id: h16-047
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Each point of interest gets a thermal and a visual inspection, and no POI ever has more than one robot on it at a time."
    expect: *full_x
    note: "writer: safety officer"
  - id: h16-048
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Every POI needs a visual scan; the bucket additionally needs a thermal scan."
    expect: *v1t2v2_s
    note: "writer: researcher"
  - id: h16-049
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Just POI 2, thermal and visual."
    expect: *p2_s
    note: "writer: operator"
  - id: h16-050
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Only one of the POIs needs looking at today: the cone. Both cameras please."
    expect: *p1_s
    note: "writer: field engineer"
  - id: h16-051
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "We don't need visual at either POI, just thermal on all of them."
    expect: *therm_s
    note: "writer: operator"
  - id: h16-052
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Check the two POIs with the two cameras; all thermal work before any visual work."
    expect: *tall_s
    note: "writer: PhD student"
  - id: h16-053
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Neither POI needs IR today - only RGB on each of them, one robot per POI at a time."
    expect: *vis_x
    note: "writer: operator"
  - id: h16-054
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Get both sensors on POI 1, and only the thermal on POI 2."
    expect: *t1v1t2_s
    note: "writer: researcher"
  - id: h16-055
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "For each POI: visual first, then thermal."
    expect: *vt_s
    note: "writer: lab notebook; both sensors implied by 'visual ... thermal' at each POI"
  - id: h16-056
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Please do all the four inspections, thermal and visual for every POI, and each POI can host only one robot in the same moment."
    expect: *full_x
    note: "writer: Italian-speaking researcher"
  - id: h16-057
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Do the thermal one at both spots and the visual one at just the second spot."
    expect: *t1t2v2_s
    note: "writer: undergrad"
  - id: h16-058
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Both robots to both points of interest, each with its own sensor (IR / RGB). Fine for them to share a POI."
    expect: *full_s
    note: "writer: test engineer"
  - id: h16-059
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Single task only: the visual check at POI 1."
    expect: *v1_s
    note: "writer: operator"
  - id: h16-060
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Only one inspection today — thermal, at the second POI."
    expect: *t2_s
    note: "writer: PI"
  - id: h16-061
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Inspect both POIs with IR and RGB. Never two robots at the same POI."
    expect: *full_x
    note: "writer: operator"
  - id: h16-062
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual at both POIs. The robots may share a POI, it's fine if they overlap."
    expect: *full_s
    note: "writer: researcher"
  - id: h16-063
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Please characterise both points of interest visually and thermally, but the robots must not be at the same point of interest simultaneously (we don't want them bumping into each other by the cone)."
    expect: *full_x
    note: "writer: visiting researcher; context"
  - id: h16-064
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Safety requirement for today's run: at no time may both Spots occupy the same POI. Tasks: thermal and visual at POI 1 only."
    expect: *p1_x
    note: "writer: safety officer"
  - id: h16-065
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "IR and visual on POI 2. no exclusivity needed, they can both be there"
    expect: *p2_s
    note: "writer: PhD student"
  - id: h16-066
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "single-server at each POI. thermal+visual at both."
    expect: *full_x
    note: "writer: researcher, paper jargon"
  - id: h16-067
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal scan of both POIs. Whatever else, one robot per POI at a time."
    expect: *therm_x
    note: "writer: operator; exclusive with one sensor"
  - id: h16-068
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Go ahead and let both dogs work the same POI at once if that's faster — thermal and visual at both points of interest."
    expect: *full_s
    note: "writer: PI"
  - id: h16-069
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Please do thermal and visual check for POI 1 and POI 2. Each POI must have one robot only at a time, the other one should wait its turn."
    expect: *full_x
    note: "writer: Swahili-speaking field engineer"
  - id: h16-070
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visual first then thermal at the cone; they take turns, only one of them at the cone at any moment."
    expect: *p1vt_x
    note: "writer: test engineer"
  - id: h16-071
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Look at both points of interest in both modalities; exclusive access per POI is NOT required."
    expect: *full_s
    note: "writer: researcher"
  - id: h16-072
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Do the whole cross-modal thing (IR + RGB at POI 1 and POI 2) but keep one dog per POI at a time, like in the paper."
    expect: *full_x
    note: "writer: PhD student"
  - id: h16-073
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Please the thermal robot check POI 1 and the visual robot check POI 2. Is not problem if they are on same POI at same time."
    expect: *t1v2_s
    note: "writer: Persian-speaking researcher"
  - id: h16-074
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal before visual at each POI, and don't let two robots be at any one POI together."
    expect: *tv_x
    note: "writer: operator; both POIs, both sensors implied"
  - id: h16-075
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Only RGB at both POIs. Co-location is allowed."
    expect: *vis_s
    note: "writer: operator"
  - id: h16-076
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal scan of POI 1, then visual scan of POI 1, then thermal of POI 2, then visual of POI 2."
    expect: *chain_s
    note: "writer: researcher; chain"
  - id: h16-077
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Once the IR robot has finished at POI 1, the RGB robot can do POI 1. Same at POI 2."
    expect: *tv_s
    note: "writer: operator"
  - id: h16-078
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Do POI 1 (thermal and visual) before you do anything at POI 2 (thermal and visual)."
    expect: *p1first_s
    note: "writer: test engineer"
  - id: h16-079
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Visual of both POIs has to be done prior to any thermal. Thermal of both POIs after."
    expect: *vall_s
    note: "writer: inspection contractor"
  - id: h16-080
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Steps:\n1. visual inspection of POI 2\n2. thermal inspection of POI 2\n3. visual inspection of POI 1\n4. thermal inspection of POI 1"
    expect: *chain_v2t2v1t1_s
    note: "writer: numbered steps"
  - id: h16-081
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Only after the ice bucket has been thermally checked should anyone do the thermal check of the cone. No visual today."
    expect: *therm21_s
    note: "writer: researcher"
  - id: h16-082
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Both POIs thermal+visual. At POI 2, do the visual before the thermal; at POI 1 the order doesn't matter."
    expect: *full_v2t2_s
    note: "writer: PhD student"
  - id: h16-083
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Ahead of the visual inspection of POI 1, thermally inspect POI 1. One robot at a time at the POI."
    expect: *p1tv_x
    note: "writer: safety officer"
  - id: h16-084
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Visual on both POIs, bucket before cone."
    expect: *vis21_s
    note: "writer: operator"
  - id: h16-085
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "When the visual check of the cone is done, go do the thermal check of the bucket."
    expect: *chain_v1t2_s
    note: "writer: field engineer; mixed pair with order"
  - id: h16-086
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "First thermal at POI 1 and POI 2, and visual at both only when all thermal is finished. Robots must not share a POI."
    expect: *tall_x
    note: "writer: operator"
  - id: h16-087
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Start with the bucket: thermal and visual there. The cone (thermal and visual) only after the bucket is finished. one robot per poi"
    expect: *p2first_x
    note: "writer: field engineer"
  - id: h16-088
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "visual poi1 -> thermal poi1 -> visual poi2 -> thermal poi2"
    expect: *chain_v1t1v2t2_s
    note: "writer: chat shorthand, arrows"
  - id: h16-089
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Do the thermal of POI 2 first, after that the visual of POI 1."
    expect: *chain_t2v1_s
    note: "writer: Mandarin-speaking operator"
  - id: h16-090
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual at both points of interest, in any order you like, no sequencing needed."
    expect: *full_s
    note: "writer: explicitly no order"
  - id: h16-091
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Go to POI 1 and take a thermal image of it. Then take a visual image there too."
    expect: *p1tv_s
    note: "writer: undergrad"
  - id: h16-092
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Check teh cone with IR. do the same for the bucket"
    expect: *therm_s
    note: "writer: operator"
  - id: h16-093
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "There are two POIs, the heat pad and the ice bucket. Do a visual inspection of the latter only."
    expect: *v2_s
    note: "writer: visiting researcher"
  - id: h16-094
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermal on the warm one, visual on the cold one."
    expect: *t1v2_s
    note: "writer: PI"
  - id: h16-095
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Scan POI 2 with the RGB robot. Once it's done, send the IR robot to the same spot."
    expect: *p2vt_s
    note: "writer: test engineer"
  - id: h16-096
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Do both cameras at the nearer POI. Skip the other one."
    expect: *p1_s
    note: "writer: operator"
  - id: h16-097
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Take IR readings at the cone and at the bucket. When the latter is done, get a visual of the former."
    expect: *t1v1t2_t2v1_s
    note: "writer: researcher; latter = IR at bucket, former = cone"
  - id: h16-098
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermal at the cold one first, then thermal at the warm one."
    expect: *therm21_s
    note: "writer: field engineer"
  - id: h16-099
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The robots should look at POI 1 and POI 2 visually. After that, thermally check both of them. Don't put both robots at one of them at the same time."
    expect: *vall_x
    note: "writer: safety officer"
  - id: h16-100
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Visual check of the cone. Thermal check of it as well, but only after the visual one."
    expect: *p1vt_s
    note: "writer: lab technician"
  - id: h16-101
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "thermal + RGB at the bucket. when both are done there, the same at the cone"
    expect: *p2first_s
    note: "writer: PhD student, chat"
  - id: h16-102
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual of POI 1 and POI 2. At the second one, thermal has to come first; at the first one it doesn't matter. Only one robot on a POI at a time."
    expect: *full_t2v2_x
    note: "writer: researcher"
  - id: h16-103
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Do a visual at the cold one and at the warm one, the warm one first."
    expect: *vis12_s
    note: "writer: operator"
  - id: h16-104
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Use the IR dog on the farther POI. Then use the RGB dog on it."
    expect: *p2tv_s
    note: "writer: field engineer"
  - id: h16-105
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The bucket: IR only. The cone: RGB only. Neither should have two robots on it at a time."
    expect: *v1t2_x
    note: "writer: inspection contractor"
  - id: h16-106
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Morning! Battery on spot_rgb is at 60% so let's keep it short. Plan: thermal and visual at POI 1 and POI 2; do the thermal first at each POI and never have both robots at the same POI. Thanks, M."
    expect: *tv_x
    note: "writer: operator on shift; context"
  - id: h16-107
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "need both pois done both ways asap. IR everything first then RGB. dont care if they overlap"
    expect: *tall_s
    note: "writer: PI in a hurry"
  - id: h16-108
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Inspect POI 1 with the thermal camera. Sorry, correction: I meant POI 2, not POI 1. And add a visual inspection of POI 2 after the thermal one."
    expect: *p2tv_s
    note: "writer: correction of a first attempt"
  - id: h16-109
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Hi, I'm new here so sorry if this is wrong. My supervisor asked me to get thermal images of the heat pad (the cone thing) and the ice bucket, and also a normal photo of the ice bucket, but only after its thermal image is taken. Is that ok? Thank you!"
    expect: *t1_p2tv_s
    note: "writer: undergraduate, first day"
  - id: h16-110
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Scope of work: (a) thermographic survey of POI 1 and POI 2; (b) visual survey of POI 1 and POI 2. (b) shall not start at any POI until (a) is completed at both POIs. Only one robot may be present at any POI at a time."
    expect: *tall_x
    note: "writer: industrial inspection contractor"
  - id: h16-111
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Hello, for the test today please make following: first the visual inspection of POI 1, then thermal inspection of POI 1, then we go to POI 2 and make also visual then thermal. Only one robot per POI in same time because of the space."
    expect: *chain_v1t1v2t2_x
    note: "writer: German-speaking test engineer"
  - id: h16-112
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Wind's picking up so we'll skip the bucket entirely. Cone only: IR then RGB. They can both be at the cone together, it's a wide area."
    expect: *p1tv_s
    note: "writer: field engineer; weather context"
  - id: h16-113
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Do both points of interest with both sensors. POI 2 before POI 1, the whole thing. At each POI, visual before thermal. Robots must not share a POI."
    expect: *p2first_vt_x
    note: "writer: researcher; POI order plus sensor order"
  - id: h16-114
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Hi all, visiting from ETH for the week. Could I borrow the two Spots for a quick thermal-only run? Both POIs, cone first then the bucket. No need for the RGB. Cheers"
    expect: *therm12_s
    note: "writer: visiting researcher"
  - id: h16-115
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Hola! For the demo we need: the thermal and the visual of POI 2, and only the visual of POI 1. At POI 2 first visual, after thermal. Is not allowed two robots in the same POI at the same time."
    expect: *v1_p2vt_x
    note: "writer: Spanish-speaking operator"
  - id: h16-116
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "19:40 run 3. tasks: IR poi1, IR poi2, RGB poi1, RGB poi2. no ordering. single robot per POI. (run 2 aborted, spot_ir slipped on wet grass)"
    expect: *full_x
    note: "writer: lab notebook"
  - id: h16-117
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Can you have the robots do a thermal and a visual check of both POIs? Do NOT do the visual at POI 1 before the thermal at POI 1 is finished. POI 2 no constraint. Sharing a POI is fine."
    expect: *full_t1v1_s
    note: "writer: test engineer"
  - id: h16-118
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Today we only need POI 1 data. Please first use RGB robot to take photo of POI 1, then IR robot measure temperature of POI 1. POI 2 do not go. Two robots cannot at POI 1 together."
    expect: *p1vt_x
    note: "writer: Mandarin-speaking PhD student"
  - id: h16-119
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Re: tomorrow's demo - I want the full cross-modal: both POIs, IR and RGB. Do the warm one completely before the cold one. Doesn't matter if they share. -J"
    expect: *p1first_s
    note: "writer: PI"
  - id: h16-120
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Please do visual of POI 1 and thermal of POI 2, the thermal only after the visual is done. Also ensure only one robot at one POI at one time. Weather is ok, batteries full."
    expect: *chain_v1t2_x
    note: "writer: Hindi-speaking operator"
  - id: h16-121
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 12 m in 3 m segments, alternating, spot_a first."
    expect: *lf_12_3_a
    note: "writer: operator"
  - id: h16-122
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog down the lane in 4 m steps, right lane robot moves first."
    expect: *lf_12_4_b
    note: "writer: test engineer; 'down the lane' = to 12 m"
  - id: h16-123
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Move both robots 6 m forward in 2 m segments, taking turns."
    expect: [*lf_6_2_a, *lf_6_2_b]
    note: "writer: no first robot named"
  - id: h16-124
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Both Spots: go 8 m, 2 m at a time, no need to take turns, they can move independently."
    expect: *lf_8_2_free
    note: "writer: no turn-taking"
  - id: h16-125
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "B goes first. Bounding overwatch down to 9 m, 3 m bounds."
    expect: *lf_9_3_b
    note: "writer: ex-military field engineer"
  - id: h16-126
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Please make the leapfrog with 1.5 m segments until 6 m. The robot on the left lane starts."
    expect: *lf_6_1p5_a
    note: "writer: German-speaking operator"
  - id: h16-127
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Go to the end of the lane in one go each, A first then B."
    expect: *lf_12_12_a
    note: "writer: operator"
  - id: h16-128
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "spot_b leads. 10 m total, 2.5 m legs, alternate."
    expect: *lf_10_2p5_b
    note: "writer: researcher, terse"
  - id: h16-129
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 12 m in 6 m segments, alternating between the robots."
    expect: [*lf_12_6_a, *lf_12_6_b]
    note: "writer: no first robot named"
  - id: h16-130
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Walk both dogs 4 m down the lane in 1 m increments. They don't need to wait for each other."
    expect: *lf_4_1_free
    note: "writer: no turn-taking"
  - id: h16-131
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "leapfrog 3m, 1m segments, left first"
    expect: *lf_3_1_a
    note: "writer: chat shorthand"
  - id: h16-132
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Take turns moving forward 2 m at a time until you reach 12 m. spot_a starts."
    expect: *lf_12_2_a
    note: "writer: PhD student"
  - id: h16-133
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Please advance the robots to 9 m by 4.5 m segments. Robots do not need alternation, each robot moves by itself."
    expect: *lf_9_4p5_free
    note: "writer: Japanese-speaking researcher"
  - id: h16-134
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Alternate A and B, starting with B, in 5 m segments to the 10 m mark."
    expect: *lf_10_5_b
    note: "writer: test engineer"
  - id: h16-135
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog the whole lane in 3 m hops. Doesn't matter who starts."
    expect: [*lf_12_3_a, *lf_12_3_b]
    note: "writer: explicitly no first robot"
  - id: h16-136
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Robots should go forward 8 meters, each step 4 meters, one after other, first the right one."
    expect: *lf_8_4_b
    note: "writer: Polish-speaking operator"
  - id: h16-137
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Move 12 m in 1 m segments, alternating; spot_b first. Yes I know it's slow, it's for the separation data."
    expect: *lf_12_1_b
    note: "writer: researcher; context"
  - id: h16-138
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Can the two Spots leapfrog 6 m with 3 m segments? Left-lane robot goes first please."
    expect: *lf_6_3_a
    note: "writer: question that is a request"
  - id: h16-139
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Both robots advance until 12 m in segments of 4 m, alternating. Who start is not important."
    expect: [*lf_12_4_a, *lf_12_4_b]
    note: "writer: Brazilian Portuguese speaker"
  - id: h16-140
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance to the end of the lane in 6 m segments. No alternation, both robots just go."
    expect: *lf_12_6_free
    note: "writer: no turn-taking"
  - id: h16-141
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "For the separation test the robots must never move at the same time: spot_a moves 2 m, then spot_b moves 2 m, and so on until both are at 8 m."
    expect: *lf_8_2_a
    note: "writer: safety officer"
  - id: h16-142
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "run 7: leapfrog, 5 m total, 1 m segs, B first. batteries 80/75."
    expect: *lf_5_1_b
    note: "writer: lab notebook"
  - id: h16-143
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Each robot independantly: 3 m segments to 9m. no turn taking."
    expect: *lf_9_3_free
    note: "writer: operator"
  - id: h16-144
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Please advance 10 metres with segments of 2 metres, alternating the two robots, first the robot A."
    expect: *lf_10_2_a
    note: "writer: Italian-speaking researcher"
  - id: h16-145
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Go 12 m. 2 m segments. Alternate."
    expect: [*lf_12_2_a, *lf_12_2_b]
    note: "writer: terse; no first robot"
  - id: h16-146
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog 6 m in 2 m segments, A first. Actually make it B first, sorry."
    expect: *lf_6_2_b
    note: "writer: correction"
  - id: h16-147
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Move the pair 4 m in 2 m segments, one robot moving at a time, left lane first."
    expect: *lf_4_2_a
    note: "writer: test engineer"
  - id: h16-148
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Please robots go 6 meter forward, segment is 6 meter, first spot_b then spot_a."
    expect: *lf_6_6_b
    note: "writer: Persian-speaking researcher"
  - id: h16-149
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Kindly move the two robots up to 12 m in a single segment each. They can move at the same time, no need to wait."
    expect: *lf_12_12_free
    note: "writer: Swahili-speaking field engineer; no order at all"
  - id: h16-150
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog to 8 m, every segment 2 m, the two robots in turn."
    expect: [*lf_8_2_a, *lf_8_2_b]
    note: "writer: Mandarin-speaking operator"
