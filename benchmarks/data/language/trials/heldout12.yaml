# Sealed held-out set 12 (150 phrasings), written by hand.
# How it was made: every text below was composed by hand by one author working only from
# AUTHOR_BRIEF.md, FORMAT.txt, conventions.txt and shapes_template.yaml (in /work/sealed12),
# the two team files examples/teams/cross_modal.yaml and examples/teams/leapfrog.yaml, and the
# hardware-trials part of the paper (cross-modal POIs with the single-server rule; the leap-frog
# maneuver in fixed segments with alternating motion). The language front-end's source, its
# tests, docs, benchmarks (data, results, scripts), the changelog and README, any other
# phrasing/corpus file and the git history were NOT read. No item was run through the parser,
# `fleet plan`, `fleet bench` or any fleet code; `fleet` was never run. Only the format checker
# (fleet.bench.readings.load_corpus) was used. A throwaway script only laid out the YAML.
# Cast of voices: safety briefing read aloud, field-engineer SMS (with typos), logistics
# dispatcher / radio, customer support ticket, grant-report prose, recipe-style step lists,
# sports coach, rushed manager, tour guide, dictated note ("um", "comma", "full stop"),
# non-native English (French, Portuguese, Chinese, Korean, Russian, Arabic, Turkish),
# Scottish, Australian, Indian and US-Southern informal registers, British understatement,
# teen chat, legal/contract clauses, weather-style outlook, firefighter incident command,
# museum conservator, farmer.
#
# Measured once, sealed, at 38fd3ca: 51 correct, 68 refused, 28 misread and reported, 3 silent misreads.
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
# Extra shape names added for this set: <a>then<b> (a mixed pair with one precedence),
# not_<key> (the three tasks other than <key>), seq_<keys> (a total order in the listed
# sequence), and compounds such as not_v1_p2tv (three tasks, thermal before visual at poi_2),
# p2first_tv (poi_2 wholly first, and thermal before visual at each POI); each lists exactly
# the precedences its texts state.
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
  v2thent1_s: &v2thent1_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v2, t1]]
  v1t2_x: &v1t2_x
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: []
  t2thenv1_s: &t2thenv1_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: [[t2, v1]]
  v1thent2_s: &v1thent2_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: [[v1, t2]]
  t1thenv2_s: &t1thenv2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, v2]]
  not_v1_s: &not_v1_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  not_v2_s: &not_v2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: []
  not_t1_s: &not_t1_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
  therm_x: &therm_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: []
  p1vt_s: &p1vt_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
    exclusive: false
    order: [[v1, t1]]
  p1tv_x: &p1tv_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
    exclusive: true
    order: [[t1, v1]]
  seq_t2v2t1v1_s: &seq_t2v2t1v1_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t2, v2], [v2, t1], [t1, v1]]
  seq_t2t1v2v1_s: &seq_t2t1v2v1_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t2, t1], [t1, v2], [v2, v1]]
  seq_v2t2v1t1_s: &seq_v2t2v1t1_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v2, t2], [t2, v1], [v1, t1]]
  seq_t1t2v2_x: &seq_t1t2v2_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t1, t2], [t2, v2]]
  p1vt_p2tv_s: &p1vt_p2tv_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v1, t1], [t2, v2]]
  not_v2_p1tv_s: &not_v2_p1tv_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: [[t1, v1]]
  not_v1_p2vt_s: &not_v1_p2vt_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v2, t2]]
  not_v1_p2tv_s: &not_v1_p2tv_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t2, v2]]
  not_t1_v1v2_t2v2_s: &not_t1_v1v2_t2v2_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v1, v2], [t2, v2]]
  not_v1_p2first_x: &not_v1_p2first_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t2, t1], [v2, t1]]
  not_t2_p1vt_s: &not_t2_p1vt_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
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
  p2first_tv_x: &p2first_tv_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t2, t1], [t2, v1], [v2, t1], [v2, v1], [t1, v1], [t2, v2]]
  not_v2_tall_s: &not_v2_tall_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: [[t1, v1], [t2, v1]]
  not_v1_t2t1_t2v2_x: &not_v1_t2t1_t2v2_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t2, t1], [t2, v2]]
  full_p2vt_x: &full_p2vt_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[v2, t2]]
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
  lf_5_2p5_a: &lf_5_2p5_a
    tasks:
      - {key: a1, requires: [navigate], at: [2.5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [5, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [2.5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [5, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2]]
  lf_5_2p5_b: &lf_5_2p5_b
    tasks:
      - {key: a1, requires: [navigate], at: [2.5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [5, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [2.5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [5, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]
  lf_7p5_2p5_b: &lf_7p5_2p5_b
    tasks:
      - {key: a1, requires: [navigate], at: [2.5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [5, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [7.5, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [2.5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [5, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [7.5, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]
  lf_6_6_free: &lf_6_6_free
    tasks:
      - {key: a1, requires: [navigate], at: [6, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [6, -1.5], robots: [spot_b]}
    exclusive: false
    order: []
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
  lf_10_2_b: &lf_10_2_b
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
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4], [a4, b5], [b5, a5]]
  lf_3_1p5_b: &lf_3_1p5_b
    tasks:
      - {key: a1, requires: [navigate], at: [1.5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [3, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [1.5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]
  lf_12_12_b: &lf_12_12_b
    tasks:
      - {key: a1, requires: [navigate], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [navigate], location: b_4, robots: [spot_b]}
    exclusive: false
    order: [[b1, a1]]
  lf_4p5_1p5_a: &lf_4p5_1p5_a
    tasks:
      - {key: a1, requires: [navigate], at: [1.5, 1.5], robots: [spot_a]}
      - {key: a2, requires: [navigate], at: [3, 1.5], robots: [spot_a]}
      - {key: a3, requires: [navigate], at: [4.5, 1.5], robots: [spot_a]}
      - {key: b1, requires: [navigate], at: [1.5, -1.5], robots: [spot_b]}
      - {key: b2, requires: [navigate], at: [3, -1.5], robots: [spot_b]}
      - {key: b3, requires: [navigate], at: [4.5, -1.5], robots: [spot_b]}
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3]]
items:
  - id: h12-001
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Dispatch for today: take thermal and visual readings at POI 1 and POI 2. That's the whole job, over."
    expect: *full_s
  - id: h12-002
    category: base
    team: examples/teams/cross_modal.yaml
    text: "pls do a thermal + visual check on poi 2 only, skip poi1 today"
    expect: *p2_s
  - id: h12-003
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Go on out to that cone and give it a look with the normal camera, nothin else needed. Heat camera can stay in the shed."
    expect: *v1_s
  - id: h12-004
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Ticket #4471 - Customer requests a thermal inspection of both points of interest. Visual inspection is not required for this ticket."
    expect: *therm_s
  - id: h12-005
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Listen up, everyone. Today the team will photograph and thermally scan the ice bucket and the heat pad. One robot per point of interest at any time, no exceptions."
    expect: *full_x
  - id: h12-006
    category: base
    team: examples/teams/cross_modal.yaml
    text: "ok quick one, just scan the heat pad thermally, that's it, gotta run"
    expect: *t1_s
  - id: h12-007
    category: base
    team: examples/teams/cross_modal.yaml
    text: "And over here, folks, our robots will inspect point of interest two, first with the thermal camera and afterwards with the colour camera."
    expect: *p2tv_s
  - id: h12-008
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Righto, have a squiz at both spots with the visual cam. No need for the heat stuff today, cheers"
    expect: *vis_s
  - id: h12-009
    category: base
    team: examples/teams/cross_modal.yaml
    text: "The team shall characterise POI 1 and POI 2 in both the thermal and the visible spectrum."
    expect: *full_s
  - id: h12-010
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Ingredients: one heat pad, one ice bucket, two Spots. Method: image both objects with the visual camera and measure both with the thermal camera, in whatever order suits."
    expect: *full_s
  - id: h12-011
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Awright, gie the cauld bucket a thermal scan an' tak a photie o' the cone, cheers pal"
    expect: *v1t2_s
  - id: h12-012
    category: base
    team: examples/teams/cross_modal.yaml
    text: "yo can u thermal the cone and also rgb the bucket thx"
    expect: *t1v2_s
  - id: h12-013
    category: base
    team: examples/teams/cross_modal.yaml
    text: "The Contractor shall perform visual and thermal inspections of Point of Interest 1. No work at Point of Interest 2 is authorised under this order."
    expect: *p1_s
  - id: h12-014
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Command to all units: IR sweep on both points, then visual on both points. Copy?"
    expect: *tall_s
  - id: h12-015
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Kindly record thermal and visible-light images of the heat pad and of the ice bucket. Please ensure only one robot approaches each object at a time; they are delicate."
    expect: *full_x
  - id: h12-016
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Deliverables for this phase: an infrared survey of point of interest 1 and a visual survey of that same point of interest. Point of interest 2 is out of scope."
    expect: *p1_s
  - id: h12-017
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Need thermal data from both sites and colour imagery from both sites. One unit per site at a time."
    expect: *full_x
  - id: h12-018
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Today's outlook: thermal measurements at the ice bucket this morning, followed by a visual inspection there later. No activity expected at the cone."
    expect: *p2tv_s
  - id: h12-019
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Request: thermography of the heat pad. Nothing else, thanks."
    expect: *t1_s
  - id: h12-020
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "We need the realisation of a thermal analysis on the two points of interest, and after that, the visual analysis of the two points. Merci."
    expect: *tall_s
  - id: h12-021
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Scope of Work: (a) visual inspection of POI 2; (b) thermal inspection of POI 1. Item (a) shall be completed prior to item (b). No other inspections are within scope."
    expect: *v2thent1_s
  - id: h12-022
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "what I want is IR and RGB coverage of the cone, then the same for the bucket - cone stuff all wrapped up before anyone touches the bucket. and don't stack both dogs on one spot"
    expect: *p1first_x
  - id: h12-023
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Please, I need the visual inspection of the point of interest 1 and also the thermal reading of the point 2, without two robots in the same point in the same time."
    expect: *v1t2_x
  - id: h12-024
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "A condition report is required for both objects on display: a thermographic record and a photographic record of each."
    expect: *full_s
  - id: h12-025
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Get me a heat readin' off that bucket of ice, and a picture of it too. Picture first, mind. Leave the cone be."
    expect: *p2vt_s
  - id: h12-026
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "need a thermal pic of the warm one and a thermal pic of the cold one lol thats it"
    expect: *therm_s
  - id: h12-027
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Tasking: visual recon of both POIs, thermal recon of both POIs. No two assets on one POI simultaneously."
    expect: *full_x
  - id: h12-028
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "note to self comma the thermal characterisation of POI 2 comes first comma then the thermal characterisation of POI 1 full stop no visual work today full stop"
    expect: *therm21_s
  - id: h12-029
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Request is visual check of the cone and visual check of ice bucket. The visual check of the ice bucket is first please. Thermal is not needed."
    expect: *vis21_s
  - id: h12-030
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "One would be rather grateful for visual imaging of both sites and infrared imaging of both sites, the infrared only once all the visual imaging is done, if it's not too much bother. And do try not to have both dogs at the same site at once."
    expect: *vall_x
  - id: h12-031
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "use the rgb dog on poi1 and the ir dog on poi1 too. nothing at 2"
    expect: *p1_s
  - id: h12-032
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Point the FLIR at the cone and at the bucket. Keep the optical camera parked."
    expect: *therm_s
  - id: h12-033
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Y'all send the heat camera over to that ice bucket, and have the regular camera look at it after, ya hear? Don't go messin' with the cone."
    expect: *p2tv_s
  - id: h12-034
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "spot_ir to POI 1 and POI 2, spot_rgb to POI 1 and POI 2, each doing its own inspection. Only one unit on a POI at any time."
    expect: *full_x
  - id: h12-035
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Hi, could you please have the VLM robot describe the heat pad? No thermal needed. Thanks!"
    expect: *v1_s
  - id: h12-036
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Kindly use the infrared camera for the cold one and the colour camera for the warm one, and do the needful."
    expect: *v1t2_s
  - id: h12-037
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Use thermal camera robot to look POI 2 first, after that use the RGB camera robot to look POI 1. Only these two."
    expect: *t2thenv1_s
  - id: h12-038
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Alright team! IR dog, you hit both spots! RGB dog, you hit both spots! Nobody shares a spot - one dog per spot at a time. Let's go!"
    expect: *full_x
  - id: h12-039
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "The infrared-equipped unit shall examine POI 1. The RGB-equipped unit shall examine POI 2. Simultaneous presence of both units at a single POI is permitted."
    expect: *t1v2_s
  - id: h12-040
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Using the LWIR imager, please record the heat pad and then the ice bucket; the visible camera is not to be used today."
    expect: *therm12_s
  - id: h12-041
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Run the EO camera over both POIs and the thermal one over both as well, EO first at each spot."
    expect: *vt_s
  - id: h12-042
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "With the FLIR robot please make measurement at both point, and with the normal camera robot make photo at both point. At every point first FLIR, later photo. Every point only one robot in same time."
    expect: *tv_x
  - id: h12-043
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Forecast for spot_rgb: visual inspections at the heat pad and at the ice bucket, clearing by noon. Forecast for spot_ir: a quiet day at home, no thermal activity."
    expect: *vis_s
  - id: h12-044
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "ok so the heat cam does the cone and the bucket and the rgb one does the bucket only. dont do rgb on the cone"
    expect: *not_v1_s
  - id: h12-045
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Please, by the visual camera robot, make inspection of point one and point two, and by the thermal robot make inspection of point one and point two. It is allowed that both robots stay together at one point."
    expect: *full_s
  - id: h12-046
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Dispatch: both sensors on both sites. Over and out."
    expect: *full_s
  - id: h12-047
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Each point of interest gets a thermal pass and a visual pass. At no time may more than one robot be at any point of interest."
    expect: *full_x
  - id: h12-048
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "just poi 2 today, thermal only"
    expect: *t2_s
  - id: h12-049
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "every site, every camera, go"
    expect: *full_s
  - id: h12-050
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Only one of the two sites needs work this time: the ice bucket. Please get both thermal and visual on it."
    expect: *p2_s
  - id: h12-051
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Them two spots both need lookin' at with the heat camera, and just the one with the cone needs the normal camera."
    expect: *not_v2_s
  - id: h12-052
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Both stations, folks! Every station gets thermal and then visual - thermal first at each one! Move it!"
    expect: *tv_s
  - id: h12-053
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Thermal imagery is not requested at either site; visual imagery is requested at both."
    expect: *vis_s
  - id: h12-054
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Make visual on both points. Thermal only on one point, the second one."
    expect: *not_t1_s
  - id: h12-055
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Just the one task, really: a thermal look at the nearer of the two."
    expect: *t1_s
  - id: h12-056
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "do all 4 things (ir + rgb at both) but never 2 bots at the same poi ok"
    expect: *full_x
  - id: h12-057
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Each of the two points of interest shall receive exactly one thermal inspection and exactly one visual inspection, in any order."
    expect: *full_s
  - id: h12-058
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Both cams to both spots, order doesn't matter, but only one dog at a spot at a time, mate."
    expect: *full_x
  - id: h12-059
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Of our two points of interest, only the first will be visited today, and only by the camera robot with the vision model."
    expect: *v1_s
  - id: h12-060
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "um both thermal scans comma POI 1 and POI 2 comma and neither visual scan full stop"
    expect: *therm_s
  - id: h12-061
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visual and thermal at both POIs. Never two robots at one POI."
    expect: *full_x
  - id: h12-062
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "thermal + visual at both, they can share a poi no prob"
    expect: *full_s
  - id: h12-063
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Notwithstanding anything herein, no Point of Interest shall be occupied by more than one robot at any time. The robots shall inspect both Points of Interest thermally and visually."
    expect: *full_x
  - id: h12-064
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Single-occupancy rule in effect at each POI. IR and visual on POI 1 only."
    expect: *p1_x
  - id: h12-065
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Both robots may approach the bucket together; it is not fragile. Please do thermal and visual there, and nothing at the cone."
    expect: *p2_s
  - id: h12-066
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual, two points. One point, one robot only at same time please."
    expect: *full_x
  - id: h12-067
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "do both sensors on both POIs, thermal before visual at each, and please keep them from piling onto the same POI at once"
    expect: *tv_x
  - id: h12-068
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Take turns at each spot, folks - one dog on a spot at a time. Heat camera and regular camera on both spots."
    expect: *full_x
  - id: h12-069
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "We had a near-collision last week, so please make sure the two robots are never at the same point of interest simultaneously. Task: thermal on POI 1 and on POI 2."
    expect: *therm_x
  - id: h12-070
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Ain't no rule about crowdin' today, both dogs can stand at the same spot if they like. Heat and picture at the warm one, heat and picture at the cold one."
    expect: *full_s
  - id: h12-071
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "It would be frightfully awkward if both robots ended up at the same point of interest at once, so do avoid that. Thermal and visual on both, please."
    expect: *full_x
  - id: h12-072
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Is no problem if the two robots are in the same point together. Make visual in the point 2 and after, thermal in the point 2."
    expect: *p2vt_s
  - id: h12-073
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Only wan robot at a POI at a time, ken. Visual on baith, thermal on baith, an' at each yin the visual goes first."
    expect: *vt_x
  - id: h12-074
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Sharing of points of interest between robots is permitted. Thermal characterisation of the cone and visual characterisation of the bucket are required."
    expect: *t1v2_s
  - id: h12-075
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "no sharing spots!!! one bot per poi. do ir at poi 2 and rgb at poi 2 and thats all"
    expect: *p2_x
  - id: h12-076
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Step 1: thermal on the heat pad. Step 2: visual on the heat pad. Step 3: thermal on the ice bucket. Step 4: visual on the ice bucket."
    expect: *chain_s
  - id: h12-077
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "do poi 2 first (both cams), poi 1 after (both cams)"
    expect: *p2first_s
  - id: h12-078
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Visual inspection of either Point of Interest shall not commence until thermal inspection of both Points of Interest has been completed. Both inspections are required at both Points."
    expect: *tall_s
  - id: h12-079
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Once you've done the visual at the cone, hit the cone with thermal. Same deal at the bucket: visual, then thermal."
    expect: *vt_s
  - id: h12-080
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Prior to any work at POI 1, finish all work at POI 2. Work = thermal plus visual at each. One unit on a POI at any time."
    expect: *p2first_x
  - id: h12-081
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "First the visual camera makes POI 1 and POI 2, only after this the thermal camera makes POI 1 and POI 2."
    expect: *vall_s
  - id: h12-082
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "rgb at the cone ahead of IR at the bucket. those two only, nothing else"
    expect: *v1thent2_s
  - id: h12-083
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "First the thermal robot at the ice bucket, after that the visual robot at the ice bucket, after that the thermal robot at the cone, and last of all the visual robot at the cone."
    expect: *seq_t2v2t1v1_s
  - id: h12-084
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Please do the thermal for point 1 after the visual for point 1 is finished. Point 2 is not needed."
    expect: *p1vt_s
  - id: h12-085
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Sequence: IR on POI 1. When IR on POI 1 is complete, visual on POI 2. That's all."
    expect: *t1thenv2_s
  - id: h12-086
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal acquisition at both sites will precede visual acquisition at both sites; no more than one platform will occupy a site at any time."
    expect: *tall_x
  - id: h12-087
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "um so the cone first comma everything there comma thermal and visual comma and then the bucket comma same two things"
    expect: *p1first_s
  - id: h12-088
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Do the bucket with the heat cam, then the cone with the heat cam, then the bucket with the normal cam, then the cone with the normal cam. One after the other, like."
    expect: *seq_t2t1v2v1_s
  - id: h12-089
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Could the visual check at each point happen before the thermal check at that same point? Please do both checks at both points. Also one robot per point at a time."
    expect: *vt_x
  - id: h12-090
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "The heat pad must be photographed before it is thermally imaged, and the ice bucket must be thermally imaged before it is photographed."
    expect: *p1vt_p2tv_s
  - id: h12-091
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "go to poi 1 with the ir cam, then take the rgb there too. poi 2 not today"
    expect: *p1tv_s
  - id: h12-092
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "See the traffic cone? Our thermal robot will examine it first, and then the visual robot will examine the ice bucket. The latter doesn't need a thermal scan, and the cone doesn't need a visual one."
    expect: *t1thenv2_s
  - id: h12-093
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "the warm one - thermal and visual. the other one - same, but only after the warm one's done."
    expect: *p1first_s
  - id: h12-094
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The Contractor shall thermally inspect POI 2 (the \"Site\"). The Contractor shall thereafter visually inspect the Site. No other work is authorised."
    expect: *p2tv_s
  - id: h12-095
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "See that bucket of ice? Get a heat readin' on it. Once that's done, the cone gets the same - heat readin' only. Don't bother with pictures of either."
    expect: *therm21_s
  - id: h12-096
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Please visual check the cold one. After that, thermal check same place. Other one, nothing."
    expect: *p2vt_s
  - id: h12-097
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "IR unit to the heat pad. RGB unit to the same location once IR has cleared it. One unit at a time on that location."
    expect: *p1tv_x
  - id: h12-098
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Would you mind photographing the ice bucket? And, while you're at it, the cone too. Neither needs the heat camera."
    expect: *vis_s
  - id: h12-099
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Point 1 and point 2, the thermal robot go to both of them. The visual robot go to the first one only, after the thermal robot finish there."
    expect: *not_v2_p1tv_s
  - id: h12-100
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The cold one needs a thermal scan. The warm one needs a visual scan. Please do the warm one's scan first."
    expect: *v1thent2_s
  - id: h12-101
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Tak the heat camera tae the bucket, then the normal camera tae it an' a'. Then dae the same at the cone, heat camera then normal camera."
    expect: *seq_t2v2t1v1_s
  - id: h12-102
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "rgb the bucket. then ir it. then do the cone, same way (rgb then ir)"
    expect: *seq_v2t2v1t1_s
  - id: h12-103
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Unit IR: POI 2. Unit RGB: POI 1, then POI 2 as well. At POI 2, Unit RGB starts only after Unit IR is finished there."
    expect: *not_t1_v1v2_t2v2_s
  - id: h12-104
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Both objects - the heat pad and the ice bucket - are to be imaged thermally; the latter is also to be imaged visually, before its thermal imaging."
    expect: *not_v1_p2vt_s
  - id: h12-105
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Go on and check the warm one with the heat camera, and when y'all are done with it, do the cold one the same way. Both dogs can be at one spot together, that's fine."
    expect: *therm12_s
  - id: h12-106
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Good morning everyone, quick safety brief before we start. Weather's dry, batteries are at ninety percent. The job: both Spots will inspect the heat pad under the cone and the ice bucket. Thermal goes first at each location, visual after. And the big one: only one robot at a point of interest at any time. Any questions? No? Good."
    expect: *tv_x
  - id: h12-107
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "hey its dave, batteries ok. need IR + rgb on teh bucket first, the cone after that, cone only needs IR tho. dont put both dogs on the same spot at once. thx"
    expect: *not_v1_p2first_x
  - id: h12-108
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Subject: inspection request\nHello team, thanks for last week. This time we need: (1) a visual check of POI 1, (2) a thermal check of POI 1, (3) a visual check of POI 2. Please do not run thermal on POI 2, the ice is being replaced. Item (2) must happen after item (1). Sharing a POI between the robots is fine. Regards, Priya"
    expect: *not_t2_p1vt_s
  - id: h12-109
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Right, ok, so, listen - we've got ten minutes. I want the cold one done first, both cameras, then the warm one, both cameras. Oh and at each of them do the photo before the heat thing. No doubling up at a spot. Go."
    expect: *p2first_vt_x
  - id: h12-110
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Good day. Task for robots: thermal on the both points, visual on the both points. All thermal must be finished before any visual begins. Robots may stand on same point together, it is allowed. Thank you, Dmitri."
    expect: *tall_s
  - id: h12-111
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Base to units. Weather's turning, so keep it tight. IR unit: cone, then bucket. RGB unit: bucket only, and not until IR has finished at the bucket. One unit per POI at a time. Nobody touches the cone with RGB. Base out."
    expect: *seq_t1t2v2_x
  - id: h12-112
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "In Phase 2 the team will (i) acquire LWIR thermography of POI 1 and POI 2 and (ii) acquire RGB imagery of POI 1 only, with (ii) commencing only after (i) is complete at both POIs. Concurrent occupancy of a POI by both platforms is acceptable."
    expect: *not_v2_tall_s
  - id: h12-113
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "All units, this is command. Objective one: IR on the heat pad. Objective two: visual on the heat pad, only after objective one. Objective three: IR on the ice bucket, after objective two. Objective four: visual on the ice bucket, after objective three. Single asset per POI. Command out."
    expect: *chain_x
  - id: h12-114
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Hello, good morning! Today the sun is strong so maybe the heat pad is more warm, no problem. I need the two robots make the photos and the thermal of the two points. Please first finish everything in the point 2 and after go to the point 1. In the point 1 is allowed the two robots together, and in point 2 also, no problem. Obrigado!"
    expect: *p2first_s
  - id: h12-115
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Kindly note the following: the thermal robot is to check both the warm one and the cold one, the cold one first. The RGB robot is to check only the cold one, and only after the thermal robot has checked it. Please do not send the RGB robot to the warm one. One robot per point at a time, please."
    expect: *not_v1_t2t1_t2v2_x
  - id: h12-116
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Serves: one lab. Method: 1. Preheat the heat pad (already done, nothing for the robots). 2. Photograph the ice bucket with the colour camera. 3. When that's done, take the bucket's temperature with the thermal camera. 4. Whenever it suits - before, during or after the bucket - also photograph the cone and take its temperature, either way round. Never let two robots crowd one spot."
    expect: *full_p2vt_x
  - id: h12-117
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "omg ok so. ir AND rgb on both pois. rgb first on the warm one, ir first on the cold one. and theyre allowed 2 be at the same poi at once dw"
    expect: *p1vt_p2tv_s
  - id: h12-118
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Dear operators, the two objects on display are a heat pad beneath a traffic cone and a bucket of ice. I should like each to be documented with the thermal camera and then, only after that, with the ordinary camera. The ice bucket is the more urgent; please complete it entirely before beginning on the heat pad. For the protection of the objects, only one robot may stand at an object at any time. With thanks, M. Okafor"
    expect: *p2first_tv_x
  - id: h12-119
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "1. Services. The Provider shall perform thermal inspection at POI 1 and POI 2 and visual inspection at POI 2. 2. Sequencing. Thermal inspection at POI 2 shall precede visual inspection at POI 2. No sequencing obligation applies to POI 1. 3. Exclusions. Visual inspection at POI 1 is expressly excluded. 4. Occupancy. Nothing herein restricts simultaneous occupancy of a POI."
    expect: *not_v1_p2tv_s
  - id: h12-120
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "um okay note for the robot guys comma uh both dogs comma heat camera and the normal camera comma on the cone and on the bucket full stop um the heat camera does all its stuff first comma both places comma then the normal camera full stop oh and one dog per spot at a time full stop thanks"
    expect: *tall_x
  - id: h12-121
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Okay A, you're up first! Leapfrog the whole lane, three metres a go - A, then B, then A again, all the way to the end!"
    expect: *lf_12_3_a
  - id: h12-122
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "leapfrog em down the lane in 3m hops pls, doesnt matter who starts"
    expect: [*lf_12_3_a, *lf_12_3_b]
  - id: h12-123
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "For this run the robots will advance six metres in two-metre segments, taking turns. The right-lane robot moves first. Everyone stay behind the tape, please."
    expect: *lf_6_2_b
  - id: h12-124
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Robots go 8 meter total, every step 2 meter, one robot then other robot. First is spot_a."
    expect: *lf_8_2_a
  - id: h12-125
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Unit B moves first. Alternate bounds of four metres each until both units reach the end of the lane."
    expect: *lf_12_4_b
  - id: h12-126
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "The pair will traverse 9 m by alternating 3 m bounds; which robot makes the first bound is left to the operators."
    expect: [*lf_9_3_a, *lf_9_3_b]
  - id: h12-127
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "The robot of the left lane begins. They advance of 2.5 m each time, one after the other, until 10 m."
    expect: *lf_10_2p5_a
  - id: h12-128
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "No need for turn-takin' today, just let both dogs mosey down to the end of the lane in 6 m jumps, each at their own pace."
    expect: *lf_12_6_free
  - id: h12-129
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "both bots just go 4m, 1m at a time, they dont have to wait for each other"
    expect: *lf_4_1_free
  - id: h12-130
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Spot B moves first. Alternating 2 m advances, full length of the lane, 12 metres. Spot A holds while B moves, and the other way round."
    expect: *lf_12_2_b
  - id: h12-131
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog, serves two robots. 1. Right-lane robot advances 1.5 m. 2. Left-lane robot advances 1.5 m. 3. Repeat, alternating, until both are at 6 m."
    expect: *lf_6_1p5_b
  - id: h12-132
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "spot_b shall move first. The robots shall thereafter alternate, each movement being 5 metres, until each robot has travelled 10 metres."
    expect: *lf_10_5_b
  - id: h12-133
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Nothing elaborate: A pops down to the far end of the lane in one go, and once it's there B does likewise."
    expect: *lf_12_12_a
  - id: h12-134
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Movement outlook: both robots proceeding independently to 9 m in 4.5 m steps, no alternation expected. Light winds."
    expect: *lf_9_4p5_free
  - id: h12-135
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "8 metres, 4 metre chunks, don't bother with the turn taking, they can both just go"
    expect: *lf_8_4_free
  - id: h12-136
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Left lane robot first please. Move 3 meter, then right robot 3 meter, then again the same, total 6 meter each."
    expect: *lf_6_3_a
  - id: h12-137
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "um leapfrog them four metres comma two metre steps comma alternating comma don't care who goes first full stop"
    expect: [*lf_4_2_a, *lf_4_2_b]
  - id: h12-138
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Now watch, folks: robot A will step forward one metre, then robot B one metre, and so on, in turn, until they've each gone three metres."
    expect: *lf_3_1_a
  - id: h12-139
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "B goes first, then A, takin' turns, six metres a hop tae the end o' the lane."
    expect: *lf_12_6_b
  - id: h12-140
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Hi, please have the two Spots leapfrog 5 m in 2.5 m segments. Either one may start. Thanks, Jo"
    expect: [*lf_5_2p5_a, *lf_5_2p5_b]
  - id: h12-141
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Right lane robot move first 2.5 m, then left lane robot 2.5 m, alternate like this until 7.5 m."
    expect: *lf_7p5_2p5_b
  - id: h12-142
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "A, you start! Four-metre bounds, swap after every bound, all the way down the lane. Go go go!"
    expect: *lf_12_4_a
  - id: h12-143
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Just send the both of 'em six metres straight up their lanes, one go each, no waitin' on each other."
    expect: *lf_6_6_free
  - id: h12-144
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Please, the two robots go to the end of the lane in steps of 3 meter, each one alone, no need to wait the other."
    expect: *lf_12_3_free
  - id: h12-145
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Y'all leapfrog them dogs ten meters, two meters a hop. Don't matter none who goes first."
    expect: [*lf_10_2_a, *lf_10_2_b]
  - id: h12-146
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Kindly make spot_a start. Alternate between the robots in 2 m segments up to 12 m."
    expect: *lf_12_2_a
  - id: h12-147
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "B first, alternate, 1.5m steps, stop at 3m"
    expect: *lf_3_1p5_b
  - id: h12-148
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog advance over 8 m in 2 m segments, alternating; either platform may take the first segment."
    expect: [*lf_8_2_a, *lf_8_2_b]
  - id: h12-149
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "First the robot B go until the end of the lane, 12 meter, in one movement. After, the robot A do the same."
    expect: *lf_12_12_b
  - id: h12-150
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Robot A starts. Step is 1.5 m, robots make steps by turn, total distance 4.5 m. Batteries are fine."
    expect: *lf_4p5_1p5_a
