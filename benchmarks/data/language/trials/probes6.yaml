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
# A draw of the trial-phrasing generator (fleet.bench.trial_corpus) with a word list of its own, written by the offline
# parser's third author before reading what the parser reads for them; measured once, then used to develop it.

format: fleet-phrasings/1
items:
- id: x-nominalisation-001
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: Shoot infrared video and a colour picture of both points of interest. Only one robot may analyze a point of interest at a time.
  parts: {target: 'plain:both points of interest', action: 'nominal:capture infrared video/take a colour picture', modalities: TV, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-nominalisation-002
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: Take a visible-light photograph and a thermal snapshot of both points of interest; only one robot at a point of interest at a time.
  parts: {target: 'plain:both points of interest', action: 'nominal:take a thermal snapshot/make a visible-light photograph', modalities: TV, constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-nominalisation-003
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: Make a visible-light photograph of POI 1 and POI 2. Only one robot may analyze a point of interest at a time.
  parts: {target: 'plain:POI 1 and POI 2', action: 'nominal:take a thermal photo/make a visible-light photograph', modalities: V, constraint: paper}
  expect:
    tasks:
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-nominalisation-004
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: POI 1 and POI 2 need an IR sweep and a snapshot. Only one robot may analyze a point of interest at a time.
  parts: {target: 'plain:POI 1 and POI 2', action: 'subject:need', modalities: TV, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-nominalisation-005
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: Do an optical survey and an IR sweep of both points of interest; only one robot at a point of interest at a time.
  parts: {target: 'plain:both points of interest', action: 'nominal:run an IR sweep/conduct an optical survey', modalities: TV, constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-nominalisation-006
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: We need a heat map and a visual sweep of POI 1 and POI 2.
  parts: {target: 'plain:POI 1 and POI 2', action: 'subject:We need', modalities: TV, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: x-nominalisation-007
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: POI 1 and POI 2 need infrared video and an optical survey. Only one robot may analyze a point of interest at a time.
  parts: {target: 'plain:POI 1 and POI 2', action: 'subject:need', modalities: TV, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-nominalisation-008
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: POI 1 and POI 2 need an optical survey. Only one robot may analyze a point of interest at a time.
  parts: {target: 'plain:POI 1 and POI 2', action: 'subject:need', modalities: V, constraint: paper}
  expect:
    tasks:
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-nominalisation-009
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: Acquire thermal and optical imagery of both points of interest; only one robot at a point of interest at a time.
  parts: {target: 'plain:both points of interest', action: 'joint:acquire thermal and optical imagery of', modalities: TV, constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-nominalisation-010
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: I want a heat signature of both points of interest.
  parts: {target: 'plain:both points of interest', action: 'subject:I want', modalities: T, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: []
- id: x-nominalisation-011
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: I need a heat map and visual imagery of both points of interest; only one robot at a point of interest at a time.
  parts: {target: 'plain:both points of interest', action: 'subject:I need', modalities: TV, constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-nominalisation-012
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: Do a visual sweep and take a thermal photo of both points of interest.
  parts: {target: 'plain:both points of interest', action: 'nominal:take a thermal photo/do a visual sweep', modalities: TV, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: x-instrument-001
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: Probe POI 1 and POI 2 with the optical camera and the infrared sensor; only one robot at a point of interest at a time.
  parts: {target: 'plain:POI 1 and POI 2', action: 'instrument:probe:the infrared sensor/the optical camera', modalities: TV, constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-instrument-002
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: Sample POI 1 and POI 2 with the two cameras; only one robot at a point of interest at a time.
  parts: {target: 'plain:POI 1 and POI 2', action: 'instrument:sample:Spot-IR''s camera/Spot-RGB''s camera:the two cameras', modalities: TV, constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-instrument-003
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: View both points of interest with the RGB sensor.
  parts: {target: 'plain:both points of interest', action: 'instrument:view:the IR imager/the RGB sensor', modalities: V, constraint: none}
  expect:
    tasks:
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: x-instrument-004
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: Probe both points of interest with the infrared sensor and the optical camera.
  parts: {target: 'plain:both points of interest', action: 'instrument:probe:the infrared sensor/the optical camera', modalities: TV, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: x-instrument-005
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: Scrutinize POI 1 and POI 2 using both the infrared sensor and the vision model.
  parts: {target: 'plain:POI 1 and POI 2', action: 'instrument:scrutinize:the infrared sensor/the vision model', modalities: TV, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: x-instrument-006
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: View POI 1 and POI 2 with the thermal and the optical cameras. Only one robot may analyze a point of interest at a time.
  parts: {target: 'plain:POI 1 and POI 2', action: 'instrument:view:the infrared sensor/the colour camera:the thermal and the optical cameras', modalities: TV, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-instrument-007
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: Point the visible-light camera and the infrared sensor at both points of interest; only one robot at a point of interest at a time.
  parts: {target: 'plain:both points of interest', action: 'instrument:monitor:the infrared sensor/the visible-light camera', modalities: TV, constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-instrument-008
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: Point the visible-light camera and the infrared sensor at POI 1 and POI 2. Only one robot may analyze a point of interest at a time.
  parts: {target: 'plain:POI 1 and POI 2', action: 'instrument:monitor:the infrared sensor/the visible-light camera', modalities: TV, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-instrument-009
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: Sample both points of interest with the RGB sensor.
  parts: {target: 'plain:both points of interest', action: 'instrument:sample:Spot-IR''s camera/the RGB sensor:both the IR and the colour camera', modalities: V, constraint: none}
  expect:
    tasks:
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: x-instrument-010
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: Probe POI 1 and POI 2 with the thermographic camera and the visible-light camera; only one robot at a point of interest at a time.
  parts: {target: 'plain:POI 1 and POI 2', action: 'instrument:probe:the thermographic camera/the visible-light camera', modalities: TV, constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-instrument-011
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: Probe POI 1 and POI 2 with the optical camera. Only one robot may analyze a point of interest at a time.
  parts: {target: 'plain:POI 1 and POI 2', action: 'instrument:probe:the infrared sensor/the optical camera', modalities: V, constraint: paper}
  expect:
    tasks:
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-instrument-012
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: Use the FLIR and the vision model on POI 1 and POI 2. Only one robot may analyze a point of interest at a time.
  parts: {target: 'plain:POI 1 and POI 2', action: 'instrument:probe:the FLIR/the vision model', modalities: TV, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-quantifier-001
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: Optically and thermally survey each of the POIs. Only one robot may analyze a point of interest at a time.
  parts: {target: 'quantifier:each of the POIs', action: 'adverb:survey:pre', modalities: TV, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-quantifier-002
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: Visually and thermographically examine POI one. Only one robot may analyze a point of interest at a time.
  parts: {target: 'single:POI one', action: 'adverb:examine:pre', modalities: TV, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    exclusive: true
    order: []
- id: x-quantifier-003
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: 'In visible light and thermographically examine POI #1 and POI #2. Only one robot may analyze a point of interest at a time.'
  parts: {target: 'coordination:POI #1 and POI #2', action: 'adverb:examine:pre', modalities: TV, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-quantifier-004
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: In colour and thermographically examine the points of interest.
  parts: {target: 'quantifier:the points of interest', action: 'adverb:examine:pre', modalities: TV, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: x-quantifier-005
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: Optically and thermally examine POI1 and POI2.
  parts: {target: 'coordination:POI1 and POI2', action: 'adverb:examine:pre', modalities: TV, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: x-quantifier-006
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: Thermally and optically examine each and every point of interest. Only one robot may analyze a point of interest at a time.
  parts: {target: 'quantifier:each and every point of interest', action: 'adverb:examine:pre', modalities: TV, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-quantifier-007
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: In infrared survey POI one and POI two. Only one robot may analyze a point of interest at a time.
  parts: {target: 'coordination:POI one and POI two', action: 'adverb:survey:pre', modalities: T, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-quantifier-008
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: In the infrared and optically survey POI1 and POI2. Only one robot may analyze a point of interest at a time.
  parts: {target: 'coordination:POI1 and POI2', action: 'adverb:survey:pre', modalities: TV, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-quantifier-009
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: In the infrared and in colour examine each and every point of interest.
  parts: {target: 'quantifier:each and every point of interest', action: 'adverb:examine:pre', modalities: TV, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: x-quantifier-010
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: In the infrared and in colour examine the 1st POI; only one robot at a point of interest at a time.
  parts: {target: 'single:the 1st POI', action: 'adverb:examine:pre', modalities: TV, constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    exclusive: true
    order: []
- id: x-quantifier-011
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: In infrared and visually survey all of the POIs.
  parts: {target: 'quantifier:all of the POIs', action: 'adverb:survey:pre', modalities: TV, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: x-quantifier-012
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: Optically and in infrared survey POI1 and POI2.
  parts: {target: 'coordination:POI1 and POI2', action: 'adverb:survey:pre', modalities: TV, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: x-constraint-001
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: In the infrared examine both points of interest, never two robots at a POI at once.
  parts: {target: 'plain:both points of interest', action: 'adverb:examine:pre', modalities: T, constraint: 'inline:never two robots at a POI at once'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-constraint-002
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: 'In infrared and in colour examine both points of interest. Safety: the robots must avoid being at the same POI at once.'
  parts: {target: 'plain:both points of interest', action: 'adverb:examine:pre', modalities: TV, constraint: 'sentence:Safety: the robots must avoid being at the same POI at once.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-constraint-003
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: Optically and in the infrared survey POI 1 and POI 2, with at most one robot at each POI.
  parts: {target: 'plain:POI 1 and POI 2', action: 'adverb:survey:pre', modalities: TV, constraint: 'inline:with at most one robot at each POI'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-constraint-004
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: Never put more than one robot at a POI. In the infrared survey POI 1 and POI 2.
  parts: {target: 'plain:POI 1 and POI 2', action: 'adverb:survey:pre', modalities: T, constraint: 'sentence:Never put more than one robot at a POI.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-constraint-005
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: The robots are free to share a point of interest. In the infrared examine both points of interest.
  parts: {target: 'plain:both points of interest', action: 'adverb:examine:pre', modalities: T, constraint: 'permissive:The robots are free to share a point of interest.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: []
- id: x-constraint-006
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: Thermally and optically examine both points of interest. At most one robot per POI at any time.
  parts: {target: 'plain:both points of interest', action: 'adverb:examine:pre', modalities: TV, constraint: 'sentence:At most one robot per POI at any time.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-constraint-007
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: Thermally and in colour examine POI 1 and POI 2. Keep the POIs single-occupancy.
  parts: {target: 'plain:POI 1 and POI 2', action: 'adverb:examine:pre', modalities: TV, constraint: 'sentence:Keep the POIs single-occupancy.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-constraint-008
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: In visible light and in infrared survey both points of interest. It doesn't matter if both robots are at the same POI.
  parts: {target: 'plain:both points of interest', action: 'adverb:survey:pre', modalities: TV, constraint: 'permissive:It doesn''t matter if both robots are at the same POI.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: x-constraint-009
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: In colour and thermally examine POI 1 and POI 2. A POI may host a single robot at once.
  parts: {target: 'plain:POI 1 and POI 2', action: 'adverb:examine:pre', modalities: TV, constraint: 'sentence:A POI may host a single robot at once.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-constraint-010
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: 'In infrared and in visible light examine both points of interest. Rule: keep the POIs single-occupancy.'
  parts: {target: 'plain:both points of interest', action: 'adverb:examine:pre', modalities: TV, constraint: 'sentence:Rule: keep the POIs single-occupancy.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-constraint-011
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: In the infrared and optically survey POI 1 and POI 2.
  parts: {target: 'plain:POI 1 and POI 2', action: 'adverb:survey:pre', modalities: TV, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: x-constraint-012
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: In the infrared and in visible light survey both points of interest, never two robots at a POI at once.
  parts: {target: 'plain:both points of interest', action: 'adverb:survey:pre', modalities: TV, constraint: 'inline:never two robots at a POI at once'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-ordering-001
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: Only one robot may analyze a point of interest at a time. Thermographically survey each and every point of interest, and only after that in colour survey it.
  parts: {target: 'quantifier:each and every point of interest', action: 'adverb:survey:pre', modalities: TV, ordering: 'poi:only after that:TV', constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order:
    - [T1, V1]
    - [T2, V2]
- id: x-ordering-002
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: Survey POI-1 optically before surveying it in the infrared; only one robot at a point of interest at a time.
  parts: {target: 'single:POI-1', action: 'adverb:survey:post', modalities: TV, ordering: 'poi:before -ing:VT', constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    exclusive: true
    order:
    - [V1, T1]
- id: x-ordering-003
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: In visible light and in infrared examine both points of interest. The visual work may only begin once all thermal work is done.
  parts: {target: 'plain:both points of interest', action: 'adverb:examine:pre', modalities: TV, ordering: 'all:The visual work may only begin once all thermal work is done.', constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order:
    - [T1, V1]
    - [T1, V2]
    - [T2, V1]
    - [T2, V2]
- id: x-ordering-004
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: At POI one, first survey in colour, then survey in infrared.
  parts: {target: 'single:POI one', action: 'adverb:survey:pre', modalities: TV, ordering: 'poi:at x first then:VT', constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    exclusive: false
    order:
    - [V1, T1]
- id: x-ordering-005
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: Examine POI-1 in the infrared before you examine it visually; only one robot at a point of interest at a time.
  parts: {target: 'single:POI-1', action: 'adverb:examine:post', modalities: TV, ordering: 'poi:before you:TV', constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    exclusive: true
    order:
    - [T1, V1]
- id: x-ordering-006
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: Survey POI one thermally after surveying it optically; only one robot at a point of interest at a time.
  parts: {target: 'single:POI one', action: 'adverb:survey:post', modalities: TV, ordering: 'poi:after -ing:VT', constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    exclusive: true
    order:
    - [V1, T1]
- id: x-ordering-007
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: Survey the second point of interest optically after surveying it thermographically; only one robot at a point of interest at a time.
  parts: {target: 'single:the second point of interest', action: 'adverb:survey:post', modalities: TV, ordering: 'poi:after -ing:TV', constraint: readme-inline}
  expect:
    tasks:
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order:
    - [T2, V2]
- id: x-ordering-008
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: Thermographically examine the 1st POI before you visually examine it.
  parts: {target: 'single:the 1st POI', action: 'adverb:examine:pre', modalities: TV, ordering: 'poi:before you:TV', constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    exclusive: false
    order:
    - [T1, V1]
- id: x-ordering-009
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: Examine the 1st POI optically after examining it in the infrared; only one robot at a point of interest at a time.
  parts: {target: 'single:the 1st POI', action: 'adverb:examine:post', modalities: TV, ordering: 'poi:after -ing:TV', constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    exclusive: true
    order:
    - [T1, V1]
- id: x-ordering-010
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: Examine POI-1 thermally before you examine it in visible light. Only one robot may analyze a point of interest at a time.
  parts: {target: 'single:POI-1', action: 'adverb:examine:post', modalities: TV, ordering: 'poi:before you:TV', constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    exclusive: true
    order:
    - [T1, V1]
- id: x-ordering-011
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: Survey POI 1 and POI 2 optically and thermally. Only one robot may analyze a point of interest at a time. Finish every thermal task before starting any visual task.
  parts: {target: 'plain:POI 1 and POI 2', action: 'adverb:survey:post', modalities: TV, ordering: 'all:Finish every thermal task before starting any visual task.', constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order:
    - [T1, V1]
    - [T1, V2]
    - [T2, V1]
    - [T2, V2]
- id: x-ordering-012
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: Only one robot may analyze a point of interest at a time. Examine POI one in visible light before examining it in the infrared.
  parts: {target: 'single:POI one', action: 'adverb:examine:post', modalities: TV, ordering: 'poi:before -ing:VT', constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    exclusive: true
    order:
    - [V1, T1]
- id: x-reference-001
  category: reference
  team: examples/teams/cross_modal.yaml
  text: In the infrared monitor POI1 and POI2, and in colour monitor them as well. Only one robot may analyze a point of interest at a time.
  parts: {target: 'coordination:POI1 and POI2', action: 'adverb:monitor:pre', modalities: TV, reference: and ... as well, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-reference-002
  category: reference
  team: examples/teams/cross_modal.yaml
  text: 'All of the POIs need checking: in the infrared and optically investigate them. Only one robot may analyze a point of interest at a time.'
  parts: {target: 'quantifier:all of the POIs', action: 'adverb:investigate:pre', modalities: TV, reference: colon then them, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-reference-003
  category: reference
  team: examples/teams/cross_modal.yaml
  text: Conduct a visual appraisal of POI 1 & POI 2, and get a heat signature of them as well.
  parts: {target: 'coordination:POI 1 & POI 2', action: 'nominal:get a heat signature/conduct a visual appraisal', modalities: TV, reference: and ... as well, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: x-reference-004
  category: reference
  team: examples/teams/cross_modal.yaml
  text: In infrared investigate point of interest two, and in colour investigate it as well.
  parts: {target: 'single:point of interest two', action: 'adverb:investigate:pre', modalities: TV, reference: and ... as well, constraint: none}
  expect:
    tasks:
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: x-reference-005
  category: reference
  team: examples/teams/cross_modal.yaml
  text: 'The points of interest are POI #1 and POI #2. Obtain a thermogram and take a colour picture of both of them.'
  parts: {target: 'coordination:POI #1 and POI #2', action: 'nominal:obtain a thermogram/take a colour picture', modalities: TV, reference: intro then both of them, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: x-reference-006
  category: reference
  team: examples/teams/cross_modal.yaml
  text: 'POI1 and POI2 need attention: get a thermal photo and an RGB snapshot of them. Only one robot may analyze a point of interest at a time.'
  parts: {target: 'coordination:POI1 and POI2', action: 'nominal:get a thermal photo/get an RGB snapshot', modalities: TV, reference: colon then them, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-reference-007
  category: reference
  team: examples/teams/cross_modal.yaml
  text: All of the POIs need a thermal appraisal. They also need photos; only one robot at a point of interest at a time.
  parts: {target: 'quantifier:all of the POIs', action: 'nominal:shoot infrared video/capture photos', modalities: TV, reference: they also need, constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-reference-008
  category: reference
  team: examples/teams/cross_modal.yaml
  text: POI 1 together with POI 2 need a thermal snapshot. They also need photos.
  parts: {target: 'coordination:POI 1 together with POI 2', action: 'nominal:conduct a thermal appraisal/conduct a visual appraisal', modalities: TV, reference: they also need, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: x-reference-009
  category: reference
  team: examples/teams/cross_modal.yaml
  text: Shoot infrared video of POI1 and POI2. Do a visual appraisal of them too. Only one robot may analyze a point of interest at a time.
  parts: {target: 'coordination:POI1 and POI2', action: 'nominal:shoot infrared video/do a visual appraisal', modalities: TV, reference: sentence ... too, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-reference-010
  category: reference
  team: examples/teams/cross_modal.yaml
  text: Take temperature measurements at points of interest one and two. Do a visual sweep of the same points of interest as well; only one robot at a point of interest at a time.
  parts: {target: 'coordination:points of interest one and two', action: 'nominal:take temperature measurements/do a visual sweep', modalities: TV, reference: 'definite:the same points of interest', constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-reference-011
  category: reference
  team: examples/teams/cross_modal.yaml
  text: The points of interest need a heat map. They also need an RGB snapshot. Only one robot may analyze a point of interest at a time.
  parts: {target: 'quantifier:the points of interest', action: 'nominal:obtain a thermogram/shoot colour video', modalities: TV, reference: they also need, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-reference-012
  category: reference
  team: examples/teams/cross_modal.yaml
  text: Do a thermographic survey of POI one and POI two. Do the same visually. Only one robot may analyze a point of interest at a time.
  parts: {target: 'coordination:POI one and POI two', action: 'nominal:do a thermographic survey/capture photos', modalities: TV, reference: do the same, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-leapfrog-001
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Bounding overwatch, 12 meters in 2 metre increments.
  parts: {form: whole, distance: 12 meters, segment: in 2 metre increments, first: unsaid}
  expect:
  - tasks:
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
    exclusive: false
    order:
    - [a1, b1]
    - [b1, a2]
    - [a2, b2]
    - [b2, a3]
    - [a3, b3]
    - [b3, a4]
    - [a4, b4]
    - [b4, a5]
    - [a5, b5]
    - [b5, a6]
    - [a6, b6]
  - tasks:
    - {key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}
    - {key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
    - {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    - {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    - {key: b4, requires: [navigate], robots: [spot_b], at: [8, -1.5]}
    - {key: a4, requires: [navigate], robots: [spot_a], at: [8, 1.5]}
    - {key: b5, requires: [navigate], robots: [spot_b], at: [10, -1.5]}
    - {key: a5, requires: [navigate], robots: [spot_a], at: [10, 1.5]}
    - {key: b6, requires: [navigate], robots: [spot_b], at: [12, -1.5]}
    - {key: a6, requires: [navigate], robots: [spot_a], at: [12, 1.5]}
    exclusive: false
    order:
    - [b1, a1]
    - [a1, b2]
    - [b2, a2]
    - [a2, b3]
    - [b3, a3]
    - [a3, b4]
    - [b4, a4]
    - [a4, b5]
    - [b5, a5]
    - [a5, b6]
    - [b6, a6]
- id: x-leapfrog-002
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Travel forward 12 meters in 6-m stages, swapping roles after every leg. Let spot_a go first.
  parts: {form: 'verb:Travel forward|alt:swapping roles after every leg', distance: 12 meters, segment: in 6-m stages, first: spot_a}
  expect:
    tasks:
    - {key: a1, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    - {key: b1, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [12, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [12, -1.5]}
    exclusive: false
    order:
    - [a1, b1]
    - [b1, a2]
    - [a2, b2]
- id: x-leapfrog-003
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Get both Spots to leapfrog to the lane's end in 6 metre increments.
  parts: {form: whole, distance: to the lane's end, segment: in 6 metre increments, first: unsaid}
  expect:
  - tasks:
    - {key: a1, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    - {key: b1, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [12, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [12, -1.5]}
    exclusive: false
    order:
    - [a1, b1]
    - [b1, a2]
    - [a2, b2]
  - tasks:
    - {key: b1, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    - {key: a1, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [12, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [12, 1.5]}
    exclusive: false
    order:
    - [b1, a1]
    - [a1, b2]
    - [b2, a2]
- id: x-leapfrog-004
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Proceed forward six m in hops of 3 m, swapping roles after every leg. robot A starts.
  parts: {form: 'verb:Proceed forward|alt:swapping roles after every leg', distance: six m, segment: in hops of 3 m, first: spot_a}
  expect:
    tasks:
    - {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}
    - {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    exclusive: false
    order:
    - [a1, b1]
    - [b1, a2]
    - [a2, b2]
- id: x-leapfrog-005
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Leapfrog a dozen metres in 6 metre increments.
  parts: {form: whole, distance: a dozen metres, segment: in 6 metre increments, first: unsaid}
  expect:
  - tasks:
    - {key: a1, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    - {key: b1, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [12, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [12, -1.5]}
    exclusive: false
    order:
    - [a1, b1]
    - [b1, a2]
    - [a2, b2]
  - tasks:
    - {key: b1, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    - {key: a1, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [12, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [12, 1.5]}
    exclusive: false
    order:
    - [b1, a1]
    - [a1, b2]
    - [b2, a2]
- id: x-leapfrog-006
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Bounding overwatch, 12m, 6 m per move. spot_a starts.
  parts: {form: whole, distance: 12m, segment: ', 6 m per move,', first: spot_a}
  expect:
    tasks:
    - {key: a1, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    - {key: b1, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [12, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [12, -1.5]}
    exclusive: false
    order:
    - [a1, b1]
    - [b1, a2]
    - [a2, b2]
- id: x-leapfrog-007
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Work your way forward the whole lane with 4 m bounds, one holding while the other advances.
  parts: {form: 'verb:Work your way forward|alt:one holding while the other advances', distance: the whole lane, segment: ', with 4 m bounds,', first: unsaid}
  expect:
  - tasks:
    - {key: a1, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
    - {key: b1, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [8, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [8, -1.5]}
    - {key: a3, requires: [navigate], robots: [spot_a], at: [12, 1.5]}
    - {key: b3, requires: [navigate], robots: [spot_b], at: [12, -1.5]}
    exclusive: false
    order:
    - [a1, b1]
    - [b1, a2]
    - [a2, b2]
    - [b2, a3]
    - [a3, b3]
  - tasks:
    - {key: b1, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
    - {key: a1, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [8, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [8, 1.5]}
    - {key: b3, requires: [navigate], robots: [spot_b], at: [12, -1.5]}
    - {key: a3, requires: [navigate], robots: [spot_a], at: [12, 1.5]}
    exclusive: false
    order:
    - [b1, a1]
    - [a1, b2]
    - [b2, a2]
    - [a2, b3]
    - [b3, a3]
- id: x-leapfrog-008
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Leapfrog the pair a dozen metres in three metre bounds.
  parts: {form: whole, distance: a dozen metres, segment: in three metre bounds, first: unsaid}
  expect:
  - tasks:
    - {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}
    - {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    - {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}
    - {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}
    - {key: a4, requires: [navigate], robots: [spot_a], at: [12, 1.5]}
    - {key: b4, requires: [navigate], robots: [spot_b], at: [12, -1.5]}
    exclusive: false
    order:
    - [a1, b1]
    - [b1, a2]
    - [a2, b2]
    - [b2, a3]
    - [a3, b3]
    - [b3, a4]
    - [a4, b4]
  - tasks:
    - {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}
    - {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    - {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}
    - {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}
    - {key: b4, requires: [navigate], robots: [spot_b], at: [12, -1.5]}
    - {key: a4, requires: [navigate], robots: [spot_a], at: [12, 1.5]}
    exclusive: false
    order:
    - [b1, a1]
    - [a1, b2]
    - [b2, a2]
    - [a2, b3]
    - [b3, a3]
    - [a3, b4]
    - [b4, a4]
- id: x-leapfrog-009
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Proceed forward 6 metres, 2 metres per leg, one holding while the other advances. The first leg is Spot B's.
  parts: {form: 'verb:Proceed forward|alt:one holding while the other advances', distance: 6 metres, segment: ', 2 metres per leg,', first: spot_b}
  expect:
    tasks:
    - {key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}
    - {key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
    - {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    - {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    exclusive: false
    order:
    - [b1, a1]
    - [a1, b2]
    - [b2, a2]
    - [a2, b3]
    - [b3, a3]
- id: x-leapfrog-010
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Edge ahead 6 metres, 3 m per move, swapping roles after every leg.
  parts: {form: 'verb:Edge ahead|alt:swapping roles after every leg', distance: 6 metres, segment: ', 3 m per move,', first: unsaid}
  expect:
  - tasks:
    - {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}
    - {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    exclusive: false
    order:
    - [a1, b1]
    - [b1, a2]
    - [a2, b2]
  - tasks:
    - {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}
    - {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    exclusive: false
    order:
    - [b1, a1]
    - [a1, b2]
    - [b2, a2]
- id: x-leapfrog-011
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Work your way forward six m in hops of 3 m, one holding while the other advances.
  parts: {form: 'verb:Work your way forward|alt:one holding while the other advances', distance: six m, segment: in hops of 3 m, first: unsaid}
  expect:
  - tasks:
    - {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}
    - {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    exclusive: false
    order:
    - [a1, b1]
    - [b1, a2]
    - [a2, b2]
  - tasks:
    - {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}
    - {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    exclusive: false
    order:
    - [b1, a1]
    - [a1, b2]
    - [b2, a2]
- id: x-leapfrog-012
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Proceed forward six m with 2 m bounds, in alternation. spot_a starts.
  parts: {form: 'verb:Proceed forward|alt:in alternation', distance: six m, segment: ', with 2 m bounds,', first: spot_a}
  expect:
    tasks:
    - {key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}
    - {key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}
    - {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    - {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    exclusive: false
    order:
    - [a1, b1]
    - [b1, a2]
    - [a2, b2]
    - [b2, a3]
    - [a3, b3]
- id: x-combined-001
  category: combined
  team: examples/teams/cross_modal.yaml
  text: 'Visually screen POI-1, and in infrared screen it after the visual screening. Constraint: a POI may host a single robot at once.'
  parts: {target: 'single:POI-1', action: 'adverb:screen:pre', modalities: TV, ordering: 'poi:after the noun:VT', constraint: 'sentence:Constraint: a POI may host a single robot at once.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    exclusive: true
    order:
    - [V1, T1]
- id: x-combined-002
  category: combined
  team: examples/teams/cross_modal.yaml
  text: Sharing a POI is allowed. Monitor each and every point of interest with the RGB sensor, and only after that monitor it with the thermographic camera.
  parts: {target: 'quantifier:each and every point of interest', action: 'instrument:monitor:the thermographic camera/the RGB sensor', modalities: TV, ordering: 'poi:only after that:VT', constraint: 'permissive:Sharing a POI is allowed.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order:
    - [V1, T1]
    - [V2, T2]
- id: x-combined-003
  category: combined
  team: examples/teams/cross_modal.yaml
  text: 'Log temperature measurements and take photos of point of interest two. Rule: the POIs are too small for two robots at once.'
  parts: {target: 'single:point of interest two', action: 'nominal:log temperature measurements/take photos', modalities: TV, constraint: 'sentence:Rule: the POIs are too small for two robots at once.'}
  expect:
    tasks:
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-combined-004
  category: combined
  team: examples/teams/cross_modal.yaml
  text: 'Capture thermographic and visual records of POI #1 and POI #2. Safety: a POI may host a single robot at once.'
  parts: {target: 'coordination:POI #1 and POI #2', action: 'joint:capture thermographic and visual records of', modalities: TV, constraint: 'sentence:Safety: a POI may host a single robot at once.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-combined-005
  category: combined
  team: examples/teams/cross_modal.yaml
  text: Probe points of interest one and two with the infrared sensor. There must never be two robots at one POI.
  parts: {target: 'coordination:points of interest one and two', action: 'instrument:probe:the infrared sensor/Spot-RGB''s camera', modalities: T, constraint: 'sentence:There must never be two robots at one POI.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-combined-006
  category: combined
  team: examples/teams/cross_modal.yaml
  text: 'Shoot a colour picture of POI 2 plus POI 1. Rule: only one of the robots can work at a given point of interest at a time.'
  parts: {target: 'coordination:POI 2 plus POI 1', action: 'nominal:do a thermal appraisal/shoot a colour picture', modalities: V, constraint: 'sentence:Rule: only one of the robots can work at a given point of interest at a time.'}
  expect:
    tasks:
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-combined-007
  category: combined
  team: examples/teams/cross_modal.yaml
  text: Conduct a visual appraisal of the 1st POI, and only after that acquire a thermogram of it. Both robots may occupy a POI together.
  parts: {target: 'single:the 1st POI', action: 'nominal:acquire a thermogram/conduct a visual appraisal', modalities: TV, ordering: 'poi:only after that:VT', constraint: 'permissive:Both robots may occupy a POI together.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    exclusive: false
    order:
    - [V1, T1]
- id: x-combined-008
  category: combined
  team: examples/teams/cross_modal.yaml
  text: At point of interest two, first view with the heat sensor, then view with Spot-RGB's camera. No more than one robot is allowed at a point of interest simultaneously.
  parts: {target: 'single:point of interest two', action: 'instrument:view:the heat sensor/Spot-RGB''s camera', modalities: TV, ordering: 'poi:at x first then:TV', constraint: 'sentence:No more than one robot is allowed at a point of interest simultaneously.'}
  expect:
    tasks:
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order:
    - [T2, V2]
- id: x-combined-009
  category: combined
  team: examples/teams/cross_modal.yaml
  text: 'Constraint: each point of interest holds at most one robot at any moment. In infrared profile POI one before you optically profile it.'
  parts: {target: 'single:POI one', action: 'adverb:profile:pre', modalities: TV, ordering: 'poi:before you:TV', constraint: 'sentence:Constraint: each point of interest holds at most one robot at any moment.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    exclusive: true
    order:
    - [T1, V1]
- id: x-combined-010
  category: combined
  team: examples/teams/cross_modal.yaml
  text: 'In infrared and optically sample both of the points of interest. Safety: there must never be two robots at one POI.'
  parts: {target: 'quantifier:both of the points of interest', action: 'adverb:sample:pre', modalities: TV, constraint: 'sentence:Safety: there must never be two robots at one POI.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: x-combined-011
  category: combined
  team: examples/teams/cross_modal.yaml
  text: The robots are free to share a point of interest. Monitor only POI one with the FLIR and the optical camera.
  parts: {target: 'only:only POI one', action: 'instrument:monitor:the FLIR/the optical camera', modalities: TV, constraint: 'permissive:The robots are free to share a point of interest.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    exclusive: false
    order: []
- id: x-combined-012
  category: combined
  team: examples/teams/cross_modal.yaml
  text: Monitor the points of interest using both the FLIR and the optical camera, never two robots at a POI at once. The thermal work may only begin once all visual work is done.
  parts: {target: 'quantifier:the points of interest', action: 'instrument:monitor:the FLIR/the optical camera', modalities: TV, ordering: 'all:The thermal work may only begin once all visual work is done.', constraint: 'inline:never two robots at a POI at once'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order:
    - [V1, T1]
    - [V1, T2]
    - [V2, T1]
    - [V2, T2]
