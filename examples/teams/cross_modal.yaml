# The two Spots of the paper's cross-modal trial, without tasks (a TEAM file).
# fleet plan "Visually and thermally characterize both points of interest; only one robot at a point of interest at a time." --team examples/teams/cross_modal.yaml
format: fleet-mission/1
name: cross-modal-team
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
