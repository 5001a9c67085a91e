# Phrasings of the two hardware trials written by the offline parser's second author after the
# parser read heldout1.yaml, probes2.yaml and probes3.yaml, in other sentence shapes (questions,
# robot roles, colon lists, subordinate orderings); measured once, then used to develop it: a
# regression check, not a held-out measure. Format: see hand.yaml.
format: fleet-phrasings/1
items:
- id: u01
  category: base
  team: examples/teams/cross_modal.yaml
  text: "Can you visually and thermally characterize both points of interest? Only one robot at a time at a point of interest, please."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: []}
- id: u02
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Both POIs need thermal images and RGB images."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: u03
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "We're after a thermal picture of POI 1 and a regular photo of POI 2."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: u04
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Collect heat signatures and visual imagery at POI 1 and POI 2, one robot per POI."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: []}
- id: u05
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Two things at each POI: an IR scan and a colour photograph."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: u06
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Spot-IR handles the thermal side and Spot-RGB handles the visual side, at both POIs."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: u07
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Send the IR robot to both points of interest to take temperatures, and the RGB robot to take pictures there."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: u08
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "With the infrared camera, image POI 2. With the RGB camera, image POI 1 and POI 2."
  expect: {tasks: [{key: T2, requires: [thermal_qa], location: poi_2}, {key: V1, requires: [visual_qa], location: poi_1}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: u09
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Check POI 1 using thermal imaging and POI 2 using visual imaging."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: u10
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Get both robots to inspect both POIs with their cameras."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: u11
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Inspect the first POI both thermally and visually; the second one just visually."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: u12
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Only POI 1 needs inspecting, thermally and visually."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}], exclusive: false, order: []}
- id: u13
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Thermal scans everywhere, visual scans only at POI 2."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: u14
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Visually inspect all the points of interest except the first one."
  expect: {tasks: [{key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: u15
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Take IR pictures of each point of interest, and an RGB picture of point of interest two."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: u16
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually characterise both POIs. At no point should two robots be at the same POI."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: []}
- id: u17
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Inspect both POIs thermally and visually; make sure the robots never occupy a POI at the same time."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: []}
- id: u18
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Do thermal and visual inspections at POI 1 and POI 2. Robots should avoid being at the same POI simultaneously."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: []}
- id: u19
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Please inspect both POIs in both modalities. Each POI should have at most one robot at any time."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: []}
- id: u20
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Inspect both POIs thermally and visually. There's no restriction on robots sharing a POI."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: u21
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect POI 1 and POI 2; one robot may wait while the other works at a POI."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: []}
- id: u22
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Head to POI 1 and take a thermal image there. Then head to POI 2 and do the same."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}], exclusive: false, order: [[T1, T2]]}
- id: u23
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect both POIs. Visually inspect them as well."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: u24
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "POI 1 and POI 2: thermal scan each of them, then photograph each of them."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[T1, V1], [T2, V2]]}
- id: u25
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Photograph POI 2. Thermally image it after that."
  expect: {tasks: [{key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[V2, T2]]}
- id: u26
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect both POIs, and once that is finished visually inspect both POIs."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[T1, V1], [T1, V2], [T2, V1], [T2, V2]]}
- id: u27
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Before the RGB pass at each POI, do the IR pass at that POI."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[T1, V1], [T2, V2]]}
- id: u28
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "For every POI, the visual check comes first and the thermal check second."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[V1, T1], [V2, T2]]}
- id: u29
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Do the thermal inspection of POI 2 first, and after that the visual inspection of POI 2."
  expect: {tasks: [{key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[T2, V2]]}
- id: u30
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Inspect POI 1 and POI 2 thermally and visually, thermal before visual at each POI."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[T1, V1], [T2, V2]]}
- id: u31
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Photograph both POIs. Only after both photos are taken, do the thermal scans of both."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[V1, T1], [V1, T2], [V2, T1], [V2, T2]]}
- id: u32
  category: combined
  team: examples/teams/cross_modal.yaml
  text: "Thermally scan POI 1 and POI 2, then visually scan them, one robot at each POI at a time."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: [[T1, V1], [T1, V2], [T2, V1], [T2, V2]]}
- id: u33
  category: combined
  team: examples/teams/cross_modal.yaml
  text: "Don't do any thermal work; just photograph both POIs."
  expect: {tasks: [{key: V1, requires: [visual_qa], location: poi_1}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: u34
  category: combined
  team: examples/teams/cross_modal.yaml
  text: "Visually inspect POI 1, thermally inspect POI 2, and keep one robot per POI at any moment."
  expect: {tasks: [{key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}], exclusive: true, order: []}
- id: u35
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Leapfrog down the lane, 3 m at a time, alternating robots, with robot A moving first."
  expect: {tasks: [{key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}, {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}, {key: a4, requires: [navigate], robots: [spot_a], at: [12, 1.5]}, {key: b4, requires: [navigate], robots: [spot_b], at: [12, -1.5]}], exclusive: false, order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4]]}
- id: u36
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "The robots should advance 12 m by leapfrogging in 4 m bounds."
  expect: [{tasks: [{key: a1, requires: [navigate], robots: [spot_a], at: [4, 1.5]}, {key: b1, requires: [navigate], robots: [spot_b], at: [4, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [8, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [8, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [12, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [12, -1.5]}], exclusive: false, order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3]]}, {tasks: [{key: b1, requires: [navigate], robots: [spot_b], at: [4, -1.5]}, {key: a1, requires: [navigate], robots: [spot_a], at: [4, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [8, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [8, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [12, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [12, 1.5]}], exclusive: false, order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]}]
- id: u37
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Advance the two Spots in alternating 2 m bounds over 6 m, Spot B first."
  expect: {tasks: [{key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}, {key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}], exclusive: false, order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]}
- id: u38
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Cover 12 metres by alternating 6-metre moves between the robots."
  expect: [{tasks: [{key: a1, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b1, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [12, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [12, -1.5]}], exclusive: false, order: [[a1, b1], [b1, a2], [a2, b2]]}, {tasks: [{key: b1, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a1, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [12, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [12, 1.5]}], exclusive: false, order: [[b1, a1], [a1, b2], [b2, a2]]}]
- id: u39
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "spot_a advances 3 m, then spot_b advances 3 m, and so on until both reach 12 m."
  expect: {tasks: [{key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}, {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}, {key: a4, requires: [navigate], robots: [spot_a], at: [12, 1.5]}, {key: b4, requires: [navigate], robots: [spot_b], at: [12, -1.5]}], exclusive: false, order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4]]}
- id: u40
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Take the robots 12 m down the lane, taking turns in 3 m segments."
  expect: [{tasks: [{key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}, {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}, {key: a4, requires: [navigate], robots: [spot_a], at: [12, 1.5]}, {key: b4, requires: [navigate], robots: [spot_b], at: [12, -1.5]}], exclusive: false, order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4]]}, {tasks: [{key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}, {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}, {key: b4, requires: [navigate], robots: [spot_b], at: [12, -1.5]}, {key: a4, requires: [navigate], robots: [spot_a], at: [12, 1.5]}], exclusive: false, order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4]]}]
- id: u41
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Advance down the entire lane using bounding overwatch with 2 m bounds, Spot A leading."
  expect: {tasks: [{key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}, {key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a4, requires: [navigate], robots: [spot_a], at: [8, 1.5]}, {key: b4, requires: [navigate], robots: [spot_b], at: [8, -1.5]}, {key: a5, requires: [navigate], robots: [spot_a], at: [10, 1.5]}, {key: b5, requires: [navigate], robots: [spot_b], at: [10, -1.5]}, {key: a6, requires: [navigate], robots: [spot_a], at: [12, 1.5]}, {key: b6, requires: [navigate], robots: [spot_b], at: [12, -1.5]}], exclusive: false, order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4], [b4, a5], [a5, b5], [b5, a6], [a6, b6]]}
- id: u42
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Move both robots forward 6 m, leapfrogging every 2 m."
  expect: [{tasks: [{key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}, {key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}], exclusive: false, order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3]]}, {tasks: [{key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}, {key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}], exclusive: false, order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]}]
