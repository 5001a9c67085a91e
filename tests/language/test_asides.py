"""Asides: everyday words around a request ("my boss asked", "sorry", "lol", "the weather is
lovely") are remarks of the reading, not refusals; a word that could change the task graph in the
same run still refuses it. The list of aside words is held apart from every word the parser reads."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

from fleet.language import build_mission
from fleet.language.offline import asides
from fleet.language.offline.senses import SENSE_INSTRUMENTS, SENSE_MODIFIERS, SENSE_NOUNS, SENSE_QUALIFIERS, SENSE_VERBS
from fleet.language.offline.typos import distance
from fleet.language.offline.vocabulary import inspect_noun_forms, inspect_verb_forms, noun_forms, verb_forms
from fleet.language.offline.words import CONSTRAINT_WORDS, FUNCTION_WORDS, Words
from tests.language.houses import TEAMS
from tests.language.test_frame_meaning import CROSS_TEAM, LEAP_TEAM, refused
from tests.language.test_frame_meaning import read as tasks

OFFLINE = Path(asides.__file__).parent
ALL_FOUR = {"thermal_poi_1": [], "thermal_poi_2": [], "visual_poi_1": [], "visual_poi_2": []}

#: words that could change a graph, by concept, written for this test: none may be an aside
_DANGEROUS_BASES = {
    "negation": "not no never nor neither none nobody nothing nowhere without except unless instead skip omit drop cancel forget "
                "ignore exclude nope nah",
    "quantity": "one two three four five six seven eight nine ten eleven twelve twenty thirty forty fifty hundred dozen couple pair "
                "single double twice half third quarter few several many much more most less least lot lots bit plenty enough "
                "extra another additional some every all etc",
    "order": "first second last next then before after until till while during once when whenever wait later earlier soon "
             "meanwhile start begin finish end stop pause halt resume continue repeat again already yet still precede follow "
             "commence conclude prior previous afterwards early late quick slow fast hurry rush sequence order turn alternate",
    "time": "time moment minute hour day week month year today tomorrow tonight morning afternoon evening noon midnight lunch "
            "breakfast dinner deadline schedule",
    "space": "near close far beside together apart alone share room space tight crowd block occupy parallel same separate "
             "collide bump touch meet overlap clash busy free empty full spare wide narrow",
    "permission": "allow allowed permit permitted okay acceptable fine-to-share optional required require need must mandatory "
                  "necessary essential forbid forbidden ban banned prohibit prohibited approve approval admit grant let rule "
                  "policy limit restriction constraint yes yeah yep yup sure",
    "condition": "if whether provided assuming case event condition depend depends",
    "place": "left right front back behind ahead forward backward up down inside outside indoors outdoors north south east west "
             "top bottom side corner middle centre center edge lane corridor hallway door gate wall floor ground area zone "
             "region place spot point room lab office building site target location station base home dock garage yard "
             "garden street road path route way",
    "robot": "robot spot dog bot rover drone machine unit agent team pair leg arm camera cam sensor lens battery motor wheel "
             "body head eye partner buddy mate twin sibling sister brother colleague companion counterpart peer teammate "
             "friend assistant helper leader follower alpha bravo charlie delta",
    "sense": "see look watch view film record photo picture image video heat warm hot cold cool temperature light dark bright "
             "shadow colour color sound noise smell touch feel sense measure read scan check inspect survey sample detect",
    "action": "go move walk run drive travel visit head return come leave stay stand sit hold carry bring take put place send "
              "fetch give open close clean fill turn switch push pull lift drop help assist support guard cover handle serve "
              "work do make use try test show tell explain describe answer ask report play",
    "reference": "it them they this that these those he she him her his its their other others same each both either any "
                 "whichever whatever ones someone anyone everyone something anything everything",
    "disapproval": "hate dislike loathe detest dread regret blame complain bad worse worst terrible awful horrible pointless "
                   "useless needless unnecessary silly stupid ridiculous absurd annoying boring worried afraid scared "
                   "upset angry unhappy sad unfortunately sadly jk kidding joking joke",
    "look": "big small little large tiny huge tall short long red blue green yellow black white grey gray orange purple pink "
            "brown round square old new young fresh wet dry icy frozen snow sun metal wooden plastic glass heavy",
}


def _forms(base: str) -> set[str]:
    return {base} if len(base) < 3 else noun_forms(base) | verb_forms(base)


DANGEROUS = frozenset(f for words in _DANGEROUS_BASES.values() for base in words.split() for f in _forms(base))
#: the words a misspelling could turn into an aside and so drop in silence (a number, an order,
#: a negation, a reference): "five" typed as "fine", "then" as "teen", "near" as "dear"
_MISSPELLABLE = frozenset(CONSTRAINT_WORDS | {w for k in ("negation", "quantity", "order", "reference", "space")
                                              for w in _DANGEROUS_BASES[k].split()})


def _words_of_strings(path: Path) -> set[str]:
    """The words in a module's string constants (not its docstrings or messages): its vocabulary."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    docs = {id(n.body[0].value) for n in ast.walk(tree)
            if isinstance(n, (ast.Module, ast.ClassDef, ast.FunctionDef)) and n.body and isinstance(n.body[0], ast.Expr)}
    messages = {id(c) for n in ast.walk(tree) if isinstance(n, ast.JoinedStr) for c in n.values}
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and isinstance(node.value, str) and id(node) not in docs | messages:
            out |= set(re.findall(r"[a-z][a-z'-]*[a-z]|[a-z]", node.value.lower()))
    return out


#: the modules whose strings are what the parser reads: senses, lexicons, places, rules, orders,
#: robots, the advance and the typo vocabulary (the remarks and the courtesy fillers are left out:
#: they are asides of their own)
_VOCABULARY_MODULES = ("senses.py", "vocabulary.py", "lexicon.py", "places.py", "place_facts.py", "constraints.py",
                       "exclusivity.py", "aliases.py", "descriptions.py", "typos.py", "text.py", "parser.py",
                       "frames/lexicon.py", "leapfrog/lexicon.py", "leapfrog/robots.py", "leapfrog/manner.py")


def parser_vocabulary() -> set[str]:
    out = set(CONSTRAINT_WORDS) | inspect_verb_forms() | inspect_noun_forms() | set(SENSE_QUALIFIERS)
    for table in (SENSE_MODIFIERS, SENSE_NOUNS, SENSE_VERBS, SENSE_INSTRUMENTS):
        out |= {w for ws in table.values() for w in ws}
    for name in _VOCABULARY_MODULES:
        out |= _words_of_strings(OFFLINE / name)
    for team in TEAMS.glob("*.yaml"):  # robot ids and profiles, place names and descriptions
        out |= set(re.findall(r"[a-z]+", team.read_text(encoding="utf-8").lower()))
    return out


def test_the_list_is_large_and_grouped() -> None:
    assert len(asides.aside_words()) >= 2000
    assert {"people", "chat", "courtesy", "feelings", "weather", "office"} <= set(asides.groups())


def test_no_aside_is_a_constraint_function_or_dangerous_word() -> None:
    words = asides.aside_words()
    assert not words & CONSTRAINT_WORDS
    assert not words & FUNCTION_WORDS, "a function word is never reported anyway"
    assert not words & DANGEROUS


#: words the parser reads only inside a phrase whose other words are never asides ("first things
#: first", "knock things over", "it would be great if")
_READ_IN_PHRASES_ONLY = frozenset({"thing", "things", "great", "kind", "happy", "comfortable",  # ("happy with", "comfortable with": a permission phrase)
                                   "firm", "wish", "suggestion",  # ("treat that as a firm rule, not a wish": how firm a rule is)
                                   "published"})  # ("as in the published trial": the rule as the paper had it)


def test_no_aside_is_a_word_the_parser_reads() -> None:
    assert sorted(asides.aside_words() & parser_vocabulary() - _READ_IN_PHRASES_ONLY) == []


def test_no_aside_is_a_misspelling_of_a_meaningful_word() -> None:
    """A typo can make a real word: an aside is never one edit from a number, an order, a negation,
    a reference or a rule word."""
    close = {a: sorted(v for v in _MISSPELLABLE if len(v) >= 3 and distance(a, v, 1) <= 1)
             for a in asides.aside_words() if len(a) >= 4}
    assert {a: vs for a, vs in close.items() if vs} == {}


def test_apologies_and_hesitations_are_slips_only() -> None:
    """Only the slips group holds the words that can take back what was just said."""
    slips = asides.groups()["slips"]
    assert {"sorry", "apologies", "oops", "um", "hmm"} <= slips
    assert all(asides.is_slip(w) for w in slips)
    assert not any(asides.is_slip(w) for topic, ws in asides.groups().items() if topic != "slips" for w in ws)


def test_every_aside_is_one_token() -> None:
    for word in asides.aside_words():
        assert Words.of(word).tokens == [word], word


# -- the policy: a run of asides only is a remark; one other word keeps the run unread -------------

@pytest.mark.parametrize(("text", "aside"), [
    ("My nephew reckons these robots are brilliant. Heat and colour images of both POIs.", "nephew reckons"),
    ("Heat and colour images of both POIs, lol.", "lol"),
    ("Heat and colour images of both POIs please, apologies.", "apologies"),
    ("Heat and colour images of both POIs. Drizzly weather here, haha.", "Drizzly weather"),
    ("Heat and colour images of both POIs, my supervisor is curious.", "supervisor is curious"),
    # a slip where nothing read follows it in its sentence takes nothing back
    ("Heat and colour images of both POIs, sorry!", "sorry"),
    ("Sorry, my nephew is curious. Heat and colour images of both POIs.", "nephew is curious"),
    ("Hmm. Heat and colour images of both POIs, cheers.", "Hmm"),
])
def test_an_aside_is_a_remark_not_a_refusal(text: str, aside: str) -> None:
    mission = build_mission(text, CROSS_TEAM)
    assert {t["id"]: sorted(t["dependencies"]) for t in mission.task_graph} == ALL_FOUR
    assert any("a remark, no task" in w and aside in w for w in mission.warnings), mission.warnings


@pytest.mark.parametrize(("text", "span"), [
    # the same asides with a word that could change the graph: the whole run is reported
    ("My nephew reckons these robots are brilliant. Heat and colour images of both POIs, nephew first.", "nephew"),
    ("Heat and colour images of both POIs, lol, the nephew goes along.", "along"),
    # an aside beside a word a reader took may belong to it: reported
    ("Heat and colour images of both POIs, nephew only.", "nephew"),
    ("Photograph poi_1, the boss first.", "boss"),
    ("Heat and colour images of both POIs, my supervisor is curious about the corridor.", "corridor"),
    ("Heat and colour images of both POIs, my supervisor is curious about POI 3.", "3"),
    # an unknown word (a typo, jargon, an abbreviation) is never an aside
    ("Heat and colour images of both POIs, my supervisro is curious.", "supervisro"),
    ("Heat and colour images of both POIs, no semaphore lol.", "semaphore"),
    # a person who could be the other robot, a size that picks one thing out
    ("Heat and colour images of both POIs, then its buddy again.", "buddy"),
    ("Heat images of both POIs, and my nephew's colleague thinks so too.", "colleague"),
    # an apology or a hesitation before more of the request may take back what came before it
    ("Take a heat image of poi_1, sorry, poi_2.", "sorry"),
    ("Heat images of poi_1, um, poi_2 I think.", "um"),
    ("Take a heat image of poi_1. Oops, poi_2.", "Oops"),
    # a person or an organisation in a clause with work may be who does it
    ("Heat images of both POIs; my nephew will photograph POI 1.", "nephew"),
    ("Heat images of both POIs, the photo of poi_1 is for the intern to take.", "intern"),
    ("Thermal and visual at both POIs. The university can handle the photos.", "university"),
    # an order or a rule word said of the aside, past an article
    ("Heat images of both POIs, then the kid.", "kid"),
    ("Heat images of both POIs, but only the professor.", "professor"),
    # an event is a time ("done by the wedding")
    ("Heat images of both POIs, done by the wedding.", "wedding"),
    # dislike and disapproval may take the work back
    ("Thermal images of both POIs. My boss dislikes the photo of POI 2.", "dislikes"),
    ("Thermal images of both POIs; honestly a photo of POI 2 would be pointless.", "pointless"),
    ("Thermal images of both POIs, my professor regrets the photo of poi_1.", "regrets"),
])
def test_an_aside_beside_a_meaningful_word_is_refused(text: str, span: str) -> None:
    assert any(span in s for s in refused(text)), refused(text)


def test_an_aside_does_not_hide_a_rule() -> None:
    text = "Heat and colour images of both POIs. Honestly my boss reckons two robots should never share a POI."
    assert dict(build_mission(text, CROSS_TEAM).mission.resources) == {"poi_1": 1, "poi_2": 1}
    assert tasks("Heat and colour images of both POIs, sorry, lol.") == ALL_FOUR


def test_an_aside_in_an_advance_is_a_remark() -> None:
    plain = build_mission("Leapfrog the two robots to 8 m, 4 m per bound.", LEAP_TEAM)
    chatty = build_mission("Leapfrog the two robots to 8 m, 4 m per bound. My professor is thrilled, lol.", LEAP_TEAM)
    assert chatty.task_graph == plain.task_graph
    assert any("a remark, no task" in w and "professor" in w for w in chatty.warnings), chatty.warnings
