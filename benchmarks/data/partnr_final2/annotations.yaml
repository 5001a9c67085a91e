# A second final PARTNR sample (fleet "final2" set): training instructions disjoint from partnr_dev,
# partnr_fresh, partnr_fresh2, partnr_fresh3, partnr_final, the parser hand checks and every
# earlier skip list. Annotated from the instructions' meaning without reading the parser, its tests
# or its documentation, and without running the parser or `fleet bench partnr` on these episodes.
# Same format and protocol as benchmarks/data/partnr_dev/annotations.yaml (docs/evaluation.md
# section 5). It was kept outside the repository, sealed, until it was measured once at commit
# f70edee (docs/results.md); it is in the repository since, and anything tuned on it later is tuned
# on it.
#
# Selection (fixed before reading any instruction): the seeded walk of
#   python benchmarks/scripts/partnr_candidates.py --data DIR --seed 5
# (DIR = PARTNR's instruction templates), with the ids partnr_fresh3 and partnr_final annotated or
# read and skipped (named in their annotations.yaml) also dropped, since the script predates them.
# Those two sets read exactly walk positions 0-201 of the seed-3 walk, so only 20 training
# instructions are left unused, all from the rearrange file (no spatial, temporal or object-state
# instruction is left). All 20 were read in seed-5 walk order; the 10 the protocol accepts make
# this set (the set is short of 60 because the pool is exhausted, not by choice). As in the earlier
# sets, a rearrange-file instruction is labelled constraint-free and skipped if its text needs a
# spatial or temporal relation.
#
# Candidates read and skipped (k = order among the unused, pos = position in the script's seed-5
# walk; file episode: reason):
#   k0 pos 27 rearrange 129 ("another living room table" for the lamp and the vase, on two
#     different living-room tables: which one? the ramekin already on the dining table)
#   k3 pos 66 rearrange 134 ("different tables": the lamp, vase and ramekin already are on three
#     different tables)
#   k7 pos 108 rearrange 114 ("another table" with no room and no second table)
#   k8 pos 111 rearrange 286 (contradicts the samplers: the lamp lies on the bed, not on "the chest
#     of drawers", and the others are on two chests of drawers)
#   k9 pos 144 rearrange 99 ("the table" in the living room: two living-room tables, table_2 and table_3)
#   k10 pos 171 rearrange 301 ("another bed", "another chest of drawers": which?)
#   k11 pos 180 rearrange 135, k14 pos 210 rearrange 105 ("a new table")
#   k12 pos 194 rearrange 11 ("toy food" with two sampled: one or both?)
#   k18 pos 216 rearrange 2 (needs two next-to relations: spatial filed as rearrange)
#
# Build and check (every oracle trace replays to success, nothing holds at step 0):
#   fleet bench build-set annotations.yaml --out partnr_final2
- id: final2-cf-14
  file: 300_rearrange_train_template.json
  episode: 14
  category: constraint_free
  furniture: {table_50: kitchen_0}
  props:
    - "on: apple_0 | table_50"
    - "on: candle_holder_0 | table_50"
    - "on: spatula_0 | table_50"
    - "on: sushi_mat_0 | table_50"
- id: final2-cf-300
  file: 300_rearrange_train_template.json
  episode: 300
  category: constraint_free
  furniture: {table_50: bedroom_2}
  note: "'the table' of the bedroom being prepared; one of each class is sampled"
  props:
    - "on: plant_container_0 | table_50"
    - "on: stuffed_toy_0 | table_50"
    - "on: cushion_0 | table_50"
    - "on: sushi_mat_0 | table_50"
- id: final2-cf-273
  file: 300_rearrange_train_template.json
  episode: 273
  category: constraint_free
  furniture: {table_50: dining_room_0}
  props:
    - "on: tomato_0 | table_50"
    - "on: sushi_mat_0 | table_50"
    - "on: stuffed_toy_0 | table_50"
    - "on: toy_fire_truck_0 | table_50"
- id: final2-cf-87
  file: 300_rearrange_train_template.json
  episode: 87
  category: constraint_free
  furniture: {coffee_table_50: living_room_0}
  note: "no sampler names a coffee table; the vase is not asked for"
  props:
    - "on: lamp_0 | coffee_table_50"
    - "on: ramekin_0 | coffee_table_50"
    - "on: laptop_stand_0 | coffee_table_50"
- id: final2-cf-19
  file: 300_rearrange_train_template.json
  episode: 19
  category: constraint_free
  furniture: {wardrobe_50: bedroom_0}
  note: "'both in my wardrobe': the bedroom's wardrobe"
  props:
    - "inside: laptop_0 | wardrobe_50"
    - "inside: lamp_0 | wardrobe_50"
- id: final2-cf-102
  file: 300_rearrange_train_template.json
  episode: 102
  category: constraint_free
  furniture: {bedside_table_50: bedroom_1}
  note: "the only bedroom is bedroom_1; no sampler names a bedside table"
  props:
    - "room: candle_0 | kitchen_0"
    - "room: hand_towel_0 | kitchen_0"
    - "on: spatula_0 | bedside_table_50"
    - "on: c_clamp_0 | bedside_table_50"
- id: final2-cf-293
  file: 300_rearrange_train_template.json
  episode: 293
  category: constraint_free
  furniture: {table_50: dining_room_0}
  note: "the coffee table is the living-room table_3 the bowl and spoon start on"
  props:
    - "on: bowl_0 | table_50"
    - "on: spoon_0 | table_50"
- id: final2-cf-278
  file: 300_rearrange_train_template.json
  episode: 278
  category: constraint_free
  furniture: {bed_50: bedroom_2}
  props:
    - "on: stuffed_toy_0 | bed_50"
    - "on: lamp_0 | bed_50"
    - "on: plant_container_0 | bed_50"
    - "on: bowl_0 | bed_50"
- id: final2-cf-119
  file: 300_rearrange_train_template.json
  episode: 119
  category: constraint_free
  furniture: {table_50: dining_room_0}
  props:
    - "on: lamp_0 | table_50"
    - "on: vase_0 | table_50"
    - "on: ramekin_0 | table_50"
- id: final2-cf-269
  file: 300_rearrange_train_template.json
  episode: 269
  category: constraint_free
  furniture: {table_50: living_room_0}
  props:
    - "on: electric_kettle_0 | table_50"
    - "on: kettle_0 | table_50"
    - "room: cushion_0 | living_room_0"
    - "room: spoon_0 | living_room_0"
