# Hand-written phrasings of the two hardware trials by the offline parser's third author, written
# at the end of its work, after every other file read 100%, and measured once on the finished
# parser (the last fresh measure of that work); a regression check afterwards. Format: see hand.yaml.
format: fleet-phrasings/1
items:
- id: m01
  category: base
  team: examples/teams/cross_modal.yaml
  text: "Please characterise both points of interest visually and thermally; no more than one robot may be at a point of interest at once."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: m02
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "I'd like an IR survey and a photo survey done at POI 2."
  expect: {"tasks": [{"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: m03
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Two heat scans, one per POI."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: m04
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "The task: colour photos of both POIs, and thermal photos of POI 1."
  expect: {"tasks": [{"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}, {"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}], "exclusive": false, "order": []}
- id: m05
  category: nominalisation
  team: examples/teams/cross_modal.yaml
  text: "Can we get thermal data from POI 1 and visual data from POI 2?"
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: m06
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Spot-RGB should take pictures at both POIs; Spot-IR only at POI 2."
  expect: {"tasks": [{"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: m07
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Use the thermal imager at POI 1, and the RGB camera at both POIs."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: m08
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Get the IR Spot to check POI 1 and the colour Spot to check POI 2."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: m09
  category: instrument
  team: examples/teams/cross_modal.yaml
  text: "Inspect both points of interest with both robots."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: m10
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect each POI, and visually inspect POI 1 too."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": []}
- id: m11
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Visually inspect POIs #1 and #2."
  expect: {"tasks": [{"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: m12
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Photograph everything except POI 2."
  expect: {"tasks": [{"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": []}
- id: m13
  category: quantifier
  team: examples/teams/cross_modal.yaml
  text: "Run thermal checks on the pair of POIs."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: m14
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs. Robots must not be at a POI together."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: m15
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs; a single robot per POI at any one time."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: m16
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs. Only one robot can occupy a point of interest at once."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: m17
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs. There is no problem with both robots at one POI."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": []}
- id: m18
  category: constraint
  team: examples/teams/cross_modal.yaml
  text: "Thermally and visually inspect both POIs, making sure the robots never overlap at a POI."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: m19
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect POI 1 and POI 2; only then photograph them."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T1", "V1"], ["T1", "V2"], ["T2", "V1"], ["T2", "V2"]]}
- id: m20
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Photograph POI 2 after you have thermally inspected it."
  expect: {"tasks": [{"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T2", "V2"]]}
- id: m21
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Thermal inspection of POI 1 must be done before its photo is taken."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": [["T1", "V1"]]}
- id: m22
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "First, photograph both POIs. Second, thermally inspect both POIs."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["V1", "T1"], ["V1", "T2"], ["V2", "T1"], ["V2", "T2"]]}
- id: m23
  category: ordering
  team: examples/teams/cross_modal.yaml
  text: "Thermally inspect POI 1, and afterwards POI 2."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T1", "T2"]]}
- id: m24
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Check out POI 1 in infrared, then do the same at POI 2."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T1", "T2"]]}
- id: m25
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "POI 1 and POI 2 both need a thermal scan, and POI 1 needs a photo as well."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}], "exclusive": false, "order": []}
- id: m26
  category: reference
  team: examples/teams/cross_modal.yaml
  text: "Thermally image POI 2. Then take a photograph of the same POI."
  expect: {"tasks": [{"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": false, "order": [["T2", "V2"]]}
- id: m27
  category: combined
  team: examples/teams/cross_modal.yaml
  text: "Inspect both POIs thermally and visually, but POI 1 needs no thermal inspection. One robot per POI at a time."
  expect: {"tasks": [{"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": []}
- id: m28
  category: combined
  team: examples/teams/cross_modal.yaml
  text: "Visually and thermally inspect both POIs, thermal first at each, and keep one robot per POI."
  expect: {"tasks": [{"key": "T1", "requires": ["thermal_qa"], "location": "poi_1"}, {"key": "V1", "requires": ["visual_qa"], "location": "poi_1"}, {"key": "T2", "requires": ["thermal_qa"], "location": "poi_2"}, {"key": "V2", "requires": ["visual_qa"], "location": "poi_2"}], "exclusive": true, "order": [["T1", "V1"], ["T2", "V2"]]}
- id: m29
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Leapfrog 12 m using 3 m bounds, Spot B going first."
  expect: {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [9, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [9, 1.5]}, {"key": "b4", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}, {"key": "a4", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"], ["a3", "b4"], ["b4", "a4"]]}
- id: m30
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Advance 12 metres, alternating bounds of 4 metres between robot A and robot B, robot A first."
  expect: {"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [8, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [8, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"]]}
- id: m31
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "The robots should take turns moving 2 m at a time until they've covered 6 m."
  expect: [{"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [2, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [2, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"], ["b2", "a3"], ["a3", "b3"]]}, {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [2, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [2, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [4, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [4, 1.5]}, {"key": "b3", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a3", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"], ["a2", "b3"], ["b3", "a3"]]}]
- id: m32
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Move up the lane 6 m at a time, leapfrogging."
  expect: [{"tasks": [{"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}], "exclusive": false, "order": [["a1", "b1"], ["b1", "a2"], ["a2", "b2"]]}, {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [12, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [12, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"]]}]
- id: m33
  category: leapfrog
  team: examples/teams/leapfrog.yaml
  text: "Leapfrog 6 m in 3 m hops; spot_b starts."
  expect: {"tasks": [{"key": "b1", "requires": ["navigate"], "robots": ["spot_b"], "at": [3, -1.5]}, {"key": "a1", "requires": ["navigate"], "robots": ["spot_a"], "at": [3, 1.5]}, {"key": "b2", "requires": ["navigate"], "robots": ["spot_b"], "at": [6, -1.5]}, {"key": "a2", "requires": ["navigate"], "robots": ["spot_a"], "at": [6, 1.5]}], "exclusive": false, "order": [["b1", "a1"], ["a1", "b2"], ["b2", "a2"]]}
