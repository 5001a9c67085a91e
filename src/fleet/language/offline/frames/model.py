"""What the frame reader reads a sentence into: items (a word's meaning and its span), frames (one
action with its senses, places, agent and flags) and the reading of a whole instruction."""

from __future__ import annotations

from dataclasses import dataclass, field

from fleet.language.offline import places as placefind
from fleet.language.offline.senses import Senses
from fleet.language.offline.state import ParseState
from fleet.model import Mission

#: items that only switch a frame's flag on: item kind -> Frame attribute
FLAG_OF_ITEM = {"all": "all_senses", "neg": "negative", "same": "same", "action": "action", "first": "first",
                 "any": "any_", "in_order": "in_order", "respectively": "respectively", "only": "only", "pro": "pro", "tool": "tool",
                "reverse": "reverse", "free": "free_time"}


@dataclass
class Frame:
    sentence: int
    lo: int
    hi: int
    group: int  # frames joined by "and" in one clause share a group
    kind: str = "inspect"  # inspect | navigate | report | places (names places only)
    senses: list[str] = field(default_factory=list)
    all_senses: bool = False
    same: bool = False
    mentions: list[placefind.Mention] = field(default_factory=list)
    places: tuple[str, ...] = ()
    distributive: bool = False
    negative: bool = False
    agent: str | None = None
    step: int = 0
    any_: bool = False  # "any thermal work": every task of its senses
    first: bool = False  # "the thermal one first"
    action: bool = False
    tool: bool = False  # an instrument of no sense of its own ("with the sensor"): its work is read or reported
    scope: bool = False  # "At each POI, ...": gives its places to the sentence
    missing: list[str] = field(default_factory=list)  # senses said that no robot has
    bad_agent: str = ""
    text: str = ""  # the piece of the sentence it was read from
    in_order: bool = False  # "visually and thermally, in that order": its senses one after another
    respectively: bool = False  # "the IR and the RGB camera on POI 1 and POI 2 respectively": paired
    count: int = 0  # "two photos of POI 1": the number of tasks said (per place when its places are distributive)
    only: bool = False  # "only the first one", "thermal only": checked against the rest of the reading
    except_: bool = False  # "every POI except POI 1": takes out of the frames of its sentence before it
    stepless: bool = False  # a copy made by "the same at POI 2": ordered by the relations it copied only
    event: bool = False  # places said with an order of their own ("with POI 2 done last"): all the work there
    closed: bool = False  # a comma ends it ("thermally and then visually, and inspect POI 2"): no object shared with what follows
    last_here: bool = False  # "At POI 1, thermal comes last": after the other work at its place only
    pro: bool = False  # "do it for the first": the senses of the action said last, even a negated one
    after_all: bool = False  # "once all of that is done, ...": after every task before it, never place by place
    instruments: bool = False  # "with both cameras": every instrument, so every sense (checked against the senses said)
    reverse: bool = False  # "in the opposite order": the places of an order said before, reversed
    reverse_senses: bool = False  # "at POI 2 the other way round": the order among the work at another place, reversed
    free_time: bool = False  # "the photo of POI 2 can happen whenever": no order, checked against the orders read
    restated: bool = False  # "the same at POI 2 (photo, then heat scan)": places whose work is said after them in full
    heads: bool = False  # "POI 1: ...", "Visit POI 2 - ...": a label of places closed by a colon or dash, with work listed after it


@dataclass
class Reading:
    frames: list[Frame] = field(default_factory=list)
    #: (frame before, frame after) by index
    relations: list[tuple[int, int]] = field(default_factory=list)
    #: (frame before, frame after) of a "then" inside a sentence: a step of that sentence only
    then_pairs: list[tuple[int, int]] = field(default_factory=list)
    capacity: str | None = None  # poi | location
    permitted: bool = False
    #: "in parallel", "at the same time" said of work (no order; at odds with a one-robot rule)
    parallel: list[str] = field(default_factory=list)
    #: (sentence, text of the span, why)
    unread: list[tuple[str, str]] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    #: the user's own words around the request (questions, who speaks, reasons): no work, reported
    remarks: list[str] = field(default_factory=list)
    #: sentences that open with an ordering word ("Then ...", "Before that, ...")
    headed: set[int] = field(default_factory=set)
    #: sentences whose step an ordering word at their end opens ("Photograph it afterwards.")
    tailed: set[int] = field(default_factory=set)
    #: "All four inspections (...)": a count of the whole job, checked against the tasks read
    counts: list[tuple[str, int]] = field(default_factory=list)
    #: "any order", "either order is fine": no order, checked against the orders read
    any_order: list[str] = field(default_factory=list)
    #: "at POI 1 the order is free", "the order between the two points does not matter": (span,
    #: "within" | "between", places): no order among the work at each place, or across the places
    free_orders: list[tuple[str, str, tuple[str, ...]]] = field(default_factory=list)
    #: "in any order" said as a phrase: (span, the frames of the piece it closes, those of its sentence),
    #: checked against the orders
    #: among their tasks (`reader._free_said_checked`)
    free_said: list[tuple[str, list[Frame], list[Frame]]] = field(default_factory=list)


@dataclass
@dataclass
class Item:
    lo: int
    hi: int
    kind: str  # sense | missing | all | agent | place | neg | same | action | nav | report | first | any
    value: object = None


class ReaderState:
    """What the frame reader keeps while it reads the sentences of one instruction (set up by
    `reader.Reader`; the item and clause readers are its parts)."""

    st: ParseState
    team: Mission
    senses: Senses
    reading: Reading
    step: int
    group: int
    robot_names: list[tuple[str, str]]
    aliases: dict[str, str]
    alias_defs: list[tuple[int, str, list[str]]]
    rule_places: list[tuple[int, str, set[str]]]
    _intro: bool
    _pre_marks: list[tuple[int, int, str]]
    _pre_neg: list[tuple[int, int]]
    _list_marks: list[tuple[int, int]]
    _no_start: bool
    _whole_marks: set[tuple[int, int]]
    _last_agent: str | None
    joined: set[int]
