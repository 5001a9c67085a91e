# heldout13.yaml: sealed held-out set 13 of free-form instructions (150 items).
#
# How this set was written: every text below was composed by hand for this set, working only
# from the author brief, FORMAT.txt, conventions.txt, shapes_template.yaml, the two team files
# (examples/teams/cross_modal.yaml, examples/teams/leapfrog.yaml) and the hardware-trials part of
# the paper. The language front-end's source, its tests, the docs, the benchmarks (data, results,
# scripts), the changelog/README, every other phrasing or corpus file, set 12 and the git history
# were NOT read. No item was run through the parser, `fleet plan`, `fleet bench` or any fleet
# code; the only fleet code used was the brief's format checker. A throwaway script laid out the
# YAML (quoting, and the coordinate lists of the new leapfrog anchors); it wrote no text.
#
# Cast of voices: facilities janitor handed the tablet, school science teacher, airport ground
# controller / tower, film director on set, startup founder in Slack, nuclear-plant shift
# supervisor (logs, work orders, turnover notes), wildlife biologist, retired engineer writing
# courteous letters, stage manager (running lists, cue sheets), quality auditor, bored intern,
# search-and-rescue team leader, chess commentator, terse poem-like notes, clipboard lists,
# over-literal translated English (Polish, German, Italian, Japanese, Vietnamese, Swahili, Hindi),
# Jamaican, Singlish, Irish, Canadian and New Zealand registers, voice-to-text homophone errors,
# questions, future tense, conditionals, and self-correcting messages.
#
# Measured once, sealed, at 36edef5: 60 correct, 56 refused, 32 misread and reported, 2 silent misreads.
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
  lf_12_12_free: &lf_12_12_free
    tasks:
      - {key: a1, requires: [navigate], location: a_4, robots: [spot_a]}
      - {key: b1, requires: [navigate], location: b_4, robots: [spot_b]}
    exclusive: false
    order: []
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
  p1tv_x: &p1tv_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
    exclusive: true
    order: [[t1, v1]]
  seq_t1t2v2_s: &seq_t1t2v2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, t2], [t2, v2]]
  seq_t1t2v2_x: &seq_t1t2v2_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t1, t2], [t2, v2]]
  seq_t1v1v2_s: &seq_t1v1v2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, v1], [v1, v2]]
  seq_t1v2_s: &seq_t1v2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t1, v2]]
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
  seq_v1t1v2t2_x: &seq_v1t1v2t2_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[v1, t1], [t1, v2], [v2, t2]]
  seq_v1t2_s: &seq_v1t2_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: [[v1, t2]]
  seq_v2t2t1_s: &seq_v2t2t1_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v2, t2], [t2, t1]]
  seq_v2t2v1t1_s: &seq_v2t2v1t1_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v2, t2], [t2, v1], [v1, t1]]
  t1_p2tv_s: &t1_p2tv_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t2, v2]]
  t1_p2tv_x: &t1_p2tv_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t2, v2]]
  t1_then_v1t2_s: &t1_then_v1t2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: [[t1, v1], [t1, t2]]
  t1t2v2_s: &t1t2v2_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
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
  t1v1v2_x: &t1v1v2_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
  t1v2_x: &t1v2_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
  therm_x: &therm_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: []
  tt_then_v1_s: &tt_then_v1_s
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: [[t1, v1], [t2, v1]]
  v1_p2tv_s: &v1_p2tv_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[t2, v2]]
  v1_p2vt_s: &v1_p2vt_s
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: [[v2, t2]]
  v1t1_t2v2_x: &v1t1_t2v2_x
    tasks:
      - {key: t1, requires: [thermal_qa], location: poi_1}
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[v1, t1], [t2, v2]]
  v1t2v2_p2first_x: &v1t2v2_p2first_x
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: t2, requires: [thermal_qa], location: poi_2}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[t2, v1], [v2, v1]]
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
  vis12_x: &vis12_x
    tasks:
      - {key: v1, requires: [visual_qa], location: poi_1}
      - {key: v2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: [[v1, v2]]
items:
  - id: h13-001
    category: base
    team: examples/teams/cross_modal.yaml
    text: "hi this is Dale from facilities, they left me the tablet. Check both the cone and the ice bucket, heat camera and regular camera on each. thats it thanks"
    expect: *full_s
  - id: h13-002
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Alright everyone, eyes up here. Robots: measure the temperature at the heat pad and at the ice bucket with the thermal camera. No photos today."
    expect: *therm_s
  - id: h13-003
    category: base
    team: examples/teams/cross_modal.yaml
    text: "RGB Spot, taxi to POI 2 and photograph it. IR Spot, hold at home. POI 1 is closed, nothing required there."
    expect: *v2_s
    note: "RGB Spot only; 'hold at home' is not a task"
  - id: h13-004
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Okay people, quiet on set. I need eyes on both marks: shoot the cone and the bucket in colour and in thermal. Only one dog on a mark at a time, they keep bumping the lights. Action!"
    expect: *full_x
  - id: h13-005
    category: base
    team: examples/teams/cross_modal.yaml
    text: "hey team 👋 can we quickly thermal scan POI 1 and visually check POI 2? ship it 🚀"
    expect: *t1v2_s
  - id: h13-006
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Shift log 0340. Perform thermal and visual inspection of POI 1, sequence at operator discretion. No entry to POI 2 this shift."
    expect: *p1_s
    note: "single POI, both sensors, no order ('sequence at operator discretion')"
  - id: h13-007
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Survey both sites visually please. Photograph the cone site and the bucket site; we don't need thermal today, the animals aren't out in this heat anyway."
    expect: *vis_s
  - id: h13-008
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Please to examine the point of interest number two with the thermal camera and also with the visual camera. The point of interest number one is not to be examined."
    expect: *p2_s
  - id: h13-009
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Dear team, I would be most grateful if you would kindly characterise both points of interest, visually and thermally. With warm regards, Harold."
    expect: *full_s
  - id: h13-010
    category: base
    team: examples/teams/cross_modal.yaml
    text: "ok so thermal on both points of interest and visual on the cone to. thanks"
    expect: *t1v1t2_s
    note: "voice-to-text: 'to' = too"
  - id: h13-011
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Places please. Tonight's running list: thermal on the cone, thermal on the bucket, colour shot of the bucket. Any order is fine."
    expect: *t1t2v2_s
  - id: h13-012
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Mi need yuh fi check di two point dem wid di heat camera an di normal camera, both a dem pon each point. Tenks."
    expect: *full_s
  - id: h13-013
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Item 1: IR inspection, POI 1. Item 2: IR inspection, POI 2. Item 3: visual inspection, POI 1. Item 4: visual inspection, POI 2. Sequence at your discretion."
    expect: *full_s
    note: "numbered list, but the text waives any sequence"
  - id: h13-014
    category: base
    team: examples/teams/cross_modal.yaml
    text: "ugh ok. look at poi 1 with the thermal thing. thats literally it"
    expect: *t1_s
  - id: h13-015
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Eh the cold one ah, must check with RGB camera and thermal camera both. The warm one no need lah, skip."
    expect: *p2_s
  - id: h13-016
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Audit requirement 4.2: thermographic survey of both points of interest, plus visual inspection of point of interest 1. No simultaneous occupancy of a point of interest by two units."
    expect: *t1v1t2_x
  - id: h13-017
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "What I need from you today is thermal data from both POIs and colour imagery from both POIs. Cheers, Mo"
    expect: *full_s
  - id: h13-018
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Required is the making of an infrared recording of the point of interest 2. The visual recording of it is not required, and of the point 1 also nothing."
    expect: *t2_s
  - id: h13-019
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Give me a heat-map pass on the cone and a beauty shot of the bucket in colour. We don't need a heat pass on the bucket."
    expect: *t1v2_s
  - id: h13-020
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "For the field report we'll want a visual assessment of the warm site and a thermal assessment of the cold site, nothing more."
    expect: *v1t2_s
  - id: h13-021
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "A thermal characterisation of the nearer point and a visual characterisation of the farther point would complete my records, though I must insist that no point be visited by two robots at once."
    expect: *t1v2_x
    note: "exclusive as stated, though the two tasks are at different POIs"
  - id: h13-022
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Deliverables: (a) IR imagery, POI 1; (b) IR imagery, POI 2. Visual deliverables: none."
    expect: *therm_s
  - id: h13-023
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "The inspection by the eyes of point one, and the inspection by the heat of point one, please do them. Point two is not needed. Thank you for your hard work."
    expect: *p1_s
  - id: h13-024
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "quick ask: thermal readout + visual readout on the ice bucket, visual one first pls"
    expect: *p2vt_s
  - id: h13-025
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Scope of this audit: visual verification at both sites. Thermal verification is out of scope."
    expect: *vis_s
  - id: h13-026
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Today's experiment: a temperature measurement of the heat pad, and a photograph of it once the measurement is done. We'll leave the ice for tomorrow."
    expect: *p1tv_s
  - id: h13-027
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Kindly do the needful: thermal checking of both points and visual checking of both points. Only one robot at one point at one time, please."
    expect: *full_x
  - id: h13-028
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Work order 7711: optical inspection of POI 1. No other work authorised."
    expect: *v1_s
  - id: h13-029
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "What I want is coverage: thermal and colour of the cone, thermal and colour of the bucket, with the thermal on each one happening before that one's colour shot."
    expect: *tv_s
  - id: h13-030
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Tasking: thermal sweep of the cone area and the bucket area, then eyes-on visual confirmation of both. The sweep completes before any visual goes in."
    expect: *tall_s
  - id: h13-031
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Point the FLIR at the cone, and point the RGB at the cone as well. Nothing else."
    expect: *p1_s
  - id: h13-032
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "the guy said use the heat dog on both of the things out there. the other dog stays put"
    expect: *therm_s
  - id: h13-033
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Send the IR unit to the bucket and the RGB unit to the cone. Both at once is fine."
    expect: *v1t2_s
  - id: h13-034
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Roll the thermal camera on both marks, then roll the colour camera on both marks. One dog per mark, always."
    expect: *tall_x
  - id: h13-035
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "With the camera of the heat you go to look at the point one, and with the camera of the colours you go to look at the point two and also at the point one."
    expect: *t1v1v2_s
  - id: h13-036
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "can u use the rgb dog on poi 2. and the ir dog on poi 2 too. nothing on poi 1"
    expect: *p2_s
  - id: h13-037
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Use Spot-IR to survey POI 2 only. Spot-RGB remains at home for this evolution."
    expect: *t2_s
  - id: h13-038
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Let's have the robot with the infrared camera look at the ice bucket first, and then the robot with the ordinary camera look at it."
    expect: *p2tv_s
  - id: h13-039
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "lets get the VLM on both pois asap, no thermal needed"
    expect: *vis_s
  - id: h13-040
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Could you get the thermal camera on the cone, eh, and the RGB one on the bucket? No rush. They're allowed at the same spot at once if it comes to that."
    expect: *t1v2_s
  - id: h13-041
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "And the IR Spot opens with the heat pad, a classic. The RGB Spot answers at the heat pad, but only after the IR Spot is done there. The ice bucket stays untouched this game."
    expect: *p1tv_s
  - id: h13-042
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "heat eye: cone, bucket. / colour eye: cone, bucket. / one at a place."
    expect: *full_x
  - id: h13-043
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "The robot with the LWIR sensor shall measure both points of interest. The robot with the EO camera shall photograph point of interest 2. Never two robots on one point."
    expect: *t1t2v2_x
    note: "exclusive as stated"
  - id: h13-044
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Ground to IR Spot: proceed to POI 2, thermal check. Ground to RGB Spot: proceed to POI 2, visual check, after IR Spot reports its thermal check complete."
    expect: *p2tv_s
  - id: h13-045
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Normal camera on the warm one and on the cold one. Heat camera on the cold one only."
    expect: *v1t2v2_s
  - id: h13-046
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Both robots, both points, every sensor you've got."
    expect: *full_s
  - id: h13-047
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Each POI gets one thermal look and one visual look, and no POI ever has two robots on it at once."
    expect: *full_x
  - id: h13-048
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Just POI 2, and just the thermal."
    expect: *t2_s
  - id: h13-049
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "All of the points, but only with the colour camera."
    expect: *vis_s
  - id: h13-050
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Only one of the two sites needs anything today, the cone: both cameras on it."
    expect: *p1_s
  - id: h13-051
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Please the two robots both go to the point two, each robot do its own checking there. The point one no need."
    expect: *p2_s
  - id: h13-052
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Every thermal reading has to be in before either visual reading starts. That's thermal at both POIs, visual at both POIs."
    expect: *tall_s
  - id: h13-053
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Neither site needs a colour photo; a heat scan of each, please."
    expect: *therm_s
  - id: h13-054
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "The two visuals, both of them, please. Of the thermals, only the one at the bucket."
    expect: *v1t2v2_s
  - id: h13-055
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "All four checks (heat and colour at the cone, heat and colour at the bucket) with no more than one robot at any point at a time."
    expect: *full_x
  - id: h13-056
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "For each of the two POIs, do the visual first and the thermal after it."
    expect: *vt_s
  - id: h13-057
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Each point, the two of them, let it be looked at by the heat camera. The ordinary camera, let it look only at point one."
    expect: *t1v1t2_s
  - id: h13-058
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "only one robot needs to go out: the thermal one, to the cone."
    expect: *t1_s
  - id: h13-059
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Every sensor on every POI; it's fine if both dogs are at one POI together."
    expect: *full_s
  - id: h13-060
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Both visuals, then both thermals. I mean all the visual work, at both POIs, is finished before any thermal work starts."
    expect: *vall_s
  - id: h13-061
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual at both POIs. No two robots may be at the same POI at the same time."
    expect: *full_x
  - id: h13-062
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Both POIs, both modalities. Single occupancy rule applies to each POI."
    expect: *full_x
  - id: h13-063
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Heat and visual on both marks. Sharing a mark is fine, they can work side by side."
    expect: *full_s
  - id: h13-064
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Only one performer on each spike mark at a time, please. Thermal and colour on the cone; thermal on the bucket."
    expect: *t1v1t2_x
  - id: h13-065
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Get both cameras on the bucket, and don't let the dogs crowd each other there, one at a time on it."
    expect: *p2_x
  - id: h13-066
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal only, both POIs. Treat each POI like a single-aircraft stand: one occupant at a time."
    expect: *therm_x
    note: "only the IR robot is needed; exclusive kept because the text says it"
  - id: h13-067
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Both sensors on the cone, and they're welcome to be there at the same time, no worries."
    expect: *p1_s
  - id: h13-068
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Ah sure do the lot, the heat and the picture at the two spots, but don't have the pair of them landing on the one spot together, grand."
    expect: *full_x
  - id: h13-069
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visual at both sites. Concurrent presence at a site is permitted."
    expect: *vis_s
  - id: h13-070
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "I should be obliged if the robots would take thermal and visual measurements at both points, taking care that each point is attended by at most one machine at any moment; they have a way of colliding."
    expect: *full_x
  - id: h13-071
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "visual on both and thermal on the cone. robots take turns at any poi, never together on one"
    expect: *t1v1v2_x
  - id: h13-072
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Both point also must check, thermal and visual. Can share one point at the same time, no problem one."
    expect: *full_s
  - id: h13-073
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "do poi 1 and poi 2 with the IR and the rgb. oh and the rule from last time about one robot per poi? ignore that, doesnt apply today"
    expect: *full_s
  - id: h13-074
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "At the point of interest one, thermal and visual please, with the condition that never are two robots at this point together. The point two is not necessary."
    expect: *p1_x
  - id: h13-075
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual at the bucket, visual at the cone. Exclusive occupancy of each point of interest is mandatory."
    expect: *v1t2v2_x
  - id: h13-076
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Once the thermal pass on POI 1 is finished, do the visual on POI 1. Same pattern at POI 2: thermal, then visual."
    expect: *tv_s
  - id: h13-077
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Scan both POIs thermally and photograph both. Only after both thermal scans are complete should the RGB robot begin photographing."
    expect: *tall_s
  - id: h13-078
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "1. Visual, POI 2. 2. Thermal, POI 2. 3. Visual, POI 1. 4. Thermal, POI 1. Steps strictly in that order."
    expect: *seq_v2t2v1t1_s
  - id: h13-079
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Prior to any work at the cone, finish everything at the bucket. Thermal and visual at both."
    expect: *p2first_s
  - id: h13-080
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "First we'll take the temperature of both the heat pad and the ice, and then, when both are done, we'll photograph the heat pad. No photo of the ice."
    expect: *tt_then_v1_s
  - id: h13-081
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "RGB Spot, you are cleared to the cone for a visual check once IR Spot completes its thermal check there. IR Spot, after the cone, continue to the bucket for a thermal check. No visual at the bucket."
    expect: *t1_then_v1t2_s
  - id: h13-082
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Do the cone completely, then the bucket completely. Thermal and visual at each."
    expect: *p1first_s
  - id: h13-083
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal at the bucket ahead of thermal at the cone. No visual."
    expect: *therm21_s
  - id: h13-084
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Visual on POI 1, then thermal on POI 1, then visual on POI 2, then thermal on POI 2, one after the other."
    expect: *seq_v1t1v2t2_s
  - id: h13-085
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "First thermal of point one you do, after that thermal of point two, after that visual of point two. Only this much."
    expect: *seq_t1t2v2_s
  - id: h13-086
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "photo the cone and the bucket, the bucket before the cone, no thermal four now"
    expect: *vis21_s
    note: "voice-to-text: 'four now' = for now"
  - id: h13-087
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Before we shoot anything in colour I want the whole thermal coverage in the can, cone and bucket. Then colour on both. One dog per mark at any time."
    expect: *tall_x
  - id: h13-088
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Do the visual at POI 1 before the thermal at POI 2. Those two tasks only."
    expect: *seq_v1t2_s
  - id: h13-089
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Pray complete both the thermal and the visual work at the farther point before the robots attend the nearer point, where likewise thermal and visual are wanted; at each point I should like the thermal to precede the visual."
    expect: *seq_t2v2t1v1_s
  - id: h13-090
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "order of ops: IR on poi1 → RGB on poi2. nothing else"
    expect: *seq_t1v2_s
  - id: h13-091
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Go to the cone and get a thermal reading of it. Then photograph it as well."
    expect: *p1tv_s
  - id: h13-092
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The bucket needs a heat scan. Once that's done, the RGB dog should take a look at the same spot."
    expect: *p2tv_s
  - id: h13-093
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "There are two things out there, the cone and the ice bucket. The latter needs both cameras; the former needs nothing."
    expect: *p2_s
  - id: h13-094
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermal on the warm one. Visual on the other one."
    expect: *t1v2_s
  - id: h13-095
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "See the cold one? Get a colour photo of it, and then a thermal of it too."
    expect: *p2vt_s
  - id: h13-096
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "IR on POI 1 and on POI 2. Once both of those are done, visual at both of them."
    expect: *tall_s
  - id: h13-097
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The heat camera goes to the cone. When it's done there, the normal camera goes there, and after that the normal camera moves on to the bucket."
    expect: *seq_t1v1v2_s
  - id: h13-098
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermal survey of POI 2. Visual survey of the same location is to follow it. POI 1: visual only, no sequencing constraint on that one."
    expect: *v1_p2tv_s
  - id: h13-099
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Take the IR robot to the nearer POI and the RGB robot to the farther one. Neither should go where the other one is working."
    expect: *t1v2_x
    note: "exclusive as stated ('neither should go where the other one is working')"
  - id: h13-100
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "First shot: thermal on the bucket. Second shot: the same thing, but in colour. Then we move to the cone and repeat both, same order."
    expect: *seq_t2v2t1v1_s
  - id: h13-101
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Photo of the cone, photo of the bucket. The thermal guy only does the one that's warm."
    expect: *t1v1v2_s
  - id: h13-102
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "The ice bucket is the one we care about. Measure its temperature, and after that take its picture. Don't bother with the other one. And only one robot near it at a time, please, it's a tight space."
    expect: *p2tv_x
  - id: h13-103
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermal at POI 1 and POI 2. The RGB should visit whichever of them has the ice in it for a photo, just that one."
    expect: *t1t2v2_s
  - id: h13-104
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Your man with the heat camera, send him to the cone, and the other lad with the colour camera after him to the same spot. Don't let the two of them stand on it at the same time. Leave the bucket alone."
    expect: *p1tv_x
  - id: h13-105
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Visual at the bucket first, then thermal there, then the same thermal at the other site."
    expect: *seq_v2t2t1_s
  - id: h13-106
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Dear Fleet Team, I hope this finds you well and the batteries charged. I would ask that both points be examined, first with the infrared camera and afterwards with the colour camera at each; further, I must ask that the machines never share a point of interest, for I have seen what happens when they do. The weather is fine. Yours faithfully, H. Pemberton (ret.)"
    expect: *tv_x
  - id: h13-107
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "ok so investors are visiting at 3 🙃 we need: thermal on the bucket, RGB on the bucket, RGB on the cone. thermal on the cone NOT needed. bucket stuff happens before the cone stuff. and pls no two robots on one POI at once, last demo was a mess"
    expect: *v1t2v2_p2first_x
  - id: h13-108
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Team, listen up. Heat sweep of both marks first: the cone, then the bucket. When both heat sweeps are in, send the visual dog to the bucket only. One dog per mark. Go."
    expect: *seq_t1t2v2_x
  - id: h13-109
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Turnover notes: the night shift finished nothing. This shift: IR thermography at POI 1 and POI 2, optical inspection at POI 1 and POI 2. Complete all IR before any optical. Single-unit occupancy at each POI. Coffee machine is broken again."
    expect: *tall_x
  - id: h13-110
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Please, the robots must go to see the two points with the heat camera and with the normal camera. Ah no, sorry, I correct: only the point two with both cameras, and the point one only with the normal one. And at the point two, first the normal one, then the heat one."
    expect: *v1_p2vt_s
    note: "self-correction: the corrected request counts"
  - id: h13-111
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Cue sheet for tonight. Cue 1: IR on the heat pad. Cue 2: colour on the heat pad, not before cue 1 is complete. Cue 3: IR on the ice. Cue 4: colour on the ice, not before cue 3. Cues 1-2 and 3-4 can run in parallel. Nobody shares a mark."
    expect: *tv_x
  - id: h13-112
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "ok recording. we need a thermal on the warm site and the cold site, their both important, and a visual on the cold site too but only after its thermal. the warm site doesn't need a visual. its okay if the dogs end up at the same site at the same time"
    expect: *t1_p2tv_s
    note: "voice-to-text: 'their' = they're"
  - id: h13-113
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Finding 3 requires re-inspection. Scope: visual and thermal at both POIs. Sequence: POI 2 fully before POI 1. Concurrent occupancy of a POI is not permitted. Note: no re-inspection of the home position required."
    expect: *p2first_x
  - id: h13-114
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Excuse me, is it possible that the robot of heat checks point one and point two, and after that the robot of vision checks point one only? Two robots at same point at same time is okay. Thank you very much."
    expect: *tt_then_v1_s
  - id: h13-115
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Scene 12. Colour on the cone, then colour on the bucket, then thermal on the cone. No wait, scratch the thermal entirely, just the two colour shots, in that order. And keep the dogs off each other's marks."
    expect: *vis12_x
    note: "self-correction: thermal scratched; exclusive as stated"
  - id: h13-116
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "the note on the clipboard says: if the cone is still warm then do a heat check and a camera check on it. it is warm, i touched it. nothing on the bucket. heat check first i think it says. yeah heat first."
    expect: *p1tv_s
    note: "the condition is confirmed true in the message"
  - id: h13-117
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "The position: both squares need a heat look and a colour look. At the bucket the IR Spot must move before the RGB Spot; at the cone it is the reverse, the RGB Spot first. And the tournament rule: never two pieces on one square at once."
    expect: *v1t1_t2v2_x
    note: "chess metaphor: squares = POIs, pieces = robots"
  - id: h13-118
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Yuh can get di heat camera pon di cone an di bucket, an di regular camera pon di bucket? Di bucket haffi get di heat one first before di regular one. Two robot cyaan stand pon di same spot same time."
    expect: *t1_p2tv_x
  - id: h13-119
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Update from command. Weather's turning, so keep it tight. We need thermal on both points, cone first and then bucket. Visual is only needed at the cone, and it can go any time after the cone's thermal. Do NOT send anything visual to the bucket. Sharing a point is acceptable. Out."
    expect: *t1_then_v1t2_s
  - id: h13-120
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "the robots will do a thermal pass on poi 1 and poi 2 and a visual pass on poi 1 and poi 2. poi 1 will be totally finished before poi 2 starts. within each poi, visual goes first. they won't share a poi"
    expect: *seq_v1t1v2t2_x
  - id: h13-121
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog the two dogs down the whole lane, 3 metre hops, the left-lane one goes first."
    expect: *lf_12_3_a
  - id: h13-122
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 12 m in 4 m segments, alternating. Spot B leads."
    expect: *lf_12_4_b
  - id: h13-123
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Take the pair forward 6 metres in 2 m bounds, taking turns. I've no preference who starts."
    expect: [*lf_6_2_a, *lf_6_2_b]
  - id: h13-124
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Bounding overwatch down the lane: 6 m bounds, right-lane dog moves first, then the left one, and so on to the end."
    expect: *lf_12_6_b
  - id: h13-125
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Both robots walk 8 m in 4 m legs, each at its own pace, no need to wait for each other."
    expect: *lf_8_4_free
  - id: h13-126
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "The robots should advance nine metres in segments of three metres, alternately, beginning with the robot A."
    expect: *lf_9_3_a
  - id: h13-127
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "leap frog for meters in too meter steps, b goes first"
    expect: *lf_4_2_b
    note: "voice-to-text: 'for meters' = four metres, 'too meter' = two metre"
  - id: h13-128
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Dolly move, people: both dogs travel 10 metres, 2.5 at a time, alternating, starting with A on the left. Lovely."
    expect: *lf_10_2p5_a
  - id: h13-129
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Tower to both Spots: advance to the lane end in a single 12 m leg each. Spot A moves first; Spot B moves once A has arrived."
    expect: *lf_12_12_a
  - id: h13-130
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Send both down the full 12 m lane in 3 m chunks. They don't have to take turns, each one just goes chunk by chunk."
    expect: *lf_12_3_free
  - id: h13-131
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Class, our two robots will play leapfrog for 5 metres, two and a half metres per jump. It doesn't matter which one jumps first."
    expect: [*lf_5_2p5_a, *lf_5_2p5_b]
  - id: h13-132
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Right so, bring the two of them up the lane the full twelve metres, two metres a go, the lad on the right going first and then they swap about."
    expect: *lf_12_2_b
  - id: h13-133
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Please, the robots advance 6 metres, each step 1.5 metres, mutually alternating. The robot B starts. Thank you."
    expect: *lf_6_1p5_b
  - id: h13-134
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Walk both 4 m, 1 m at a time. No turn-taking, they can move together."
    expect: *lf_4_1_free
  - id: h13-135
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "leapfrog down the lane i guess. 6m segments. doesnt matter who starts"
    expect: [*lf_12_6_a, *lf_12_6_b]
  - id: h13-136
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Yeah nah, don't make them take turns. Just send both up 9 m in 4.5 m goes, sweet as."
    expect: *lf_9_4p5_free
  - id: h13-137
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "White, that is Spot A, advances first, 2 metres; Black, Spot B, replies with 2 metres; and so they alternate until both stand at 8 metres."
    expect: *lf_8_2_a
  - id: h13-138
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance of 12 metres in segments of 3 metres, alternating, spot_a begins. Correction: spot_b begins, not spot_a."
    expect: *lf_12_3_b
    note: "self-correction: spot_b starts"
  - id: h13-139
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Standby leapfrog. Ten metres total, five metre moves. B goes, then A, then B, then A. Go."
    expect: *lf_10_5_b
  - id: h13-140
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "can we get the leapfrog demo again but 2 m segments over the full 12? dont care which dog starts"
    expect: [*lf_12_2_a, *lf_12_2_b]
  - id: h13-141
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Move up in 4 metre bounds to the end of the lane, alternating, left dog first."
    expect: *lf_12_4_a
  - id: h13-142
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Just a short one today: 3 metres, a metre per move, alternating, A then B."
    expect: *lf_3_1_a
  - id: h13-143
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Both dogs straight to the end of the lane in one go each, no waiting on each other."
    expect: *lf_12_12_free
    note: "one 12 m segment each, no turn-taking: no precedence at all"
  - id: h13-144
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Might the two robots advance alternately by three-metre stages over a distance of six metres, the right-hand robot having the first move? With thanks, H."
    expect: *lf_6_3_b
  - id: h13-145
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Both robots please go forward 8 metres, 2 metres each time, one by one alternately. Who will start, you decide."
    expect: [*lf_8_2_a, *lf_8_2_b]
  - id: h13-146
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 6 m in 2 m segments. They move independently, no alternation."
    expect: *lf_6_2_free
  - id: h13-147
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Evolution: leapfrog advance, 9 m, 3 m increments, Spot-B leads."
    expect: *lf_9_3_b
  - id: h13-148
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "The left robot will move 2 m, then the right robot will move 2 m, and they will keep alternating like that until both have gone 6 m."
    expect: *lf_6_2_a
  - id: h13-149
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Two robots go forward 10 metre, each step 2 metre, taking turn, the robot of right side go first."
    expect: *lf_10_2_b
  - id: h13-150
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "one, then the other, / and again, and again, / three metres each, / to the lane's end."
    expect: [*lf_12_3_a, *lf_12_3_b]
    note: "no first robot named: both alternations"
