# Phrasings of the two hardware trials written by the offline parser's second author after reading
# held-out set 1's failures and before changing the parser (measured once on that parser, then used
# to develop it: a regression check, not a held-out measure). Written to probe kinds of wording
# rather than heldout1's own words: fillers and hedges, sense and action words, quantifiers and
# exceptions, ellipsis and reference, ordering in subordinate clauses, leap-frog repetition.
# Format: see hand.yaml.
format: fleet-phrasings/1
items:
- id: q01
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Safety rule: one robot per POI at any time. Please get thermal and visual readings of both POIs."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: []}
- id: q02
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Could you take a heat map and a colour picture of each point of interest? Only one robot at a POI at a time, please."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: []}
- id: q03
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermographic survey of POI 1 and POI 2, plus photos of both. Keep it to one robot per POI."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: []}
- id: q04
  category: combined
  team: examples/teams/cross_modal.yaml
  text: "If possible, please do a thermal inspection and a visual inspection of POI 1. Thanks!"
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}], exclusive: false, order: []}
- id: q05
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "OK so basically I want both POIs looked at thermally and visually, one robot per POI at a time, that's all."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: []}
- id: q06
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Check the temperature of both points of interest and take pictures of them as well. It's fine for both robots to be at one POI."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: q07
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Please do thermal and visual inspections of both POIs if you can, making sure that only one robot is at a POI at a time."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: []}
- id: q08
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "The two POIs need to be thermally and visually assessed. No more than one robot may occupy a POI at any given moment."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: []}
- id: q09
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Both robots can inspect at the same point of interest at the same time; check POI 1 and POI 2 thermally and visually."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: q10
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "We need thermal images of each POI. The robots are not allowed to be at the same POI together."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}], exclusive: true, order: []}
- id: q11
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Get a temperature profile and an RGB photo of POI one and POI two."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: q12
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Inspect the points of interest with the infrared camera only."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}], exclusive: false, order: []}
- id: q13
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Photograph the POIs."
  expect: {tasks: [{key: V1, requires: [visual_qa], location: poi_1}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: q14
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Do a heat inspection of POI 2 and nothing else."
  expect: {tasks: [{key: T2, requires: [thermal_qa], location: poi_2}], exclusive: false, order: []}
- id: q15
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Inspect POI 1 and POI 2 with the thermal sensor and POI 2 with the visual sensor too."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: q16
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Get IR readings at both POIs but skip the colour photos."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}], exclusive: false, order: []}
- id: q17
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Take thermal pictures of the points of interest; no visual pictures are needed."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}], exclusive: false, order: []}
- id: q18
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Only the first POI needs a thermal scan; both need pictures."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: q19
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Inspect both POIs visually, but only thermally at the second one."
  expect: {tasks: [{key: V1, requires: [visual_qa], location: poi_1}, {key: V2, requires: [visual_qa], location: poi_2}, {key: T2, requires: [thermal_qa], location: poi_2}], exclusive: false, order: []}
- id: q20
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "POI 2 only: thermal and RGB imaging."
  expect: {tasks: [{key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: q21
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Thermal imaging at POI 1, visual imaging at POI 2, nothing more."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: q22
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Have the thermal robot check POI 1 and POI 2 and have the colour robot check POI 2 only."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: q23
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Scan every POI with both sensors except POI 1, which only needs a thermal scan."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: q24
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Both POIs, thermal only."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}], exclusive: false, order: []}
- id: q25
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Use the IR camera and the RGB camera on POI 1 and POI 2 respectively."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: []}
- id: q26
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Do a visual check of POI 1. Do the same for POI 2, and also do a thermal check of POI 2."
  expect: {tasks: [{key: V1, requires: [visual_qa], location: poi_1}, {key: V2, requires: [visual_qa], location: poi_2}, {key: T2, requires: [thermal_qa], location: poi_2}], exclusive: false, order: []}
- id: q27
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect POI 1. Visual inspection of POI 1 as well, once the thermal one is done."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}], exclusive: false, order: [[T1, V1]]}
- id: q28
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "The IR Spot should scan both POIs and the RGB Spot should photograph them, but not at the same POI simultaneously."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: []}
- id: q29
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Spot-IR: thermal survey of both POIs. Spot-RGB: visual survey of both POIs. They must take turns at each POI."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: []}
- id: q30
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Inspect POI 1 thermally and visually; then the same for POI 2."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[T1, T2], [T1, V2], [V1, T2], [V1, V2]]}
- id: q31
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Image both POIs in infrared, then photograph them."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[T1, V1], [T1, V2], [T2, V1], [T2, V2]]}
- id: q32
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "I'd like each POI photographed and then thermally scanned."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[V1, T1], [V2, T2]]}
- id: q33
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Before any heat imaging, both POIs should be photographed. Robots must never share a POI."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: true, order: [[V1, T1], [V1, T2], [V2, T1], [V2, T2]]}
- id: q34
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Get infrared images of the POIs. When you've finished that, take RGB images of them."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[T1, V1], [T1, V2], [T2, V1], [T2, V2]]}
- id: q35
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "For each of the two POIs, do a thermal inspection followed by a visual one."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[T1, V1], [T2, V2]]}
- id: q36
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Visually inspect each POI after its thermal inspection is done."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[T1, V1], [T2, V2]]}
- id: q37
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Measure temperatures at both POIs; after each measurement, photograph the same POI."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[T1, V1], [T2, V2]]}
- id: q38
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Capture thermal data at both POIs. After that, capture visual data there too."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[T1, V1], [T1, V2], [T2, V1], [T2, V2]]}
- id: q39
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Inspect both POIs thermally and visually; the visual inspection has to wait until the thermal inspection of that POI is done."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[T1, V1], [T2, V2]]}
- id: q40
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Thermally characterise both points of interest, and visually characterise POI 2 only after POI 2's thermal characterisation."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[T2, V2]]}
- id: q41
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Characterize POI 2 thermally and visually, in that order."
  expect: {tasks: [{key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[T2, V2]]}
- id: q42
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Use the thermal camera at POI 1 first and then at POI 2."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}], exclusive: false, order: [[T1, T2]]}
- id: q43
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Each POI's thermal scan must be done before its visual scan. Scan both POIs thermally and visually."
  expect: {tasks: [{key: T1, requires: [thermal_qa], location: poi_1}, {key: V1, requires: [visual_qa], location: poi_1}, {key: T2, requires: [thermal_qa], location: poi_2}, {key: V2, requires: [visual_qa], location: poi_2}], exclusive: false, order: [[T1, V1], [T2, V2]]}
- id: q44
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Leapfrog the robots forward 12 m, 3 m per hop; swap and repeat until you reach the end."
  expect: [{tasks: [{key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}, {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}, {key: a4, requires: [navigate], robots: [spot_a], at: [12, 1.5]}, {key: b4, requires: [navigate], robots: [spot_b], at: [12, -1.5]}], exclusive: false, order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4]]}, {tasks: [{key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}, {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}, {key: b4, requires: [navigate], robots: [spot_b], at: [12, -1.5]}, {key: a4, requires: [navigate], robots: [spot_a], at: [12, 1.5]}], exclusive: false, order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4]]}]
- id: q45
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Spot B starts: it moves 3 m, then Spot A moves 3 m past it, and so on for 12 m."
  expect: {tasks: [{key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}, {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}, {key: b4, requires: [navigate], robots: [spot_b], at: [12, -1.5]}, {key: a4, requires: [navigate], robots: [spot_a], at: [12, 1.5]}], exclusive: false, order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4]]}
- id: q46
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Advance in 4 m bounds, alternating, until both robots have covered the full 12 m."
  expect: [{tasks: [{key: a1, requires: [navigate], robots: [spot_a], at: [4, 1.5]}, {key: b1, requires: [navigate], robots: [spot_b], at: [4, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [8, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [8, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [12, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [12, -1.5]}], exclusive: false, order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3]]}, {tasks: [{key: b1, requires: [navigate], robots: [spot_b], at: [4, -1.5]}, {key: a1, requires: [navigate], robots: [spot_a], at: [4, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [8, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [8, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [12, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [12, 1.5]}], exclusive: false, order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]}]
- id: q47
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Move the two robots down the 12 m lane by turns, each hop 6 m long, robot A first."
  expect: {tasks: [{key: a1, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b1, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [12, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [12, -1.5]}], exclusive: false, order: [[a1, b1], [b1, a2], [a2, b2]]}
- id: q48
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Bounding overwatch for 6 metres in 2 m bounds, starting with spot_b."
  expect: {tasks: [{key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}, {key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}], exclusive: false, order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]}
- id: q49
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Alternate the robots in 3 m segments over a total distance of 12 m."
  expect: [{tasks: [{key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}, {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}, {key: a4, requires: [navigate], robots: [spot_a], at: [12, 1.5]}, {key: b4, requires: [navigate], robots: [spot_b], at: [12, -1.5]}], exclusive: false, order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4]]}, {tasks: [{key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}, {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}, {key: b4, requires: [navigate], robots: [spot_b], at: [12, -1.5]}, {key: a4, requires: [navigate], robots: [spot_a], at: [12, 1.5]}], exclusive: false, order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4]]}]
- id: q50
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Take it in turns to advance 2 m at a time until the end of the lane."
  expect: [{tasks: [{key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}, {key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a4, requires: [navigate], robots: [spot_a], at: [8, 1.5]}, {key: b4, requires: [navigate], robots: [spot_b], at: [8, -1.5]}, {key: a5, requires: [navigate], robots: [spot_a], at: [10, 1.5]}, {key: b5, requires: [navigate], robots: [spot_b], at: [10, -1.5]}, {key: a6, requires: [navigate], robots: [spot_a], at: [12, 1.5]}, {key: b6, requires: [navigate], robots: [spot_b], at: [12, -1.5]}], exclusive: false, order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4], [b4, a5], [a5, b5], [b5, a6], [a6, b6]]}, {tasks: [{key: b1, requires: [navigate], robots: [spot_b], at: [2, -1.5]}, {key: a1, requires: [navigate], robots: [spot_a], at: [2, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [4, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [4, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b4, requires: [navigate], robots: [spot_b], at: [8, -1.5]}, {key: a4, requires: [navigate], robots: [spot_a], at: [8, 1.5]}, {key: b5, requires: [navigate], robots: [spot_b], at: [10, -1.5]}, {key: a5, requires: [navigate], robots: [spot_a], at: [10, 1.5]}, {key: b6, requires: [navigate], robots: [spot_b], at: [12, -1.5]}, {key: a6, requires: [navigate], robots: [spot_a], at: [12, 1.5]}], exclusive: false, order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4], [a4, b5], [b5, a5], [a5, b6], [b6, a6]]}]
- id: q51
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Leapfrog 12 m: spot_a moves 4 m, then spot_b moves 4 m, and repeat."
  expect: {tasks: [{key: a1, requires: [navigate], robots: [spot_a], at: [4, 1.5]}, {key: b1, requires: [navigate], robots: [spot_b], at: [4, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [8, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [8, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [12, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [12, -1.5]}], exclusive: false, order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3]]}
- id: q52
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Cover the 12 m lane in segments of 3 m, with the two Spots leapfrogging one another. Robot B first."
  expect: {tasks: [{key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}, {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}, {key: b4, requires: [navigate], robots: [spot_b], at: [12, -1.5]}, {key: a4, requires: [navigate], robots: [spot_a], at: [12, 1.5]}], exclusive: false, order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4]]}
- id: q53
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Spot A goes first. Leapfrog twelve metres in four-metre bounds."
  expect: {tasks: [{key: a1, requires: [navigate], robots: [spot_a], at: [4, 1.5]}, {key: b1, requires: [navigate], robots: [spot_b], at: [4, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [8, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [8, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [12, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [12, -1.5]}], exclusive: false, order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3]]}
- id: q54
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Advance 6 m, alternating robots every 3 m."
  expect: [{tasks: [{key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}, {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}], exclusive: false, order: [[a1, b1], [b1, a2], [a2, b2]]}, {tasks: [{key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}, {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}], exclusive: false, order: [[b1, a1], [a1, b2], [b2, a2]]}]
- id: q55
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Have the robots leapfrog to the end of the lane, 6 m each leg, and let Spot B lead."
  expect: {tasks: [{key: b1, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a1, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [12, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [12, 1.5]}], exclusive: false, order: [[b1, a1], [a1, b2], [b2, a2]]}
- id: q56
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Advance the team down the lane in 3 m bounds; one robot stays put while the other bounds, then they switch."
  expect: [{tasks: [{key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}, {key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}, {key: a4, requires: [navigate], robots: [spot_a], at: [12, 1.5]}, {key: b4, requires: [navigate], robots: [spot_b], at: [12, -1.5]}], exclusive: false, order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3], [b3, a4], [a4, b4]]}, {tasks: [{key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}, {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}, {key: b4, requires: [navigate], robots: [spot_b], at: [12, -1.5]}, {key: a4, requires: [navigate], robots: [spot_a], at: [12, 1.5]}], exclusive: false, order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4]]}]
- id: q57
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Please leapfrog the two robots the whole way down the lane, 4 m at a time."
  expect: [{tasks: [{key: a1, requires: [navigate], robots: [spot_a], at: [4, 1.5]}, {key: b1, requires: [navigate], robots: [spot_b], at: [4, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [8, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [8, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [12, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [12, -1.5]}], exclusive: false, order: [[a1, b1], [b1, a2], [a2, b2], [b2, a3], [a3, b3]]}, {tasks: [{key: b1, requires: [navigate], robots: [spot_b], at: [4, -1.5]}, {key: a1, requires: [navigate], robots: [spot_a], at: [4, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [8, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [8, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [12, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [12, 1.5]}], exclusive: false, order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3]]}]
- id: q58
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Leapfrog forward: 3 m legs, 12 m overall, spot_b going first."
  expect: {tasks: [{key: b1, requires: [navigate], robots: [spot_b], at: [3, -1.5]}, {key: a1, requires: [navigate], robots: [spot_a], at: [3, 1.5]}, {key: b2, requires: [navigate], robots: [spot_b], at: [6, -1.5]}, {key: a2, requires: [navigate], robots: [spot_a], at: [6, 1.5]}, {key: b3, requires: [navigate], robots: [spot_b], at: [9, -1.5]}, {key: a3, requires: [navigate], robots: [spot_a], at: [9, 1.5]}, {key: b4, requires: [navigate], robots: [spot_b], at: [12, -1.5]}, {key: a4, requires: [navigate], robots: [spot_a], at: [12, 1.5]}], exclusive: false, order: [[b1, a1], [a1, b2], [b2, a2], [a2, b3], [b3, a3], [a3, b4], [b4, a4]]}
