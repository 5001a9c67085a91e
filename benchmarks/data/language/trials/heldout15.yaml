# heldout15.yaml - sealed held-out set 15 of phrasings (150 items).
#
# How it was written: every text and every expected graph was written by hand, from the brief
# (AUTHOR_BRIEF.md), FORMAT.txt, conventions.txt, shapes_template.yaml, the two team files
# (examples/teams/cross_modal.yaml, examples/teams/leapfrog.yaml) and the hardware-trial section of
# the paper. The parser's source, its tests, docs, benchmarks, other corpora and the git history
# were not read; no item was run through the parser, `fleet plan`, `fleet bench` or any fleet code;
# only the brief's format checker was run on this file.
#
# Cast of voices: a plumber's job sheet, a wedding planner, a surveyor's field book, a librarian,
# a pharmacist's label, meeting minutes, a real-estate listing, a beekeeper, a firefighter's size-up,
# a quiz-show host, a rowing cox, a courtroom clerk reading an order, a yoga instructor, a football commentator,
# a taxi dispatcher's shorthand, a pilot's checklist, a poet in free verse, a philosopher who hedges,
# a child of eight, a sarcastic engineer, an overly polite Canadian, a Texan rancher, a Cockney,
# a Geordie, a Trinidadian, Ghanaian, Kenyan, Pakistani, Malaysian and Hong Kong English speakers,
# the over-literal English of Dutch, Arabic, Chinese, Thai, Greek, Hungarian and Finnish speakers,
# email threads with quoted replies, a to-do app export, markdown checklists, CSV-like lines,
# forms with fields, voice notes with fillers, texts full of abbreviations, British understatement,
# hedged requests, rhetorical questions and end-state descriptions.
#
# Measured once, sealed, at 675f9fd: 30 correct, 86 refused, 34 misread and reported, 0 silent misreads.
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
  chain_vt_s: &chain_vt_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v1, t1], [t1, v2], [v2, t2]]
  chain_vt_x: &chain_vt_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[v1, t1], [t1, v2], [v2, t2]]
  p1tv_p2vt_x: &p1tv_p2vt_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t1, v1], [v2, t2]]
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
  p2vt_x: &p2vt_x
    tasks:
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[v2, t2]]
  seq_t1t2v1v2_s: &seq_t1t2v1v2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, t2], [t2, v1], [v1, v2]]
  seq_t1v1t2_x: &seq_t1v1t2_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: [[t1, v1], [v1, t2]]
  seq_t1v1v2t2_s: &seq_t1v1v2t2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, v1], [v1, v2], [v2, t2]]
  seq_t2v2v1_x: &seq_t2v2v1_x
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t2, v2], [v2, v1]]
  seq_v1t2v2_s: &seq_v1t2v2_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v1, t2], [t2, v2]]
  t1_then_v2_s: &t1_then_v2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, v2]]
  t1_x: &t1_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
    exclusive: true
    order: []
  t1t2v2_12_x: &t1t2v2_12_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t1, t2]]
  t1t2v2_s: &t1t2v2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  t1t2v2_tv_x: &t1t2v2_tv_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t2, v2]]
  t1t2v2_vt_s: &t1t2v2_vt_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v2, t2]]
  t1t2v2_x: &t1t2v2_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
  t1v1t2_s: &t1v1t2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: []
  t1v1t2_t21_s: &t1v1t2_t21_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: [[t2, t1]]
  t1v1t2_tv_s: &t1v1t2_tv_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: [[t1, v1]]
  t1v1t2_tv_x: &t1v1t2_tv_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: [[t1, v1]]
  t1v1t2_x: &t1v1t2_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: []
  t1v1v2_t1v2_s: &t1v1v2_t1v2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, v2]]
  t1v1v2_x: &t1v1v2_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
  t2_then_v1_s: &t2_then_v1_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: [[t2, v1]]
  tall12_s: &tall12_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, t2], [t1, v1], [t1, v2], [t2, v1], [t2, v2]]
  v1_then_t2_s: &v1_then_t2_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: [[v1, t2]]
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
  v2_s: &v2_s
    tasks:
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  vis21_x: &vis21_x
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[v2, v1]]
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
  lf_3_3_b: &lf_3_3_b
    tasks:
      - {key: a1, requires: [navigate], at: [3, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1]]
  lf_5_1_a: &lf_5_1_a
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
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4], [b4, a5], [a5, b5]]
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
  lf_6_2_free: &lf_6_2_free
    tasks:
      - {key: a1, requires: [navigate], at: [2, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [4, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [2, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [4, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, a2], [a2, a3], [b1, b2], [b2, b3]]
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
  lf_9_4p5_a: &lf_9_4p5_a
    tasks:
      - {key: a1, requires: [navigate], at: [4.5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [9, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [4.5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [9, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2]]

items:
  - id: h15-001
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "JOB SHEET #4471\nScope of works: thermal survey of POI 1 and POI 2, plus visual inspection of both.\nOne operative per site at any one time pls, same as last visit.\nCustomer has left side gate open. Parking round back."
    expect: *full_x
    note: "plumber's job sheet"
  - id: h15-002
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Running order for the day, darlings! First the IR survey of the heat pad, and only once that's wrapped, the photography of the heat pad. The ice bucket is NOT on the guest list this time. Love you all x"
    expect: *p1tv_s
    note: "wedding planner"
  - id: h15-003
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Stn POI 2 - thermal obs req'd.\nStn POI 1 - thermal obs req'd.\nNo visual obs this visit. Sequence of stns immaterial.\nWind NW light, overcast."
    expect: *therm_s
    note: "surveyor's field book"
  - id: h15-004
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Requested items: one (1) colour photograph of the ice bucket; one (1) thermographic record of the ice bucket. Kindly have the photograph made before the thermographic record. As in the reading room, only one robot at the bucket at a time, please."
    expect: *p2vt_x
    note: "librarian"
  - id: h15-005
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Rx: Thermal imaging, both points of interest, followed by visual imaging, both points of interest.\nComplete ALL thermal imaging before starting ANY visual imaging.\nDo not share sites: one robot per POI at a time.\nKeep out of reach of children."
    expect: *tall_x
    note: "pharmacist's label"
  - id: h15-006
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Minutes, Tues 10:00\nAction 1: acquisition of thermal data from the cone (owner: robot team).\nAction 2: acquisition of RGB imagery of the ice bucket (owner: robot team).\nNo dependency between actions 1 and 2.\nAOB: none. Next meeting Thurs."
    expect: *t1v2_s
    note: "meeting minutes"
  - id: h15-007
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "JUST LISTED! Full walk-through of both properties (POI 1 and POI 2) - a visual tour and a thermal (heat-loss) survey at each one. Strictly one robot through each door at a time. Don't miss out!!"
    expect: *full_x
    note: "real-estate listing"
  - id: h15-008
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Hive check, as it were: a heat reading on the warm one (POI 1, where the pad is) and a look-see photo of the cold one. Heat reading first, the photo after. They can both be at one spot together, bees don't mind a crowd."
    expect: *t1_then_v2_s
    note: "beekeeper"
  - id: h15-009
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Size-up: two POIs, warm side and cold side. Need a thermal scan of the cone and a thermal scan of the ice bucket, bucket first. No visual needed at this time."
    expect: *therm21_s
    note: "firefighter's size-up"
  - id: h15-010
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "And for tonight's jackpot: a complete visual AND thermal characterisation of point of interest two! Sharing the spotlight is allowed, folks, both robots can be at the bucket together. Point one? Not tonight!"
    expect: *p2_s
    note: "quiz-show host"
  - id: h15-011
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "It is hereby ordered that: (1) an infrared inspection of point of interest 1 be carried out; (2) a visual inspection of point of interest 1 be carried out; (3) an infrared inspection of point of interest 2 be carried out; (4) a visual inspection of point of interest 2 be carried out; each numbered item to be completed before the next commences. So ordered."
    expect: *chain_s
    note: "courtroom clerk reading an order"
  - id: h15-012
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "I would like the making of photos at both points, and after that the measuring of heat at both points. The photos must all be ready before any heat measuring starts. It is no problem if the robots stand together at one point."
    expect: *vall_s
    note: "over-literal Dutch English"
  - id: h15-013
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "It might be nice, if nobody minds terribly, to have some thermal data from the farther one - the ice bucket, I mean. Nothing else needed really. Thanks ever so."
    expect: *t2_s
    note: "hedged request"
  - id: h15-014
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Request type: Inspection\nSites: POI 1, POI 2\nModalities: thermal + visual\nSequence: visual before thermal at each site\nSite access: exclusive (one robot per site)\nNotes: n/a"
    expect: *vt_x
    note: "form with fields"
  - id: h15-015
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Oh wonderful, another request. Visual documentation of the cone. That's it. Not the bucket, not thermal, just pictures of a cone. Living the dream."
    expect: *v1_s
    note: "sarcastic engineer"
  - id: h15-016
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Breathe in... bring the heat camera to the cone. Breathe out... let the RGB camera visit the cone too. Now, gently, both cameras to the ice bucket as well. No rush, in whatever order feels right. Remember, only one robot at each spot at a time, like one body per mat. Namaste."
    expect: *full_x
    note: "yoga instructor"
  - id: h15-017
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "And it's the IR dog off the line, straight to the ice bucket for a thermal look! The RGB dog? Sitting this one out on the bench! Just the bucket, just the heat camera, what a call from the gaffer!"
    expect: *t2_s
    note: "football commentator"
  - id: h15-018
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "IR unit > POI1 then POI2, thermal both\nRGB unit > POI2 only, pics, whenever\n1 car per stop at a time\nover"
    expect: *t1t2v2_12_x
    note: "taxi dispatcher's shorthand"
  - id: h15-019
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Right, stick the normal camera on the cone first, 'ave a butcher's, then get the 'eat camera on the same cone after. Don't bovver wiv the bucket, it ain't going nowhere."
    expect: *p1vt_s
    note: "Cockney"
  - id: h15-020
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "PRE-INSPECTION CHECKLIST\n1. FLIR - POINT AT POI 2 ......... PERFORM\n2. FLIR - POINT AT POI 1 ......... PERFORM\n3. RGB CAMERA .................... NOT REQUIRED\nITEMS IN SEQUENCE AS LISTED"
    expect: *therm21_s
    note: "pilot's checklist"
  - id: h15-021
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Now listen here, I want that RGB dog moseyin' on over to both them spots, the cone and the bucket, and takin' pictures. Leave the heat camera in the barn today. Don't care which spot he hits first."
    expect: *vis_s
    note: "Texan rancher"
  - id: h15-022
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Howay man, point the thermal camera at the bucket an' the cone, an' get the RGB one lookin' at them both an' all. Divvent let the two dogs crowd the same spot at once, like."
    expect: *full_x
    note: "Geordie"
  - id: h15-023
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Please use the infrared camera robot check the cone first, after that use the RGB robot check the cone also. Bucket no need lah, skip it."
    expect: *p1tv_s
    note: "Hong Kong English"
  - id: h15-024
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Kindly deploy the thermal camera to point of interest 1 and the VLM camera to point of interest 2. Each one can go on its own, no need to wait for the other. Asante sana."
    expect: *t1v2_s
    note: "Kenyan English"
  - id: h15-025
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "can the hot-seeing robot look at the ice bucket and can the picture robot look at the ice bucket too and the hot-seeing one has to go first because i said so. the cone doesnt need anything"
    expect: *p2tv_s
    note: "child of eight"
  - id: h15-026
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "- [ ] Spot-IR: thermal @ POI 1\n- [ ] Spot-IR: thermal @ POI 2\n- [ ] Spot-RGB: visual @ POI 1\n- [ ] Spot-RGB: visual @ POI 2\n- [ ] Rule: never two Spots at one POI at the same time\n- [ ] Order: doesn't matter"
    expect: *full_x
    note: "markdown checklist"
  - id: h15-027
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "First the camera of heat goes to the second point. When it is finished there, the camera of heat goes to the first point. The optical camera goes to the first point also, any time, it does not wait for nothing."
    expect: *t1v1t2_t21_s
    note: "over-literal Greek English"
  - id: h15-028
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "uh yeah hi so um could you get the, the LWIR on the heat pad, like the cone one, and um also on the ice bucket, and then, yeah, after both of those are done, the EO camera on both as well. Um. Cool. Thanks."
    expect: *tall_s
    note: "voice note with fillers"
  - id: h15-029
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Use RGB for the cold one. Use FLIR for the cold one. First RGB. Then FLIR. That is all."
    expect: *p2vt_s
    note: "over-literal Finnish English"
  - id: h15-030
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Shocking idea, I know, but maybe point the thermal camera at the warm thing. Just the warm thing. The VLM can have the day off, it's earned it apparently."
    expect: *t1_s
    note: "sarcastic engineer"
  - id: h15-031
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Ey, leh both dogs check out both spots, yuh hear? Heat an' picture at each one. Dey could lime together at de same spot, no problem."
    expect: *full_s
    note: "Trinidadian"
  - id: h15-032
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Every point of interest needs a thermal reading; none of them needs a photograph. Thank you for your patience."
    expect: *therm_s
    note: "librarian"
  - id: h15-033
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Please my brother, only POI 2 and only the visual check. The thermal one, leave it. POI 1 too, leave it. Thank you, God bless."
    expect: *v2_s
    note: "Ghanaian English"
  - id: h15-034
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Each site must do photo first then only thermal, can? One robot one site at a time ah. Thanks boss."
    expect: *vt_x
    note: "Malaysian English"
  - id: h15-035
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Only one of the two POIs needs doing today, the cone, but it needs both kinds of look, heat and visual."
    expect: *p1_s
    note: "plain message"
  - id: h15-036
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "All two points must be photographed. All two points must be measured with the thermal. All the photographing must be finished before any of the thermal measuring is beginning."
    expect: *vall_s
    note: "over-literal Hungarian English"
  - id: h15-037
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Contestants, you have two sites and two cameras: that's four jobs, every camera at every site! And remember the house rule: no two robots at the same site at the same time!"
    expect: *full_x
    note: "quiz-show host"
  - id: h15-038
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Kindly do the needful: thermal at both the POIs, visual only at the first one. Everything can happen same time also, no restriction on sharing."
    expect: *t1v1t2_s
    note: "Pakistani English"
  - id: h15-039
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "One might say, though I hold it loosely, that each of the two points of interest deserves a thermal look, and that the first of them, and only the first, deserves a visual look as well, one which, I think we can agree, must come after that point's thermal look. Sharing a point seems harmless enough."
    expect: *t1v1t2_tv_s
    note: "philosopher who hedges"
  - id: h15-040
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Two robot go two place. Heat camera robot go both place. Photo robot go both place. Same place same time two robot, not allow."
    expect: *full_x
    note: "over-literal Thai English"
  - id: h15-041
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Wouldn't be the end of the world if both spots got the thermal treatment, and I suppose the cold one might as well be photographed while you're at it."
    expect: *t1t2v2_s
    note: "British understatement"
  - id: h15-042
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "site,thermal,visual\nPOI 1,no,yes\nPOI 2,yes,yes\n# any order; robots may share a site"
    expect: *v1t2v2_s
    note: "CSV-like lines"
  - id: h15-043
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Is it really so hard to get both cameras on the ice bucket? Both of them. The bucket. Not the cone. And one robot at a time at the bucket, is that too much to ask?"
    expect: *p2_x
    note: "rhetorical questions"
  - id: h15-044
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "With permission, the two robots must visit the two points. The thermal of the two points completes first, all of it, and after it the pictures of the two points. And one robot only in each point at the same time, please."
    expect: *tall_x
    note: "over-literal Arabic English"
  - id: h15-045
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Sorry to bother, eh, but we'd only need the one robot today, the RGB one, to take a look at both spots, the far one first and then the near one, if that's alright. Thanks so much, sorry again!"
    expect: *vis21_s
    note: "overly polite Canadian"
  - id: h15-046
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Both sites, both cameras.\nNB one operative per site at any time - no doubling up. Health & safety.\nInvoice to follow."
    expect: *full_x
    note: "plumber's job sheet"
  - id: h15-047
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "If it's not too much trouble, could we have both points looked at with both cameras? And it's totally fine if both robots end up at the same point together, no worries at all! Thanks a bunch!"
    expect: *full_s
    note: "overly polite Canadian"
  - id: h15-048
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "The court further orders that no point of interest shall at any time be occupied by more than one robot. Subject to the foregoing, a thermal inspection and a visual inspection of point of interest 2 shall be carried out."
    expect: *p2_x
    note: "courtroom clerk"
  - id: h15-049
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Do the thermal and the picture at the cone only. The two robots can stand there together, chale, the space is big."
    expect: *p1_s
    note: "Ghanaian English"
  - id: h15-050
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Entry control: one unit per compartment. Compartments = POI 1, POI 2. Tasks: TIC (thermal) both compartments, visual both compartments. Visual before TIC in each compartment."
    expect: *vt_x
    note: "firefighter"
  - id: h15-051
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Each mat holds one body at a time, and today our mats are the points of interest. On mat one, the cone, a warm gaze with the thermal eye, and then a soft look with the colour eye. Mat two, the bucket, rests today."
    expect: *p1tv_x
    note: "yoga instructor"
  - id: h15-052
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Yes, they're allowed to stand next to each other at the same POI. No, they won't fall in love. Thermal and RGB at the bucket, thermal first."
    expect: *p2tv_s
    note: "sarcastic engineer"
  - id: h15-053
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "> Can the two Spots be at the cone at the same time?\nNo, keep it to one per POI at a time.\n> And the job itself?\nThermal on both POIs, visual on both POIs. All the IR has to be done before any visual starts."
    expect: *tall_x
    note: "email thread with quoted replies"
  - id: h15-054
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "It would be lovely if the robots never ended up at the same point of interest together. The job itself is just pictures of the cone and a thermal of the bucket, in any order."
    expect: *v1t2_x
    note: "hedged request"
  - id: h15-055
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Ne bother if they end up at the same spot, like. Just want the heat camera on both the cone an' the bucket, cone first."
    expect: *therm12_s
    note: "Geordie"
  - id: h15-056
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Concurrency at site: NOT PERMITTED (max 1 robot)\nSite: POI 1\nChecks wanted: thermal\nChecks not wanted: visual"
    expect: *t1_x
    note: "form with fields"
  - id: h15-057
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "It is forbidden that two robots are on the same point at the same moment. Make photos of both points, first of the second point and then of the first point."
    expect: *vis21_x
    note: "over-literal Dutch English"
  - id: h15-058
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Allyuh could share de spots, doh worry. Just get de heat an' de picture on de bucket, picture first."
    expect: *p2vt_s
    note: "Trinidadian"
  - id: h15-059
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "On every point, at the same time only one robot can be there. Please do all checks, thermal and visual, on point 1 and point 2. First finish point 2 completely, then go to point 1."
    expect: *p2first_x
    note: "over-literal Chinese English"
  - id: h15-060
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Ain't no rule about 'em bunchin' up, they can share a spot all they want. Do the cone with both cameras, then once that's done the bucket with both cameras."
    expect: *p1first_s
    note: "Texan rancher"
  - id: h15-061
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "[ ] 1. thermal - cone\n[ ] 2. thermal - ice bucket\n[ ] 3. photo - cone\n[ ] 4. photo - ice bucket\n(do strictly in this order, one after another)"
    expect: *seq_t1t2v1v2_s
    note: "to-do app export"
  - id: h15-062
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Prior to any photography of the cone, a heat reading of the cone must be taken. Ice bucket: not indicated (do not inspect)."
    expect: *p1tv_s
    note: "pharmacist's label"
  - id: h15-063
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "get the bucket done ahead of the cone pls - both cameras at each. no rush on the batteries, they're full"
    expect: *p2first_s
    note: "text message"
  - id: h15-064
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "once thermal @ POI 2 clears, visual @ POI 1. thats the lot today"
    expect: *t2_then_v1_s
    note: "taxi dispatcher's shorthand"
  - id: h15-065
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Before the RGB robot photographs either site, the IR robot should have finished thermals at both of them."
    expect: *tall_s
    note: "subordinate clause"
  - id: h15-066
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "And the running order is crystal clear: visual at the cone, then thermal at the cone, then visual at the bucket, then thermal at the bucket, one after the other like a relay!"
    expect: *chain_vt_s
    note: "football commentator"
  - id: h15-067
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "SEQ (1): VISUAL POI 1 AND POI 2, ANY ORDER\nSEQ (2): UPON COMPLETION OF SEQ (1), THERMAL POI 1 AND POI 2, ANY ORDER\nONE ROBOT PER POI AT ANY TIME"
    expect: *vall_x
    note: "pilot's checklist"
  - id: h15-068
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Treat 'em like hives: don't open the cold one, the ice bucket, till the warm one's done. Both cameras on each, and whichever camera goes first within a hive, don't matter."
    expect: *p1first_s
    note: "beekeeper"
  - id: h15-069
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Agreed: thermal at POI 1 only after visual at POI 1; thermal at POI 2 only after visual at POI 2. No cross-site dependency. Minutes approved."
    expect: *vt_s
    note: "meeting minutes"
  - id: h15-070
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "first\nthe cold bucket, seen in colour,\nthen\nthe cold bucket, seen in heat -\nnothing for the cone today"
    expect: *p2vt_s
    note: "poet in free verse"
  - id: h15-071
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Start with thermal at POI 1. After that, thermal at POI 2. Visual not required. Karibu."
    expect: *therm12_s
    note: "Kenyan English"
  - id: h15-072
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal at the cone has to wrap up ahead of the visual at the bucket. Also do a visual at the cone, whenever suits. No thermal at the bucket. Cheers, off to lunch."
    expect: *t1v1v2_t1v2_s
    note: "plain, with an aside"
  - id: h15-073
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "In round one, our robots will photograph both points of interest. In round two, and not one second before round one is over, they'll take thermal readings at both!"
    expect: *vall_s
    note: "quiz-show host"
  - id: h15-074
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "I suppose the sensible thing is to finish everything at the first site before moving to the second; yes, let's insist on that. Both sensors at both sites, and only one robot at a site at a time."
    expect: *p1first_x
    note: "philosopher who hedges"
  - id: h15-075
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "pls do IR @ POI2 b4 RGB @ POI2, & IR @ POI1 b4 RGB @ POI1. thx. ttyl"
    expect: *tv_s
    note: "text full of abbreviations"
  - id: h15-076
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Right then: take a thermal of the cone. Then photograph it. Ta."
    expect: *p1tv_s
    note: "terse British text, pronoun"
  - id: h15-077
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The ice bucket needs a photo. Once that's done, get a heat reading there too."
    expect: *p2vt_s
    note: "there"
  - id: h15-078
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Check the warm one and the cold one with the IR camera, the latter first, if you'd be so kind."
    expect: *therm21_s
    note: "the latter"
  - id: h15-079
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermal obs at POI 1 and POI 2. Visual obs at the former only, after its thermal."
    expect: *t1v1t2_tv_s
    note: "the former / its"
  - id: h15-080
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Photograph the cone, and do the same at the bucket, in either order. Then, once both photos are in, thermal on both of them."
    expect: *vall_s
    note: "do the same"
  - id: h15-081
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The bucket is the star today: a picture of it first, then its thermal portrait. The other one, the cone, only gets a thermal portrait, whenever it likes."
    expect: *t1t2v2_vt_s
    note: "wedding planner"
  - id: h15-082
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The cone: take its temperature. The bucket: don't take its temperature, just photograph it. Either one first."
    expect: *t1v2_s
    note: "its"
  - id: h15-083
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Two spots, the cone and the bucket. The first gets both cameras, the second only the colour one. Keep it to one robot per spot at a time."
    expect: *t1v1v2_x
    note: "the first / the second"
  - id: h15-084
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Check the ice bucket with the heat camera. After, photograph the other one. Nothing more, my sister."
    expect: *t2_then_v1_s
    note: "Ghanaian English, the other one"
  - id: h15-085
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "> Which one is the warm one?\nPOI 1, the cone.\n> OK, what do you want there?\nThermal, then visual. Then the same at the other one afterwards, same order."
    expect: *chain_s
    note: "email thread with quoted replies"
  - id: h15-086
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The cold one: thermal. The warm one: thermal and visual. Whatever order. Only one robot at each of them at a time."
    expect: *t1v1t2_x
    note: "the cold one / the warm one"
  - id: h15-087
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "the robot with the hot eyes goes to the ice bucket and looks at it and then the other robot goes to the same place and takes a picture of it"
    expect: *p2tv_s
    note: "child of eight"
  - id: h15-088
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Photograph the nearer one. Afterwards, IR the farther one, then photograph that one too."
    expect: *seq_v1t2v2_s
    note: "the nearer / the farther / that one"
  - id: h15-089
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Both places get an IR scan. The cold one's scan has to wait for the warm one's."
    expect: *therm12_s
    note: "the cold one's / the warm one's"
  - id: h15-090
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Do a thermal pass on the cone. Same spot, a visual pass, but before the thermal. Only one robot there at once."
    expect: *p1vt_x
    note: "same spot / there"
  - id: h15-091
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Hi all,\n\n> Are we doing the full inspection tomorrow?\nYes. Thermal and visual at both POIs.\n\n> Any ordering?\nThermal first at each POI, then visual at that same POI. The two POIs are independent of each other.\n\n> Sharing?\nNo, one Spot per POI at a time, same as the paper trial.\n\nCheers, M."
    expect: *tv_x
    note: "email thread with quoted replies"
  - id: h15-092
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "OK team, here's the flow! The cone (POI 1) is the ceremony: IR camera first, then the photographer. Then, and only after the cone is completely wrapped, we move to the reception at the ice bucket: photographer first this time, then the IR camera. Two robots at one venue at once is fine. Canapes at 4!"
    expect: *seq_t1v1v2t2_s
    note: "wedding planner"
  - id: h15-093
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "okay so, um, the batteries are at like sixty percent so let's not do the cone today. just the bucket. um, photo of it and thermal of it, any order, and, uh, don't let both of them be at the bucket at the same time, please. that's it. bye"
    expect: *p2_x
    note: "voice note with fillers"
  - id: h15-094
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Minutes 14/03. Present: JK, AL, RS.\n1. Thermal inspection of both POIs: approved.\n2. Visual inspection of POI 2: approved; must follow the thermal inspection of POI 2.\n3. Visual inspection of POI 1: NOT approved (glare).\n4. One-robot-per-POI rule: in force.\nMeeting closed 10:42."
    expect: *t1t2v2_tv_x
    note: "meeting minutes"
  - id: h15-095
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Good morning team. Kindly note the following for today's run: the IR robot will check POI 1 and POI 2, starting with POI 1. The RGB robot will then photograph POI 1 and POI 2, but only after the IR robot has finished with both. Sharing of a POI is allowed. Thank you and have a blessed day."
    expect: *tall12_s
    note: "Kenyan English"
  - id: h15-096
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Today is not necessary the visual of the bucket. The other three is necessary: the heat of the cone, the picture of the cone, the heat of the bucket. The heat of the cone must be before the picture of the cone. The heat of the bucket, whenever. Never two robots in one point together."
    expect: *t1v1t2_tv_x
    note: "over-literal Hungarian English"
  - id: h15-097
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Since apparently nobody reads the wiki: thermal at both POIs, visual at both POIs, ALL thermal before ANY visual because the VLM needs the IR results, and yes, they're allowed to share a POI, that was never a rule for this run. You're welcome."
    expect: *tall_s
    note: "sarcastic engineer"
  - id: h15-098
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "☐ Thermal survey – POI 2 (due 10:00)\n☐ Visual survey – POI 2 (after: Thermal survey – POI 2)\n☐ Visual survey – POI 1 (after: Visual survey – POI 2)\n☒ Thermal survey – POI 1 – REMOVED, not needed\nTag: #one-robot-per-site"
    expect: *seq_t2v2v1_x
    note: "to-do app export"
  - id: h15-099
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Command to all units: two-POI incident. Warm side is POI 1 (cone), cold side is POI 2 (bucket). Assignments: thermal and visual at both. Cold side first, completely, then warm side. Single unit per POI at all times. Weather clear, wind light."
    expect: *p2first_x
    note: "firefighter's size-up"
  - id: h15-100
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Salaam. Please do the following: at the ice bucket, first the photo and then the thermal. At the cone, first the thermal and then the photo. No other order between the two places. And one robot per place at one time, please. JazakAllah."
    expect: *p1tv_p2vt_x
    note: "Pakistani English"
  - id: h15-101
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "I suspect, though who can be certain of anything, that what we want is every POI thermally imaged and every POI visually imaged. On reflection I would insist that the imaging at POI 2 be finished, in both modes, before POI 1 is touched. Whether the robots share a point I leave entirely open; let them."
    expect: *p2first_s
    note: "philosopher who hedges"
  - id: h15-102
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Oi oi, listen up. Cone first, yeah: 'eat camera, then the normal camera, in that order. Then, once the cone's all done, the bucket: 'eat camera only, no pictures. And don't 'ave both dogs on the same spot at once, it's a liberty."
    expect: *seq_t1v1t2_x
    note: "Cockney"
  - id: h15-103
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Morning! Rain fallin' but dat eh go stop we. Today is only de visual side: picture de cone an' picture de bucket. De heat camera stayin' home. Do de bucket picture first. An' dem could share de spot, no big ting."
    expect: *vis21_s
    note: "Trinidadian"
  - id: h15-104
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "## Today\n- [ ] visual @ POI 1\n- [ ] thermal @ POI 1 (after visual @ POI 1)\n- [ ] visual @ POI 2 (after thermal @ POI 1)\n- [ ] thermal @ POI 2 (after visual @ POI 2)\n## Rules\n- [x] max one robot per POI at a time"
    expect: *chain_vt_x
    note: "markdown checklist"
  - id: h15-105
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "By the end of the day I'd like both places to have been photographed and both to have been checked with the thermal camera. Whatever happens at a place, the photo there should come first. The robots shouldn't be at the same place together. Oh and someone grab coffee."
    expect: *vt_x
    note: "end-state description"
  - id: h15-106
    category: base
    team: examples/teams/cross_modal.yaml
    text: "morning! inspect both POIs with both cameras pls. batteries are charged, go whenever"
    expect: *full_s
    note: "text message"
  - id: h15-107
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Go photograph the cone, y'all. That's the whole job."
    expect: *v1_s
    note: "Texan rancher"
  - id: h15-108
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Measure heat of point 1. Measure heat of point 2. Photograph point 2. Order is free. Robots one per point at a time."
    expect: *t1t2v2_x
    note: "over-literal Finnish English"
  - id: h15-109
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Gan an' scan the bucket wi' the thermal, then take a picture of it."
    expect: *p2tv_s
    note: "Geordie"
  - id: h15-110
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Please examine the cone thermally and visually, and then examine the ice bucket thermally and visually. Quietly, if possible."
    expect: *p1first_s
    note: "librarian"
  - id: h15-111
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Photograph POI 1, then thermally check POI 2. Kindly revert once done."
    expect: *v1_then_t2_s
    note: "Kenyan English"
  - id: h15-112
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Check POI 1 and POI 2 with all the cameras, and never two robots in one POI."
    expect: *full_x
    note: "over-literal Greek English"
  - id: h15-113
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Go snap photo at both POI lah, then after that only do thermal at both."
    expect: *vall_s
    note: "Malaysian English"
  - id: h15-114
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Please scan heat at the cone and take photo at the bucket. Heat first."
    expect: *t1_then_v2_s
    note: "over-literal Thai English"
  - id: h15-115
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Check the temperature at both spots, mate, and 'ave a look at the bucket wiv the normal camera."
    expect: *t1t2v2_s
    note: "Cockney"
  - id: h15-116
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Photo the cone. Photo the bucket. Thermal the bucket. Any sequence OK."
    expect: *v1t2v2_s
    note: "Hong Kong English"
  - id: h15-117
    category: base
    team: examples/teams/cross_modal.yaml
    text: "DIRECTIONS: Thermally image point of interest 1.\nDo not visually image.\nDo not visit point of interest 2."
    expect: *t1_s
    note: "pharmacist's label"
  - id: h15-118
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Attend POI 2: thermal check, then visual check. Attend POI 1: thermal check, then visual check. Sites in any order, and both dogs may be on site together."
    expect: *tv_s
    note: "plumber's job sheet"
  - id: h15-119
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Would you mind terribly having a look at both places with the colour camera and the heat camera? No particular order, and no fuss about sharing."
    expect: *full_s
    note: "British understatement"
  - id: h15-120
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Photograph the second point. Only this, nothing else. Thank you very much."
    expect: *v2_s
    note: "over-literal Arabic English"
  - id: h15-121
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "And they're off! Spot A leads down the left, 3 metres, then B answers on the right, 3 metres, and they swap like that all the way to the end of the 12-metre lane!"
    expect: *lf_12_3_a
    note: "football commentator"
  - id: h15-122
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Traverse 9.0 m, legs of 3.0 m. Robots alternate legs; B (right lane) leads."
    expect: *lf_9_3_b
    note: "surveyor's field book"
  - id: h15-123
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "FORMATION ADVANCE: DIST 8 M, STEP 2 M, ALTERNATE, LEAD = SPOT_A."
    expect: *lf_8_2_a
    note: "pilot's checklist"
  - id: h15-124
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "the robots play leapfrog all the way to the end! each jump is 4 metres. the left one goes first"
    expect: *lf_12_4_a
    note: "child of eight"
  - id: h15-125
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Right crew, leapfrog down the lane in 6 m bounds. Nice and tidy."
    expect: [*lf_12_6_a, *lf_12_6_b]
    note: "rowing cox, no first robot"
  - id: h15-126
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Both robots walk 8 m in 4 m steps, each at its own pace, no waiting on each other."
    expect: *lf_8_4_free
    note: "no turn-taking"
  - id: h15-127
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Howay, the right-hand dog gans first, 2 metres a go, swappin' turns, 6 metres total."
    expect: *lf_6_2_b
    note: "Geordie"
  - id: h15-128
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "The robots must go 10 metres forward, in pieces of 2.5 metre, and they take turns. Who begins, is not important."
    expect: [*lf_10_2p5_a, *lf_10_2p5_b]
    note: "over-literal Dutch English"
  - id: h15-129
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Step forward, spot_a, one and a half metres... now spot_b, one and a half... and keep alternating like this until each of you has travelled six metres. Breathe."
    expect: *lf_6_1p5_a
    note: "yoga instructor"
  - id: h15-130
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "A+B to 12m mark, 3m hops, alt, B 1st"
    expect: *lf_12_3_b
    note: "taxi dispatcher's shorthand"
  - id: h15-131
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Send both dogs to the end of the lane, 3 m at a time. They don't need to take turns."
    expect: *lf_12_3_free
    note: "no turn-taking"
  - id: h15-132
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "> How far?\n4 m.\n> Segments?\n1 m each.\n> Taking turns?\nNo, let them go independently."
    expect: *lf_4_1_free
    note: "email thread with quoted replies"
  - id: h15-133
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "It might be nice to advance the pair 9 metres, 4.5 at a time, alternating, with the left one leading."
    expect: *lf_9_4p5_a
    note: "hedged request"
  - id: h15-134
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Alternating leapfrog, 12 metres, in one single 12 m segment each, A first. Yes, that's just 'A goes, then B goes'. Revolutionary."
    expect: *lf_12_12_a
    note: "sarcastic engineer"
  - id: h15-135
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Maneuver: leapfrog\nDistance: 6 m\nSegment: 3 m\nLead robot: (not specified)"
    expect: [*lf_6_3_a, *lf_6_3_b]
    note: "form with fields"
  - id: h15-136
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Kindly move the two Spots 4 metres down the lane, 2 metres per bound, alternating, with spot_b moving first."
    expect: *lf_4_2_b
    note: "Kenyan English"
  - id: h15-137
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "The two robots go forward to 12 metres with alternating, every step 2 metres, the robot A is the first."
    expect: *lf_12_2_a
    note: "over-literal Hungarian English"
  - id: h15-138
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Run them dogs down the whole lane, turn and turn about, 4 metres a stretch. Right-lane dog leads off."
    expect: *lf_12_4_b
    note: "Texan rancher"
  - id: h15-139
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "No leapfrogging today: each robot just walks 9 m in 3 m legs, whenever it's ready."
    expect: *lf_9_3_free
    note: "no turn-taking"
  - id: h15-140
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Right, A an' B, take it in turns, two metres each go, till you've both done eight metres. Don't matter 'oo starts."
    expect: [*lf_8_2_a, *lf_8_2_b]
    note: "Cockney"
  - id: h15-141
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "For the final round: a 3-metre dash! One single segment of 3 metres each, taking turns, and spot_b, you're up first!"
    expect: *lf_3_3_b
    note: "quiz-show host"
  - id: h15-142
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Decision: bounding overwatch over 10 m in 5 m bounds. Right lane bounds first; left lane covers, then bounds; and so on, alternating."
    expect: *lf_10_5_b
    note: "meeting minutes"
  - id: h15-143
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Two robot advance 12 metre, each time 6 metre, one by one in turn. Robot B move first."
    expect: *lf_12_6_b
    note: "over-literal Chinese English"
  - id: h15-144
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "um so yeah, the leapfrog thing, uh, full lane, in, uh, three metre chunks, and, uh, yeah they take turns. I don't mind who goes first honestly."
    expect: [*lf_12_3_a, *lf_12_3_b]
    note: "voice note with fillers"
  - id: h15-145
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Both Spots to the 6 m mark in 2 m increments; they needn't coordinate, just move independently."
    expect: *lf_6_2_free
    note: "no turn-taking"
  - id: h15-146
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance on the lane, alternating, 1 m at a time, 5 m total. Left lane leads. Report when set."
    expect: *lf_5_1_a
    note: "firefighter"
  - id: h15-147
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Could the two robots please take turns moving up the lane, 4 metres each turn, until they reach the 8-metre mark? Whichever one wants to go first can, sorry!"
    expect: [*lf_8_4_a, *lf_8_4_b]
    note: "overly polite Canadian"
  - id: h15-148
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "- [ ] spot_a: 0 -> 2 m\n- [ ] spot_b: 0 -> 2 m\n- [ ] spot_a: 2 -> 4 m\n- [ ] spot_b: 2 -> 4 m\n- [ ] spot_a: 4 -> 6 m\n- [ ] spot_b: 4 -> 6 m\n(tick off in this order)"
    expect: *lf_6_2_a
    note: "markdown checklist"
  - id: h15-149
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Robots go to end of lane. One step of 12 metres. No taking turns. Each robot goes when it wants, no waiting."
    expect: *lf_12_12_free
    note: "over-literal Finnish English"
  - id: h15-150
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Both robot go forward 10 metre, each time 2 metre, take turn one by one, left one go first ah."
    expect: *lf_10_2_a
    note: "Malaysian English"
