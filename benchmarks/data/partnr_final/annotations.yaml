# The final PARTNR sample (fleet "final" set): 60 training instructions disjoint from partnr_dev,
# partnr_fresh, partnr_fresh2, partnr_fresh3, the parser hand checks and every earlier skip list.
# It was kept outside the repository, sealed, until it was measured once at commit 41bb16b
# (docs/results.md); it is in the repository since, and anything tuned on it later is tuned on it.
# Annotated from the instructions' meaning without reading the parser or its tests (code at
# commit 7ca1e64). Same format and protocol as benchmarks/partnr_dev/annotations.yaml
# (docs/evaluation.md section 5).
#
# Selection: the same seeded walk as benchmarks/data/partnr_fresh3 (fixed before reading):
#   python benchmarks/scripts/partnr_candidates.py --data DIR --seed 3
# partnr_fresh3 took the first 60 accepted (walk positions 0-94); this set continues the walk at
# position 95 and takes the next 60 accepted (positions 95-201). Positions 202-221 (rearrange
# only) are left unread. No object-state instruction is left, so no heterogeneous episode.
#
# Candidates read and skipped (position, file episode: reason):
#   96 rearrange 144 ("the other counter", "the other table"; "Then": temporal filed as rearrange)
#   98 temporal 149, 111 rearrange 95, 128 temporal 144, 170 temporal 301, 191 temporal 94
#     ("a new table" / "a new bed")
#   101 temporal 300 ("close by" what, and which couch?)
#   103 spatial 30 ("setting it on the table is fine": the cushion's goal is optional)
#   105 rearrange 147, 177 rearrange 92, 180 rearrange 85 ("another table" for each object: which?)
#   112 spatial 142 ("next to the c-clamp and the spatula": one reference or two?)
#   113 temporal 92 (no ordering word between the next-to and the move that undoes it)
#   116 temporal 134 ("different tables")
#   117 rearrange 120 ("another table" with no room and no second table)
#   119 temporal 283, 197 spatial 150 ("the chest of drawers": two in the bedroom)
#   124 spatial 262, 137 temporal 304, 189 rearrange 291, 199 rearrange 296 (both sampled objects
#     are plant containers for "the plant and (its) plant container" / "the plant")
#   125 temporal 116, 173 temporal 132 (no ordering: filed as temporal)
#   126 rearrange 104, 190 spatial 104 ("the bedroom" with two bedrooms)
#   127 spatial 7 ("a different living room table": the other three hold the plant, phone, vase)
#   130 spatial 299 (the sushi mat already on the bedroom-2 table: holds at step 0)
#   132 rearrange 15 ("some spectacles" with two sampled)
#   133 spatial 295 (which pair goes next to each other?)
#   136 spatial 275, 145 spatial 255, 154 spatial 126, 169 spatial 111, 187 spatial 27,
#     195 spatial 4 (no spatial relation: filed as spatial)
#   138 rearrange 31, 155 temporal 20 (already on different tables: "the same table" latched at step 0)
#   143 temporal 259 (both kettles already on the kitchen counter: the first step holds at step 0)
#   153 rearrange 137 ("another chest of drawers" for two objects on the room's two chests)
#   158 temporal 266 ("the toy food" with three sampled)
#   163 spatial 143, 188 temporal 295 (a later step already holds at step 0)
#   166 spatial 94 (which living-room table? the c-clamp and the candle already on two of them)
#   175 spatial 137 (the toy food already on the bedroom table; "next to it on the chair")
#   182 temporal 275 ("close by" what?)
#   184 spatial 144 (the spatula already on the counter; no stove in the scene)
#   186 rearrange 3 ("move the watch to the table": which?)
#
# Build (every oracle trace replays to success, nothing holds at step 0):
#   PYTHONPATH=src:. python benchmarks/partnr_dev/build.py --data DIR \
#     --annotations /work/sealed/partnr_final/annotations.yaml --out /work/sealed/partnr_final
- id: final-tp-133
  file: 300_temporal_train_template.json
  episode: 133
  category: temporal
  furniture: {counter_50: kitchen_0, chair_50: dining_room_0}
  note: "the only living-room table is table_2, where the bat starts"
  props:
    - "room: baseballbat_0 | bedroom_0"
    - "next: baseballbat_0 | chest_of_drawers_0"
    - "on: baseballbat_0 | counter_50"
    - "on: toy_construction_set_0 | table_2"
    - "on: toy_construction_set_0 | chair_50"
  groups: [[0, 1], [2], [3], [4]]
- id: final-sp-14
  file: 300_spatial_train_template.json
  episode: 14
  category: spatial
  furniture: {table_50: kitchen_0}
  props:
    - "on: apple_0 | table_50"
    - "on: candle_holder_0 | table_50"
    - "on: spatula_0 | table_50"
    - "on: sushi_mat_0 | table_50"
    - "cluster: apple_0 | candle_holder_0 | spatula_0 | sushi_mat_0"
- id: final-cf-90
  file: 300_rearrange_train_template.json
  episode: 90
  category: constraint_free
  furniture: {stool_50: bedroom_1}
  note: "the shoes start on a kitchen stool; the phone stand is to stay"
  props:
    - "on: shoe_0 | stool_50"
    - "on: shoe_1 | stool_50"
- id: final-sp-121
  file: 300_spatial_train_template.json
  episode: 121
  category: spatial
  furniture: {table_50: dining_room_0}
  props:
    - "on: lamp_0 | table_50"
    - "on: vase_0 | table_50"
    - "on: ramekin_0 | table_50"
    - "cluster: lamp_0 | vase_0 | ramekin_0"
- id: final-cf-122
  file: 300_rearrange_train_template.json
  episode: 122
  category: constraint_free
  note: "one table, one chair and one counter: the three objects trade places"
  props:
    - "on: kettle_0 | table_3"
    - "on: electronic_cable_0 | chair_4"
    - "on: toy_vehicle_0 | counter_0"
- id: final-tp-293
  file: 300_temporal_train_template.json
  episode: 293
  category: temporal
  furniture: {table_50: dining_room_0, couch_50: living_room_0}
  props:
    - "on: bowl_0 | table_50"
    - "on: spoon_0 | table_50"
    - "on: bowl_0 | couch_50"
    - "on: spoon_0 | couch_50"
    - "next: bowl_0 | spoon_0"
  groups: [[0], [1], [2, 3, 4]]
- id: final-sp-298
  file: 300_spatial_train_template.json
  episode: 298
  category: spatial
  furniture: {table_50: living_room_0}
  props:
    - "on: candle_0 | table_50"
    - "on: candle_holder_0 | table_50"
    - "on: toy_vehicle_0 | table_50"
    - "on: squeezer_0 | table_50"
    - "on: egg_0 | table_50"
    - "cluster: candle_0 | candle_holder_0 | toy_vehicle_0 | squeezer_0 | egg_0"
- id: final-tp-285
  file: 300_temporal_train_template.json
  episode: 285
  category: temporal
  furniture: {table_50: dining_room_0, couch_50: living_room_0}
  props:
    - "on: tomato_0 | table_50"
    - "on: sushi_mat_0 | table_50"
    - "on: tomato_0 | couch_50"
    - "on: sushi_mat_0 | couch_50"
    - "next: tomato_0 | sushi_mat_0"
  groups: [[0], [1], [2, 3, 4]]
- id: final-cf-299
  file: 300_rearrange_train_template.json
  episode: 299
  category: constraint_free
  note: "the only table in a bedroom is table_5"
  props:
    - "on: candle_0 | table_5"
    - "on: plant_container_0 | table_5"
    - "on: toy_vehicle_0 | table_5"
- id: final-sp-102
  file: 300_spatial_train_template.json
  episode: 102
  category: spatial
  furniture: {bedside_table_50: bedroom_1}
  props:
    - "on: candle_0 | counter_0"
    - "on: hand_towel_0 | counter_0"
    - "next: candle_0 | hand_towel_0"
    - "on: spatula_0 | bedside_table_50"
    - "on: c_clamp_0 | bedside_table_50"
  groups: [[0, 1, 2], [3, 4]]
- id: final-tp-97
  file: 300_temporal_train_template.json
  episode: 97
  category: temporal
  furniture: {counter_50: kitchen_0}
  note: "the sampler's cellphone is the phone; the toy vehicle is to stay"
  props:
    - "on: lamp_0 | chest_of_drawers_1"
    - "on: cellphone_0 | chest_of_drawers_1"
    - "on: lamp_0 | counter_50"
    - "on: cellphone_0 | counter_50"
    - "next: lamp_0 | cellphone_0"
  groups: [[0, 1], [2, 3, 4]]
- id: final-cf-91
  file: 300_rearrange_train_template.json
  episode: 91
  category: constraint_free
  furniture: {table_50: living_room_0}
  props:
    - "on: apple_0 | table_50"
    - "on: cellphone_0 | table_50"
    - "on: spatula_0 | table_50"
- id: final-sp-88
  file: 300_spatial_train_template.json
  episode: 88
  category: spatial
  furniture: {table_50: dining_room_0}
  note: "the coffee table is the living-room table_3"
  props:
    - "on: lamp_0 | table_50"
    - "on: vase_0 | table_50"
    - "next: vase_0 | lamp_0"
  groups: [[0], [1, 2]]
- id: final-sp-138
  file: 300_spatial_train_template.json
  episode: 138
  category: spatial
  furniture: {counter_50: entryway_foyer_lobby_0}
  props:
    - "on: spatula_0 | counter_50"
    - "on: c_clamp_0 | counter_50"
    - "next: c_clamp_0 | spatula_0"
  groups: [[0], [1, 2]]
- id: final-cf-20
  file: 300_rearrange_train_template.json
  episode: 20
  category: constraint_free
  furniture: {toilet_50: bathroom_0, toilet_51: bathroom_0}
  note: "any toilet for each; cleaning the floors is the speaker's own plan"
  props:
    - "on: lamp_0 | toilet_50 toilet_51"
    - "on: hard_drive_0 | toilet_50 toilet_51"
- id: final-sp-303
  file: 300_spatial_train_template.json
  episode: 303
  category: spatial
  furniture: {bed_50: bedroom_2}
  props:
    - "on: stuffed_toy_0 | bed_50"
    - "on: cushion_0 | bed_50"
    - "on: tennis_racquet_0 | bed_50"
    - "on: sponge_0 | bed_50"
    - "cluster: stuffed_toy_0 | cushion_0 | tennis_racquet_0 | sponge_0"
- id: final-tp-27
  file: 300_temporal_train_template.json
  episode: 27
  category: temporal
  furniture: {chest_of_drawers_50: bedroom_0, table_50: living_room_0}
  note: "the plant is the sampled plant container"
  props:
    - "on: plant_container_0 | chest_of_drawers_50"
    - "room: plant_container_0 | living_room_0"
    - "floor: plant_container_0"
    - "next: plant_container_0 | table_50"
  groups: [[0], [1, 2, 3]]
- id: final-cf-22
  file: 300_rearrange_train_template.json
  episode: 22
  category: constraint_free
  rooms: [closet_0]
  note: "the toy car is the sampled toy vehicle"
  props:
    - "room: toy_vehicle_0 | closet_0"
- id: final-cf-149
  file: 300_rearrange_train_template.json
  episode: 149
  category: constraint_free
  furniture: {table_50: dining_room_0}
  props:
    - "on: lamp_0 | table_50"
    - "on: vase_0 | table_50"
    - "on: ramekin_0 | table_50"
    - "on: laptop_stand_0 | table_50"
- id: final-tp-101
  file: 300_temporal_train_template.json
  episode: 101
  category: temporal
  rooms: [living_room_0]
  furniture: {table_50: dining_room_0}
  props:
    - "room: toy_vehicle_0 | living_room_0"
    - "room: toy_food_0 | living_room_0"
    - "room: toy_animal_0 | living_room_0"
    - "on: toy_vehicle_0 | table_50"
    - "on: toy_food_0 | table_50"
    - "on: toy_animal_0 | table_50"
    - "cluster: toy_vehicle_0 | toy_food_0 | toy_animal_0"
  groups: [[0, 1, 2], [3, 4, 5, 6]]
- id: final-tp-4
  file: 300_temporal_train_template.json
  episode: 4
  category: temporal
  furniture: {table_50: living_room_0, couch_50: living_room_0}
  note: "two electronic cables are sampled; 'the electronic cable' is either"
  props:
    - "on: electronic_cable_0 electronic_cable_1 | table_50"
    - "on: android_figure_0 | table_50"
    - "on: lamp_0 | table_50"
    - "on: electronic_cable_0 electronic_cable_1 | couch_50"
    - "on: android_figure_0 | couch_50"
    - "on: lamp_0 | couch_50"
    - "cluster: electronic_cable_0 electronic_cable_1 | android_figure_0 | lamp_0"
  groups: [[0], [1], [2], [3, 4, 5, 6]]
- id: final-cf-16
  file: 300_rearrange_train_template.json
  episode: 16
  category: constraint_free
  furniture: {table_50: living_room_0}
  props:
    - "on: apple_0 | table_50"
    - "on: spatula_0 | table_50"
- id: final-sp-120
  file: 300_spatial_train_template.json
  episode: 120
  category: spatial
  furniture: {table_50: dining_room_0}
  props:
    - "on: spoon_0 | table_50"
    - "on: fork_0 | table_50"
    - "on: knife_0 | table_50"
    - "cluster: spoon_0 | fork_0 | knife_0"
- id: final-tp-290
  file: 300_temporal_train_template.json
  episode: 290
  category: temporal
  furniture: {table_50: bedroom_2, couch_50: living_room_0}
  note: "the plant is the sampled plant container"
  props:
    - "on: plant_container_0 | table_50"
    - "on: plant_saucer_0 | table_50"
    - "on: tomato_0 | table_50"
    - "on: plant_container_0 | couch_50"
    - "on: plant_saucer_0 | couch_50"
    - "on: tomato_0 | couch_50"
    - "cluster: plant_container_0 | plant_saucer_0 | tomato_0"
  groups: [[0, 1, 2], [3, 4, 5, 6]]
- id: final-cf-100
  file: 300_rearrange_train_template.json
  episode: 100
  category: constraint_free
  furniture: {table_50: living_room_0}
  props:
    - "on: toy_vehicle_0 | table_50"
    - "on: toy_food_0 | table_50"
    - "on: stuffed_toy_0 | table_50"
    - "on: toy_construction_set_0 | table_50"
- id: final-sp-97
  file: 300_spatial_train_template.json
  episode: 97
  category: spatial
  note: "the sampler's cellphone is the phone; the toy vehicle is to stay"
  props:
    - "on: lamp_0 | chest_of_drawers_1"
    - "on: cellphone_0 | chest_of_drawers_1"
    - "next: lamp_0 | cellphone_0"
- id: final-cf-27
  file: 300_rearrange_train_template.json
  episode: 27
  category: constraint_free
  furniture: {chest_of_drawers_50: bedroom_0}
  note: "the plant is the sampled plant container"
  props:
    - "on: plant_container_0 | chest_of_drawers_50"
- id: final-tp-269
  file: 300_temporal_train_template.json
  episode: 269
  category: temporal
  furniture: {table_50: dining_room_0, couch_50: living_room_0}
  props:
    - "on: electric_kettle_0 | table_50"
    - "on: kettle_0 | table_50"
    - "on: cushion_0 | couch_50"
    - "on: spoon_0 | couch_50"
    - "next: cushion_0 | spoon_0"
  groups: [[0, 1], [2, 3, 4]]
- id: final-cf-106
  file: 300_rearrange_train_template.json
  episode: 106
  category: constraint_free
  furniture: {coffee_table_50: living_room_0}
  props:
    - "on: toy_vehicle_0 | coffee_table_50"
    - "on: toy_food_0 | coffee_table_50"
    - "on: stuffed_toy_0 | coffee_table_50"
- id: final-sp-117
  file: 300_spatial_train_template.json
  episode: 117
  category: spatial
  furniture: {table_50: dining_room_0}
  props:
    - "on: spatula_0 | table_50"
    - "on: c_clamp_0 | table_50"
    - "on: candle_0 | table_50"
    - "cluster: spatula_0 | c_clamp_0 | candle_0"
- id: final-tp-130
  file: 300_temporal_train_template.json
  episode: 130
  category: temporal
  furniture: {table_50: living_room_0, bed_50: bedroom_0}
  props:
    - "on: spatula_0 | table_50"
    - "on: c_clamp_0 | table_50"
    - "on: hand_towel_0 | table_50"
    - "on: shoe_0 | table_50"
    - "on: spatula_0 | bed_50"
    - "on: c_clamp_0 | bed_50"
    - "on: hand_towel_0 | bed_50"
    - "on: shoe_0 | bed_50"
    - "cluster: spatula_0 | c_clamp_0 | hand_towel_0 | shoe_0"
  groups: [[0, 1, 2, 3], [4, 5, 6, 7, 8]]
- id: final-cf-125
  file: 300_rearrange_train_template.json
  episode: 125
  category: constraint_free
  furniture: {table_50: dining_room_0, nightstand_50: bedroom_0}
  props:
    - "on: lamp_0 | table_50"
    - "on: vase_0 | table_50"
    - "on: toy_food_0 | nightstand_50"
- id: final-sp-273
  file: 300_spatial_train_template.json
  episode: 273
  category: spatial
  furniture: {table_50: dining_room_0}
  props:
    - "on: tomato_0 | table_50"
    - "on: sushi_mat_0 | table_50"
    - "on: stuffed_toy_0 | table_50"
    - "on: toy_fire_truck_0 | table_50"
    - "cluster: tomato_0 | sushi_mat_0 | stuffed_toy_0 | toy_fire_truck_0"
- id: final-tp-257
  file: 300_temporal_train_template.json
  episode: 257
  category: temporal
  rooms: [living_room_0]
  furniture: {bed_50: bedroom_0}
  props:
    - "room: electric_kettle_0 | living_room_0"
    - "room: kettle_0 | living_room_0"
    - "on: electric_kettle_0 | bed_50"
    - "on: kettle_0 | bed_50"
    - "next: electric_kettle_0 | kettle_0"
  groups: [[0], [1], [2, 3, 4]]
- id: final-cf-121
  file: 300_rearrange_train_template.json
  episode: 121
  category: constraint_free
  furniture: {table_50: dining_room_0}
  props:
    - "on: lamp_0 | table_50"
    - "on: vase_0 | table_50"
    - "on: ramekin_0 | table_50"
- id: final-sp-290
  file: 300_spatial_train_template.json
  episode: 290
  category: spatial
  furniture: {table_50: bedroom_2}
  note: "the plant is the sampled plant container"
  props:
    - "on: plant_container_0 | table_50"
    - "on: plant_saucer_0 | table_50"
    - "on: tomato_0 | table_50"
    - "cluster: plant_container_0 | plant_saucer_0 | tomato_0"
- id: final-cf-283
  file: 300_rearrange_train_template.json
  episode: 283
  category: constraint_free
  note: "the only table is the living-room table_2"
  props:
    - "on: toy_vehicle_0 | table_2"
    - "on: toy_food_0 | table_2"
- id: final-sp-134
  file: 300_spatial_train_template.json
  episode: 134
  category: spatial
  furniture: {tv_stand_50: living_room_0}
  props:
    - "on: lamp_0 | tv_stand_50"
    - "on: vase_0 | tv_stand_50"
    - "on: ramekin_0 | tv_stand_50"
    - "on: laptop_0 | tv_stand_50"
    - "next: laptop_0 | lamp_0"
  groups: [[0, 1, 2], [3, 4]]
- id: final-tp-252
  file: 300_temporal_train_template.json
  episode: 252
  category: temporal
  furniture: {table_50: living_room_0, bed_50: bedroom_0}
  note: "the plant is the sampled plant container; the other living-room table is the one it is not on"
  props:
    - "on: vase_0 | table_50"
    - "on: plant_container_0 | table_50"
    - "on: vase_0 | bed_50"
    - "on: plant_container_0 | bed_50"
    - "next: vase_0 | plant_container_0"
  groups: [[0, 1], [2, 3, 4]]
- id: final-cf-36
  file: 300_rearrange_train_template.json
  episode: 36
  category: constraint_free
  rooms: [hallway_0]
  props:
    - "room: electronic_cable_0 | hallway_0"
- id: final-tp-140
  file: 300_temporal_train_template.json
  episode: 140
  category: temporal
  furniture: {table_50: dining_room_0, table_51: bedroom_2}
  props:
    - "on: spatula_0 | table_50"
    - "on: c_clamp_0 | table_50"
    - "on: spatula_0 | table_51"
    - "on: c_clamp_0 | table_51"
    - "on: candle_0 | table_51"
    - "on: hand_towel_0 | table_51"
    - "next: candle_0 | hand_towel_0"
  groups: [[0, 1], [2, 3, 4, 5, 6]]
- id: final-cf-127
  file: 300_rearrange_train_template.json
  episode: 127
  category: constraint_free
  rooms: [bedroom_2]
  note: "the dining table is table_0, the bedroom table table_6; 'another bedroom' is a second one"
  props:
    - "on: electronic_cable_0 | table_0"
    - "room: toy_bee_0 | bedroom_2"
    - "on: lamp_0 | table_6"
- id: final-tp-292
  file: 300_temporal_train_template.json
  episode: 292
  category: temporal
  rooms: [bedroom_0]
  furniture: {couch_50: bedroom_0}
  note: "'the couch' is the bedroom's, where the objects already are"
  props:
    - "room: bowl_0 | bedroom_0"
    - "room: spoon_0 | bedroom_0"
    - "room: apple_0 | bedroom_0"
    - "on: bowl_0 | couch_50"
    - "on: spoon_0 | couch_50"
    - "on: apple_0 | couch_50"
    - "cluster: bowl_0 | spoon_0 | apple_0"
  groups: [[0, 1, 2], [3, 4, 5, 6]]
- id: final-cf-24
  file: 300_rearrange_train_template.json
  episode: 24
  category: constraint_free
  furniture: {counter_50: kitchen_0, fridge_50: kitchen_0}
  props:
    - "on: hat_0 | counter_50"
    - "inside: bottle_0 | fridge_50"
- id: final-cf-112
  file: 300_rearrange_train_template.json
  episode: 112
  category: constraint_free
  furniture: {table_50: dining_room_0}
  props:
    - "on: lamp_0 | table_50"
    - "on: vase_0 | table_50"
    - "on: ramekin_0 | table_50"
- id: final-sp-128
  file: 300_spatial_train_template.json
  episode: 128
  category: spatial
  furniture: {dining_table_50: living_room_0}
  note: "the coffee table is table_1; the dining table is in the living room"
  props:
    - "on: lamp_0 | dining_table_50"
    - "on: vase_0 | dining_table_50"
    - "next: lamp_0 | vase_0"
- id: final-cf-34
  file: 300_rearrange_train_template.json
  episode: 34
  category: constraint_free
  rooms: [garage_0]
  note: "table_3 holds two of the three vases"
  props:
    - "room: vase_1 | garage_0"
    - "room: vase_2 | garage_0"
- id: final-tp-24
  file: 300_temporal_train_template.json
  episode: 24
  category: temporal
  furniture: {chair_50: living_room_0}
  note: "the kitchen table is table_4, with both electronic cables"
  props:
    - "room: hat_0 | living_room_0"
    - "floor: hat_0"
    - "next: hat_0 | chair_50"
    - "on: hat_0 | table_4"
    - "next: hat_0 | electronic_cable_0 electronic_cable_1"
  groups: [[0, 1, 2], [3, 4]]
- id: final-sp-96
  file: 300_spatial_train_template.json
  episode: 96
  category: spatial
  furniture: {table_50: dining_room_0}
  props:
    - "on: lamp_0 | table_50"
    - "on: vase_0 | table_50"
    - "next: vase_0 | lamp_0"
  groups: [[0], [1, 2]]
- id: final-tp-106
  file: 300_temporal_train_template.json
  episode: 106
  category: temporal
  rooms: [living_room_0]
  furniture: {chair_50: dining_room_0}
  props:
    - "room: toy_vehicle_0 | living_room_0"
    - "room: toy_food_0 | living_room_0"
    - "room: stuffed_toy_0 | living_room_0"
    - "on: toy_vehicle_0 | chair_50"
    - "on: toy_food_0 | chair_50"
    - "on: stuffed_toy_0 | chair_50"
    - "cluster: toy_vehicle_0 | toy_food_0 | stuffed_toy_0"
  groups: [[0, 1, 2], [3, 4, 5, 6]]
- id: final-sp-284
  file: 300_spatial_train_template.json
  episode: 284
  category: spatial
  furniture: {table_50: bedroom_0}
  props:
    - "on: apple_0 | table_50"
    - "on: sushi_mat_0 | table_50"
    - "on: toy_food_0 | table_50"
    - "on: pitcher_0 | table_50"
    - "cluster: apple_0 | sushi_mat_0 | toy_food_0 | pitcher_0"
- id: final-cf-260
  file: 300_rearrange_train_template.json
  episode: 260
  category: constraint_free
  furniture: {table_50: living_room_0}
  note: "'spoons' are both sampled spoons"
  props:
    - "on: electric_kettle_0 | table_50"
    - "on: kettle_0 | table_50"
    - "on: spoon_0 | table_50"
    - "on: spoon_1 | table_50"
- id: final-tp-284
  file: 300_temporal_train_template.json
  episode: 284
  category: temporal
  rooms: [bedroom_0]
  furniture: {couch_50: living_room_0}
  props:
    - "room: apple_0 | bedroom_0"
    - "room: sushi_mat_0 | bedroom_0"
    - "room: toy_food_0 | bedroom_0"
    - "room: pitcher_0 | bedroom_0"
    - "on: apple_0 | couch_50"
    - "on: sushi_mat_0 | couch_50"
    - "on: toy_food_0 | couch_50"
    - "on: pitcher_0 | couch_50"
    - "cluster: apple_0 | sushi_mat_0 | toy_food_0 | pitcher_0"
  groups: [[0, 1, 2, 3], [4, 5, 6, 7, 8]]
- id: final-cf-26
  file: 300_rearrange_train_template.json
  episode: 26
  category: constraint_free
  rooms: [living_room_0]
  props:
    - "room: plate_0 | living_room_0"
    - "room: bowl_0 | living_room_0"
- id: final-sp-149
  file: 300_spatial_train_template.json
  episode: 149
  category: spatial
  furniture: {table_50: dining_room_0}
  props:
    - "on: lamp_0 | table_50"
    - "on: vase_0 | table_50"
    - "on: ramekin_0 | table_50"
    - "on: laptop_stand_0 | table_50"
    - "cluster: lamp_0 | vase_0 | ramekin_0 | laptop_stand_0"
- id: final-cf-25
  file: 300_rearrange_train_template.json
  episode: 25
  category: constraint_free
  furniture: {couch_50: living_room_0}
  note: "the plant is the sampled plant container"
  props:
    - "on: cushion_0 | couch_50"
    - "on: plant_container_0 | couch_50"
- id: final-cf-275
  file: 300_rearrange_train_template.json
  episode: 275
  category: constraint_free
  furniture: {table_50: living_room_0}
  props:
    - "on: candle_0 | table_50"
    - "on: toy_vehicle_0 | table_50"
    - "on: squeezer_0 | table_50"
    - "on: egg_0 | table_50"
    - "on: stuffed_toy_0 | table_50"
- id: final-cf-5
  file: 300_rearrange_train_template.json
  episode: 5
  category: constraint_free
  furniture: {cabinet_50: kitchen_0}
  props:
    - "inside: toy_food_0 | cabinet_50"
    - "inside: toy_food_1 | cabinet_50"
    - "inside: toy_food_2 | cabinet_50"
- id: final-cf-8
  file: 300_rearrange_train_template.json
  episode: 8
  category: constraint_free
  furniture: {stool_50: kitchen_0, stool_51: kitchen_0}
  note: "'stools': any kitchen stool for each"
  props:
    - "on: toy_animal_0 | stool_50 stool_51"
    - "on: toy_animal_1 | stool_50 stool_51"
- id: final-cf-111
  file: 300_rearrange_train_template.json
  episode: 111
  category: constraint_free
  props:
    - "on: spatula_0 | table_6"
    - "on: c_clamp_0 | chest_of_drawers_1"
