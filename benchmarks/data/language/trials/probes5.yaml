# Phrasings of the two hardware trials written by the offline parser's third author before reading
# its code or its failures on them (fresh wording for each phenomenon: synonyms of the action and
# the senses, quantifiers, capacity, ordering, reference, negation, leap-frog units and repetition);
# measured once, then used to develop it: a regression check, not a held-out measure.
# Format: see hand.yaml.
format: fleet-phrasings/1
items:
- id: w01
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Get a thermographic survey and an optical survey of both points of interest."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w02
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "I'd like temperature data and colour imagery from POI 1 and POI 2."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w03
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Both POIs need an assessment in the infrared and one in visible light."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w04
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Perform a heat-signature sweep of POI 2."
  expect: {"tasks": [{"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w05
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "A photo survey of each point of interest, please."
  expect: {"tasks": [{"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w06
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Collect IR footage and RGB footage at both POIs; at most one robot per POI at any time."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: w07
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Thermal imagery of point of interest 1 is required, plus an RGB picture of it."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": []}
- id: w08
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Acquire thermal and visual readings at POI1 and POI2."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w09
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Scrutinize both points of interest with the infrared sensor."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w10
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Assess POI 1 and POI 2 using the RGB camera and the IR camera."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w11
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Have the thermal Spot examine both POIs, and have the colour Spot examine them too."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w12
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Probe POI 2 with the heat camera, then with the colour camera."
  expect: {"tasks": [{"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T2", "V2"]]}
- id: w13
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Let Spot-RGB photograph POI 1 while Spot-IR takes a thermal reading of POI 2."
  expect: {"tasks": [{"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w14
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Monitor both POIs thermally with spot_ir."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w15
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Use the infrared camera at every point of interest."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w16
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Assess both POIs with both robots' sensors."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w17
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Thermally assess POIs 1 and 2."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w18
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Visually inspect POI 1 & POI 2."
  expect: {"tasks": [{"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w19
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect all points of interest."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w20
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect each of the two points of interest."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w21
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Visually scan POI one and POI two, and thermally scan POI two."
  expect: {"tasks": [{"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w22
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect the second point of interest but not the first."
  expect: {"tasks": [{"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w23
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Photograph all of the POIs."
  expect: {"tasks": [{"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w24
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Thermally examine the two POIs, and visually examine just POI 1."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": []}
- id: w25
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Inspect both POIs thermally and visually. At most one robot per point of interest."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: w26
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect POI 1 and POI 2. No more than one robot may occupy a POI at once."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: w27
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs. Never have two robots at the same POI."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: w28
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs. Each point of interest fits only a single robot."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: w29
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs. The robots need exclusive access to a POI while they work there."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: w30
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs; avoid having both robots at one POI at the same time."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: w31
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs. Two robots at one POI at once is not allowed."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: w32
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs. It is okay for the robots to be at a POI together."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w33
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs, with a maximum of one robot at each POI."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: w34
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs. A POI must never host more than one robot at a time."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: w35
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "At each POI, the thermal inspection precedes the visual one. Inspect both POIs thermally and visually."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T1", "V1"], ["T2", "V2"]]}
- id: w36
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect both POIs. When that's done, visually inspect both POIs."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T1", "V1"], ["T1", "V2"], ["T2", "V1"], ["T2", "V2"]]}
- id: w37
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Visually inspect POI 1 only after its thermal inspection is complete. Thermally inspect POI 1."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": [["T1", "V1"]]}
- id: w38
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Start with a thermal scan of POI 2, and follow up with a visual scan of POI 2."
  expect: {"tasks": [{"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T2", "V2"]]}
- id: w39
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Inspect both POIs thermally and visually, doing the thermal work first at each POI."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T1", "V1"], ["T2", "V2"]]}
- id: w40
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect POI 1, next visually inspect POI 1."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": [["T1", "V1"]]}
- id: w41
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Do not begin the visual inspection of POI 2 until POI 2 has been thermally inspected. Visually inspect POI 2."
  expect: {"tasks": [{"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T2", "V2"]]}
- id: w42
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Visually inspect POI 1 and POI 2 after the thermal inspections of both are finished. Thermally inspect both POIs."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T1", "V1"], ["T1", "V2"], ["T2", "V1"], ["T2", "V2"]]}
- id: w43
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect POI 1; subsequently, visually inspect POI 2."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T1", "V2"]]}
- id: w44
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect POI 2. Afterwards, photograph that same POI."
  expect: {"tasks": [{"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T2", "V2"]]}
- id: w45
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Visually inspect POI 1. Also inspect it thermally."
  expect: {"tasks": [{"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}], "exclusive": false, "order": []}
- id: w46
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Take an IR scan of POI 1 and of POI 2, then photograph both."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T1", "V1"], ["T1", "V2"], ["T2", "V1"], ["T2", "V2"]]}
- id: w47
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect POI 1. Repeat for POI 2."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w48
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Go to POI 2 and check it with the thermal camera."
  expect: {"tasks": [{"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w49
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "The two POIs need a thermal check; photograph them afterwards."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T1", "V1"], ["T1", "V2"], ["T2", "V1"], ["T2", "V2"]]}
- id: w50
  category: combined
  team: examples/teams/cross_modal.yaml
  text: "Inspect both POIs thermally and visually, except for a visual inspection of POI 2."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w51
  category: combined
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs but skip the thermal check at POI 1."
  expect: {"tasks": [{"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w52
  category: combined
  team: examples/teams/cross_modal.yaml
  text: "POI 2 doesn't need a visual inspection; thermally inspect it, and inspect POI 1 visually and thermally."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w53
  category: combined
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect both POIs and then visually inspect both POIs, and keep to one robot per POI at a time."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": [["T1", "V1"], ["T1", "V2"], ["T2", "V1"], ["T2", "V2"]]}
- id: w54
  category: combined
  team: examples/teams/cross_modal.yaml
  text: "Photograph POI 1 and POI 2 without any thermal inspection."
  expect: {"tasks": [{"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: w55
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Advance twelve meters in alternating bounds of three meters."
  expect: [{"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"], ["b3", "a4"], ["a4", "b4"]]}, {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"], ["a3", "b4"], ["b4", "a4"]]}]
- id: w56
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Bound forward 12m in 3m hops, the robots alternating."
  expect: [{"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"], ["b3", "a4"], ["a4", "b4"]]}, {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"], ["a3", "b4"], ["b4", "a4"]]}]
- id: w57
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Leapfrog 12 m (3 m legs), spot_b leading."
  expect: {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"], ["a3", "b4"], ["b4", "a4"]]}
- id: w58
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Move 12 m with alternating 4 m bounds, robot A first."
  expect: {"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [8, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [8, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"]]}
- id: w59
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Perform a bounding overwatch over 12 metres with bounds of 4 metres."
  expect: [{"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [8, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [8, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"]]}, {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [8, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [8, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"]]}]
- id: w60
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Each robot in turn advances 3 m until both have gone 12 m."
  expect: [{"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"], ["b3", "a4"], ["a4", "b4"]]}, {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"], ["a3", "b4"], ["b4", "a4"]]}]
- id: w61
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Alternate 2-meter moves for 6 m total."
  expect: [{"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [2, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [2, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"]]}, {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [2, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [2, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"]]}]
- id: w62
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Advance 12 m; the robots move 6 m in turn, Spot B first."
  expect: {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"]]}
- id: w63
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Go 12 m in steps of 3 m, one robot moving at a time, alternating."
  expect: [{"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"], ["b3", "a4"], ["a4", "b4"]]}, {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"], ["a3", "b4"], ["b4", "a4"]]}]
- id: w64
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "spot_b moves 4 m, then spot_a moves 4 m; repeat until the end of the lane."
  expect: {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [8, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [8, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"]]}
- id: w65
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Leapfrog the robots forward 6 metres, two metres per leg, Spot A leads."
  expect: {"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [2, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [2, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"]]}
- id: w66
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Advance the length of the lane in 3 m bounds, the robots leapfrogging each other."
  expect: [{"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"], ["b3", "a4"], ["a4", "b4"]]}, {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"], ["a3", "b4"], ["b4", "a4"]]}]
