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
# A second draw of the trial-phrasing generator (fleet.bench.trial_corpus) with a word list of its own (not
# probes6's), written by the offline parser's third author after probes8 read 100%; measured once, then used to develop it.

format: fleet-phrasings/1
items:
- id: y-nominalisation-001
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: Take a colour photograph and a thermal photograph of POI 1 and POI 2; only one robot at a point of interest at a time.
  parts: {target: 'plain:POI 1 and POI 2', action: 'nominal:take a thermal photograph/take a colour photograph', modalities: TV, constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-nominalisation-002
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: Run a thermographic scan and produce a visual map of both POIs; only one robot at a point of interest at a time.
  parts: {target: 'plain:both POIs', action: 'nominal:run a thermographic scan/produce a visual map', modalities: TV, constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-nominalisation-003
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: Perform an infrared and an optical inspection of both POIs.
  parts: {target: 'plain:both POIs', action: 'joint:perform an infrared and an optical inspection of', modalities: TV, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: y-nominalisation-004
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: Collect visual observations and do an infrared inspection of both POIs. Only one robot may analyze a point of interest at a time.
  parts: {target: 'plain:both POIs', action: 'nominal:do an infrared inspection/collect visual observations', modalities: TV, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-nominalisation-005
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: Please get a thermal photograph and visual observations from both POIs. Only one robot may analyze a point of interest at a time.
  parts: {target: 'plain:both POIs', action: 'subject:Please get', modalities: TV, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-nominalisation-006
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: Run an RGB scan and take IR pictures of both POIs. Only one robot may analyze a point of interest at a time.
  parts: {target: 'plain:both POIs', action: 'nominal:take IR pictures/run an RGB scan', modalities: TV, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-nominalisation-007
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: Carry out a visual analysis and collect temperature readings at both POIs; only one robot at a point of interest at a time.
  parts: {target: 'plain:both POIs', action: 'nominal:collect temperature readings/carry out a visual analysis', modalities: TV, constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-nominalisation-008
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: Do a thermographic scan of both POIs.
  parts: {target: 'plain:both POIs', action: 'nominal:do a thermographic scan/take a colour photograph', modalities: T, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    exclusive: false
    order: []
- id: y-nominalisation-009
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: Do an RGB scan and get a thermal photograph of POI 1 and POI 2; only one robot at a point of interest at a time.
  parts: {target: 'plain:POI 1 and POI 2', action: 'nominal:get a thermal photograph/do an RGB scan', modalities: TV, constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-nominalisation-010
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: Get a thermal photograph of both POIs; only one robot at a point of interest at a time.
  parts: {target: 'plain:both POIs', action: 'nominal:get a thermal photograph/collect visual observations', modalities: T, constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-nominalisation-011
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: Both POIs need a thermal analysis and visual observations; only one robot at a point of interest at a time.
  parts: {target: 'plain:both POIs', action: 'subject:need', modalities: TV, constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-nominalisation-012
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: Both POIs need a thermal photograph and a colour photograph. Only one robot may analyze a point of interest at a time.
  parts: {target: 'plain:both POIs', action: 'subject:need', modalities: TV, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-instrument-001
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: Examine both POIs with each of the cameras; only one robot at a point of interest at a time.
  parts: {target: 'plain:both POIs', action: 'instrument:examine:the thermal scanner/the visible camera:each of the cameras', modalities: TV, constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-instrument-002
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: Capture both POIs with the colour camera and the heat-sensing camera.
  parts: {target: 'plain:both POIs', action: 'instrument:capture:the heat-sensing camera/the colour camera', modalities: TV, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: y-instrument-003
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: Point the radiometric camera and the RGB cam at POI 1 and POI 2; only one robot at a point of interest at a time.
  parts: {target: 'plain:POI 1 and POI 2', action: 'instrument:capture:the radiometric camera/the RGB cam', modalities: TV, constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-instrument-004
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: Examine both POIs with every camera.
  parts: {target: 'plain:both POIs', action: 'instrument:examine:the thermal scanner/the daylight camera:every camera', modalities: TV, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: y-instrument-005
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: Use the optical sensor and the infrared camera on POI 1 and POI 2. Only one robot may analyze a point of interest at a time.
  parts: {target: 'plain:POI 1 and POI 2', action: 'instrument:study:the infrared camera/the optical sensor', modalities: TV, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-instrument-006
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: Use the heat-sensing camera and the optical sensor on both POIs; only one robot at a point of interest at a time.
  parts: {target: 'plain:both POIs', action: 'instrument:study:the heat-sensing camera/the optical sensor', modalities: TV, constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-instrument-007
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: Point the radiometric camera and the daylight camera at both POIs. Only one robot may analyze a point of interest at a time.
  parts: {target: 'plain:both POIs', action: 'instrument:capture:the radiometric camera/the daylight camera', modalities: TV, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-instrument-008
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: Map both POIs with every camera.
  parts: {target: 'plain:both POIs', action: 'instrument:map:the thermal imaging camera/the VLM camera:every camera', modalities: TV, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: y-instrument-009
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: Study POI 1 and POI 2 with the daylight camera.
  parts: {target: 'plain:POI 1 and POI 2', action: 'instrument:study:the thermal scanner/the daylight camera', modalities: V, constraint: none}
  expect:
    tasks:
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: y-instrument-010
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: Document both POIs with both robots' cameras. Only one robot may analyze a point of interest at a time.
  parts: {target: 'plain:both POIs', action: 'instrument:document:the thermal imaging camera/the optical sensor:both robots'' cameras', modalities: TV, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-instrument-011
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: Examine both POIs using both the infrared camera and the colour camera. Only one robot may analyze a point of interest at a time.
  parts: {target: 'plain:both POIs', action: 'instrument:examine:the infrared camera/the colour camera', modalities: TV, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-instrument-012
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: Use the IR cam and the visible camera on both POIs.
  parts: {target: 'plain:both POIs', action: 'instrument:examine:the IR cam/the visible camera', modalities: TV, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: y-quantifier-001
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: With infrared check just POI one.
  parts: {target: 'only:just POI one', action: 'adverb:check:pre', modalities: T, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    exclusive: false
    order: []
- id: y-quantifier-002
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: Photographically and by heat signature check each of the points of interest; only one robot at a point of interest at a time.
  parts: {target: 'quantifier:each of the points of interest', action: 'adverb:check:pre', modalities: TV, constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-quantifier-003
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: With infrared inspect POI 1, and POI 2. Only one robot may analyze a point of interest at a time.
  parts: {target: 'coordination:POI 1, and POI 2', action: 'adverb:inspect:pre', modalities: T, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-quantifier-004
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: By heat signature and photographically check both of the POIs.
  parts: {target: 'quantifier:both of the POIs', action: 'adverb:check:pre', modalities: TV, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: y-quantifier-005
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: With infrared inspect POI 2 by itself. Only one robot may analyze a point of interest at a time.
  parts: {target: 'only:POI 2 by itself', action: 'adverb:inspect:pre', modalities: T, constraint: paper}
  expect:
    tasks:
    - {key: T2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-quantifier-006
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: Thermally and by sight inspect each of the points of interest.
  parts: {target: 'quantifier:each of the points of interest', action: 'adverb:inspect:pre', modalities: TV, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: y-quantifier-007
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: By sight and with infrared inspect every single POI; only one robot at a point of interest at a time.
  parts: {target: 'quantifier:every single POI', action: 'adverb:inspect:pre', modalities: TV, constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-quantifier-008
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: With infrared and visually inspect both POIs; only one robot at a point of interest at a time.
  parts: {target: 'quantifier:both POIs', action: 'adverb:inspect:pre', modalities: TV, constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-quantifier-009
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: Using thermal imaging and with colour imaging check the two points.
  parts: {target: 'quantifier:the two points', action: 'adverb:check:pre', modalities: TV, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: y-quantifier-010
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: With colour imaging and using thermal imaging inspect the 2nd point of interest.
  parts: {target: 'single:the 2nd point of interest', action: 'adverb:inspect:pre', modalities: TV, constraint: none}
  expect:
    tasks:
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: y-quantifier-011
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: Photographically and with infrared inspect just POI one. Only one robot may analyze a point of interest at a time.
  parts: {target: 'only:just POI one', action: 'adverb:inspect:pre', modalities: TV, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    exclusive: true
    order: []
- id: y-quantifier-012
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: 'Photographically and by heat signature inspect POI #1 only. Only one robot may analyze a point of interest at a time.'
  parts: {target: 'only:POI #1 only', action: 'adverb:inspect:pre', modalities: TV, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    exclusive: true
    order: []
- id: y-constraint-001
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: 'Note: only one robot is permitted at a POI at any one time. With infrared and by sight check both POIs.'
  parts: {target: 'plain:both POIs', action: 'adverb:check:pre', modalities: TV, constraint: 'sentence:Note: only one robot is permitted at a POI at any one time.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-constraint-002
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: With infrared and with colour imaging inspect both POIs.
  parts: {target: 'plain:both POIs', action: 'adverb:inspect:pre', modalities: TV, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: y-constraint-003
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: By sight check both POIs.
  parts: {target: 'plain:both POIs', action: 'adverb:check:pre', modalities: V, constraint: none}
  expect:
    tasks:
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: y-constraint-004
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: Visually and using thermal imaging check POI 1 and POI 2, with a limit of one robot per point of interest.
  parts: {target: 'plain:POI 1 and POI 2', action: 'adverb:check:pre', modalities: TV, constraint: 'inline:with a limit of one robot per point of interest'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-constraint-005
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: 'With colour imaging and by heat signature check POI 1 and POI 2. Rules: no POI may have two robots at once.'
  parts: {target: 'plain:POI 1 and POI 2', action: 'adverb:check:pre', modalities: TV, constraint: 'sentence:Rules: no POI may have two robots at once.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-constraint-006
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: 'Rules: each POI should have at most one robot at a time. By heat signature and with colour imaging check POI 1 and POI 2.'
  parts: {target: 'plain:POI 1 and POI 2', action: 'adverb:check:pre', modalities: TV, constraint: 'sentence:Rules: each POI should have at most one robot at a time.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-constraint-007
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: 'By heat signature inspect both POIs. Important: no POI may have two robots at once.'
  parts: {target: 'plain:both POIs', action: 'adverb:inspect:pre', modalities: T, constraint: 'sentence:Important: no POI may have two robots at once.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-constraint-008
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: Photographically and using thermal imaging check both POIs. Limit each POI to one robot at a time.
  parts: {target: 'plain:both POIs', action: 'adverb:check:pre', modalities: TV, constraint: 'sentence:Limit each POI to one robot at a time.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-constraint-009
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: Visually inspect both POIs, and the robots must not share a POI.
  parts: {target: 'plain:both POIs', action: 'adverb:inspect:pre', modalities: V, constraint: 'inline:and the robots must not share a POI'}
  expect:
    tasks:
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-constraint-010
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: By heat signature inspect POI 1 and POI 2, and the robots must not share a POI.
  parts: {target: 'plain:POI 1 and POI 2', action: 'adverb:inspect:pre', modalities: T, constraint: 'inline:and the robots must not share a POI'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-constraint-011
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: Photographically and with infrared inspect both POIs. There is room for just one robot at each POI.
  parts: {target: 'plain:both POIs', action: 'adverb:inspect:pre', modalities: TV, constraint: 'sentence:There is room for just one robot at each POI.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-constraint-012
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: By heat signature and visually inspect POI 1 and POI 2, but never two robots at one POI.
  parts: {target: 'plain:POI 1 and POI 2', action: 'adverb:inspect:pre', modalities: TV, constraint: 'inline:but never two robots at one POI'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-ordering-001
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: Inspect POI No. 2 by sight after inspecting it thermally. Only one robot may analyze a point of interest at a time.
  parts: {target: 'single:POI No. 2', action: 'adverb:inspect:post', modalities: TV, ordering: 'poi:after -ing:TV', constraint: paper}
  expect:
    tasks:
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order:
    - [T2, V2]
- id: y-ordering-002
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: At each of the points of interest, first inspect using thermal imaging, then inspect by sight. Only one robot may analyze a point of interest at a time.
  parts: {target: 'quantifier:each of the points of interest', action: 'adverb:inspect:post', modalities: TV, ordering: 'poi:at x first then:TV', constraint: paper}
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
- id: y-ordering-003
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: 'Photographically inspect point of interest #2, and using thermal imaging inspect it after the visual inspection; only one robot at a point of interest at a time.'
  parts: {target: 'single:point of interest #2', action: 'adverb:inspect:pre', modalities: TV, ordering: 'poi:after the noun:VT', constraint: readme-inline}
  expect:
    tasks:
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order:
    - [V2, T2]
- id: y-ordering-004
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: Check poi-2 using thermal imaging, and only after that check it photographically. Only one robot may analyze a point of interest at a time.
  parts: {target: 'single:poi-2', action: 'adverb:check:post', modalities: TV, ordering: 'poi:only after that:TV', constraint: paper}
  expect:
    tasks:
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order:
    - [T2, V2]
- id: y-ordering-005
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: Visually check POI No. 2 before by heat signature checking it; only one robot at a point of interest at a time.
  parts: {target: 'single:POI No. 2', action: 'adverb:check:pre', modalities: TV, ordering: 'poi:before -ing:VT', constraint: readme-inline}
  expect:
    tasks:
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order:
    - [V2, T2]
- id: y-ordering-006
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: 'With infrared check point of interest #2 before by sight checking it. Only one robot may analyze a point of interest at a time.'
  parts: {target: 'single:point of interest #2', action: 'adverb:check:pre', modalities: TV, ordering: 'poi:before -ing:TV', constraint: paper}
  expect:
    tasks:
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order:
    - [T2, V2]
- id: y-ordering-007
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: Check POI number 1 by heat signature before checking it photographically.
  parts: {target: 'single:POI number 1', action: 'adverb:check:post', modalities: TV, ordering: 'poi:before -ing:TV', constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    exclusive: false
    order:
    - [T1, V1]
- id: y-ordering-008
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: Photographically and by heat signature inspect POI 1 and POI 2. Visual tasks must wait until every thermal task is finished.
  parts: {target: 'plain:POI 1 and POI 2', action: 'adverb:inspect:pre', modalities: TV, ordering: 'all:Visual tasks must wait until every thermal task is finished.', constraint: none}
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
- id: y-ordering-009
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: At the 2nd point of interest, first inspect by heat signature, then inspect photographically. Only one robot may analyze a point of interest at a time.
  parts: {target: 'single:the 2nd point of interest', action: 'adverb:inspect:post', modalities: TV, ordering: 'poi:at x first then:TV', constraint: paper}
  expect:
    tasks:
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order:
    - [T2, V2]
- id: y-ordering-010
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: By heat signature check the first POI, and only after that visually check it. Only one robot may analyze a point of interest at a time.
  parts: {target: 'single:the first POI', action: 'adverb:check:pre', modalities: TV, ordering: 'poi:only after that:TV', constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    exclusive: true
    order:
    - [T1, V1]
- id: y-ordering-011
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: Inspect POI 1 and POI 2 both visually and with infrared; only one robot at a point of interest at a time. Start no visual task before the thermal ones are complete.
  parts: {target: 'plain:POI 1 and POI 2', action: 'adverb:inspect:post', modalities: TV, ordering: 'all:Start no visual task before the thermal ones are complete.', constraint: readme-inline}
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
- id: y-ordering-012
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: By heat signature check each of the points of interest, and only after that by sight check it. Only one robot may analyze a point of interest at a time.
  parts: {target: 'quantifier:each of the points of interest', action: 'adverb:check:pre', modalities: TV, ordering: 'poi:only after that:TV', constraint: paper}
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
- id: y-reference-001
  category: reference
  team: examples/teams/cross_modal.yaml
  text: 'Check over point of interest #2 with colour imaging. Do the same thermally.'
  parts: {target: 'single:point of interest #2', action: 'adverb:check over:post', modalities: TV, reference: do the same, constraint: none}
  expect:
    tasks:
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: y-reference-002
  category: reference
  team: examples/teams/cross_modal.yaml
  text: 'By sight examine point of interest #2. Using thermal imaging examine it too. Only one robot may analyze a point of interest at a time.'
  parts: {target: 'single:point of interest #2', action: 'adverb:examine:pre', modalities: TV, reference: sentence ... too, constraint: paper}
  expect:
    tasks:
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-reference-003
  category: reference
  team: examples/teams/cross_modal.yaml
  text: Thermally characterise both of the POIs. Visually characterise those two POIs as well.
  parts: {target: 'quantifier:both of the POIs', action: 'adverb:characterise:pre', modalities: TV, reference: 'definite:those two POIs', constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: y-reference-004
  category: reference
  team: examples/teams/cross_modal.yaml
  text: Do a thermographic scan of the 2nd point of interest, and carry out a visual analysis of it as well.
  parts: {target: 'single:the 2nd point of interest', action: 'nominal:do a thermographic scan/carry out a visual analysis', modalities: TV, reference: and ... as well, constraint: none}
  expect:
    tasks:
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: y-reference-005
  category: reference
  team: examples/teams/cross_modal.yaml
  text: 'Poi_1 & poi_2 need checking: carry out a thermal analysis and run an RGB scan of them.'
  parts: {target: 'coordination:poi_1 & poi_2', action: 'nominal:carry out a thermal analysis/run an RGB scan', modalities: TV, reference: colon then them, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: y-reference-006
  category: reference
  team: examples/teams/cross_modal.yaml
  text: By heat signature image POI 1, and POI 2, and by sight image them as well. Only one robot may analyze a point of interest at a time.
  parts: {target: 'coordination:POI 1, and POI 2', action: 'adverb:image:pre', modalities: TV, reference: and ... as well, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-reference-007
  category: reference
  team: examples/teams/cross_modal.yaml
  text: Capture a visible image of POI 1, and POI 2. Collect temperature readings at them too. Only one robot may analyze a point of interest at a time.
  parts: {target: 'coordination:POI 1, and POI 2', action: 'nominal:collect temperature readings/capture a visible image', modalities: TV, reference: sentence ... too, constraint: paper}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-reference-008
  category: reference
  team: examples/teams/cross_modal.yaml
  text: The points of interest are POI one as well as POI two. With colour imaging and using thermal imaging map them.
  parts: {target: 'coordination:POI one as well as POI two', action: 'adverb:map:pre', modalities: TV, reference: intro then them, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: y-reference-009
  category: reference
  team: examples/teams/cross_modal.yaml
  text: 'POIs #1 and #2 need checking: visually map them and using thermal imaging map them.'
  parts: {target: 'coordination:POIs #1 and #2', action: 'adverb:map:pre', modalities: TV, reference: colon then them, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: y-reference-010
  category: reference
  team: examples/teams/cross_modal.yaml
  text: By heat signature map the first POI, and photographically map it as well; only one robot at a point of interest at a time.
  parts: {target: 'single:the first POI', action: 'adverb:map:pre', modalities: TV, reference: and ... as well, constraint: readme-inline}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    exclusive: true
    order: []
- id: y-reference-011
  category: reference
  team: examples/teams/cross_modal.yaml
  text: The points of interest are POI one as well as POI two. Thermally and photographically examine each of them.
  parts: {target: 'coordination:POI one as well as POI two', action: 'adverb:examine:pre', modalities: TV, reference: intro then each of them, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: y-reference-012
  category: reference
  team: examples/teams/cross_modal.yaml
  text: 'Point of interest #2 needs a visual analysis. It also needs an infrared inspection. Only one robot may analyze a point of interest at a time.'
  parts: {target: 'single:point of interest #2', action: 'nominal:capture a heat image/get a colour photograph', modalities: TV, reference: they also need, constraint: paper}
  expect:
    tasks:
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-leapfrog-001
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Go forward 6 meters, 2 metres at a time, one advancing while the other waits.
  parts: {form: 'verb:Go forward|alt:one advancing while the other waits', distance: 6 meters, segment: ', 2 metres at a time,', first: unsaid}
  expect:
  - tasks:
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
  - tasks:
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
- id: y-leapfrog-002
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Move forward 12 m in 4-metre jumps, one advancing while the other waits.
  parts: {form: 'verb:Move forward|alt:one advancing while the other waits', distance: 12 m, segment: in 4-metre jumps, first: unsaid}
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
- id: y-leapfrog-003
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Leapfrog 12 m, 2 metres at a time. robot B moves first.
  parts: {form: whole, distance: 12 m, segment: ', 2 metres at a time,', first: spot_b}
  expect:
    tasks:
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
- id: y-leapfrog-004
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Move forward over 12 m, 6 metres at a time, alternating the robots. spot_b moves first.
  parts: {form: 'verb:Move forward|alt:alternating the robots', distance: over 12 m, segment: ', 6 metres at a time,', first: spot_b}
  expect:
    tasks:
    - {key: b1, requires: [navigate], robots: [spot_b], at: [6, -1.5]}
    - {key: a1, requires: [navigate], robots: [spot_a], at: [6, 1.5]}
    - {key: b2, requires: [navigate], robots: [spot_b], at: [12, -1.5]}
    - {key: a2, requires: [navigate], robots: [spot_a], at: [12, 1.5]}
    exclusive: false
    order:
    - [b1, a1]
    - [a1, b2]
    - [b2, a2]
- id: y-leapfrog-005
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Head down the lane the entire lane in 4-metre jumps, the robots taking turns. Spot B moves first.
  parts: {form: 'verb:Head down the lane|alt:the robots taking turns', distance: the entire lane, segment: in 4-metre jumps, first: spot_b}
  expect:
    tasks:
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
- id: y-leapfrog-006
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Push ahead 12 m, 6 m per bound, the robots taking turns.
  parts: {form: 'verb:Push ahead|alt:the robots taking turns', distance: 12 m, segment: ', 6 m per bound,', first: unsaid}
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
- id: y-leapfrog-007
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Go forward a distance of 12 m in three-metre steps, taking it in turns.
  parts: {form: 'verb:Go forward|alt:taking it in turns', distance: a distance of 12 m, segment: in three-metre steps, first: unsaid}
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
- id: y-leapfrog-008
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Use bounding overwatch over twelve metres, 2 metres at a time.
  parts: {form: whole, distance: twelve metres, segment: ', 2 metres at a time,', first: unsaid}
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
- id: y-leapfrog-009
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Go forward 6 meters in 2 m sections, alternating the robots.
  parts: {form: 'verb:Go forward|alt:alternating the robots', distance: 6 meters, segment: in 2 m sections, first: unsaid}
  expect:
  - tasks:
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
  - tasks:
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
- id: y-leapfrog-010
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Push ahead down the full lane in six-metre steps with one robot always stationary.
  parts: {form: 'verb:Push ahead|alt:with one robot always stationary', distance: down the full lane, segment: in six-metre steps, first: unsaid}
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
- id: y-leapfrog-011
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Leapfrog the two robots twelve metres in 2 m bounds.
  parts: {form: whole, distance: twelve metres, segment: in 2 m bounds, first: unsaid}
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
- id: y-leapfrog-012
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: Go forward down the full lane in 4 m sections, the robots taking turns.
  parts: {form: 'verb:Go forward|alt:the robots taking turns', distance: down the full lane, segment: in 4 m sections, first: unsaid}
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
- id: y-combined-001
  category: combined
  team: examples/teams/cross_modal.yaml
  text: Do a thermal analysis of all the points of interest, with a limit of one robot per point of interest.
  parts: {target: 'quantifier:all the points of interest', action: 'nominal:do a thermal analysis/get a colour photograph', modalities: T, constraint: 'inline:with a limit of one robot per point of interest'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-combined-002
  category: combined
  team: examples/teams/cross_modal.yaml
  text: With colour imaging and using thermal imaging map only the 2nd POI. Limit each POI to one robot at a time.
  parts: {target: 'only:only the 2nd POI', action: 'adverb:map:pre', modalities: TV, constraint: 'sentence:Limit each POI to one robot at a time.'}
  expect:
    tasks:
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-combined-003
  category: combined
  team: examples/teams/cross_modal.yaml
  text: At no point should both robots be at the same POI. Take pictures of the first POI, and run a thermographic scan of it after the pictures.
  parts: {target: 'single:the first POI', action: 'nominal:run a thermographic scan/take pictures', modalities: TV, ordering: 'poi:after the noun:VT', constraint: 'sentence:At no point should both robots be at the same POI.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    exclusive: true
    order:
    - [V1, T1]
- id: y-combined-004
  category: combined
  team: examples/teams/cross_modal.yaml
  text: By heat signature and photographically check over each of the points of interest.
  parts: {target: 'quantifier:each of the points of interest', action: 'adverb:check over:pre', modalities: TV, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: false
    order: []
- id: y-combined-005
  category: combined
  team: examples/teams/cross_modal.yaml
  text: Visually analyse each of the points of interest, and by heat signature analyse it after the visual analysis. Each POI should have at most one robot at a time.
  parts: {target: 'quantifier:each of the points of interest', action: 'adverb:analyse:pre', modalities: TV, ordering: 'poi:after the noun:VT', constraint: 'sentence:Each POI should have at most one robot at a time.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order:
    - [V1, T1]
    - [V2, T2]
- id: y-combined-006
  category: combined
  team: examples/teams/cross_modal.yaml
  text: Robots must not share a POI. Photographically document the 2nd point of interest before thermally documenting it.
  parts: {target: 'single:the 2nd point of interest', action: 'adverb:document:pre', modalities: TV, ordering: 'poi:before -ing:VT', constraint: 'sentence:Robots must not share a POI.'}
  expect:
    tasks:
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order:
    - [V2, T2]
- id: y-combined-007
  category: combined
  team: examples/teams/cross_modal.yaml
  text: Capture every single POI with the thermal scanner and the VLM camera, and the robots must not share a POI.
  parts: {target: 'quantifier:every single POI', action: 'instrument:capture:the thermal scanner/the VLM camera', modalities: TV, constraint: 'inline:and the robots must not share a POI'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order: []
- id: y-combined-008
  category: combined
  team: examples/teams/cross_modal.yaml
  text: 'Take pictures and get a thermal photograph of all the points of interest. Important: a point of interest can take only a single robot. Do all the visual work first, then all the thermal work.'
  parts: {target: 'quantifier:all the points of interest', action: 'nominal:get a thermal photograph/take pictures', modalities: TV, ordering: 'all:Do all the visual work first, then all the thermal work.', constraint: 'sentence:Important: a point of interest can take only a single robot.'}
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
- id: y-combined-009
  category: combined
  team: examples/teams/cross_modal.yaml
  text: Only one robot is permitted at a POI at any one time. Point the RGB cam and the infrared camera at POI 1 and nothing else.
  parts: {target: 'only:POI 1 and nothing else', action: 'instrument:document:the infrared camera/the RGB cam', modalities: TV, constraint: 'sentence:Only one robot is permitted at a POI at any one time.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    - {key: V1, requires: [visual_qa], location: poi_1}
    exclusive: true
    order: []
- id: y-combined-010
  category: combined
  team: examples/teams/cross_modal.yaml
  text: 'Important: no POI may have two robots at once. Do an RGB scan of POI No. 2 after doing a thermal analysis of it.'
  parts: {target: 'single:POI No. 2', action: 'nominal:do a thermal analysis/do an RGB scan', modalities: TV, ordering: 'poi:after -ing:TV', constraint: 'sentence:Important: no POI may have two robots at once.'}
  expect:
    tasks:
    - {key: T2, requires: [thermal_qa], location: poi_2}
    - {key: V2, requires: [visual_qa], location: poi_2}
    exclusive: true
    order:
    - [T2, V2]
- id: y-combined-011
  category: combined
  team: examples/teams/cross_modal.yaml
  text: By heat signature map POI number 1.
  parts: {target: 'single:POI number 1', action: 'adverb:map:pre', modalities: T, constraint: none}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    exclusive: false
    order: []
- id: y-combined-012
  category: combined
  team: examples/teams/cross_modal.yaml
  text: Perform an infrared inspection of POI 1 and nothing else. Each POI should have at most one robot at a time.
  parts: {target: 'only:POI 1 and nothing else', action: 'nominal:perform an infrared inspection/take a colour photograph', modalities: T, constraint: 'sentence:Each POI should have at most one robot at a time.'}
  expect:
    tasks:
    - {key: T1, requires: [thermal_qa], location: poi_1}
    exclusive: true
    order: []
