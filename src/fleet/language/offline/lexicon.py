"""Words the offline parser knows: verbs and the skills they imply, rooms, furniture, objects,
ordering words and fillers. Multi-word names are written with spaces; ids use underscores."""

from __future__ import annotations

import re

#: verb -> action kind. Kinds map to skills in the parser.
VERBS: dict[str, str] = {
    **{v: "move" for v in (
        "move", "bring", "take", "put", "place", "carry", "relocate", "set", "arrange", "return",
        "transfer", "store", "position", "organize", "gather", "get", "keep", "deliver", "stow",
        "pick", "grab", "fetch", "collect", "shift", "leave",
    )},
    **{v: "clean" for v in ("clean", "wash", "wipe", "dust", "rinse", "scrub")},
    "fill": "fill",
    "open": "open",
    "close": "close",
    **{v: "inspect" for v in ("inspect", "characterize", "characterise", "check", "scan", "examine", "survey", "analyse", "analyze",
                              "assess", "image", "photograph", "observe", "investigate")},
    **{v: "report" for v in ("report", "summarize", "summarise", "write", "document", "compile")},
    **{v: "navigate" for v in ("go", "navigate", "patrol", "visit", "drive", "walk", "head", "proceed", "travel", "fly")},
    **{v: "advance" for v in ("advance", "leapfrog", "leap-frog", "bound", "traverse", "progress")},
}
#: "turn on", "switch off", "power on" and friends (the particle may follow the object).
POWER_VERBS = ("turn", "switch", "power")

#: verb forms seen in text -> base verb.
VERB_FORMS: dict[str, str] = {}
for _v in list(VERBS) + list(POWER_VERBS):
    for _f in (_v, _v + "s", _v + "ing", _v + "ed", _v + "d"):
        VERB_FORMS.setdefault(_f, _v)
VERB_FORMS.update({
    "placing": "place", "moving": "move", "taking": "take", "putting": "put", "bringing": "bring",
    "setting": "set", "arranging": "arrange", "storing": "store", "cleaning": "clean",
    "washing": "wash", "filling": "fill", "turning": "turn", "carried": "carry",
    "characterizing": "characterize", "relocating": "relocate", "dusting": "dust",
    "wiping": "wipe", "advancing": "advance", "scanning": "scan", "inspecting": "inspect",
    "leapfrogging": "leapfrog", "writing": "write", "wrote": "write", "examining": "examine",
    "checking": "check", "surveying": "survey", "went": "go", "goes": "go", "headed": "head",
})

#: two-word verbs and noun phrases that stand for a verb: rewritten before the verb look-up.
PHRASAL: tuple[tuple[str, str], ...] = (
    (r"^(?:take|have|get) a (?:close |closer |quick |good )?look (?:at|over)\b", "inspect"),
    (r"^look (?:at|over|into)\b", "inspect"),
    (r"^check (?:out|on|up on)\b", "inspect"),
    (r"^(?:pick up|pick|grab|fetch|collect)\b", "take"),
    (r"^(?:put|pour|add) (?:some |a little )?water (?:in|into)\b", "fill"),
    (r"^give (.+?) an? (?:good |quick |thorough |proper |nice )?(?:clean|wash|wipe|scrub|rinse|dusting)$", r"clean \1"),
    (r"^(?:move|go|head|drive|walk|push) (?:forward|ahead|onward|onwards|up|down)\b", "advance"),
    (r"^(?:make|do|write up|draw up|put together|prepare|produce|create|send|give|deliver|generate|file|submit|provide) "
     r"(?=(?:an? |the |one |a single )?(?:final |short |brief |separate |combined |joint |fused |written )?(?:report|summary|write-up)s?\b)", "write"),
)

ROOMS: dict[str, str] = {
    # phrase -> room class (PARTNR region names)
    "living room": "living_room", "lounge room": "living_room", "lounge": "living_room",
    "bedroom": "bedroom", "bed room": "bedroom", "kitchen": "kitchen", "dining room": "dining_room",
    "hallway": "hallway", "hall": "hallway", "bathroom": "bathroom", "garage": "garage",
    "laundry room": "laundryroom/mudroom", "laundryroom": "laundryroom/mudroom", "mudroom": "laundryroom/mudroom",
    "mud room": "laundryroom/mudroom", "entryway": "entryway/foyer/lobby", "foyer": "entryway/foyer/lobby",
    "lobby": "entryway/foyer/lobby", "entrance": "entryway/foyer/lobby", "office": "office",
    "study": "office", "closet": "closet", "porch": "porch", "balcony": "balcony", "basement": "basement",
    "workout room": "workout_room", "rec room": "rec_room", "tv room": "tv",
    "entryway/foyer/lobby": "entryway/foyer/lobby", "laundary room": "laundryroom/mudroom", "livingroom": "living_room", "diningroom": "dining_room", "laundryroom/mudroom": "laundryroom/mudroom",
}

#: furniture phrase -> (class, qualifier). The qualifier narrows nothing in the symbolic world but
#: is kept in descriptions.
FURNITURE: dict[str, tuple[str, str]] = {
    "table": ("table", ""), "bedside table": ("table", "bedside"), "nightstand": ("table", "bedside"),
    "night stand": ("table", "bedside"), "dining table": ("table", "dining"), "dinner table": ("table", "dining"),
    "coffee table": ("table", "coffee"), "side table": ("table", "side"), "desk": ("table", "desk"),
    "glass table": ("table", "glass"), "end table": ("table", "end"), "tv stand": ("table", "tv"), "stand": ("table", "stand"), "sofa table": ("table", "sofa"),
    "console table": ("table", "console"),
    "counter": ("counter", ""), "countertop": ("counter", ""), "counters": ("counter", ""),
    "kitchen island": ("counter", "island"), "island": ("counter", "island"),
    "chest of drawers": ("chest_of_drawers", ""), "dresser": ("chest_of_drawers", "dresser"),
    "drawers": ("chest_of_drawers", ""), "drawer": ("chest_of_drawers", ""),
    "chair": ("chair", ""), "armchair": ("chair", "arm"), "stool": ("stool", ""), "bench": ("bench", ""),
    "couch": ("couch", ""), "sofa": ("couch", ""), "cabinet": ("cabinet", ""), "cupboard": ("cabinet", ""),
    "shelves": ("shelves", ""), "shelf": ("shelves", ""), "bookshelf": ("shelves", "book"),
    "bookcase": ("shelves", "book"), "closet shelves": ("shelves", "closet"), "bed": ("bed", ""),
    "fridge": ("fridge", ""), "refrigerator": ("fridge", ""), "sink": ("sink", ""),
    "washing machine": ("washer_dryer", ""), "washer": ("washer_dryer", ""), "oven": ("oven", ""),
    "stove": ("stove", ""), "toilet": ("toilet", ""), "bathtub": ("bathtub", ""), "tub": ("bathtub", ""),
    "filing cabinet": ("filing_cabinet", ""), "wardrobe": ("wardrobe", ""), "ottoman": ("ottoman", ""),
    "floor": ("floor", ""),
}
#: furniture qualifiers that say which kind of room the piece stands in
QUALIFIER_ROOMS: dict[str, str] = {"dining": "dining_room", "bedside": "bedroom", "coffee": "living_room", "sofa": "living_room",
                                   "tv": "living_room", "console": "living_room", "desk": "office"}
#: furniture classes that hold things inside (place ... within).
CONTAINERS = frozenset({"cabinet", "fridge", "chest_of_drawers", "wardrobe", "filing_cabinet", "washer_dryer", "oven"})
#: containers whose top is the usual place: "to the chest of drawers" is on top, "into it" is within
TOPPED_CONTAINERS = frozenset({"chest_of_drawers"})

#: object phrases the world may not spell as its class (phrase -> class).
OBJECT_ALIASES: dict[str, str] = {
    "phone": "cellphone", "cell phone": "cellphone", "mobile phone": "cellphone", "smartphone": "cellphone",
    "mouse pad": "mouse_pad", "mousepad": "mouse_pad", "baseball bat": "baseballbat",
    "toy fruit": "toy_fruits", "toy fruits": "toy_fruits", "plant": "plant_container",
    "plants": "plant_container", "potted plant": "plant_container", "plant pot": "plant_container",
    "toy car": "toy_vehicle", "toy truck": "toy_vehicle", "water bottle": "bottle",
    "cable": "electronic_cable", "charger": "electronic_cable", "kettles": "kettle",
    "glasses": "glass", "eyeglasses": "spectacles", "tennis racket": "tennis_racquet",
    "frame": "picture_frame", "photo frame": "picture_frame", "towel": "hand_towel|bath_towel",
    "dishes": "plate|bowl", "mug": "cup", "mugs": "cup", "shoes": "shoe", "clamp": "c-clamp",
    "figurine": "action_figure", "soap": "soap_dispenser", "toy food items": "toy_food",
    "food items": "toy_food", "toy foods": "toy_food", "teddy bear": "stuffed_toy", "stuffed animal": "stuffed_toy",
    "plant containers": "plant_container", "plant saucer": "plant_saucer",
}

#: words for a group of classes: every object of all of them ("the dishes": plates, bowls and cups).
OBJECT_GROUPS: dict[str, tuple[str, ...]] = {
    "dishes": ("plate", "bowl", "cup", "glass", "mug"), "dirty dishes": ("plate", "bowl", "cup", "glass", "mug"),
    "dishware": ("plate", "bowl", "cup", "glass", "mug"), "cutlery": ("fork", "knife", "spoon"),
    "silverware": ("fork", "knife", "spoon"), "utensils": ("fork", "knife", "spoon", "spatula", "ladle"),
}

#: toys whose class name does not start with "toy" ("all the toys" includes them)
TOY_CLASSES = frozenset({"action_figure", "android_figure", "stuffed_toy", "doll", "board_game", "teddy_bear"})
#: objects the parser recognises without a world (PARTNR's object classes, and the trial's).
KNOWN_OBJECTS: tuple[str, ...] = (
    "action_figure", "android_figure", "apple", "backpack", "baseballbat", "basket", "bath_towel",
    "board_game", "book", "bottle", "bowl", "bread", "c-clamp", "can", "candle", "candle_holder",
    "carrying_case", "casserole", "cellphone", "clock", "credit_card", "cup", "cushion", "doll",
    "dumbbell", "egg", "electric_kettle", "electronic_cable", "file_sorter", "folder", "fork", "glass",
    "hammer", "hand_towel", "hard_drive", "hat", "helmet", "jug", "kettle", "knife", "ladle", "lamp",
    "laptop", "laptop_cover", "laptop_stand", "milk_frother_cup", "mouse_pad", "pencil_case",
    "phone_stand", "picture_frame", "pitcher", "plant_container", "plant_saucer", "plate", "ramekin",
    "scissors", "screwdriver", "shoe", "soap_dispenser", "spatula", "spectacles", "sponge", "spoon",
    "spray_bottle", "squeezer", "statue", "stuffed_toy", "sushi_mat", "teapot", "tennis_racquet",
    "tomato", "toy_airplane", "toy_animal", "toy_bee", "toy_cactus", "toy_construction_set",
    "toy_fire_truck", "toy_food", "toy_fruits", "toy_pineapple", "toy_swing", "toy_vehicle", "tray",
    "vase", "watch", "potato", "vase", "soy_sauce_dish", "salt_shaker", "pepper_shaker", "toy",
)

NUMBERS: dict[str, int] = {
    "one": 1, "a": 1, "an": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
    "eight": 8, "nine": 9, "ten": 10, "both": 2, "a pair of": 2, "pair of": 2, "couple of": 2, "a couple of": 2,
}

#: words before a noun that carry no meaning for grounding.
DETERMINERS = frozenset({
    "the", "my", "our", "your", "its", "their", "these", "those", "this", "that", "some", "his", "her",
    "any", "of", "also", "current", "respective", "same", "remaining", "rest", "items", "item",
    "dirty", "clean", "empty", "filled", "full", "used", "various", "different", "small", "big",
    "large", "little", "nearby", "old", "favorite", "favourite",
})
#: "another table", "a new table", "the other couch": a different instance than before.
ANOTHER = frozenset({"another", "other", "new", "different", "second", "separate", "next"})
ALL_WORDS = ("all of the", "all the", "all of", "all", "each of the", "each of", "every", "each")

PRONOUNS = frozenset({"it", "them", "they", "those", "these", "both", "all", "everything", "each", "one"})

#: sentence openers meaning "this comes after what was said before".
ORDER_AFTER = ("after that", "afterwards", "afterward", "then", "next", "finally", "lastly",
               "once done", "when done", "once that is done", "when you are done", "after this",
               "subsequently", "and then", "later", "after all this", "after all that", "after that is done",
               "after everything", "once everything is done", "last of all", "last", "once that's done", "after that's done", "when everything is done", "in the end", "at the end")
ORDER_FIRST = ("first of all", "first", "to start", "to start with", "to begin", "to begin with", "begin by", "start by", "firstly",
               "before anything else", "first things first")
ORDER_ALSO = ("also", "additionally", "in addition", "and", "meanwhile", "at the same time", "simultaneously")

#: polite or framing openers that precede the actual verb.
FILLERS = (
    "help me to", "help me", "let me", "please", "can you", "could you", "can we", "could we", "would you",
    "let's", "lets", "let us", "i want you to", "i need you to", "i'd like you to", "we need to",
    "i want to", "i need to", "go ahead and", "you should", "you can", "kindly", "now",
    "make sure to", "make sure you", "be sure to", "remember to", "don't forget to", "do not forget to", "try to",
)

#: whole sentences that frame the job without adding any task ("Help me prepare a snack.").
FRAMING = re.compile(
    r"^(?:help me |let's |lets |let us |i want to |i'd like to |we need to |please |time to )?"
    r"(?:prepare|set up|setup|create|make|get ready|tidy|tidy up|clean up|declutter|organize|organise|"
    r"rearrange|reorganize|change|do|have|start|get|plan|decorate|refresh|spruce up|move things|move some|"
    r"move these|exchange|swap|redecorate|prep|help|give)\b"
)

SPACE = re.compile(r"\s+")


def slug(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "_", text.lower()).strip("_")


#: plurals no suffix rule gives (multi-word names with their head noun inside)
IRREGULAR_PLURALS: dict[str, str] = {"chest of drawers": "chests of drawers", "shelves": "shelves", "glass": "glasses"}


def plural(words: str) -> str:
    """The plural of a name written with spaces ("picture frame" -> "picture frames"); a name that
    already ends in a plural "s" ("scissors", "toy fruits") is its own plural."""
    if words in IRREGULAR_PLURALS:
        return IRREGULAR_PLURALS[words]
    if words.endswith(("ss", "x", "ch", "sh")):
        return words + "es"
    if words.endswith("s"):
        return words
    if words.endswith("y") and not words.endswith(("ay", "ey", "oy", "uy")):
        return words[:-1] + "ies"
    if words.endswith("o") and not words.endswith(("oo", "eo", "io")):
        return words + "es"
    return words + "s"


def singular(word: str) -> str:
    """A crude English singular for lexicon look-ups (benches -> bench, shelves stays)."""
    if word in ("shelves", "scissors", "glasses", "spectacles", "toy_fruits", "dishes", "drawers", "counters"):
        return word
    for suffix, repl in (("ies", "y"), ("ches", "ch"), ("shes", "sh"), ("xes", "x"), ("oes", "o"), ("ses", "s")):
        if word.endswith(suffix) and len(word) > len(suffix) + 1:
            return word[: -len(suffix)] + repl
    if word.endswith("s") and not word.endswith("ss") and len(word) > 3:
        return word[:-1]
    return word
