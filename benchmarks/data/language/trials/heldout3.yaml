# Phrasings of the paper's two hardware trials, each with the task graph it must give
# (format fleet-phrasings/1). Checked by `fleet bench phrasings`.
#
# items: a list; each item has
#   id        unique string
#   category  the part of the phrasing that is varied: nominalisation, instrument, quantifier,
#             constraint, ordering, reference, leapfrog, combined (several parts at once)
#   team      the team file (repository-relative) the instruction is given with
#   text      the instruction, exactly as a user would type it
#   expect    the task graph it means; a mapping, or a list of mappings when any of several
#             graphs is right (leapfrog without a named first robot: either robot may start):
#     tasks:     one entry per task, matched one-to-one with the mission's tasks:
#                  key       a name for the task, used in `order`
#                  requires  capabilities of the team's robots the task needs; capabilities that
#                            every robot of the team has are ignored when comparing
#                  location  a location id of the team (the task is done there), or
#                  at        [x, y] of the task's location (for places the team file does not name)
#                  robots    (optional) the robots eligible for it; default: every robot with all
#                            of `requires`
#     exclusive: true  -> every task with a location holds a capacity-1 resource, and two tasks
#                         exclude each other (share a capacity-1 resource) exactly when they are at
#                         the same location (one robot at a point of interest at a time);
#                false -> no two tasks exclude each other and no resource limits anything
#     order:     [[a, b], ...] a finishes before b starts; compared as transitive closures, so a
#                missing or an extra ordering is a difference
#
# Held-out set 3 (sealed): written by hand without reading the parser, its tests, its
# documentation or the other corpus files (only the format header of held-out set 2 was read),
# and kept sealed until the parser is finished; to be measured once on that code.
# Phrasings imitate what operators, researchers and field engineers would type; every one was
# kept only if a careful human reader would agree on the single graph (or, for leapfrog without
# a named first robot, the pair of graphs) given.
#
# shapes: the task graphs that several items share (YAML anchors); the items refer to them.
# Cross-modal tasks: t1/v1 thermal/visual at poi_1, t2/v2 at poi_2. Leapfrog: each robot advances
# in its own lane (spot_a at y = 1.5, spot_b at y = -1.5) from x = 0, a segment at a time; aK/bK is
# a robot's K-th segment, ending at x = K * segment length; the lane is 12 m long; the robots
# alternate (a robot's segment starts only after the other robot's previous segment finished).
format: fleet-phrasings/1
shapes:
  t1: &t1 {key: t1, requires: [thermal_qa], location: poi_1}
  v1: &v1 {key: v1, requires: [visual_qa], location: poi_1}
  t2: &t2 {key: t2, requires: [thermal_qa], location: poi_2}
  v2: &v2 {key: v2, requires: [visual_qa], location: poi_2}
  all: &all {tasks: [*t1, *v1, *t2, *v2], exclusive: false, order: []}
  all_x: &all_x {tasks: [*t1, *v1, *t2, *v2], exclusive: true, order: []}
  thermal_first_each: &tfe {tasks: [*t1, *v1, *t2, *v2], exclusive: false, order: [[t1, v1], [t2, v2]]}
  thermal_first_each_x: &tfe_x {tasks: [*t1, *v1, *t2, *v2], exclusive: true, order: [[t1, v1], [t2, v2]]}
  visual_first_each: &vfe {tasks: [*t1, *v1, *t2, *v2], exclusive: false, order: [[v1, t1], [v2, t2]]}
  thermal_phase_first: &tpf {tasks: [*t1, *v1, *t2, *v2], exclusive: false, order: [[t1, v1], [t1, v2], [t2, v1], [t2, v2]]}
  thermal_phase_first_x: &tpf_x {tasks: [*t1, *v1, *t2, *v2], exclusive: true, order: [[t1, v1], [t1, v2], [t2, v1], [t2, v2]]}
  visual_phase_first: &vpf {tasks: [*t1, *v1, *t2, *v2], exclusive: false, order: [[v1, t1], [v1, t2], [v2, t1], [v2, t2]]}
  visual_phase_first_x: &vpf_x {tasks: [*t1, *v1, *t2, *v2], exclusive: true, order: [[v1, t1], [v1, t2], [v2, t1], [v2, t2]]}
  poi1_first: &p1f {tasks: [*t1, *v1, *t2, *v2], exclusive: false, order: [[t1, t2], [t1, v2], [v1, t2], [v1, v2]]}
  poi1_first_x: &p1f_x {tasks: [*t1, *v1, *t2, *v2], exclusive: true, order: [[t1, t2], [t1, v2], [v1, t2], [v1, v2]]}
  poi2_first: &p2f {tasks: [*t2, *v2, *t1, *v1], exclusive: false, order: [[t2, t1], [t2, v1], [v2, t1], [v2, v1]]}

  lf12_3_tasks: &lf12_3_tasks
    - {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}
    - {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    - {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}
    - {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}
    - {key: a4, requires: [navigate], robots: [spot_a], at: [12, 1.5]}
    - {key: b4, requires: [navigate], robots: [spot_b], at: [12, -1.5]}
  lf12_3a: &lf12_3a
    tasks: *lf12_3_tasks
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4]]
  lf12_3b: &lf12_3b
    tasks: *lf12_3_tasks
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4]]

  lf12_4_tasks: &lf12_4_tasks
    - {key: a1, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
    - {key: b1, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [8, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [8, -1.5]}
    - {key: a3, requires: [navigate], robots: [spot_a], at: [12, 1.5]}
    - {key: b3, requires: [navigate], robots: [spot_b], at: [12, -1.5]}
  lf12_4a: &lf12_4a
    tasks: *lf12_4_tasks
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3]]
  lf12_4b: &lf12_4b
    tasks: *lf12_4_tasks
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]

  lf12_6_tasks: &lf12_6_tasks
    - {key: a1, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    - {key: b1, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [12, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [12, -1.5]}
  lf12_6a: &lf12_6a
    tasks: *lf12_6_tasks
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2]]
  lf12_6b: &lf12_6b
    tasks: *lf12_6_tasks
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]

  lf12_2_tasks: &lf12_2_tasks
    - {key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}
    - {key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
    - {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    - {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    - {key: a4, requires: [navigate], robots: [spot_a], at: [8, 1.5]}
    - {key: b4, requires: [navigate], robots: [spot_b], at: [8, -1.5]}
    - {key: a5, requires: [navigate], robots: [spot_a], at: [10, 1.5]}
    - {key: b5, requires: [navigate], robots: [spot_b], at: [10, -1.5]}
    - {key: a6, requires: [navigate], robots: [spot_a], at: [12, 1.5]}
    - {key: b6, requires: [navigate], robots: [spot_b], at: [12, -1.5]}
  lf12_2a: &lf12_2a
    tasks: *lf12_2_tasks
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4], [b4, a5], [a5, b5], [b5, a6], [a6, b6]]
  lf12_2b: &lf12_2b
    tasks: *lf12_2_tasks
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4], [a4, b5], [b5, a5], [a5, b6], [b6, a6]]

  lf9_3_tasks: &lf9_3_tasks
    - {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}
    - {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    - {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}
    - {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}
  lf9_3a: &lf9_3a
    tasks: *lf9_3_tasks
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3]]
  lf9_3b: &lf9_3b
    tasks: *lf9_3_tasks
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]

  lf8_2_tasks: &lf8_2_tasks
    - {key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}
    - {key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
    - {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    - {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    - {key: a4, requires: [navigate], robots: [spot_a], at: [8, 1.5]}
    - {key: b4, requires: [navigate], robots: [spot_b], at: [8, -1.5]}
  lf8_2a: &lf8_2a
    tasks: *lf8_2_tasks
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4]]
  lf8_2b: &lf8_2b
    tasks: *lf8_2_tasks
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4]]

  lf10_5_tasks: &lf10_5_tasks
    - {key: a1, requires: [navigate], robots: [spot_a], at: [5, 1.5]}
    - {key: b1, requires: [navigate], robots: [spot_b], at: [5, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [10, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [10, -1.5]}
  lf10_5a: &lf10_5a
    tasks: *lf10_5_tasks
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2]]
  lf10_5b: &lf10_5b
    tasks: *lf10_5_tasks
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]

  lf6_3_tasks: &lf6_3_tasks
    - {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}
    - {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
  lf6_3a: &lf6_3a
    tasks: *lf6_3_tasks
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2]]
  lf6_3b: &lf6_3b
    tasks: *lf6_3_tasks
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]

  lf6_2_tasks: &lf6_2_tasks
    - {key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}
    - {key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
    - {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    - {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
  lf6_2a: &lf6_2a
    tasks: *lf6_2_tasks
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3]]
  lf6_2b: &lf6_2b
    tasks: *lf6_2_tasks
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]

  lf10_2_tasks: &lf10_2_tasks
    - {key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}
    - {key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
    - {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    - {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    - {key: a4, requires: [navigate], robots: [spot_a], at: [8, 1.5]}
    - {key: b4, requires: [navigate], robots: [spot_b], at: [8, -1.5]}
    - {key: a5, requires: [navigate], robots: [spot_a], at: [10, 1.5]}
    - {key: b5, requires: [navigate], robots: [spot_b], at: [10, -1.5]}
  lf10_2a: &lf10_2a
    tasks: *lf10_2_tasks
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4], [b4, a5], [a5, b5]]
  lf10_2b: &lf10_2b
    tasks: *lf10_2_tasks
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4], [a4, b5], [b5, a5]]

  lf8_4_tasks: &lf8_4_tasks
    - {key: a1, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
    - {key: b1, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [8, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [8, -1.5]}
  lf8_4a: &lf8_4a
    tasks: *lf8_4_tasks
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2]]
  lf8_4b: &lf8_4b
    tasks: *lf8_4_tasks
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]

  lf4_2_tasks: &lf4_2_tasks
    - {key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}
    - {key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
  lf4_2a: &lf4_2a
    tasks: *lf4_2_tasks
    exclusive: false
    order: [[a1, b1], [b1, a2], [a2, b2]]
  lf4_2b: &lf4_2b
    tasks: *lf4_2_tasks
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]

items:
  - id: h3-001
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Visual and thermal characterization of both points of interest, please."
    expect: *all
  - id: h3-002
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "I need a thermal characterization of poi_1 and a visual characterization of poi_2."
    expect: {tasks: [*t1, *v2], exclusive: false, order: []}
  - id: h3-003
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Requested: thermal inspection of POI 1 and POI 2."
    expect: {tasks: [*t1, *t2], exclusive: false, order: []}
  - id: h3-004
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Task for today is a visual survey of poi_2. Nothing else."
    expect: {tasks: [*v2], exclusive: false, order: []}
  - id: h3-005
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Can we get thermal and visual characterisations of point of interest 1?"
    expect: {tasks: [*t1, *v1], exclusive: false, order: []}
  - id: h3-006
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Thermal characterization of poi_2 is the only thing needed."
    expect: {tasks: [*t2], exclusive: false, order: []}
  - id: h3-007
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Objective: visual characterization of both POIs."
    expect: {tasks: [*v1, *v2], exclusive: false, order: []}
  - id: h3-008
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Deliverables: (1) a thermal profile of poi_1, (2) a thermal profile of poi_2, (3) a visual assessment of poi_1."
    expect: {tasks: [*t1, *t2, *v1], exclusive: false, order: []}
  - id: h3-009
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "What we're after is a visual inspection and a thermal inspection at each point of interest."
    expect: *all
  - id: h3-010
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Characterization of both POIs -- thermal and visual."
    expect: *all
  - id: h3-011
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual characterizations of poi_1 and poi_2 are required for the report."
    expect: *all
  - id: h3-012
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Visual characterisation of the second point of interest; thermal characterisation of the first."
    expect: {tasks: [*v2, *t1], exclusive: false, order: []}
  - id: h3-013
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "request: thermal analysis of point of interest 1"
    expect: {tasks: [*t1], exclusive: false, order: []}
  - id: h3-014
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "We want a visual analysis of poi_1, and a thermal analysis of poi_1 as well."
    expect: {tasks: [*t1, *v1], exclusive: false, order: []}
  - id: h3-015
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Both points of interest need a thermal and a visual characterization."
    expect: *all
  - id: h3-016
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "A visual characterization of POI 2, and a thermal characterization of POI 2 too."
    expect: {tasks: [*t2, *v2], exclusive: false, order: []}
  - id: h3-017
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Characterize both points of interest with the IR camera."
    expect: {tasks: [*t1, *t2], exclusive: false, order: []}
  - id: h3-018
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Use the RGB camera to characterize poi_1."
    expect: {tasks: [*v1], exclusive: false, order: []}
  - id: h3-019
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Image both POIs with the infrared camera and with the RGB camera."
    expect: *all
  - id: h3-020
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Using the thermal camera, check poi_2."
    expect: {tasks: [*t2], exclusive: false, order: []}
  - id: h3-021
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "With the colour camera, look at both points of interest."
    expect: {tasks: [*v1, *v2], exclusive: false, order: []}
  - id: h3-022
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Inspect poi_1 with the IR camera and poi_2 with the RGB camera."
    expect: {tasks: [*t1, *v2], exclusive: false, order: []}
  - id: h3-023
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Scan POI 1 and POI 2 using infrared."
    expect: {tasks: [*t1, *t2], exclusive: false, order: []}
  - id: h3-024
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Use the RGB camera and the vision-language model to characterize POI 2."
    expect: {tasks: [*v2], exclusive: false, order: []}
  - id: h3-025
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Both POIs, IR camera only."
    expect: {tasks: [*t1, *t2], exclusive: false, order: []}
  - id: h3-026
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Point the thermal imager at poi_1 and at poi_2, and the RGB camera at poi_2."
    expect: {tasks: [*t1, *t2, *v2], exclusive: false, order: []}
  - id: h3-027
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Characterize poi_1 using both cameras."
    expect: {tasks: [*t1, *v1], exclusive: false, order: []}
  - id: h3-028
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Characterize each point of interest with each of the two cameras."
    expect: *all
  - id: h3-029
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Take IR imagery of poi_2 and RGB imagery of poi_1."
    expect: {tasks: [*t2, *v1], exclusive: false, order: []}
  - id: h3-030
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Get eyes on poi_1 with the infrared sensor."
    expect: {tasks: [*t1], exclusive: false, order: []}
  - id: h3-031
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Use the Spot with the IR camera on both points of interest, and the Spot with the RGB camera on poi_1 only."
    expect: {tasks: [*t1, *t2, *v1], exclusive: false, order: []}
  - id: h3-032
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "pls characterize POI 2 with the RGB cam and the IR cam"
    expect: {tasks: [*t2, *v2], exclusive: false, order: []}
  - id: h3-033
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize every point of interest."
    expect: *all
  - id: h3-034
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize each POI."
    expect: {tasks: [*t1, *t2], exclusive: false, order: []}
  - id: h3-035
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Visually characterize all of the points of interest."
    expect: {tasks: [*v1, *v2], exclusive: false, order: []}
  - id: h3-036
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Characterize both POIs in every modality the team has."
    expect: *all
  - id: h3-037
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize just one point of interest: poi_2."
    expect: {tasks: [*t2], exclusive: false, order: []}
  - id: h3-038
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Characterize both points of interest, both thermally and visually."
    expect: *all
  - id: h3-039
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Characterize poi_1 in both modalities and poi_2 only thermally."
    expect: {tasks: [*t1, *v1, *t2], exclusive: false, order: []}
  - id: h3-040
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Visually characterize the two points of interest."
    expect: {tasks: [*v1, *v2], exclusive: false, order: []}
  - id: h3-041
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Do a thermal and a visual characterization at each of the two POIs."
    expect: *all
  - id: h3-042
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Every POI gets a visual characterization; only poi_1 also gets a thermal one."
    expect: {tasks: [*v1, *v2, *t1], exclusive: false, order: []}
  - id: h3-043
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize all POIs, and visually characterize none of them."
    expect: {tasks: [*t1, *t2], exclusive: false, order: []}
  - id: h3-044
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Characterize both points of interest, thermal only."
    expect: {tasks: [*t1, *t2], exclusive: false, order: []}
  - id: h3-045
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Each robot should characterize each point of interest with its own sensor."
    expect: *all
  - id: h3-046
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Run all available characterizations at poi_2 and none at poi_1."
    expect: {tasks: [*t2, *v2], exclusive: false, order: []}
  - id: h3-047
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Visually characterize each and every point of interest."
    expect: {tasks: [*v1, *v2], exclusive: false, order: []}
  - id: h3-048
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Characterize all points of interest thermally, and the first one visually too."
    expect: {tasks: [*t1, *t2, *v1], exclusive: false, order: []}
  - id: h3-049
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both points of interest. Never put two robots at the same point of interest at once."
    expect: *all_x
  - id: h3-050
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Characterize both POIs, thermal and visual; one robot per POI at any given time."
    expect: *all_x
  - id: h3-051
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermally and visually characterize poi_1 and poi_2. The robots may share a point of interest, no need to keep them apart."
    expect: *all
  - id: h3-052
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Characterize both POIs thermally and visually. POIs are single-occupancy: a robot has to wait until the other one has left."
    expect: *all_x
  - id: h3-053
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Do thermal and visual characterization of both points of interest, and make sure the two Spots are never at the same POI simultaneously."
    expect: *all_x
  - id: h3-054
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermally and visually characterize poi_1, one robot at a time."
    expect: {tasks: [*t1, *v1], exclusive: true, order: []}
  - id: h3-055
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Characterize both points of interest in both modalities, without any restriction on robots sharing a location."
    expect: *all
  - id: h3-056
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Only a single robot is allowed at a point of interest at any moment. With that in mind, characterize both POIs visually and thermally."
    expect: *all_x
  - id: h3-057
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermal + visual at both POIs. No more than one robot at a POI at a time!"
    expect: *all_x
  - id: h3-058
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Characterize poi_2 visually and thermally; don't let both robots be at poi_2 together."
    expect: {tasks: [*t2, *v2], exclusive: true, order: []}
  - id: h3-059
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both points of interest; it's fine if both robots are at the same POI at the same time."
    expect: *all
  - id: h3-060
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Please characterize both POIs (thermal and visual). The POIs are tight spaces, so only one Spot fits at a POI at a time."
    expect: *all_x
  - id: h3-061
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Characterize every point of interest thermally and visually, with mutual exclusion at each POI."
    expect: *all_x
  - id: h3-062
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize poi_1 and poi_2 and visually characterize poi_1. Keep it to one robot per point of interest at a time."
    expect: {tasks: [*t1, *t2, *v1], exclusive: true, order: []}
  - id: h3-063
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Both POIs, both modalities, and at each point of interest the robots must take turns rather than work side by side."
    expect: *all_x
  - id: h3-064
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Characterize both points of interest visually and thermally. Two robots may never occupy a POI simultaneously."
    expect: *all_x
  - id: h3-065
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "At each point of interest, do the thermal characterization before the visual one. Characterize both points of interest."
    expect: *tfe
  - id: h3-066
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize both points of interest first; only after that, visually characterize both."
    expect: *tpf
  - id: h3-067
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Characterize poi_1 completely (thermal and visual) before starting on poi_2, which also needs both."
    expect: *p1f
  - id: h3-068
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both POIs, in any order."
    expect: *all
  - id: h3-069
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Visually characterize both points of interest, and when that is all done, thermally characterize both of them."
    expect: *vpf
  - id: h3-070
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Characterize both POIs thermally and visually; at each POI the visual characterization must come first."
    expect: *vfe
  - id: h3-071
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Start with poi_2: characterize it thermally and visually. Then do the same at poi_1."
    expect: *p2f
  - id: h3-072
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "First thermally characterize poi_1, then visually characterize poi_1, then thermally characterize poi_2, and finally visually characterize poi_2."
    expect: {tasks: [*t1, *v1, *t2, *v2], exclusive: false, order: [[t1, v1], [v1, t2], [t2, v2]]}
  - id: h3-073
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize poi_2, and once that's done, visually characterize poi_2."
    expect: {tasks: [*t2, *v2], exclusive: false, order: [[t2, v2]]}
  - id: h3-074
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize poi_2, and visually characterize poi_1 only after that is complete."
    expect: {tasks: [*t2, *v1], exclusive: false, order: [[t2, v1]]}
  - id: h3-075
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Characterize both points of interest thermally and visually. No ordering constraints."
    expect: *all
  - id: h3-076
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal first, visual second, at every point of interest."
    expect: *tfe
  - id: h3-077
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Complete all thermal work on both POIs before any visual work begins. Both POIs need both."
    expect: *tpf
  - id: h3-078
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Do poi_1 before poi_2, thermal and visual at each."
    expect: *p1f
  - id: h3-079
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize poi_1, then poi_2; after both are done, visually characterize poi_2."
    expect: {tasks: [*t1, *t2, *v2], exclusive: false, order: [[t1, t2], [t2, v2]]}
  - id: h3-080
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Before any thermal characterization happens, visually characterize poi_1. Then thermally characterize both points of interest."
    expect: {tasks: [*v1, *t1, *t2], exclusive: false, order: [[v1, t1], [v1, t2]]}
  - id: h3-081
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize poi_1, and visually characterize it too."
    expect: {tasks: [*t1, *v1], exclusive: false, order: []}
  - id: h3-082
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Take a look at poi_2 with spot_rgb, then have the other robot check it thermally."
    expect: {tasks: [*v2, *t2], exclusive: false, order: [[v2, t2]]}
  - id: h3-083
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Visually characterize poi_1. Do the same for poi_2."
    expect: {tasks: [*v1, *v2], exclusive: false, order: []}
  - id: h3-084
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize poi_1, but visually characterize the other point of interest."
    expect: {tasks: [*t1, *v2], exclusive: false, order: []}
  - id: h3-085
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "spot_ir should thermally characterize both POIs; the other Spot should visually characterize them."
    expect: *all
  - id: h3-086
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize poi_2 and, while you're there, visually characterize it as well."
    expect: {tasks: [*t2, *v2], exclusive: false, order: []}
  - id: h3-087
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Characterize poi_1 thermally. Poi_2 as well."
    expect: {tasks: [*t1, *t2], exclusive: false, order: []}
  - id: h3-088
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Visually characterize poi_2 and thermally characterize the other one."
    expect: {tasks: [*v2, *t1], exclusive: false, order: []}
  - id: h3-089
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "spot_ir: characterize poi_1. spot_rgb: same point, visually."
    expect: {tasks: [*t1, *v1], exclusive: false, order: []}
  - id: h3-090
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize the first point of interest, then visually characterize it once spot_ir is done there."
    expect: {tasks: [*t1, *v1], exclusive: false, order: [[t1, v1]]}
  - id: h3-091
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Characterize poi_1 and poi_2 with the RGB camera, and the former with the IR camera as well."
    expect: {tasks: [*v1, *v2, *t1], exclusive: false, order: []}
  - id: h3-092
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize poi_2 and poi_1; the latter also needs a visual characterization."
    expect: {tasks: [*t2, *t1, *v1], exclusive: false, order: []}
  - id: h3-093
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Have spot_rgb visually characterize poi_1, and have spot_ir do the thermal side of that same POI."
    expect: {tasks: [*v1, *t1], exclusive: false, order: []}
  - id: h3-094
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Characterize each point of interest thermally; afterwards, once all of that is finished, characterize them visually as well."
    expect: *tpf
  - id: h3-095
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize poi_1 and poi_2. Skip the visual characterization of the second one, but do it for the first."
    expect: {tasks: [*t1, *t2, *v1], exclusive: false, order: []}
  - id: h3-096
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog the two Spots 12 meters down their lanes, 3 meters per hop."
    expect: [*lf12_3a, *lf12_3b]
  - id: h3-097
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "spot_a goes first: advance 12 m in 3 m bounds, alternating with spot_b."
    expect: *lf12_3a
  - id: h3-098
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Bound forward 12 m in 4 m segments; spot_b moves first, and one robot holds while the other moves."
    expect: *lf12_4b
  - id: h3-099
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog down the lane in 6 m segments."
    expect: [*lf12_6a, *lf12_6b]
  - id: h3-100
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Move the robots forward 9 m total, 3 m at a time, taking turns. Start with spot_b."
    expect: *lf9_3b
  - id: h3-101
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 8 metres in 2-metre legs, alternating robots, spot_a leading."
    expect: *lf8_2a
  - id: h3-102
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog 10 m with 5 m segments, spot_b first."
    expect: *lf10_5b
  - id: h3-103
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Alternate the two robots in 3 m segments for 6 m, with spot_b moving first."
    expect: *lf6_3b
  - id: h3-104
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance twelve meters in three-meter segments, one robot moving while the other holds position."
    expect: [*lf12_3a, *lf12_3b]
  - id: h3-105
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Have spot_a and spot_b leapfrog 12 m: 2 m per segment, spot_a first."
    expect: *lf12_2a
  - id: h3-106
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Cover the full lane (12 m) in 4 m bounds, alternating who moves."
    expect: [*lf12_4a, *lf12_4b]
  - id: h3-107
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 1200 cm in 300 cm segments, alternating between the robots."
    expect: [*lf12_3a, *lf12_3b]
  - id: h3-108
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Each robot advances four 3 m segments, alternating with the other; spot_b starts."
    expect: *lf12_3b
  - id: h3-109
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "spot_b, then spot_a, then spot_b, and so on: advance 12 m in 6 m steps."
    expect: *lf12_6b
  - id: h3-110
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance down the lane in 3 m segments. The robots alternate: while one moves, the other holds. spot_a moves first."
    expect: *lf12_3a
  - id: h3-111
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Bounding overwatch down the lane, 4 m per bound; spot_a bounds first."
    expect: *lf12_4a
  - id: h3-112
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Move 6 m forward, 2 m at a time, robots alternating."
    expect: [*lf6_2a, *lf6_2b]
  - id: h3-113
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 9 m in 3 m segments, taking turns (either robot can start)."
    expect: [*lf9_3a, *lf9_3b]
  - id: h3-114
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog the robots 10 metres in 2 metre segments, starting with spot_a."
    expect: *lf10_2a
  - id: h3-115
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Could you leapfrog spot_a and spot_b 8 m down the lane, 4 m a hop? spot_b should lead off."
    expect: *lf8_4b
  - id: h3-116
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "advance 12m in 3m segments alternating, the right-lane robot first"
    expect: *lf12_3b
  - id: h3-117
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Left-lane robot moves first; leapfrog 12 m, 6 m segments."
    expect: *lf12_6a
  - id: h3-118
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Alternating advance, 3 m segments, 12 m total. spot_b holds while spot_a makes the first move."
    expect: *lf12_3a
  - id: h3-119
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Take the pair 6 m down the lane in 3 m bounds, alternating; spot_a first."
    expect: *lf6_3a
  - id: h3-120
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog 4 m in 2 m segments, spot_b first."
    expect: *lf4_2b
  - id: h3-121
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance the full 12 m of the lane, each robot moving 3 m at a time while the other waits."
    expect: [*lf12_3a, *lf12_3b]
  - id: h3-122
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Alternate spot_a and spot_b in 2 m increments until both have covered 8 m."
    expect: [*lf8_2a, *lf8_2b]
  - id: h3-123
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog 12 m. Segments are 4 m. No preference on who starts."
    expect: [*lf12_4a, *lf12_4b]
  - id: h3-124
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "spot_a, spot_b: leapfrog 10 m in 5 m segments, spot_a first."
    expect: *lf10_5a
  - id: h3-125
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 9 m; segment length 3 m; spot_a leads; the robots alternate."
    expect: *lf9_3a
  - id: h3-126
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Using the IR camera, thermally characterize both POIs first; after that, use the RGB camera on both. One robot per POI at a time."
    expect: *tpf_x
  - id: h3-127
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "At each point of interest, a thermal characterization followed by a visual characterization. Never two robots at the same POI."
    expect: *tfe_x
  - id: h3-128
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Characterize both POIs thermally and visually, except for the visual at poi_2, and keep it to one robot per POI at a time."
    expect: {tasks: [*t1, *v1, *t2], exclusive: true, order: []}
  - id: h3-129
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Skip poi_1. At poi_2, do the thermal characterization first and then the visual one."
    expect: {tasks: [*t2, *v2], exclusive: false, order: [[t2, v2]]}
  - id: h3-130
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "spot_ir thermally characterizes both points of interest, and spot_rgb visually characterizes each POI only after spot_ir has finished at that same POI."
    expect: *tfe
  - id: h3-131
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual characterization of both points of interest, POI 1 before POI 2, with only one robot at a POI at a time."
    expect: *p1f_x
  - id: h3-132
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Visually inspect both POIs with the RGB camera, and once both are done, inspect them with the IR camera; the robots must never share a POI."
    expect: *vpf_x
  - id: h3-133
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Both POIs, both modalities, except no thermal at poi_1. Wherever a POI gets both, visual goes before thermal."
    expect: {tasks: [*v1, *t2, *v2], exclusive: false, order: [[v2, t2]]}
  - id: h3-134
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "A thermal characterization of poi_1, followed by a visual characterization of the same point, and nothing at poi_2."
    expect: {tasks: [*t1, *v1], exclusive: false, order: [[t1, v1]]}
  - id: h3-135
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Characterize both POIs with both cameras. Do the IR pass of each POI before its RGB pass, and don't put two Spots at one POI simultaneously."
    expect: *tfe_x
  - id: h3-136
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Characterize the first POI thermally and visually, then the second one thermally only, one robot per point of interest at a time."
    expect: {tasks: [*t1, *v1, *t2], exclusive: true, order: [[t1, t2], [v1, t2]]}
  - id: h3-137
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize poi_2, then visually characterize it, then do both characterizations at poi_1 in any order."
    expect: {tasks: [*t2, *v2, *t1, *v1], exclusive: false, order: [[t2, v2], [v2, t1], [v2, v1]]}
  - id: h3-138
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Please do a full characterization (IR and RGB) of every POI. Thermal work at each POI must precede the visual work there; the robots may share a POI."
    expect: *tfe
  - id: h3-139
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Have spot_ir survey both points of interest and spot_rgb survey only the second one, with spot_rgb waiting until spot_ir is completely done."
    expect: {tasks: [*t1, *t2, *v2], exclusive: false, order: [[t1, v2], [t2, v2]]}
  - id: h3-140
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Don't bother with any thermal characterization; just visually characterize both POIs, poi_2 first."
    expect: {tasks: [*v1, *v2], exclusive: false, order: [[v2, v1]]}
  - id: h3-141
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Visual and thermal characterizations of both POIs are needed; all visual characterizations must be done before the thermal ones start, and only one robot may be at a point of interest at a time."
    expect: *vpf_x
  - id: h3-142
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Using both cameras at poi_1 and only the IR camera at poi_2, characterize the points of interest, with poi_2 done last."
    expect: {tasks: [*t1, *v1, *t2], exclusive: false, order: [[t1, t2], [v1, t2]]}
  - id: h3-143
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Characterize both points of interest thermally and visually, except that poi_2 doesn't need a visual characterization. Finish all thermal work before any visual work."
    expect: {tasks: [*t1, *v1, *t2], exclusive: false, order: [[t1, v1], [t2, v1]]}
  - id: h3-144
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "For each POI: IR first, then RGB. Start with POI 2 and finish it before moving on to POI 1. One robot per POI at a time."
    expect: {tasks: [*t2, *v2, *t1, *v1], exclusive: true, order: [[t2, v2], [v2, t1], [t1, v1]]}
  - id: h3-145
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "The thermal characterization of both POIs comes first (in parallel is fine), then the visual characterization of both; the robots may be at a POI together."
    expect: *tpf
  - id: h3-146
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "spot_rgb: visually characterize poi_1 and then poi_2. spot_ir: thermally characterize poi_2 and then poi_1. Keep the POIs single-occupancy."
    expect: {tasks: [*t1, *v1, *t2, *v2], exclusive: true, order: [[v1, v2], [t2, t1]]}
  - id: h3-147
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Thermally and visually characterize both POIs, but skip the thermal characterization of poi_2; thermal before visual at poi_1; one robot per POI at a time."
    expect: {tasks: [*t1, *v1, *v2], exclusive: true, order: [[t1, v1]]}
  - id: h3-148
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "I'd like an IR characterization of each point of interest and an RGB characterization of the first one; the RGB one should happen only after both IR ones are done."
    expect: {tasks: [*t1, *t2, *v1], exclusive: false, order: [[t1, v1], [t2, v1]]}
  - id: h3-149
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Visually characterize poi_2 with the RGB Spot, then thermally characterize the same POI with the other Spot; poi_1 is out of scope. Don't let them overlap at the POI."
    expect: {tasks: [*v2, *t2], exclusive: true, order: [[v2, t2]]}
  - id: h3-150
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "First, a visual characterization of both points of interest; second, a thermal characterization of each; at no time two robots at the same POI."
    expect: *vpf_x
