# The paper's hardware trial "Cross-modal POIs": two Spots with disjoint sensing.
# Spot-IR can only do thermal QA, Spot-RGB/VLM only visual QA; both points of interest need a
# visual and a thermal characterization, and only one robot may analyse a POI at a time.
format: fleet-mission/1
name: cross-modal-pois
robots:
  - id: spot_ir
    capabilities: [navigate, thermal_qa]
    speed: 1.2
    start: home
    profile: "Boston Dynamics Spot with an infrared camera; answers thermal questions only"
  - id: spot_rgb
    capabilities: [navigate, visual_qa]
    speed: 1.0
    start: home
    profile: "Boston Dynamics Spot with an RGB camera and a vision-language model for visual questions"
locations:
  home: [0, 0]
  poi_1: [12, 4]
  poi_2: [20, -6]
# what stands at each point of interest in the paper's trial; instructions may name a POI by it
# ("the cone", "the ice bucket", "the cold one")
descriptions:
  poi_1: "a heat pad under a traffic cone"
  poi_2: "a bucket of ice"
resources:
  poi_1: 1   # single-server: one robot at a point of interest at a time
  poi_2: 1
tasks:
  - id: thermal_poi_1
    description: "Thermally characterize point of interest 1"
    duration: 40
    requires: [thermal_qa]
    location: poi_1
    uses: [poi_1]
  - id: visual_poi_1
    description: "Visually characterize point of interest 1"
    duration: 30
    requires: [visual_qa]
    location: poi_1
    uses: [poi_1]
  - id: thermal_poi_2
    description: "Thermally characterize point of interest 2"
    duration: 40
    requires: [thermal_qa]
    location: poi_2
    uses: [poi_2]
  - id: visual_poi_2
    description: "Visually characterize point of interest 2"
    duration: 30
    requires: [visual_qa]
    location: poi_2
    uses: [poi_2]
  - id: report_poi_1
    description: "Fuse the visual and thermal findings for point of interest 1"
    duration: 5
    after: [thermal_poi_1, visual_poi_1]
  - id: report_poi_2
    description: "Fuse the visual and thermal findings for point of interest 2"
    duration: 5
    after: [thermal_poi_2, visual_poi_2]
fitness:
  spot_ir: {thermal_poi_1: 1.0, visual_poi_1: 0.0, thermal_poi_2: 1.0, visual_poi_2: 0.0, report_poi_1: 0.5, report_poi_2: 0.5}
  spot_rgb: {thermal_poi_1: 0.0, visual_poi_1: 1.0, thermal_poi_2: 0.0, visual_poi_2: 1.0, report_poi_1: 1.0, report_poi_2: 1.0}
objective: {alpha: 1.0, beta: 0.01, lambda: 0.1, gamma: 1.0, tau: 0.0}
