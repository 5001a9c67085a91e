# Phrasings of the paper's two hardware trials, each with the task graph it must give
# (format fleet-phrasings/1). Checked by `fleet bench phrasings`.
#
# items: a list; each item has
#   id        unique string
#   category  the part of the phrasing that is varied: nominalisation, instrument, quantifier,
#             constraint, ordering, reference, leapfrog, combined (several parts at once) or base
#             (the paper's and the README's own wording)
#   team      the team file (repository-relative) the instruction is given with
#   text      the instruction, exactly as a user would type it
#   parts     (generated items) which word-list entries the phrasing was built from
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
# Held-out set 2 (sealed): written by hand without reading the parser, its tests or the other
# corpus files, and kept sealed until the parser is finished; measured once on that code.
#
# shapes: the task graphs that several items share (YAML anchors); the items refer to them.
# Cross-modal tasks: t1/v1 thermal/visual at poi_1, t2/v2 at poi_2. Leapfrog: each robot advances
# in its own lane (spot_a at y = 1.5, spot_b at y = -1.5) from x = 0, a segment at a time; aK/bK is
# a robot's K-th segment, ending at x = K * segment length; the lane is 12 m long.
format: fleet-phrasings/1
shapes:
  t1: &t1 {key: t1, requires: [thermal_qa], location: poi_1}
  v1: &v1 {key: v1, requires: [visual_qa], location: poi_1}
  t2: &t2 {key: t2, requires: [thermal_qa], location: poi_2}
  v2: &v2 {key: v2, requires: [visual_qa], location: poi_2}
  all: &all {tasks: [*t1, *v1, *t2, *v2], exclusive: false, order: []}
  all_x: &all_x {tasks: [*t1, *v1, *t2, *v2], exclusive: true, order: []}
  all_thermal_first_each: &all_tfe {tasks: [*t1, *v1, *t2, *v2], exclusive: false, order: [[t1, v1], [t2, v2]]}
  all_thermal_first_each_x: &all_tfe_x {tasks: [*t1, *v1, *t2, *v2], exclusive: true, order: [[t1, v1], [t2, v2]]}
  all_thermal_phase_first: &all_tpf {tasks: [*t1, *v1, *t2, *v2], exclusive: false, order: [[t1, v1], [t1, v2], [t2, v1], [t2, v2]]}
  all_thermal_phase_first_x: &all_tpf_x {tasks: [*t1, *v1, *t2, *v2], exclusive: true, order: [[t1, v1], [t1, v2], [t2, v1], [t2, v2]]}
  all_poi1_first: &all_p1f {tasks: [*t1, *v1, *t2, *v2], exclusive: false, order: [[t1, t2], [t1, v2], [v1, t2], [v1, v2]]}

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
  lf10_5b: &lf10_5b
    tasks: *lf10_5_tasks
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]

  lf6_3_tasks: &lf6_3_tasks
    - {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}
    - {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
  lf6_3b: &lf6_3b
    tasks: *lf6_3_tasks
    exclusive: false
    order: [[b1, a1], [a1, b2], [b2, a2]]

items:
# -- base ----------------------------------------------------------------------------------------
  - id: h2-001
    category: base
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both points of interest. Only one robot may analyze a point of interest at a time."
    expect: *all_x

# -- nominalisation ------------------------------------------------------------------------------
  - id: h2-002
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "I need a thermal inspection and a visual inspection of both points of interest."
    expect: *all
  - id: h2-003
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Thermal and visual characterization of POI 1 and POI 2, please."
    expect: *all
  - id: h2-004
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Get me visual and thermal data for both POIs."
    expect: *all
  - id: h2-005
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Requesting an infrared image and a colour photo of each point of interest."
    expect: *all
  - id: h2-006
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "A thermal reading at POI 1 and a visual check at POI 2."
    expect: {tasks: [*t1, *v2], exclusive: false, order: []}
  - id: h2-007
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Task: thermal survey of POI 2."
    expect: {tasks: [*t2], exclusive: false, order: []}
  - id: h2-008
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "A visual assessment of point of interest 1 is needed, plus a thermal assessment of the same point."
    expect: {tasks: [*t1, *v1], exclusive: false, order: []}
  - id: h2-009
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "We want a heat scan and a visual scan of both points of interest; only one robot at a POI at any time."
    expect: *all_x
  - id: h2-010
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Both POIs need a thermal check and a visual check."
    expect: *all
  - id: h2-011
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Perform thermal imaging and visual inspection at both points of interest."
    expect: *all
  - id: h2-012
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Temperature readings at both POIs, and photos of both."
    expect: *all
  - id: h2-013
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "The job is a full visual-plus-thermal characterization of each point of interest, with one robot per POI at a time."
    expect: *all_x
  - id: h2-014
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Inspection request - POI 1: thermal and visual. POI 2: thermal and visual."
    expect: *all
  - id: h2-015
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Thermal characterization of both points of interest. No visual work needed."
    expect: {tasks: [*t1, *t2], exclusive: false, order: []}
  - id: h2-016
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "A visual inspection of POI 2 only."
    expect: {tasks: [*v2], exclusive: false, order: []}
  - id: h2-017
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Could I get IR and RGB imagery of both points of interest?"
    expect: *all
  - id: h2-018
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Objective: visual and thermal characterisation of both POIs. Constraint: a single robot per POI at any one time."
    expect: *all_x
  - id: h2-019
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "What I need: the thermal signatures of POI 1 and POI 2, and a visual description of each."
    expect: *all
  - id: h2-020
    category: nominalisation
    team: examples/teams/cross_modal.yaml
    text: "Thermal QA and visual QA at point of interest 2."
    expect: {tasks: [*t2, *v2], exclusive: false, order: []}

# -- instrument ----------------------------------------------------------------------------------
  - id: h2-021
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Inspect both points of interest with the IR camera and with the RGB camera."
    expect: *all
  - id: h2-022
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Use the heat camera on POI 1 and POI 2, and the colour camera on both as well."
    expect: *all
  - id: h2-023
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Look at POI 1 with each camera."
    expect: {tasks: [*t1, *v1], exclusive: false, order: []}
  - id: h2-024
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Scan POI 2 with the infrared sensor."
    expect: {tasks: [*t2], exclusive: false, order: []}
  - id: h2-025
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Photograph both points of interest with the RGB camera."
    expect: {tasks: [*v1, *v2], exclusive: false, order: []}
  - id: h2-026
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Using the thermal camera, check POI 1."
    expect: {tasks: [*t1], exclusive: false, order: []}
  - id: h2-027
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "With both cameras, characterize each point of interest."
    expect: *all
  - id: h2-028
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Have Spot-IR take thermal readings at both POIs and Spot-RGB look at both of them visually."
    expect: *all
  - id: h2-029
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Point the IR camera at POI 2 and the RGB camera at POI 1."
    expect: {tasks: [*t2, *v1], exclusive: false, order: []}
  - id: h2-030
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Inspect POI 1 and POI 2 using infrared and visible-light imaging."
    expect: *all
  - id: h2-031
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Get a thermal image of POI 1 with the IR Spot."
    expect: {tasks: [*t1], exclusive: false, order: []}
  - id: h2-032
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Run the VLM on POI 2 and the thermal camera on POI 1."
    expect: {tasks: [*v2, *t1], exclusive: false, order: []}
  - id: h2-033
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Check both POIs with the infrared camera; only one robot per POI at a time."
    expect: {tasks: [*t1, *t2], exclusive: true, order: []}
  - id: h2-034
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Examine each point of interest through the RGB camera and through the IR camera."
    expect: *all
  - id: h2-035
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Take pictures of both POIs with the RGB Spot and heat images with the IR Spot."
    expect: *all
  - id: h2-036
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Inspect POI 2 with the thermal imager and POI 1 with the visual camera, one robot at a POI at a time."
    expect: {tasks: [*t2, *v1], exclusive: true, order: []}
  - id: h2-037
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Using the IR camera and the RGB camera, characterize POI 1."
    expect: {tasks: [*t1, *v1], exclusive: false, order: []}
  - id: h2-038
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Image point of interest 2 in infrared."
    expect: {tasks: [*t2], exclusive: false, order: []}
  - id: h2-039
    category: instrument
    team: examples/teams/cross_modal.yaml
    text: "Characterize both points of interest with the heat camera, and with the colour camera too."
    expect: *all

# -- quantifier ----------------------------------------------------------------------------------
  - id: h2-040
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Thermally and visually characterize every point of interest."
    expect: *all
  - id: h2-041
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally inspect all points of interest."
    expect: *all
  - id: h2-042
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Check both POIs thermally and visually."
    expect: *all
  - id: h2-043
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize each of the two POIs."
    expect: *all
  - id: h2-044
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Do a thermal check at both POIs, but a visual check only at POI 1."
    expect: {tasks: [*t1, *t2, *v1], exclusive: false, order: []}
  - id: h2-045
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Characterize both POIs visually and thermally, except skip the visual at POI 2."
    expect: {tasks: [*t1, *v1, *t2], exclusive: false, order: []}
  - id: h2-046
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both POIs, but only a thermal check at the second."
    expect: {tasks: [*t1, *v1, *t2], exclusive: false, order: []}
  - id: h2-047
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize POI 2 only."
    expect: {tasks: [*t2, *v2], exclusive: false, order: []}
  - id: h2-048
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize just the first point of interest."
    expect: {tasks: [*t1], exclusive: false, order: []}
  - id: h2-049
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Visually inspect both of them: POI 1 and POI 2."
    expect: {tasks: [*v1, *v2], exclusive: false, order: []}
  - id: h2-050
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Thermally and visually characterize all POIs except POI 1."
    expect: {tasks: [*t2, *v2], exclusive: false, order: []}
  - id: h2-051
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Every POI needs a thermal scan; only POI 2 needs a visual one as well."
    expect: {tasks: [*t1, *t2, *v2], exclusive: false, order: []}
  - id: h2-052
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize both points of interest, and visually characterize neither."
    expect: {tasks: [*t1, *t2], exclusive: false, order: []}
  - id: h2-053
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Visually characterize the second point of interest and thermally characterize both."
    expect: {tasks: [*v2, *t1, *t2], exclusive: false, order: []}
  - id: h2-054
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Characterize both points of interest in both modalities, thermal and visual."
    expect: *all
  - id: h2-055
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Do thermal and visual at each POI."
    expect: *all
  - id: h2-056
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize each point of interest and visually characterize only the first one."
    expect: {tasks: [*t1, *t2, *v1], exclusive: false, order: []}
  - id: h2-057
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Visual and thermal characterization for POI 1 and for POI 2 alike."
    expect: *all
  - id: h2-058
    category: quantifier
    team: examples/teams/cross_modal.yaml
    text: "Look at both POIs thermally. Visually, just POI 2."
    expect: {tasks: [*t1, *t2, *v2], exclusive: false, order: []}

# -- constraint ----------------------------------------------------------------------------------
  - id: h2-059
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both points of interest. No two robots at the same point of interest simultaneously."
    expect: *all_x
  - id: h2-060
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both POIs; a POI can only hold one robot."
    expect: *all_x
  - id: h2-061
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both points of interest. Each point of interest may be occupied by only one robot at a time."
    expect: *all_x
  - id: h2-062
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both POIs. Never have both Spots at the same POI at the same time."
    expect: *all_x
  - id: h2-063
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Characterize both points of interest visually and thermally. Treat each POI as a single-robot zone."
    expect: *all_x
  - id: h2-064
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both POIs. Don't let two robots work on one POI at once."
    expect: *all_x
  - id: h2-065
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermally and visually characterize both points of interest, one robot per POI at a time."
    expect: *all_x
  - id: h2-066
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both points of interest. The robots must take turns at each POI."
    expect: *all_x
  - id: h2-067
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both POIs. Rule: at most one robot per point of interest at any moment."
    expect: *all_x
  - id: h2-068
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both POIs. A robot has to wait until the other one has left a POI before it starts working there."
    expect: *all_x
  - id: h2-069
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both points of interest; the POIs are single-server."
    expect: *all_x
  - id: h2-070
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both POIs. It's fine for both robots to be at a POI together."
    expect: *all
  - id: h2-071
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both POIs, and make sure the two robots are never at the same POI at the same time."
    expect: *all_x
  - id: h2-072
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Thermally and visually characterize both points of interest. Only one robot is allowed inside a POI zone at a time."
    expect: *all_x
  - id: h2-073
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize POI 1. Only one robot may analyze it at a time."
    expect: {tasks: [*t1, *v1], exclusive: true, order: []}
  - id: h2-074
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both POIs. Exclusive access: one robot per POI at a time."
    expect: *all_x
  - id: h2-075
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both points of interest, with no overlap of robots at any point of interest."
    expect: *all_x
  - id: h2-076
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both POIs. Avoid crowding: no POI should ever have more than one robot at it."
    expect: *all_x
  - id: h2-077
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both POIs. Two robots at one POI at once is not allowed."
    expect: *all_x
  - id: h2-078
    category: constraint
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both POIs. There is no restriction on how many robots can be at a POI."
    expect: *all

# -- ordering ------------------------------------------------------------------------------------
  - id: h2-079
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both POIs. At each POI, do the thermal scan before the visual one."
    expect: *all_tfe
  - id: h2-080
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both POIs, thermal first at each."
    expect: *all_tfe
  - id: h2-081
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize POI 1 before you visually characterize it."
    expect: {tasks: [*t1, *v1], exclusive: false, order: [[t1, v1]]}
  - id: h2-082
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Before you visually characterize POI 2, thermally characterize it."
    expect: {tasks: [*t2, *v2], exclusive: false, order: [[t2, v2]]}
  - id: h2-083
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Finish everything at POI 1 before starting on POI 2. Both need thermal and visual characterization."
    expect: *all_p1f
  - id: h2-084
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both points of interest, but do all the thermal work before any visual work."
    expect: *all_tpf
  - id: h2-085
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "The visual inspections must wait until both thermal inspections are done. Inspect both POIs visually and thermally."
    expect: *all_tpf
  - id: h2-086
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Visually characterize POI 1 after it has been thermally characterized, and do the same at POI 2."
    expect: *all_tfe
  - id: h2-087
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Check POI 1 thermally, then visually."
    expect: {tasks: [*t1, *v1], exclusive: false, order: [[t1, v1]]}
  - id: h2-088
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermally check POI 2. Once the thermal check at POI 2 is complete, take a photo of POI 2."
    expect: {tasks: [*t2, *v2], exclusive: false, order: [[t2, v2]]}
  - id: h2-089
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Visually inspect POI 1 first, and thermally inspect it afterwards."
    expect: {tasks: [*v1, *t1], exclusive: false, order: [[v1, t1]]}
  - id: h2-090
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Visual and thermal characterization of both POIs, visual before thermal at each."
    expect: {tasks: [*t1, *v1, *t2, *v2], exclusive: false, order: [[v1, t1], [v2, t2]]}
  - id: h2-091
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize POI 1 and POI 2, but POI 2 only after POI 1 has been thermally characterized."
    expect: {tasks: [*t1, *t2], exclusive: false, order: [[t1, t2]]}
  - id: h2-092
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Visually check both POIs. Start the visual check at POI 2 only when the one at POI 1 has finished."
    expect: {tasks: [*v1, *v2], exclusive: false, order: [[v1, v2]]}
  - id: h2-093
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize both points of interest; POI 2 must not be started until POI 1 is completely finished."
    expect: *all_p1f
  - id: h2-094
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermal scans at both POIs, then visual scans at both POIs."
    expect: *all_tpf
  - id: h2-095
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Visually characterize both POIs after thermally characterizing POI 1."
    expect: {tasks: [*t1, *v1, *v2], exclusive: false, order: [[t1, v1], [t1, v2]]}
  - id: h2-096
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "After the visual inspection of POI 1, thermally inspect POI 2."
    expect: {tasks: [*v1, *t2], exclusive: false, order: [[v1, t2]]}
  - id: h2-097
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "First a thermal characterization of both points of interest; when both are done, a visual characterization of both."
    expect: *all_tpf
  - id: h2-098
    category: ordering
    team: examples/teams/cross_modal.yaml
    text: "Thermally and visually characterize both POIs. The visual characterization of a POI may only begin once its thermal characterization is complete."
    expect: *all_tfe

# -- reference -----------------------------------------------------------------------------------
  - id: h2-099
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize both points of interest. Visually characterize them as well."
    expect: *all
  - id: h2-100
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Check POI 1 with the IR camera... and the same for POI 2."
    expect: {tasks: [*t1, *t2], exclusive: false, order: []}
  - id: h2-101
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Go to POI 2 and take a thermal reading there."
    expect: {tasks: [*t2], exclusive: false, order: []}
  - id: h2-102
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize POI 1 and visually characterize it too."
    expect: {tasks: [*t1, *v1], exclusive: false, order: []}
  - id: h2-103
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Visually inspect POI 1. Do the same at POI 2."
    expect: {tasks: [*v1, *v2], exclusive: false, order: []}
  - id: h2-104
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermally and visually characterize POI 1, and repeat that for POI 2."
    expect: *all
  - id: h2-105
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "There are two points of interest. Characterize each of them visually and thermally."
    expect: *all
  - id: h2-106
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize POI 1 and POI 2. Visually characterize the latter as well."
    expect: {tasks: [*t1, *t2, *v2], exclusive: false, order: []}
  - id: h2-107
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Visually characterize POI 2. Thermally characterize it and POI 1 as well."
    expect: {tasks: [*v2, *t2, *t1], exclusive: false, order: []}
  - id: h2-108
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Take a thermal reading at POI 1. Take a visual one there too."
    expect: {tasks: [*t1, *v1], exclusive: false, order: []}
  - id: h2-109
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "POI 1 and POI 2 both need a visual characterization. Thermally characterize the first one too."
    expect: {tasks: [*v1, *v2, *t1], exclusive: false, order: []}
  - id: h2-110
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermally inspect POI 2. Once you've done that, look at it visually."
    expect: {tasks: [*t2, *v2], exclusive: false, order: [[t2, v2]]}
  - id: h2-111
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Visually characterize both points of interest, and thermally characterize both of them."
    expect: *all
  - id: h2-112
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Visually and thermally characterize point of interest 1. Point of interest 2 as well."
    expect: *all
  - id: h2-113
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermally scan POI 1; visually too. Same for POI 2."
    expect: *all
  - id: h2-114
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Here's the job: both POIs need to be looked at thermally. Once they have been, have the RGB robot look at each of them."
    expect: *all_tpf
  - id: h2-115
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize POI 1. The RGB Spot should visually characterize the same POI."
    expect: {tasks: [*t1, *v1], exclusive: false, order: []}
  - id: h2-116
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Visually check POI 2 and thermally check the other one."
    expect: {tasks: [*v2, *t1], exclusive: false, order: []}
  - id: h2-117
    category: reference
    team: examples/teams/cross_modal.yaml
    text: "Both POIs need a visual check. Only one of them, POI 1, needs a thermal check too."
    expect: {tasks: [*v1, *v2, *t1], exclusive: false, order: []}

# -- combined ------------------------------------------------------------------------------------
  - id: h2-118
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Using the IR camera, take thermal readings at both POIs. After each reading, the RGB Spot photographs that same POI. Never two robots at one POI at the same time."
    expect: *all_tfe_x
  - id: h2-119
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Thermal inspection of both POIs first, then a visual inspection of each; only one robot may be at a point of interest at a time."
    expect: *all_tpf_x
  - id: h2-120
    category: combined
    team: examples/teams/cross_modal.yaml
    text: |
      Please do the following, in any order:
      - thermal scan of POI 1
      - visual scan of POI 1
      - thermal scan of POI 2
      One robot per POI at a time.
    expect: {tasks: [*t1, *v1, *t2], exclusive: true, order: []}
  - id: h2-121
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "POI 1: thermal and visual. POI 2: thermal only. Don't put two robots on the same POI at once."
    expect: {tasks: [*t1, *v1, *t2], exclusive: true, order: []}
  - id: h2-122
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "With each camera, characterize both of them - POI 1 and POI 2 - and keep it to one robot per POI at any time."
    expect: *all_x
  - id: h2-123
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "A heat image and a photo of each POI, heat image first; only one robot per POI at a time."
    expect: *all_tfe_x
  - id: h2-124
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Spot-IR: thermal check at both POIs. Spot-RGB: visual check at both POIs, but only after Spot-IR has finished at that POI. The POIs are single-occupancy."
    expect: *all_tfe_x
  - id: h2-125
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "I'd like a thermal and a visual characterization of every point of interest. The visual one at POI 2 should wait until POI 1 is completely done. One robot at a POI at a time."
    expect: {tasks: [*t1, *v1, *t2, *v2], exclusive: true, order: [[t1, v2], [v1, v2]]}
  - id: h2-126
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Thermally characterize both POIs with the infrared camera, but visually characterize only the second, and never let both robots share a POI at the same time."
    expect: {tasks: [*t1, *t2, *v2], exclusive: true, order: []}
  - id: h2-127
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Before any visual inspection, get thermal images of both points of interest; after that, photograph each of them. One robot per point of interest at a time."
    expect: *all_tpf_x
  - id: h2-128
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Hi team! Could you please check out both points of interest with your cameras, IR and RGB, and make sure no POI ever has two robots at the same time? Thanks."
    expect: *all_x
  - id: h2-129
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Characterize POI 2 thermally and visually, and POI 1 thermally only; do POI 2 completely before POI 1."
    expect: {tasks: [*t2, *v2, *t1], exclusive: false, order: [[t2, t1], [v2, t1]]}
  - id: h2-130
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Mission brief. Two points of interest, POI 1 and POI 2. Each needs a visual and a thermal characterization. Spot-IR handles the thermal side, Spot-RGB the visual side. Only one robot may analyze a POI at a time."
    expect: *all_x
  - id: h2-131
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Thermal reading at POI 1, then a visual check there; same at POI 2. A single robot per POI at any time."
    expect: *all_tfe_x
  - id: h2-132
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Visually characterize every POI except POI 1, thermally characterize both, and do not let two robots occupy a POI together."
    expect: {tasks: [*v2, *t1, *t2], exclusive: true, order: []}
  - id: h2-133
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Get visual and thermal data from POI 1 and POI 2. At each POI the thermal data comes first. No sharing of a POI between robots at the same time."
    expect: *all_tfe_x
  - id: h2-134
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Inspect both points of interest: thermally with the IR Spot, visually with the RGB Spot. Only one of the robots at a point of interest at a time."
    expect: *all_x
  - id: h2-135
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Only one robot may analyze a point of interest at a time. With that in mind, visually and thermally characterize both points of interest."
    expect: *all_x
  - id: h2-136
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Both POIs need IR imaging, and POI 1 also needs an RGB photo, which should be taken after its IR image. Keep the POIs to one robot at a time."
    expect: {tasks: [*t1, *t2, *v1], exclusive: true, order: [[t1, v1]]}
  - id: h2-137
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Do thermal checks of both points of interest, one after the other, POI 1 first; visual checks are not needed."
    expect: {tasks: [*t1, *t2], exclusive: false, order: [[t1, t2]]}
  - id: h2-138
    category: combined
    team: examples/teams/cross_modal.yaml
    text: "Take a colour photo and an infrared image at each point of interest; the photo must come after the infrared image, and no two robots may be at the same point of interest at once."
    expect: *all_tfe_x

# -- leapfrog ------------------------------------------------------------------------------------
  - id: h2-139
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog the two Spots 12 m down the lane in 3 m segments, spot_a first."
    expect: *lf12_3a
  - id: h2-140
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 12 metres in 3-metre bounds, alternating robots. Spot B goes first."
    expect: *lf12_3b
  - id: h2-141
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Bounding overwatch down the lane: 3 m bounds, one robot moves while the other covers."
    expect: [*lf12_3a, *lf12_3b]
  - id: h2-142
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Take turns moving forward 3 m at a time until you've both covered 12 m."
    expect: [*lf12_3a, *lf12_3b]
  - id: h2-143
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "spot_a, move up 4 m. Then spot_b, 4 m. Keep alternating like that until you are both at 12 m."
    expect: *lf12_4a
  - id: h2-144
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog to the end of the lane in 6 m jumps, starting with spot_b."
    expect: *lf12_6b
  - id: h2-145
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 9 m in 3 m segments, alternating between the robots; A leads."
    expect: *lf9_3a
  - id: h2-146
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Alternate the robots in 2 m hops for a total advance of 8 m."
    expect: [*lf8_2a, *lf8_2b]
  - id: h2-147
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Please leapfrog 12 m in 2 m segments."
    expect: [*lf12_2a, *lf12_2b]
  - id: h2-148
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "We need both robots 12 m forward. Move them in 3 m segments, never together, strictly alternating, B first."
    expect: *lf12_3b
  - id: h2-149
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Bound forward by 3 m, alternating Spot A and Spot B and starting with Spot A, until the team has advanced 12 m."
    expect: *lf12_3a
  - id: h2-150
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog down the lane, 4 m per bound."
    expect: [*lf12_4a, *lf12_4b]
  - id: h2-151
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance down the lane in 3 m segments; the left-lane Spot moves first, then they alternate."
    expect: *lf12_3a
  - id: h2-152
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Move 10 m forward in 5 m bounds, one robot at a time, taking turns, with spot_b leading."
    expect: *lf10_5b
  - id: h2-153
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Alternating advance: 3 m segments, 12 m total, spot_a starts."
    expect: *lf12_3a
  - id: h2-154
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Cover 12 m of lane. Each robot advances 4 m while the other holds position, and they swap after every segment."
    expect: [*lf12_4a, *lf12_4b]
  - id: h2-155
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "A moves 3 m, then B moves 3 m, then A again, and so on, until both have gone 12 m."
    expect: *lf12_3a
  - id: h2-156
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog 12 meters. Segments of three meters. Spot B first."
    expect: *lf12_3b
  - id: h2-157
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance twelve metres in three-metre legs, alternating."
    expect: [*lf12_3a, *lf12_3b]
  - id: h2-158
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Each robot should make four 3 m bounds, alternating with the other one, starting with spot_a."
    expect: *lf12_3a
  - id: h2-159
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Eight bounds in total, 3 m each, alternating between the Spots; B goes first."
    expect: *lf12_3b
  - id: h2-160
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Move down the lane in 3 m increments. Only one robot moves at a time and they alternate; spot_a goes first."
    expect: *lf12_3a
  - id: h2-161
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Do a leapfrog maneuver over 9 m with 3 m segments."
    expect: [*lf9_3a, *lf9_3b]
  - id: h2-162
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "I want the pair to leapfrog: spot_b steps forward 6 m, then spot_a, then spot_b, then spot_a."
    expect: *lf12_6b
  - id: h2-163
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Advance 8 m, 2 m at a time, alternating; let spot_a lead."
    expect: *lf8_2a
  - id: h2-164
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Alternately advance the two robots in 3 m segments for 12 m, with spot_b moving first and spot_a following."
    expect: *lf12_3b
  - id: h2-165
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Leapfrog the lane in 3 m steps."
    expect: [*lf12_3a, *lf12_3b]
  - id: h2-166
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Robots, take turns: advance 4 m each turn until you are 12 m down the lane. A starts."
    expect: *lf12_4a
  - id: h2-167
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Could you have the two Spots leapfrog forward 12 m? 6 m segments, please."
    expect: [*lf12_6a, *lf12_6b]
  - id: h2-168
    category: leapfrog
    team: examples/teams/leapfrog.yaml
    text: "Moving in alternation, go 6 m in 3 m segments, starting with the right-lane Spot."
    expect: *lf6_3b
