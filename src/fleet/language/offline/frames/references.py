"""What the frames of an instruction refer to, once all are read: their places (said, in scope,
shared with the next frame, or said before), their senses ("the same", a robot's own, a gapped
verb) and "the same at POI 2" copying the work said last."""

from __future__ import annotations

import itertools
import re
from dataclasses import replace

from fleet.language.offline import places as placefind
from fleet.language.offline.frames.clauses import WHOLE_WORK
from fleet.language.offline.frames.lexicon import ACTION_NOUNS
from fleet.language.offline.frames.model import Frame, ReaderState
from fleet.language.offline.text import pretty

#: a quantifier said of places, not of the work ("both POIs", not "everything")
_PLACE_NOUN = re.compile(r"\b(?:pois?|points?|locations?|sites?|spots?|targets?|places?)\b")


#: a verb that makes a piece a clause of its own, not a noun phrase ordered beside another
_CLAUSE_VERB = re.compile(r"\b(?:is|are|was|were|be|been|being|has|have|had|may|must|can|could|should|will|would|start|starts|begin|begins|"
                          r"waits?|goes|comes|follows|happens|done|finished|complete|completed|over|in)\b")


def _places_alone(f: Frame) -> bool:
    """Places said with no work of their own named: a label, or places in turn ("POI 2 first, then
    POI 1", "POI 1 entirely first and then POI 2")."""
    if f.kind == "places":
        return True
    return f.kind == "inspect" and bool(f.mentions) and not (f.senses or f.negative or f.same or f.agent or f.tool) \
        and all(m.kind == "explicit" for m in f.mentions)


def resolve_places(r: ReaderState) -> None:
    frames = r.reading.frames
    last: tuple[tuple[str, ...], bool] | None = None  # the places said last, and whether distributively
    # the places said together last ("poi_1 and poi_2") and the sentence, for "the latter", "the first of them"
    several: tuple[tuple[str, ...], int] | None = None
    ranked: tuple[tuple[str, ...], int] | None = None  # the list a "latter" or "former" was read against
    scope: dict[int, tuple[tuple[str, ...], bool]] = {}
    taken: set[int] = set()  # sentences whose scope a frame took
    other_of: dict[int, tuple[str, ...]] = {}  # "the other one": the places each such mention was read as
    said_in: dict[int, list[str]] = {}  # each sentence's places in the order said, for "the latter" of two said apart
    shares: list[tuple[int, int]] = []  # (frame, the next conjunct whose reference it shares)
    for f in frames:
        # "Thermal first, then visual, for each point of interest": places said for the whole
        # sentence hold for its frames before them too
        named = [m for m in f.mentions if m.kind in ("explicit", "all")]
        if f.scope and named and len(named) == len(f.mentions) and not f.event:
            # several place pieces in one sentence ("POI 2 before POI 1, ..."): their union
            before = scope.get(f.sentence, ((), False))
            ps = tuple(dict.fromkeys(before[0] + tuple(p for m in named for p in m.places)))
            # "At both points, first the photo, then the heat scan": what is said at the places is said at each
            fronted = re.match(r"(?:at|for|on|in)\s", f.text.lower()) is not None and f.closed
            scope[f.sentence] = (ps, (before[1] or fronted or any(m.distributive for m in named)) and len(ps) > 1)
    for i, f in enumerate(frames):
        opening = _opening_places(f)
        if opening is not None and (i == 0 or frames[i - 1].sentence != f.sentence) and f.sentence not in scope:
            # "At each POI the IR goes before the RGB": a place phrase that opens the sentence
            # without a comma is still said of the whole sentence, not of its first piece only
            scope[f.sentence] = opening
    for i, f in enumerate(frames):
        explicit = [m for m in f.mentions if m.kind in ("explicit", "all")]
        refs = [m for m in f.mentions if m.kind == "ref"]
        places: list[str] = []
        distributive = False
        for m in explicit:
            places.extend(m.places)
            distributive = distributive or m.distributive
        for m in refs:
            if explicit and m.said in ("it", "its", "them", "they", "there") and any(e.hi <= m.lo for e in explicit):
                continue  # "Start with POI 2 and finish it": the place said just before in the same frame
            if m.said == "both" and _FLOATING_BOTH.search(f.text.lower()) and any(o is not m and (o.kind != "ref" or o.said in ("there", "here"))
                                                                                for o in f.mentions):
                continue  # "only when they're both done there": both robots, the place said beside it
            if m.said == "they" and any(e.lo >= m.hi for e in explicit):
                continue  # "do they move on to POI 1": the robots, the subject of a clause that names its place
            if m.said in ("its", "their") and any(e.lo == m.hi or e.lo == m.hi + 1 for e in explicit):
                continue  # "the camera robot starts on its two points": the robot's places, named after it
            if re.search(r"\b(?:one|either|any|some)\s+of\s+" + re.escape(m.said) + r"\b", f.text.lower()):
                # "only one of them, POI 1": the place said beside it picks which one; alone it is a question
                if not explicit and (f.text, "which one? name the point of interest") not in r.reading.unread:
                    r.reading.unread.append((f.text, "which one? name the point of interest"))
                continue
            rank = placefind.rank_of(m.said)
            if rank is not None:
                # "the latter", "the first of those": by its rank among the places said last together
                # (a place said alone since, in another sentence, leaves it unclear which list is meant)
                # ("The latter needs both; the former nothing": a rank said in the clause a semicolon joins holds its list)
                group = last[0] if last is not None and len(last[0]) > 1 else (
                    several[0] if several is not None and several[1] == f.sentence else
                    ranked[0] if ranked is not None and ranked[1] == f.sentence - 1 and f.sentence in r.joined else None)
                apart = said_in.get(f.sentence) or said_in.get(f.sentence - 1, [])
                if group is None and len(apart) == 2:
                    # "Scan the cone first, then the ice bucket. The latter ...": the two places of the
                    # sentence before, said one by one
                    group = tuple(apart)
                if group is not None and rank <= len(group):
                    places.append(group[rank - 1] if rank > 0 else group[-1])
                    # "Don't start on the latter until the former is done": the other rank refers to the same list
                    several = ranked = (group, f.sentence)
                else:
                    r.reading.unread.append((m.said, "which place? several must be said before"))
            elif ((re.fullmatch(r"both|them both|(?:both|the two|the pair) of (?:them|these|those)", m.said) and (last is None or len(last[0]) != 2))
                  or (re.fullmatch(r"each of (?:them|these|those)", m.said) and last is not None and len(last[0]) == 1)) and len(placefind.pois(r.team)) == 2:
                # "Only the first POI needs a scan; both need pictures"; "the cold one, then the warm one. At
                # each of them ...": a plural said after one place is both
                places.extend(placefind.pois(r.team))
                distributive = distributive or m.distributive
            elif last is not None:
                places.extend(last[0])
                # a singular "it" for one place says nothing of how the others pair ("scan it and POI 1")
                distributive = distributive or (m.distributive and len(last[0]) > 1)
            elif m.said in ("there", "it") and len(ruled := {p for k, _t, ps in r.rule_places if k < f.sentence for p in ps}) == 1:
                # "Both robots may approach the bucket together. Do both checks there.": the one place a
                # rule or leave said before named, when no work was said before
                places.extend(ruled)
            elif r.reading.capacity is not None and re.fullmatch(r"them|them all|each one|(?:all|both|each|the two) of (?:them|these|those)", m.said):
                # "Every POI has room for one robot only. Characterize all of them.": the places of the rule
                places.extend(placefind.pois(r.team))
                distributive = distributive or m.distributive
        others = [m for m in f.mentions if m.kind == "other"]
        if others and all(id(m) in other_of for m in others):
            # "Other one, nothing": a label's "other" lent to the frame after it is the place it was read as
            places.extend(p for m in others for p in other_of[id(m)])
            refs = refs + others
        elif others and last is not None:
            ps = tuple(p for p in placefind.pois(r.team) if p not in last[0])
            places.extend(ps)
            other_of.update((id(m), ps) for m in others)
            refs = refs + others
        if explicit or refs:
            f.places = tuple(dict.fromkeys(places))
            f.distributive = distributive and len(f.places) > 1
            if f.scope and not f.event:
                before = scope.get(f.sentence, ((), False))
                if not set(f.places) <= set(before[0]):
                    ps = tuple(dict.fromkeys(before[0] + f.places)) if any(g.scope and g.sentence == f.sentence for g in frames[:i]) else f.places
                    scope[f.sentence] = (ps, f.distributive and len(ps) > 1)
            if f.places:
                prev = frames[i - 1] if i else None
                if _places_alone(f) and prev is not None and _places_alone(prev) and prev.sentence == f.sentence and last is not None:
                    # "Do POI 1 before POI 2, both ways at each", "POI 2 first, then POI 1: both sensors at each"
                    last = (tuple(dict.fromkeys(last[0] + f.places)), last[1])
                else:
                    last = (f.places, f.distributive)
                several = (last[0], f.sentence) if len(last[0]) > 1 else several
                mine = said_in.setdefault(f.sentence, [])
                mine.extend(p for p in f.places if p not in mine)
            continue
        heads = [g for g in frames if g.sentence == f.sentence and g.heads]
        if len(heads) > 1 and heads[0].lo < f.lo:
            # "At POI 1: a photo, then at POI 2: a heat scan": each label holds up to the next one
            head = next(g for g in reversed(heads) if g.lo < f.lo)
            f.places = tuple(dict.fromkeys(p for m in head.mentions for p in m.places))
            f.distributive = len(f.places) > 1
            continue
        # "Thermal then visual at each POI", "a heat scan and then a photo of both POIs": with no comma
        # between, the object said after an ordered pair is the object of both
        later = next((frames[j] for a, j in r.reading.then_pairs if a == i and j == i + 1), None)
        if later is not None and _shares_object(r, i, later, 2) and not any(i in rel for rel in r.reading.relations):
            raised = [m for m in later.mentions if m.kind in ("explicit", "all")]
            if raised:
                _take_places(f, raised, any(m.distributive for m in raised))
                continue
        earlier = [g for g in frames[:i] if g.places and g.kind == "inspect" and not g.negative and set(g.senses) & set(f.senses)
                   and g.sentence < f.sentence]
        if f.senses and earlier and not f.same and re.fullmatch(r"the\s+[\w-]+(?:\s+[\w-]+)?", f.text.lower()) \
                and any(a == i and frames[b].sentence == f.sentence and frames[b].hi <= f.lo for a, b in r.reading.relations):
            # "Photograph POI 2. POI 1 gets a heat scan, after the photo.": the work an order is said
            # after, named by its noun alone, is that work said before, not work at the sentence's place
            f.places = tuple(dict.fromkeys(p for g in earlier for p in g.places))
            f.distributive = any(g.distributive for g in earlier) and len(f.places) > 1
            continue
        # "Visual before thermal at both POIs", "IR after RGB at each POI": bare senses ordered by a
        # connective, with the places said once after them, are ordered at each of those places
        paired = next((frames[j if a == i else a] for a, j in r.reading.relations if (a, j) in ((i, i + 1), (i + 1, i))), None)
        # ("The photo waits until the thermal at poi_1 and the thermal at poi_2 are done": ordered against a
        # list, it is the subject of its own clause, sharing no object with the list's first item)
        listed = len({a if j == i else j for a, j in r.reading.relations if i in (a, j)}) > 1
        if paired is not None and _shares_object(r, i, paired, 3) and not f.mentions and paired.senses and not listed:
            raised = [m for m in paired.mentions if m.kind == "explicit" or (m.kind == "all" and _PLACE_NOUN.search(paired.text.lower()))]
            # ("Heat scan before photo at POI 1": an action noun shares the place said last, not the
            # subject of a clause of its own: "no thermal scan may start until both POIs have been photographed")
            if f.action and (f.any_ or _CLAUSE_VERB.search(f.text.lower()) or not (raised and all(m.hi == paired.hi for m in raised))):
                raised = []
            if raised:
                _take_places(f, raised, True)
                continue
        if f.kind in ("places", "report", "senses") or _agent_event(r, i):
            continue  # a report with no place is one report on everything; a robot's event all its work
        # no place said: the next frame of the same clause (a shared object: "Photograph and
        # thermally inspect the two POIs"), the sentence's scope, or the last places
        nxt = next((g for g in frames[i + 1:] if g.group == f.group and g.sentence == f.sentence and g.mentions), None)
        if nxt is not None and f.closed and any(i in pair for pair in r.reading.then_pairs):
            nxt = None  # "POI 1 thermally and then visually, and inspect POI 2 ...": the order's own place, not the next clause's
        shared = [m for m in nxt.mentions if m.kind in ("explicit", "all")] if nxt is not None and not f.same else []
        if shared:
            f.places = tuple(dict.fromkeys(p for m in shared for p in m.places))
            f.distributive = any(m.distributive for m in shared) and len(f.places) > 1
            continue
        trip = next((g for g in reversed(frames[:i]) if g.sentence == f.sentence and g.kind == "navigate" and g.places), None)
        if trip is not None and any(g.mentions for g in frames[frames.index(trip) + 1:i]):
            trip = None  # another place said since
        if trip is not None and (trip.group == f.group if f.same else not f.any_):
            # "... do they move on to POI 1 and do the same": the same work at the place of the trip;
            # "Go to POI 1 and take a photo": work said after a trip is done there, not where its sense was said before
            f.places, f.distributive = trip.places, trip.distributive
            continue
        if f.any_ and any(i in rel for rel in r.reading.relations):
            continue  # "POI 1 also: RGB, but only after every IR scan is in": every IR scan, not those of the sentence's places
        label = [g for g in frames[:i] if g.sentence == f.sentence and g.kind == "places" and g.scope and g.places and not g.event]
        if f.same and label:
            # "POI 1 - same, but only once POI 2 is finished": the same at the places of its label, not
            # at a place the order after it names
            f.places = tuple(dict.fromkeys(p for g in label for p in g.places))
            f.distributive = len(f.places) > 1
            continue
        if f.sentence in scope:
            f.places, f.distributive = scope[f.sentence]
            # "At both POIs the visual pass comes before the thermal pass": an order said under a
            # fronted place holds at each of its places
            f.distributive = f.distributive or (len(f.places) > 1 and any(
                i in pair and all(frames[x].sentence == f.sentence for x in pair) for pair in (*r.reading.relations, *r.reading.then_pairs)))
            taken.add(f.sentence)
            continue
        if nxt is not None and not f.same:
            ex = [m for m in nxt.mentions if m.kind in ("explicit", "all")]
            if not ex and any(m.kind in ("ref", "other") for m in nxt.mentions):
                # "Go to POI 1. Photos and heat scans at both.": the object shared with the next conjunct
                # is what its reference is read as (below), not the place said last
                shares.append((i, frames.index(nxt)))
                continue
            if ex:
                f.places = tuple(dict.fromkeys(p for m in ex for p in m.places))
                f.distributive = any(m.distributive for m in ex) and len(f.places) > 1
                continue
            if last is not None:
                f.places, f.distributive = last
                continue
        if f.any_:
            continue  # every task of its senses, wherever they are
        partners = [frames[j] for pair in (*r.reading.then_pairs, *r.reading.relations) if i in pair
                    for j in pair if j < i and frames[j].sentence == f.sentence and frames[j].places
                    and any(m.kind == "explicit" for m in frames[j].mentions)]
        if partners and f.senses and not f.same:
            # "POI 2 needs a visual and then a thermal scan": a place left out in an ordering of one
            # sentence is the place of the work it is ordered after, not the same sense said elsewhere
            f.places = tuple(dict.fromkeys(p for g in partners for p in g.places))
            f.distributive = any(g.distributive for g in partners) and len(f.places) > 1
            continue
        earlier = [g for g in frames[:i] if g.places and g.kind == "inspect" and not g.negative and set(g.senses) & set(f.senses)]
        if f.senses and earlier and not f.same:
            # "the visual inspection", "the thermal one": the tasks of that sense said before
            f.places = tuple(dict.fromkeys(p for g in earlier for p in g.places))
            f.distributive = any(g.distributive for g in earlier) and len(f.places) > 1
            continue
        if last is not None:
            f.places, f.distributive = last
        elif f.senses and f.kind == "inspect" and not f.negative and any(i in rel for rel in r.reading.relations):
            # "The visual inspections must wait until both thermal inspections are done. Inspect
            # both POIs ...": work of a sense said in an order before any place, every task of it
            f.any_ = True
    for i, j in shares:
        frames[i].places, frames[i].distributive = frames[j].places, frames[j].distributive
    _definite_beyond_said(r, scope)
    for i, f in enumerate(frames):
        said = {p for g in frames if g is not f and g.sentence == f.sentence and g.kind in ("inspect", "navigate", "report") for p in g.places}
        used = f.event or f.first or any(i in rel for rel in (*r.reading.relations, *r.reading.then_pairs))
        if f.kind == "places" and f.sentence not in taken and said and not set(f.places) <= said and not used \
                and not any(g.kind in ("inspect", "navigate", "report") and not g.mentions for g in frames[i + 1:] if g.sentence != f.sentence):
            # places said after the work of their sentence, with nothing to do there: no frame took
            # them, so what they are for was not understood (an apposition, "the POIs, both of
            # them", names no new place)
            r.reading.unread.append((f.text, "what should be done there was not understood"))


#: "they're both done", "have both finished", "both are done at the cone": "both" of the subject, not of places
_FLOATING_BOTH = re.compile(r"(?:(?:'re|\bare|\bwere|\bhave|\bhad)\s+both|\bboth\s+(?:are|were|have|had|have been|are all))\s+(?:been\s+)?"
                            r"(?:done|finished|complete|completed|over|through)\b")


#: all the work at a place said by how much of it is done ("Do POI 1 completely (IR and RGB)")
_WHOLLY = re.compile(r"\b(?:completely|fully|entirely|in full|in its entirety)\b")


#: finishing the work at a place, and starting on another: "Finish POI 2 (both analyses) before starting on POI 1"
_FINISH = re.compile(r"\b(?:finish|finishes|finished|finishing|complete|completes|completing|wrap up|wraps up|wrapping up|done with)\b")
_START_ON = re.compile(r"^(?:(?:you|we|they|anyone|anybody)\s+)?(?:start|starts|starting|begin|begins|beginning|move|moves|moving)\s+(?:on|with|at|on to|onto)\b")


def _job_per_place(r: ReaderState) -> None:
    """"Finish POI 2 (both analyses) before starting on POI 1": a place started on after the work at
    another place is finished, with no work of its own said anywhere, is the same job there."""
    frames = r.reading.frames
    for i, f in enumerate(frames):
        if not (f.kind == "inspect" and not (f.senses or f.all_senses or f.negative or f.same or f.agent or f.tool) and f.places
                and all(m.kind == "explicit" for m in f.mentions) and _START_ON.match(f.text.lower())):
            continue
        if any(g is not f and g.kind == "inspect" and not g.negative and set(g.places) & set(f.places) for g in frames):
            continue
        earlier = [frames[a] for a, b in r.reading.relations if b == i and frames[a].kind == "inspect" and frames[a].senses
                   and not frames[a].negative and not set(frames[a].places) & set(f.places)]
        finished = any(g.sentence == f.sentence and g.lo < f.lo and _FINISH.search(g.text.lower()) for g in frames)
        if len(earlier) == 1 and finished:
            f.senses = list(earlier[0].senses)


def parallel_whole_work(r: ReaderState) -> None:
    """"Finish everything at poi_1 (IR and RGB) before starting anything at poi_2": all the work at
    a place where nothing else is asked is, by the parallel "everything" it is ordered against, the
    same work there (without that parallel the place's work is not said, and is reported)."""
    _job_per_place(r)
    frames = r.reading.frames
    for i, f in enumerate(frames):
        if f.kind != "places" or f.negative or not f.places or not WHOLE_WORK.search(f.text.lower()):
            continue
        if any(g is not f and g.kind == "inspect" and not g.negative and set(g.places) & set(f.places) for g in frames):
            continue
        partners = [frames[j] for pair in (*r.reading.relations, *r.reading.then_pairs) if i in pair for j in pair if j != i]
        said = [g for g in partners if g.kind == "inspect" and not g.negative and g.senses
                and (WHOLE_WORK.search(g.text.lower()) or _WHOLLY.search(g.text.lower()))]
        if len(said) == 1:
            # every sense asked for at the partner's places ("Photograph and heat-scan POI 2 fully before ...")
            there = set(said[0].places)
            senses = [x for g in frames if g.kind == "inspect" and not g.negative and set(g.places) & there for x in g.senses]
            f.kind, f.senses, f.action, f.scope = "inspect", list(dict.fromkeys(senses)), True, False


def _definite_beyond_said(r: ReaderState, scope: dict[int, tuple[tuple[str, ...], bool]]) -> None:
    """"Photograph POI 1. ... At each POI the heat scan goes before the photo": "the photo" is the
    photo said before; a scope wider than where it was said leaves unclear whether more is asked."""
    frames = r.reading.frames
    for i, f in enumerate(frames):
        if f.kind != "inspect" or f.negative or not f.senses or f.sentence not in scope or f.places != scope[f.sentence][0] or f.reverse:
            continue  # ("at POI 2 the other way round" is the work said before, at its own place)
        own = [m for m in f.mentions if m.kind in ("explicit", "all")]
        text = f.text.lower()
        if own and own[0] is (_opening_mention(f)):
            text = re.sub(r"^(?:at|for|on)\s+\S+(?:\s+\S+)*?(?=\s+(?:the|that|those|these)\b)", "", text).strip()
        elif own:
            continue
        if not re.match(r"(?:the|that|those|these)\b", text):
            continue
        said = {p for g in frames[:i] if g.kind == "inspect" and not g.negative and set(g.senses) & set(f.senses) for p in g.places}
        beyond = [p for p in f.places if p not in said]
        if said and beyond:
            r.reading.unread.append((f.text, f"which {' and '.join(f.senses)} work? it was asked for at "
                                     + ", ".join(pretty(p) for p in sorted(said)) + " only"))


def _opening_mention(f: Frame) -> placefind.Mention | None:
    named = [m for m in f.mentions if m.kind in ("explicit", "all")]
    if not named or named[0].lo != f.lo + 1 or not re.match(r"(?:at|for|on|in)\s", f.text.lower()):
        return None
    return named[0]


def _opening_places(f: Frame) -> tuple[tuple[str, ...], bool] | None:
    """The places of "At each POI ..." / "For POI 2 ..." when the frame opens with them."""
    m = _opening_mention(f)
    return None if m is None else (m.places, m.distributive and len(m.places) > 1)


#: a verb phrase left out after a robot: "Spot-RGB should too", "spot_rgb as well", "and so should spot_rgb"
_SO_DOES = re.compile(r"^(?:and\s+|but\s+)?(?:so\s+(?:should|must|will|does|can|shall)\s+\S+|\S+(?:\s+\S+)?\s+(?:(?:should|must|will|does|can|shall|has to|needs to|is to)\s+)?"
                      r"(?:(?:do|does)\s+(?:so|it|that|the same)\s+)?(?:too|as well|also))$")


def _shares_object(r: ReaderState, i: int, other: Frame, gap: int) -> bool:
    """May frame i, a sense with no place of its own, take the places said with `other`, the next
    piece of its sentence at most `gap` words on (no comma between)?"""
    f = r.reading.frames[i]
    return (not f.closed and not f.same and other.sentence == f.sentence and other.lo - f.hi <= gap and other.kind == "inspect"
            and f.kind in ("inspect", "senses") and bool(f.senses) and not _agent_event(r, i))


def _take_places(f: Frame, mentions: list[placefind.Mention], distributive: bool) -> None:
    """The places said after a sense are its own: its work ("Do IR then RGB at each POI": a sense
    named alone is its work)."""
    f.places = tuple(dict.fromkeys(p for m in mentions for p in m.places))
    f.distributive = distributive and len(f.places) > 1
    f.kind, f.action = "inspect", True


def _agent_event(r: ReaderState, i: int) -> bool:
    """Is frame i a robot said in an ordering with nothing it does ("until spot_ir is done")?"""
    f = r.reading.frames[i]
    return f.agent is not None and not f.senses and not f.action and not f.negative and f.kind in ("inspect", "places") \
        and any(i in rel for rel in r.reading.relations)


def resolve_senses(r: ReaderState) -> None:
    frames = r.reading.frames
    for i, f in enumerate(frames):
        if f.kind != "inspect" and not (f.kind == "navigate" and f.agent is not None):
            continue
        if _agent_event(r, i):
            # "once spot_ir is done there", "with spot_rgb waiting until spot_ir is completely
            # done": a robot said in an ordering stands for its own work (there, or all of it),
            # work said elsewhere, so it makes no step of its own
            f.senses, f.all_senses, f.action, f.stepless = list(r.senses.of_robot.get(f.agent or "", ())), False, True, True
            spread = [frames[j] for pair in r.reading.relations if i in pair for j in pair
                      if j != i and frames[j].sentence == f.sentence and frames[j].distributive]
            if not f.places and spread:
                # "spot ir goes first at each poi, spot rgb after it": the robot's work at each of those places
                f.places, f.distributive = spread[0].places, True
            f.any_ = not f.places
            f.kind = "inspect"
            continue
        if f.all_senses and not f.senses:
            f.senses = list(r.senses.all)
        if not f.senses and not f.all_senses and f.action and not (f.same or f.negative or f.agent):
            f.senses = _named_by_noun(frames[:i], f)
        if not f.senses and f.same:
            prev_group = next((g.group for g in reversed(frames[:i]) if g.kind == "inspect" and g.senses and (f.pro or not g.negative)), None)
            f.senses = list(dict.fromkeys(s for g in frames[:i] if g.group == prev_group for s in g.senses))
            if f.same and not f.mentions and not any(g.sentence == f.sentence and g.places for g in frames[:i]):
                # "Then head to POI 2 and do the same" keeps the place of its own sentence
                f.places = tuple(dict.fromkeys(p for g in frames[:i] if g.group == prev_group for p in g.places))
        mates = [g for g in frames if g.group == f.group and g is not f]
        acting = f.action or any(g.action for g in mates)
        if not f.senses and f.agent is not None and acting:
            # "Use spot_ir and spot_rgb to inspect both POIs": what the named robot senses
            f.senses = list(r.senses.of_robot.get(f.agent, ()))
        alone = all(g is f for g in frames if g.sentence == f.sentence)  # a fragment: "...; Spot-IR only at POI 2."
        gapped = next((g for g in reversed(frames[:i]) if (g.sentence == f.sentence or (alone and g.sentence == f.sentence - 1))
                       and g.agent not in (None, f.agent) and g.kind == "inspect"
                       and g.senses and not g.negative), None)
        elliptic = not f.mentions and _SO_DOES.search(f.text.lower()) is not None
        if f.agent is not None and not (acting or f.senses or f.all_senses) and f.kind in ("inspect", "places") and (f.mentions or elliptic) \
                and gapped is not None:
            if elliptic:
                # "Spot-IR should characterise both POIs. Spot-RGB should too.": the same work at the same places
                f.places, f.distributive = gapped.places, gapped.distributive
            # "Spot-RGB should take pictures at both POIs; Spot-IR only at POI 2": the verb is
            # gapped; the robot does that work, in its own sense when it cannot do the same
            own = r.senses.of_robot.get(f.agent, ())
            f.senses = [x for x in gapped.senses if x in own] or list(own)
            f.kind, f.action, f.scope = "inspect", True, False
        elif f.agent is not None and not (acting or f.senses or f.all_senses) and f.first and f.kind == "inspect" and set(
                r.senses.of_robot.get(f.agent, ())) & {x for g in frames if g is not f and not g.negative for x in g.senses}:
            # "spot_rgb first at each POI": the robot's own work asked for elsewhere, first
            f.senses = [x for x in r.senses.of_robot.get(f.agent, ()) if any(x in g.senses for g in frames if g is not f and not g.negative)]
            f.action = True
        elif f.agent is not None and not (acting or f.senses or f.all_senses) and f.kind in ("inspect", "places", "navigate") and f.places \
                and set(f.places) <= set(placefind.pois(r.team)) and r.senses.of_robot.get(f.agent) and not (f.negative or f.first) \
                and not any(m.kind == "ref" and m.said in ("both", "all", "each") for m in f.mentions):
            # "Send spot_rgb to the traffic cone", "spot_ir -> POI 1, POI 2", "Use Spot-IR on the closest
            # POI": a robot sent to points of interest with nothing said to do there does its own work there
            # ("Spot-IR gets both": both places, or both kinds of work? left unread)
            f.senses, f.kind, f.action, f.scope = list(r.senses.of_robot[f.agent]), "inspect", True, False
        elif f.agent is not None and not (acting or f.senses or f.all_senses) and f.kind in ("inspect", "places"):
            # "Send spot_ir home": a trip of one named robot; the plan could give it to another
            f.bad_agent = f"what {f.agent} should do there is not understood (a trip of one named robot cannot be planned)"
        if f.agent is not None and f.senses:
            lacking = [s for s in f.senses if s not in r.senses.of_robot.get(f.agent, ())]
            if lacking:
                f.bad_agent = f"{f.agent} cannot inspect {' or '.join(lacking)}ly"


#: a definite action noun with no sense of its own: "the measurement", "that documentation"
_DEFINITE_NOUN = re.compile(r"\b(?:the|that|this|those|these)\s+(" + ACTION_NOUNS + r")\b")


def _named_by_noun(before: list[Frame], f: Frame) -> list[str]:
    """"heat-signature measurement and visual documentation ..., with the measurement preceding the
    documentation": a definite noun is the work said before by that noun, when that names some
    senses only (a noun every work was said by names none)."""
    m = _DEFINITE_NOUN.search(f.text.lower())
    if m is None:
        return []
    stem = re.escape(m.group(1).rstrip("s"))
    said = [g for g in before if g.kind == "inspect" and g.senses and not g.negative and re.search(r"\b" + stem + r"s?\b", g.text.lower())]
    senses = list(dict.fromkeys(x for g in said for x in g.senses))
    others = {x for g in before if g.kind == "inspect" and not g.negative for x in g.senses} - set(senses)
    return senses if senses and others else []


def copy_same(r: ReaderState) -> None:
    """"Thermal reading at POI 1, then a visual check there; same at POI 2": "the same" at other
    places repeats all the work said last at one place, with the order said among it."""
    frames = r.reading.frames
    out: list[Frame] = []
    index: dict[int, list[int]] = {}
    relations = list(r.reading.relations)
    for i, f in enumerate(frames):
        index[i] = [len(out)]
        out.append(f)
        if not (f.same and not f.pro and f.kind == "inspect" and not f.negative and not f.senses and not f.all_senses and f.places):
            continue
        work = [j for j in range(i) if frames[j].kind == "inspect" and not frames[j].negative and not frames[j].same and frames[j].places]
        if not work:
            continue
        here = frames[work[-1]].places
        sources: list[int] = []
        for j in reversed(work):
            if frames[j].places != here:
                break
            sources.insert(0, j)
        if len(sources) < 2 or set(here) & set(f.places):
            continue
        stepless = f.step <= max(frames[j].step for j in sources)
        groups: dict[int, int] = {}
        copies: list[int] = []
        for k, j in enumerate(sources):
            src = frames[j]
            if src.group not in groups:
                r.group += 1
                groups[src.group] = r.group
            g = f if k == 0 else replace(f, mentions=list(f.mentions))
            g.senses, g.all_senses, g.in_order, g.same = list(src.senses), src.all_senses, src.in_order, False
            g.group, g.stepless = groups[src.group], stepless
            if k:
                out.append(g)
            copies.append(len(out) - 1)
        index[i] = copies
        at = dict(zip(sources, copies, strict=True))
        for a, b in (*r.reading.relations, *r.reading.then_pairs):
            if a in at and b in at:
                relations.append((-1 - at[a], -1 - at[b]))  # already in the new numbering
        for a, b in itertools.combinations(sources, 2):
            if frames[a].step < frames[b].step:
                relations.append((-1 - at[a], -1 - at[b]))
    if len(out) == len(frames):
        return
    r.reading.frames = out
    r.reading.relations = [(-1 - a if a < 0 else index[a][0], -1 - b if b < 0 else index[b][0]) for a, b in relations]
    r.reading.then_pairs = [(index[a][0], index[b][0]) for a, b in r.reading.then_pairs]
