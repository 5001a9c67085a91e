# Two bedrooms, each with a chest of drawers and a table, for tests/language/test_move_lists.py.
rooms:
  - {id: hallway_0, xy: [0, 0]}
  - {id: bedroom_0, xy: [6, 0]}
  - {id: bedroom_1, xy: [0, 6]}
  - {id: dining_room_0, xy: [6, 6]}
doors: [[hallway_0, bedroom_0], [hallway_0, bedroom_1], [hallway_0, dining_room_0]]
furniture:
  - {id: chest_of_drawers_0, class: chest_of_drawers, room: bedroom_0, openable: true, is_open: false}
  - {id: table_0, class: table, room: bedroom_0}
  - {id: chest_of_drawers_1, class: chest_of_drawers, room: bedroom_1, openable: true, is_open: false}
  - {id: table_1, class: table, room: dining_room_0}
  - {id: cabinet_0, class: cabinet, room: dining_room_0, openable: true, is_open: false}
  - {id: chair_0, class: chair, room: bedroom_0}
  - {id: chair_1, class: chair, room: dining_room_0}
  - {id: shelves_0, class: shelves, room: hallway_0}
objects:
  - {id: toy_bee_0, class: toy_bee, "on": chest_of_drawers_0}
  - {id: vase_0, class: vase, "on": table_0}
  - {id: candle_0, class: candle, "on": table_0}
  - {id: bowl_0, class: bowl, "on": table_1}
  - {id: teapot_0, class: teapot, "on": table_1}
  - {id: hat_0, class: hat, "on": chair_0}
  - {id: toy_food_0, class: toy_food, "on": shelves_0}
  - {id: toy_food_1, class: toy_food, "on": shelves_0}
