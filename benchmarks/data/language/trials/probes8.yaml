# Hand-written phrasings of the two hardware trials by the offline parser's third author, written
# after probes7 read 100% and before reading what the parser makes of them (labels and lists, terse
# notes, ellipsis, 'the latter', counted bounds); measured once, then used to develop it.
# Format: see hand.yaml.
format: fleet-phrasings/1
items:
- id: k01
  category: base
  team: examples/teams/cross_modal.yaml
  text: "Characterize both points of interest thermally and visually. No more than one robot may analyze a point of interest at any time."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: k02
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Tasks: (1) thermal scan of POI 1, (2) visual scan of POI 2."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: k03
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "POI 1 - thermal and visual. POI 2 - thermal."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: k04
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Need thermal imagery for POI 2 asap."
  expect: {"tasks": [{"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: k05
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Get the thermal and the visual picture of each point of interest."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: k06
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "A quick IR look at POI 1 and a quick colour look at POI 2 would be great."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: k07
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Both POIs want an infrared reading."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: k08
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Spot-IR: POI 1 and POI 2. Spot-RGB: POI 2."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: k09
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Have spot_rgb photograph POI 1 and have spot_ir scan POI 1."
  expect: {"tasks": [{"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}], "exclusive": false, "order": []}
- id: k10
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Run the heat camera over both POIs."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: k11
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "The thermal camera should look at POI 2 and the colour camera at POI 1."
  expect: {"tasks": [{"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": []}
- id: k12
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Inspect both POIs with every camera we have."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: k13
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect POI 1, POI 2."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: k14
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Visually check POI no. 2."
  expect: {"tasks": [{"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: k15
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Inspect both POIs visually; POI 2 also thermally."
  expect: {"tasks": [{"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: k16
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Thermally scan both POIs, then visually scan only the second."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T1", "V2"], ["T2", "V2"]]}
- id: k17
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Visually inspect all POIs apart from POI 1."
  expect: {"tasks": [{"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: k18
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Visually inspect the two points of interest and thermally inspect neither of them."
  expect: {"tasks": [{"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: k19
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs. Robots must not overlap at any POI."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: k20
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs. Only one robot should be working at any given POI."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: k21
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs - one robot per POI, always."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: k22
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs. Never send both robots to the same POI at the same time."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: k23
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs. Each POI: one robot max."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: k24
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs. The robots can't be at a POI at the same time."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: k25
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs. Overlapping at a POI is fine."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: k26
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "1) Thermally inspect both POIs. 2) Visually inspect both POIs."
  note: "numbers label a list (as in hand-021), they do not order it; corrected after the first measurement"
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: k27
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect POI 2 and then POI 1."
  expect: {"tasks": [{"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}], "exclusive": false, "order": [["T2", "T1"]]}
- id: k28
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Photograph POI 1 first and thermally inspect it second."
  expect: {"tasks": [{"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}], "exclusive": false, "order": [["V1", "T1"]]}
- id: k29
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect POI 1 prior to photographing it."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": [["T1", "V1"]]}
- id: k30
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Begin with the thermal inspection of POI 1; end with its visual inspection."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": [["T1", "V1"]]}
- id: k31
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Visually inspect both POIs. Before that, thermally inspect both POIs."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T1", "V1"], ["T1", "V2"], ["T2", "V1"], ["T2", "V2"]]}
- id: k32
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Inspect POI 1 thermally and visually, thermal before visual."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": [["T1", "V1"]]}
- id: k33
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "POI 1 needs a thermal scan. So does POI 2."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: k34
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Photograph POI 1. Then do POI 2."
  expect: {"tasks": [{"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["V1", "V2"]]}
- id: k35
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect POI 2; afterwards photograph it as well."
  expect: {"tasks": [{"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T2", "V2"]]}
- id: k36
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect POI 1 and POI 2, and photograph the latter."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: k37
  category: combined
  team: examples/teams/cross_modal.yaml
  text: "Leave POI 2 alone; inspect POI 1 thermally and visually."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": []}
- id: k38
  category: combined
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect both POIs, no photos needed."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: k39
  category: combined
  team: examples/teams/cross_modal.yaml
  text: "Thermal and visual inspection of POI 1 only, one robot at a time at the POI."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": true, "order": []}
- id: k40
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Advance 12 m in four bounds per robot, alternating."
  expect: [{"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"], ["b3", "a4"], ["a4", "b4"]]}, {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"], ["a3", "b4"], ["b4", "a4"]]}]
- id: k41
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Leapfrog the full lane in 3 m increments with Spot A leading off."
  expect: {"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"], ["b3", "a4"], ["a4", "b4"]]}
- id: k42
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Advance a total of 12 m, 3 m apiece per bound, alternating robots."
  expect: [{"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"], ["b3", "a4"], ["a4", "b4"]]}, {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"], ["a3", "b4"], ["b4", "a4"]]}]
- id: k43
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Leapfrog 12 metres, 6 metres a go."
  expect: [{"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"]]}, {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"]]}]
- id: k44
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Advance 12-metre distance in 4-metre bounds, robots alternating, B first."
  expect: {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [8, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [8, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"]]}
- id: k45
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Bounding overwatch down the lane: 2 m per bound."
  expect: [{"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [2, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [2, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [8, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [8, -1.5]}, {"key": "a5", "requires": ["navigate"], "robots": ["spot_a"], "at": [10, 1.5]}, {"key": "b5", "requires": ["navigate"], "robots": ["spot_b"], "at": [10, -1.5]}, {"key": "a6", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}, {"key": "b6", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"], ["b3", "a4"], ["a4", "b4"], ["b4", "a5"], ["a5", "b5"], ["b5", "a6"], ["a6", "b6"]]}, {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [2, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [2, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [8, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [8, 1.5]}, {"key": "b5", "requires": ["navigate"], "robots": ["spot_b"], "at": [10, -1.5]}, {"key": "a5", "requires": ["navigate"], "robots": ["spot_a"], "at": [10, 1.5]}, {"key": "b6", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}, {"key": "a6", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"], ["a3", "b4"], ["b4", "a4"], ["a4", "b5"], ["b5", "a5"], ["a5", "b6"], ["b6", "a6"]]}]
- id: k46
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "One robot moves 3 m forward and stops, then the other passes it by 3 m; continue for 12 m."
  expect: [{"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"], ["b3", "a4"], ["a4", "b4"]]}, {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"], ["a3", "b4"], ["b4", "a4"]]}]
