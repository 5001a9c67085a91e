# Hand-written phrasings of the two hardware trials by the offline parser's third author, written
# after probes5 and probes6 read 100% and before reading what the parser makes of them (whole
# requests in other sentence shapes: robots as subjects, passives, colon heads, exceptions,
# 'in any order', centimetres); measured once, then used to develop it. Format: see hand.yaml.
format: fleet-phrasings/1
items:
- id: h01
  category: base
  team: examples/teams/cross_modal.yaml
  text: "We need both points of interest characterized visually and thermally, and only one robot may analyze a point of interest at a time."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: h02
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Could you get me IR and colour pictures of both POIs?"
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: h03
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "What I need: a thermal survey of POI 1, and a visual survey of POI 2."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: h04
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Thermal and visual characterizations are required at both points of interest."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: h05
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "The job is a temperature check at each point of interest."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: h06
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Please bring back thermal images of POI 2 and a photo of POI 1."
  expect: {"tasks": [{"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": []}
- id: h07
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "I'm looking for an infrared scan plus a colour photo, for each POI."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: h08
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "I want Spot-IR to scan both POIs and Spot-RGB to photograph them."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: h09
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Spot-IR should inspect POI 1 and POI 2; Spot-RGB should inspect them too."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: h10
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "The IR robot checks POI 2, and the RGB robot checks POI 1."
  expect: {"tasks": [{"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": []}
- id: h11
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Both POIs should be imaged with the thermal camera and with the RGB camera."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: h12
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Send spot_ir to POI 1 for a thermal scan."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}], "exclusive": false, "order": []}
- id: h13
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Using infrared, check both points of interest; using the colour camera, check POI 2."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: h14
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Photograph the POIs, both of them."
  expect: {"tasks": [{"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: h15
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect POI 1 as well as POI 2, but visually inspect neither."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: h16
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Thermally scan every POI, and visually scan POI 2 only."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: h17
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Each of the points of interest needs a thermal and a visual inspection."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: h18
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Inspect poi_1 and poi_2, each thermally and visually."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: h19
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Only POI 1 needs inspecting, thermally and visually."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": []}
- id: h20
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs. Robots should wait their turn at a POI."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: h21
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Inspect both POIs thermally and visually. Make sure a POI is free before a robot goes there."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: h22
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Inspect both POIs thermally and visually. Don't have the two robots at one POI at the same time."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: h23
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Inspect both POIs thermally and visually, one robot at a time per POI."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: h24
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Inspect both POIs thermally and visually. There's only room for one robot at each POI."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: h25
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Inspect both POIs thermally and visually. The robots can work at the same POI at once; that's no problem."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: h26
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Inspect both POIs thermally and visually. A robot must leave a POI before the other one enters it."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: h27
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Inspect both POIs thermally and visually; robots are not allowed to be together at a POI."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: h28
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "First the thermal pass on both POIs, then the visual pass on both."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T1", "V1"], ["T1", "V2"], ["T2", "V1"], ["T2", "V2"]]}
- id: h29
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect POI 1. When done, visually inspect POI 1."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": [["T1", "V1"]]}
- id: h30
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Photograph POI 2, but only once its thermal inspection is complete. Thermally inspect POI 2."
  expect: {"tasks": [{"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T2", "V2"]]}
- id: h31
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect both POIs and visually inspect both POIs, thermal first."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T1", "V1"], ["T1", "V2"], ["T2", "V1"], ["T2", "V2"]]}
- id: h32
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Inspect POI 1 visually and thermally; the visual inspection has to come last."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": [["T1", "V1"]]}
- id: h33
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect POI 1 and POI 2 in any order, then photograph both."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T1", "V1"], ["T1", "V2"], ["T2", "V1"], ["T2", "V2"]]}
- id: h34
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Take a photo of POI 1 once the thermal scan of POI 1 is done, and thermally scan POI 1."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": [["T1", "V1"]]}
- id: h35
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Thermal scans of both POIs come first; photos of both POIs afterwards."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T1", "V1"], ["T1", "V2"], ["T2", "V1"], ["T2", "V2"]]}
- id: h36
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "POI 2: scan it thermally, then photograph it."
  expect: {"tasks": [{"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T2", "V2"]]}
- id: h37
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Check POI 1 with the IR camera. After that, check the same POI with the RGB camera."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": [["T1", "V1"]]}
- id: h38
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect both POIs. Visually inspect the first one as well."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": []}
- id: h39
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Visit POI 1 and POI 2 and take thermal and colour images at each."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: h40
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Thermally scan POI 1. Visually scan it, and POI 2 too."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: h41
  category: combined
  team: examples/teams/cross_modal.yaml
  text: "Inspect both POIs thermally and visually, except POI 1 doesn't need a visual inspection."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: h42
  category: combined
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs, but no visual inspection of POI 2, and one robot at a POI at a time."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: h43
  category: combined
  team: examples/teams/cross_modal.yaml
  text: "Skip the thermal scan at POI 2; otherwise inspect both POIs thermally and visually."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: h44
  category: combined
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect both POIs before photographing them, with one robot per POI at a time."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": [["T1", "V1"], ["T1", "V2"], ["T2", "V1"], ["T2", "V2"]]}
- id: h45
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Leapfrog forward 12 m: each bound 3 m, spot_a first, robots alternating."
  expect: {"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"], ["b3", "a4"], ["a4", "b4"]]}
- id: h46
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "We need to advance 12 m. Use 4 m bounds and alternate the robots."
  expect: [{"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [8, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [8, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"]]}, {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [8, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [8, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"]]}]
- id: h47
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Leapfrog to the end of the lane, 3 m bounds, Spot B moving first."
  expect: {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"], ["a3", "b4"], ["b4", "a4"]]}
- id: h48
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Advance 6 m in 2 m bounds. Spot A goes first, then Spot B, and so on."
  expect: {"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [2, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [2, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"]]}
- id: h49
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Bound the robots forward in 3 m legs over 12 m, alternating who moves."
  expect: [{"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"], ["b3", "a4"], ["a4", "b4"]]}, {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"], ["a3", "b4"], ["b4", "a4"]]}]
- id: h50
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Leapfrog 12 m, 300 cm per bound."
  expect: [{"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"], ["b3", "a4"], ["a4", "b4"]]}, {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"], ["a3", "b4"], ["b4", "a4"]]}]
- id: h51
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Advance down the 12 m lane, one robot at a time, 6 m per move."
  expect: [{"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"]]}, {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"]]}]
- id: h52
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Move both Spots 12 m forward using alternating 3 m bounds; robot B leads."
  expect: {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"], ["a3", "b4"], ["b4", "a4"]]}
