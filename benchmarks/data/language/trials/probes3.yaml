# Phrasings of the two hardware trials written by the offline parser's second author after the
# parser read heldout1.yaml and probes2.yaml, to check that what was fixed carries over to new
# wording (measured once, then used to develop it: a regression check, not a held-out measure).
# Format: see hand.yaml.
format: fleet-phrasings/1
items:
- id: s01
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Grab a thermal capture and a colour capture at each of the POIs."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: s02
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "We'd appreciate an infrared assessment plus a photographic record of POI 1 and POI 2."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: s03
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "I need temperature data and visual data for both points of interest, one robot per point at a time."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: []}
- id: s04
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "A heat survey of POI 2, please, and a colour survey of POI 1."
  expect: {tasks: [{key: T2, requires: [thermal_qa], location: poi_2}, {key: V1, requires: [visual_qa], location: poi_1}], exclusive: false, order: []}
- id: s05
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Thermal imagery of both POIs is all we need."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}], exclusive: false, order: []}
- id: s06
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Run the IR sensor over POI 1 and POI 2, then run the RGB camera over them."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[T1, V1], [T1, V2], [T2, V1], [T2, V2]]}
- id: s07
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Using the thermal imager, survey POI 1; using the optical camera, survey POI 2."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: s08
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Aim both cameras at each POI. No two robots at one POI at the same time."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: []}
- id: s09
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Have spot_ir check both POIs and spot_rgb check both POIs too."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: s10
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "The VLM should look at POI 2 only."
  expect: {tasks: [{key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: s11
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Check all the POIs thermally, but POI 2 also needs a visual check."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: s12
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect both POIs; visually inspect just POI 1."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V1, requires: [visual_qa], location: poi_1}], exclusive: false, order: []}
- id: s13
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Inspect every POI apart from POI 2, visually and thermally."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}], exclusive: false, order: []}
- id: s14
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Do a full inspection (thermal plus visual) of the second POI."
  expect: {tasks: [{key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: s15
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Visual inspection for both POIs, thermal for POI 1 alone."
  expect: {tasks: [{key: V1, requires: [visual_qa], location: poi_1}, {key: V2, requires: [visual_qa], location: poi_2}, {key: T1, requires: [thermal_qa], location: poi_1}], exclusive: false, order: []}
- id: s16
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Characterise POI 1 and POI 2 visually and thermally, but the robots should never be at the same POI at once."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: []}
- id: s17
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Inspect both POIs thermally and visually. Remember: one robot at a time per POI."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: []}
- id: s18
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermal and RGB scans of both POIs. The POIs are too small for two robots."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: []}
- id: s19
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Get thermal and visual readings at POI 1 and POI 2. Only a single robot may be present at a point of interest at any time."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: []}
- id: s20
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs, and feel free to have both robots at a POI together."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: s21
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Check both POIs with both sensors; the robots are allowed to overlap at a POI."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: s22
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Inspect POI 1 and POI 2 visually and thermally, with no more than one robot at any POI at once."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: []}
- id: s23
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Look at POI 1 with the heat camera. Then do the same at POI 2."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}], exclusive: false, order: [[T1, T2]]}
- id: s24
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Scan POI 1 and POI 2 in infrared. Photograph them afterwards."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[T1, V1], [T1, V2], [T2, V1], [T2, V2]]}
- id: s25
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Visit both POIs and photograph each of them."
  expect: {tasks: [{key: V1, requires: [visual_qa], location: poi_1}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: s26
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "POI 1 needs a thermal scan. So does POI 2."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}], exclusive: false, order: []}
- id: s27
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Thermally scan POI 2, and visually scan it too."
  expect: {tasks: [{key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: s28
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Start with thermal scans of both POIs; after those, take colour photos of both."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[T1, V1], [T1, V2], [T2, V1], [T2, V2]]}
- id: s29
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Photograph each POI first, then image it in infrared."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[V1, T1], [V2, T2]]}
- id: s30
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect POI 1, then POI 2."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}], exclusive: false, order: [[T1, T2]]}
- id: s31
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Visual checks of both POIs must all be done before any thermal check begins; do thermal checks of both POIs."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[V1, T1], [V1, T2], [V2, T1], [V2, T2]]}
- id: s32
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "At each POI, do the infrared scan before the colour photo."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[T1, V1], [T2, V2]]}
- id: s33
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Inspect both POIs thermally. Once you are done with that, inspect them visually."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[T1, V1], [T1, V2], [T2, V1], [T2, V2]]}
- id: s34
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Inspect POI 2 visually after you have inspected it thermally."
  expect: {tasks: [{key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[T2, V2]]}
- id: s35
  category: combined
  team: examples/teams/cross_modal.yaml
  text: "First do a thermal survey of both POIs, then a visual survey of both; only one robot per POI at any moment."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: [[T1, V1], [T1, V2], [T2, V1], [T2, V2]]}
- id: s36
  category: combined
  team: examples/teams/cross_modal.yaml
  text: "Please just take IR pictures of POI 1, nothing else needed."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}], exclusive: false, order: []}
- id: s37
  category: combined
  team: examples/teams/cross_modal.yaml
  text: "No thermal work at POI 2, but inspect POI 1 thermally and both POIs visually."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: s38
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Leapfrog 12 m with 3 m bounds, Spot B taking the first bound."
  expect: {tasks: [{key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}, {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}, {key: b4, requires: [navigate], robots: [spot_b], at: [12, -1.5]}, {key: a4, requires: [navigate], robots: [spot_a], at: [12, 1.5]}], exclusive: false, order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4]]}
- id: s39
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Advance the robots 12 meters, switching leader every 4 meters."
  expect: [{tasks: [{key: a1, requires: [navigate], robots: [spot_a], at: [4, 1.5]}, {key: b1, requires: [navigate], robots: [spot_b], at: [4, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [8, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [8, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [12, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [12, -1.5]}], exclusive: false, order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3]]}, {tasks: [{key: b1, requires: [navigate], robots: [spot_b], at: [4, -1.5]}, {key: a1, requires: [navigate], robots: [spot_a], at: [4, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [8, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [8, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [12, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [12, 1.5]}], exclusive: false, order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]}]
- id: s40
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Take turns moving forward 2 m each time until you've covered 6 m."
  expect: [{tasks: [{key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}, {key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}], exclusive: false, order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3]]}, {tasks: [{key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}, {key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}], exclusive: false, order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]}]
- id: s41
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Bound forward in 6-metre legs down the full lane, with spot_a moving first."
  expect: {tasks: [{key: a1, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b1, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [12, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [12, -1.5]}], exclusive: false, order: [[a1, b1], [b1, a2], [a2, b2]]}
- id: s42
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Move down the lane leapfrog style, 3 m per leg."
  expect: [{tasks: [{key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}, {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}, {key: a4, requires: [navigate], robots: [spot_a], at: [12, 1.5]}, {key: b4, requires: [navigate], robots: [spot_b], at: [12, -1.5]}], exclusive: false, order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4]]}, {tasks: [{key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}, {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}, {key: b4, requires: [navigate], robots: [spot_b], at: [12, -1.5]}, {key: a4, requires: [navigate], robots: [spot_a], at: [12, 1.5]}], exclusive: false, order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4]]}]
- id: s43
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "spot_b goes 4 m, stops, then spot_a goes 4 m, and they keep alternating to the end of the lane."
  expect: {tasks: [{key: b1, requires: [navigate], robots: [spot_b], at: [4, -1.5]}, {key: a1, requires: [navigate], robots: [spot_a], at: [4, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [8, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [8, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [12, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [12, 1.5]}], exclusive: false, order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]}
- id: s44
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Use bounding overwatch to cover 12 m, with bounds of 3 m."
  expect: [{tasks: [{key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}, {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}, {key: a4, requires: [navigate], robots: [spot_a], at: [12, 1.5]}, {key: b4, requires: [navigate], robots: [spot_b], at: [12, -1.5]}], exclusive: false, order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4]]}, {tasks: [{key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}, {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}, {key: b4, requires: [navigate], robots: [spot_b], at: [12, -1.5]}, {key: a4, requires: [navigate], robots: [spot_a], at: [12, 1.5]}], exclusive: false, order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4]]}]
- id: s45
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "I want the two robots to leapfrog 6 m in 3 m steps, starting with Spot A."
  expect: {tasks: [{key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}, {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}], exclusive: false, order: [[a1, b1], [b1, a2], [a2, b2]]}
