"""The reading of an instruction as operations: (sense, place) tasks, negations and exceptions
taken out, the order from relations and steps (place by place when a side is distributive), and
reports after the inspections of their place."""

from __future__ import annotations

import itertools
import re

from fleet.language.offline import places as placefind
from fleet.language.offline.frames.counts import check as count_check
from fleet.language.offline.frames.model import Frame, Reading
from fleet.language.offline.senses import ADVERB, Senses, op_kind
from fleet.language.offline.state import Op, ParseState
from fleet.language.offline.text import pretty
from fleet.language.skills import canonical

#: a place said by "either" or "any" ("looks at either POI", "at any point")
_PER_ROBOT = re.compile(r"\b(?:each|every)\s+(?:one\s+of\s+the\s+|of\s+the\s+)?(?:robots?|spots?|dogs?|bots?|rovers?)\b")
#: "both of its scans", "all their checks": the work of an instrument or robot as a whole set ("its" is the robot's, not a place's)
_WHOLE_SET = re.compile(r"\b(?:both|all|the two)\s+(?:of\s+)?(?:its|their)\b")
#: an "only" of a place: before it ("just POI 1", "only the second one") or closing the clause ("POI 2
#: only.", "POI 2 alone"); "POI 2 only needs a photo", "poi_2 only thermally" are of what is done there
_PLACE_ONLY = re.compile(r"\b(?:only|just|solely|exclusively)\s+(?:the\s+|at\s+|of\s+)?(?:pois?|points?|poi_\d|first|second|near|far|nearer|farther|"
                         r"closer|further|one|places?|sites?|locations?|targets?)\b|\b(?:only|alone|by itself|on its own|nothing else)\s*(?:[,.;:!?)\u2014\u2013-]|$)|"
                         r"\b(?:nothing|none) but\b")
#: "Thermal only.", "Just the thermal.": an "only" of the senses a sentence names ("The visual work may only
#: begin once ..." is of the verb)
_SENSES_ONLY = re.compile(r"^(?:only|just|solely|exclusively)\b|\b(?:only|alone)\s*(?:[,.;:!?)]|$)")
_ANY_PLACE = re.compile(r"\b(?:either|any)\s+(?:of\s+(?:the\s+)?(?:two\s+)?)?(?:pois?|points?|places?|locations?|sites?|targets?|one|of them)\b")

_SELF_WAIT = "which work? it is said to wait for part of itself"


def emit(st: ParseState, reading: Reading) -> None:
    """The reading's tasks as operations, in an order every edge points forward in."""
    frames = reading.frames
    senses = Senses.of(st.team)
    tasks: list[tuple[str, str]] = []  # (sense | "navigate", place)
    of_frame: dict[int, list[tuple[str, str]]] = {}
    for i, f in enumerate(frames):
        if f.respectively and not len(f.senses) == len(f.places) > 1:
            # "Use the IR camera and the RGB camera on POI 1 and POI 2 respectively": one frame per place
            mates = [g for g in frames[:i + 1] if g.sentence == f.sentence and g.group == f.group and g.kind == "inspect"
                     and not g.negative and g.places == f.places]
            if len(mates) == len(f.places) > 1 and all(len(g.senses) == 1 for g in mates):
                for g, p in zip(mates, f.places, strict=True):
                    g.places, g.respectively = (p,), False
    _everywhere(st, frames)
    for i, f in enumerate(frames):
        if f.kind == "inspect" and not f.negative:
            if f.any_ and not f.places:
                continue  # every task of its senses: read once the negations took theirs out
            if f.respectively and len(f.senses) == len(f.places) > 1:
                mine = list(zip(f.senses, f.places, strict=True))  # the first sense at the first place ...
            else:
                mine = [(s, p) for p in f.places for s in f.senses]
                if f.respectively:
                    reading.unread.append((f.text, "'respectively' pairs lists of the same length"))
            of_frame[i] = mine
            tasks.extend(t for t in mine if t not in tasks)
        elif f.kind == "navigate" and not f.negative:  # ("don't go to POI 2" takes its work out, below)
            of_frame[i] = [("navigate", p) for p in f.places]
            tasks.extend(t for t in of_frame[i] if t not in tasks)
    # negations take tasks out; an exception only out of the frames of its sentence before it
    for i, f in enumerate(frames):
        if not f.negative:
            continue
        if f.first:
            # "don't photograph POI 1 first", "POI 1 should not go first": the order is negated, not the
            # work; which work goes first instead is not said
            reading.unread.append((f.text, "an order said not to hold: say which work goes first"))
            continue
        if not (f.senses or f.all_senses or f.mentions or f.action or f.same):
            # "but never at night": a negation of nothing the reader knows takes nothing out
            reading.unread.append((f.text, "a constraint was not understood"))
            continue
        ss = set(f.senses) or {t[0] for t in tasks}
        ps = set(f.places) or {t[1] for t in tasks}
        if f.except_:
            # "Photograph both POIs, then thermally scan POI 1 but not POI 2": out of its own step only
            earlier_step = {a for a, b in reading.then_pairs if b <= i}  # before a "then" of the sentence
            for j in of_frame:
                # (nor out of a clause a comma closed before: "Scan POI 1 but not POI 2, and photograph POI 2 but not POI 1")
                if j < i and frames[j].sentence == f.sentence and frames[j].step == f.step and j not in earlier_step \
                        and not any(frames[x].closed for x in range(j + 1, i)):
                    of_frame[j] = [t for t in of_frame[j] if not (t[0] in ss and t[1] in ps)]
            still = {t for j in of_frame for t in of_frame[j] if not frames[j].negative}
            tasks = [t for t in tasks if t in still]
            continue
        out = {t for t in tasks if t[0] in ss and t[1] in ps}
        for j, mine in of_frame.items():
            if mine and set(mine) <= out and frames[j].mentions and all(m.kind == "explicit" for m in frames[j].mentions):
                # "Neither POI needs a photo; photograph POI 1": work asked for by name and ruled out
                # is a contradiction to report, never work dropped in silence
                reading.unread.append((frames[j].text, f"asked for, and ruled out by {f.text!r}"))
        tasks = [t for t in tasks if t not in out]
    # "any visual work" said before the work: every task of the sense, once all are known and negations
    # took theirs out (a later "any visual work" brings back nothing excepted); when
    # there is none, the work is asked for at the places of the sentence ("Prior to any thermal
    # imaging, take photos of both POIs")
    for i, f in enumerate(frames):
        if f.kind == "inspect" and f.any_ and not f.places and not f.negative:
            of_frame[i] = [t for t in tasks if t[0] in f.senses]
            if not of_frame[i]:
                here = tuple(dict.fromkeys(p for g in frames if g.sentence == f.sentence and g is not f for p in g.places))
                of_frame[i] = [(s, p) for p in here for s in f.senses]
                f.places = here
                tasks.extend(t for t in of_frame[i] if t not in tasks)
    # a trip to a place that is inspected is part of the inspection
    inspected = {p for s, p in tasks if s != "navigate"}
    tasks = [t for t in tasks if not (t[0] == "navigate" and t[1] in inspected)]
    keep = set(tasks)
    for i in of_frame:
        of_frame[i] = [t for t in of_frame[i] if t in keep]
    # an inspection whose sense was not said: said elsewhere for the same place, or the team's one sense
    unsaid = [i for i, f in enumerate(frames) if f.kind == "inspect" and not f.senses and not f.negative and f.places and not f.any_
              and not f.missing and not f.bad_agent]
    for i in unsaid:
        f = frames[i]
        covered = all(any(t[1] == p and t[0] != "navigate" for t in tasks) for p in f.places)
        if covered and f.tool:
            # "..., and a scanner inspection at POI 1": an instrument names work, not work said
            # elsewhere; never merged into it in silence
            reading.unread.append((f.text, "which sensor? say thermal or visual"))
            continue
        if covered:
            of_frame[i] = [t for t in tasks if t[1] in f.places and t[0] != "navigate"]
            # "Thermal at both POIs, cone first and then bucket": places said beside the work of their
            # sentence are that work there, not work a later sentence adds at them
            if f.mentions and all(m.kind == "explicit" for m in f.mentions):
                said_here = {x for g in frames if g.sentence == f.sentence and g is not f and g.kind == "inspect" and not g.negative for x in g.senses}
                of_frame[i] = [t for t in of_frame[i] if t[0] in said_here] or of_frame[i]
            continue
        if len(senses.all) == 1:
            new = [(senses.all[0], p) for p in f.places]
            of_frame[i] = new
            tasks.extend(t for t in new if t not in tasks)
        else:
            reading.unread.append((", ".join(pretty(p) for p in f.places),
                                   "which inspection? say visually, thermally or both" if set(senses.all) >= {"visual", "thermal"} else
                                   f"which inspection? the team can inspect {', '.join(senses.all) or 'nothing'}"))
    for f in frames:
        if f.missing or f.bad_agent or any(m.kind == "unknown" for m in f.mentions):
            continue  # reported already
        if f.kind in ("inspect", "navigate") and not f.negative and not f.places and not f.any_ and (f.senses or f.action or f.kind == "navigate"):
            reading.unread.append((f.text, "where? no place was named (say the points of interest, e.g. 'both POIs')"))
    worked = {p for s, p in tasks if s != "navigate"}
    for f in frames:
        if f.kind == "places" and set(f.places) - worked and re.search(r"\b(?:needs?|requires?|wants?|gets?)\b", f.text.lower()):
            # "..., which needs both too": work asked for at a place where nothing the reader knows is asked
            reading.unread.append((f.text, "what should be done there was not understood"))
    tasks = _check_only(reading, frames, tasks, of_frame)
    _check_counts(reading, frames, of_frame)
    work = [t for t in tasks if t[0] != "navigate"]
    reading.unread.extend(count_check(reading.counts, len(work)))
    if reading.capacity is not None:
        reading.unread.extend((p, "at odds with one robot at a place at a time") for p in reading.parallel)
    keep = set(tasks)
    # the order: relations and steps
    edges: set[tuple[tuple[str, str], tuple[str, str]]] = set()

    def relate(a: int, b: int, restated: frozenset[tuple[str, str]] | None = None, phase: bool = False,
               own: bool = False, across: bool = False) -> int:
        """Every task of frame a before every task of frame b (place by place when either side is
        distributive); with `restated` (the tasks frames of b's step or later name), a task said
        again later keeps its later place in the order ("Inspect both POIs. Do the thermal ones
        first, then all the visual inspections."). Returns how many pairs it ordered."""
        fa, fb = frames[a], frames[b]
        # "The thermal imager must have completed both of its scans before ...": the set, not place by place
        fa_dist = fa.distributive and not _WHOLE_SET.search(fa.text.lower())
        ta, tb = of_frame.get(a, []), of_frame.get(b, [])
        # "Thermal inspection of both POIs first, then a visual inspection of each", "First, X of
        # both; second, Y of each": a "first" on the whole earlier step orders step by step; a
        # backward "each" only spreads the later work
        enumerated = any(g.step == fa.step and re.search(r"\bfirst(?:ly)?\b", g.text.lower()) for g in frames)
        # "Once they have been, look at each of them": a plural "they" done is the whole set done
        # ("until spot_ir is done there": "there" is the place of the other clause, each of them in turn)
        plural_done = bool(fa.mentions) and all(m.kind == "ref" and not m.distributive and m.said not in ("there", "here") for m in fa.mentions)
        later = fb.distributive and not (not fa_dist and ((phase and enumerated) or plural_done) and bool(fb.mentions)
                                         and all(m.kind == "ref" for m in fb.mentions))
        # "Before the RGB robot looks at either POI, the IR robot must have finished both": the later
        # work at any of its places waits for the whole set
        later = later and not (not fa_dist and _ANY_PLACE.search(fb.text.lower()) is not None)
        distributive = (fa_dist or later) and not (fa.any_ or fb.any_ or fb.after_all or across)
        # "Each robot should do the farther POI before the nearer one": within each robot's own work
        per_robot = any(_PER_ROBOT.search(f.text.lower()) for f in (fa, fb))
        made = 0
        for x in ta:
            for y in tb:
                if x == y or (distributive and x[1] != y[1]) or (restated is not None and x in restated) or (own and y in ta):
                    continue
                if per_robot and not any(x[0] in mine and y[0] in mine for mine in senses.of_robot.values()):
                    continue
                edges.add((x, y))
                made += 1
        return made

    labels: set[tuple[int, int]] = set()  # (label, place frame): "Thermal and visual: POI 1, then POI 2"
    # a place said alone (or a trip to an inspected place) in an ordering is all the work there:
    # "POI 1 before POI 2", "Do poi_1 before poi_2", "finish it before moving on to POI 1"
    # ("Do POI 1 and then POI 2, each with IR and RGB": a "then" between places orders their work too)
    for i in {x for rel in (*reading.relations, *reading.then_pairs) for x in rel} | {i for i, f in enumerate(frames) if f.event}:
        f = frames[i]
        if f.kind in ("places", "navigate") and f.places and not of_frame.get(i) and not f.negative:
            # "Spot-RGB should visit POI 2 first and then POI 1": a robot's trips order its own work only
            its = senses.of_robot.get(f.agent, ()) if f.agent else ()
            label = [g for g in frames if g.sentence == f.sentence and g.kind == "inspect" and not g.negative and g.lo < f.lo]
            if not its and label and not f.heads and not any(g.mentions for g in label):
                # "Thermal: POI 1, then POI 2.", "IR Spot: POI 1 and then POI 2.": senses said before the
                # places with no place in the sentence of their own (a label) are the work the places order
                # ("Photograph and thermally inspect the two POIs, with POI 1 done last" says its places;
                # "..., then POI 2: a photo" is a label of its own, not places the senses before it order)
                its = tuple(dict.fromkeys(x for g in label for x in g.senses))
                labels.update((frames.index(g), i) for g in label)
            of_frame[i] = [t for t in tasks if t[1] in f.places and t[0] != "navigate" and (not its or t[0] in its)]
            f.stepless = not f.event  # ordered by what it is said before or after, not by the step it stands in
            nothing = (f.text, "what should be done there was not understood")
            related = any(i in rel for rel in reading.relations)  # reported with the relation below
            if f.kind == "places" and not related and all(u[0] != f.text for u in reading.unread) and {p for p in f.places if not any(t[1] == p for t in of_frame[i])}:
                # "Do POI 1 and then POI 2 with IR and RGB": an order of a place where nothing is asked
                reading.unread.append(nothing)
    _parallel_sentences(reading, of_frame)
    for a, b in reading.relations:
        if not of_frame.get(a) or not of_frame.get(b):
            # an order said of work that is not asked for (or was taken out) would be lost
            said = frames[a] if not of_frame.get(a) else frames[b]
            reading.unread.append((said.text, "an ordering was said of work that is not asked for"))
            continue
        if not frames[b].mentions and any(m.kind == "explicit" for m in frames[a].mentions) and set(of_frame[a]) & set(of_frame[b]):
            # "Thermal goes last: only after the thermal at poi_1 and ...": work with no place of its own
            # said after some of itself; which of it is meant is not said
            if (frames[b].text, _SELF_WAIT) not in reading.unread:
                reading.unread.append((frames[b].text, _SELF_WAIT))
            continue
        if not relate(a, b):
            reading.unread.append((frames[b].text, "the ordering relates no two different tasks"))
    task_frames = [i for i in of_frame if of_frame[i]]
    # "afterwards" at the end of a piece, and "then": a new step
    steps = {i: f.step for i, f in enumerate(frames)}
    by_step: dict[int, list[int]] = {}
    for i in task_frames:
        if not frames[i].stepless:
            by_step.setdefault(steps[i], []).append(i)
    ordered = sorted(by_step)
    for s0, s1 in itertools.pairwise(ordered):
        later = frozenset(t for s in ordered if s >= s1 for j in by_step[s] for t in of_frame[j])
        made = 0
        for a in by_step[s0]:
            for b in by_step[s1]:
                made += relate(a, b, restated=later, phase=True)
        if not made:
            reading.unread.append((frames[by_step[s1][0]].text, "the ordering relates no two different tasks"))
    for a, b in reading.then_pairs:
        if (a, b) not in labels:  # the label's work is what the places order, not work before the later place
            relate(a, b, phase=True)
    # "visually and thermally, in that order": each sense after the one said before it, place by place
    for grp in dict.fromkeys(f.group for f in frames if f.in_order):
        members = [f for f in frames if f.group == grp and f.kind == "inspect" and not f.negative]
        made = len(edges)
        order_said = list(dict.fromkeys(sense for f in members for sense in f.senses))
        for first, then in itertools.pairwise(order_said):
            for p in dict.fromkeys(p for f in members for p in f.places):
                if (first, p) in keep and (then, p) in keep:
                    edges.add(((first, p), (then, p)))
        if len(order_said) == 1:
            # "thermal checks of both POIs, one after the other(, POI 2 first)": its places in turn
            places = list(dict.fromkeys(p for f in members for p in f.places))
            firsts = [p for g in frames if g.first and g.sentence == members[0].sentence for p in g.places if p in places] if members else []
            places = list(dict.fromkeys(firsts + places))
            for p0, p1 in itertools.pairwise(places):
                if (order_said[0], p0) in keep and (order_said[0], p1) in keep:
                    edges.add(((order_said[0], p0), (order_said[0], p1)))
        if len(edges) == made and not any(f.first or f.reverse for f in members):
            # "Do it in this order" read as one task: an order of nothing, which would drop the order meant
            said = next(f for f in frames if f.group == grp and f.in_order)
            reading.unread.append((said.text, "an order was said of one task: which tasks does it order?"))
    # "the thermal one first": before every other task of the sentence (or of the instruction)
    for i, f in enumerate(frames):
        if not f.first or i not in of_frame:
            continue
        senses_said = {x for g in frames if g is not f and g.sentence == f.sentence and g.kind == "inspect" and not g.negative for x in g.senses}
        if not f.senses and senses_said:
            # "The IR robot checks both, the cold one first. The RGB robot checks the cold one.": a place
            # first among the work of its sentence is its work there in the senses said, not the rest
            of_frame[i] = [t for t in of_frame[i] if t[0] in senses_said]
        others = [j for j in task_frames if j != i and frames[j].sentence == f.sentence and set(of_frame[j]) - set(of_frame[i])]
        sentence_work = {t for j in others for t in of_frame[j]}
        if others and not f.senses and not f.all_senses and sentence_work & set(of_frame[i]):
            # "the thermal robot checks both, the cold one first": the sentence's work at that place,
            # not work asked there elsewhere
            of_frame[i] = [t for t in of_frame[i] if t in sentence_work]
        others = others or [j for j in task_frames if j != i and set(of_frame[j]) - set(of_frame[i])]
        opening = next(g for g in frames if g.sentence == f.sentence)
        if f.senses and len(f.places) == 1 and any(g.first and g is not f and g.sentence == f.sentence and len(g.places) == 1 and g.places != f.places
                                                   for g in frames):
            # "rgb first on the warm one, ir first on the cold one": a first at each place, among its work
            for j in task_frames:
                edges.update((x, y) for x in of_frame[i] for y in of_frame[j] if j != i and y[1] in f.places and x != y)
            continue
        # ("the same at POI 1 (heat scan first, then photo)": first among the work restated for the place)
        restated = any(g.restated and g.sentence == f.sentence and g.lo < f.lo and g.places == f.places for g in frames)
        # ("POI 2: heat scan first": a label of one place is said in front as "At POI 2," is)
        labelled = opening is not f and opening.kind == "places" and opening.scope and opening.closed and bool(f.senses)
        if restated or ((labelled or re.match(r"(?:at|for|on|in)\b", opening.text.lower())) and len(opening.places) == 1
                        and not opening.distributive and f.places == opening.places):
            # "At POI 2, do thermal first": first among the work at that place, not before the rest
            for j in others:
                edges.update((x, y) for x in of_frame[i] for y in of_frame[j] if y[1] in f.places and x != y)
            continue
        # ("Thermal and visual at each POI, POI 2 first": a place said first orders across the places,
        # whatever "each" spreads the rest over)
        across = not f.senses and any(m.kind == "explicit" for m in f.mentions)
        for j in others:
            # ("..., and the thermal camera on poi_1; the thermal goes first": said after the rest, with no
            # place of its own, it is first before all of that work, not place by place)
            relate(i, j, own=True, across=across or (not (f.mentions or f.distributive) and j < i and frames[j].group != f.group))
    for i, f in enumerate(frames):
        # "POI 2 first and photograph both POIs", "begin with POI 2 and scan both": one frame took in
        # the place said first and the rest, so its "first" orders nothing; which goes first is reported
        if f.first and not f.negative and len(f.mentions) > 1 and len(of_frame.get(i, ())) > 1 \
                and not any(x in of_frame[i] for x, _y in edges):
            reading.unread.append((f.text, "a 'first' was said inside the work it would order: which goes first?"))
    for f in frames:
        # "... and spot_rgb at them in the opposite order": its places in turn, as `_reversed_orders` set them
        if f.reverse and not f.negative:
            for s, (p0, p1) in itertools.product(f.senses, itertools.pairwise(f.places)):
                edges.add(((s, p0), (s, p1)))
    for i, f in enumerate(frames):
        if f.last_here and of_frame.get(i):
            own = set(of_frame[i])
            edges.update((x, y) for x in tasks if x[1] in f.places and x not in own and x[0] != "navigate" for y in of_frame[i])
    edges = {(x, y) for x, y in edges if x in keep and y in keep}
    for i, f in enumerate(frames):
        if f.reverse_senses:
            # "at POI 2 it's the other way round": the order said among the work at one other place, reversed
            its_places = set(f.places)
            elsewhere = [(x, y) for x, y in edges if x[1] == y[1] and x[1] not in its_places and x[0] != y[0]]
            if len({x[1] for x, _y in elsewhere}) != 1 or not of_frame.get(i):
                reading.unread.append((f.text, "which order? say the work at its place in turn"))
                continue
            edges.update(((y[0], p), (x[0], p)) for x, y in elsewhere for p in its_places if (x[0], p) in keep and (y[0], p) in keep)
    for i, f in enumerate(frames):
        # "the visual reading at POI 2 can happen whenever": none of its work waits for other work
        # (other work may still wait for it: "... whenever, but the photos wait for the thermal at POI 1")
        if f.free_time and (not of_frame.get(i) or any(y in of_frame[i] for _x, y in edges)):
            reading.unread.append((f.text, "an order was said of work said to go at any time"))
    for span, scope, where in reading.free_orders:
        # "at POI 1 the order is free": no order read among the work there (or across the places)
        if any(x[1] in where and y[1] in where and (x[1] == y[1]) == (scope == "within") for x, y in edges):
            reading.unread.append((span, "an order was asked for too: which work may go in any order?"))
    # place by place, visual before thermal (then any other sense), as far as the order allows
    place_rank = {p: k for k, p in enumerate(dict.fromkeys(p for _s, p in tasks))}
    sense_rank = {"visual": 0, "thermal": 1, "navigate": 3}
    tasks = sorted(tasks, key=lambda t: (place_rank[t[1]], sense_rank.get(t[0], 2)))
    order = _topological(tasks, edges)
    if order is None:
        reading.unread.append(("the order", "the order asked for has a cycle"))
        order = tasks
        edges = set()
    index = {t: k for k, t in enumerate(order)}
    base = len(st.ops)
    for s, p in order:
        after = sorted(base + index[x] for x, y in edges if y == (s, p))
        if s == "navigate":
            st.ops.append(Op("navigate", target=p, group=st.group, desc=f"Go to {pretty(p)}", after=after))
            continue
        extra: dict[str, object] = {}
        kind = op_kind(s)
        if canonical(senses.capability[s]) != kind:
            # a capability no skill synonym names ("flir_cam"): the task requires it by its own name
            kind = "inspect"
            extra["skills"] = (senses.capability[s],)
            extra["prefix"] = s
        word = ADVERB.get(s, s.capitalize() + " inspection of")
        desc = f"{word} characterize {pretty(p)}" if s in ADVERB else f"{word} {pretty(p)}"
        st.ops.append(Op(kind, target=p, group=st.group, desc=desc, after=after, extra=extra))
    _reports(st, reading, base)
    if reading.capacity is not None:
        st.capacity_rule = reading.capacity
    if len(st.ops) == base and not reading.unread and frames:
        reading.unread.append((frames[-1].text, "no task is asked for"))


def _everywhere(st: ParseState, frames: list[Frame]) -> None:
    """"all thermal first, then visual" with no place said anywhere: a sense quantified as a whole
    is its work at every point of interest of the team, and so is the work ordered beside it."""
    if any(f.places or f.mentions for f in frames) or not any(f.any_ and f.kind == "inspect" and not f.negative for f in frames):
        return
    every = tuple(placefind.pois(st.team))
    for f in frames:
        if f.kind == "inspect" and not f.negative and f.senses:
            f.places = every


def _parallel_sentences(reading: Reading, of_frame: dict[int, list[tuple[str, str]]]) -> None:
    """"POI 1: photo, then heat scan. POI 2: heat scan only.": a sentence that opens with no
    ordering word, after a sentence with steps of its own, about places none said before, is
    work beside those steps, not after their last one; a later "Then ..." still follows it. So is a
    sentence after one whose closing "afterwards" ordered it after the sentence before it ("Heat-scan
    POI 2. Photograph it afterwards. POI 1: photo only."); there, work at a place said before is
    reported (beside the steps or after them?)."""
    frames = reading.frames
    for k in sorted({f.sentence for f in frames}):
        mine = [i for i, f in enumerate(frames) if f.sentence == k and of_frame.get(i)]
        tailed = k - 1 in reading.tailed
        opened = tailed or k - 1 in reading.headed  # the sentence before is a step of its own
        before = [i for i, f in enumerate(frames) if (f.sentence == k - 1 or (opened and f.sentence == k - 2)) and of_frame.get(i)]
        if not mine or not before or k in reading.headed or (opened and k in reading.tailed) or any(i in rel for rel in reading.relations for i in mine):
            continue
        if len({frames[i].step for i in before}) < 2 or len({frames[i].step for i in mine}) != 1:
            continue
        said = {t[1] for j, f in enumerate(frames) if f.sentence < k for t in of_frame.get(j, [])}
        if said & {t[1] for i in mine for t in of_frame[i]}:
            if tailed and frames[mine[0]].step == max(frames[i].step for i in before):
                reading.unread.append((frames[mine[0]].text, "after the work the order before was said of, or beside it? say which"))
            continue
        step = frames[mine[0]].step
        for i in mine:
            frames[i].stepless = True
            reading.relations.extend((i, j) for j, g in enumerate(frames) if g.sentence > k and g.step > step and of_frame.get(j)
                                     and not g.stepless)


def _check_only(reading: Reading, frames: list[Frame], tasks: list[tuple[str, str]],
                of_frame: dict[int, list[tuple[str, str]]]) -> list[tuple[str, str]]:
    """"only" says a frame's tasks are all there is of its senses (at other places) or of its
    places (in other senses): "visually inspect only the first one", "POI 2: thermal only". Said
    of a place ("POI 2 only", "just the second one") it rules out the other places; said of senses
    alone ("Thermal only.") it rules out the other senses; otherwise a reading is taken when one of
    the two holds. A sentence of its own after the work narrows it when that leaves no work outside
    what it names ("Photograph both POIs. POI 2 only."); anything else asked for beside it is
    reported, never kept or dropped in silence. Returns the tasks left."""
    work = [t for t in tasks if t[0] != "navigate"]
    drop: set[tuple[str, str]] = set()
    for i, f in enumerate(frames):
        only_places = {p for m in f.mentions if m.only for p in m.places} if _PLACE_ONLY.search(f.text.lower() + " .") else set()
        if not (f.only or only_places) or f.negative or f.kind != "inspect" or not f.places:
            continue
        if only_places and set(f.places) - only_places and not only_places <= {p for m in f.mentions if not m.only for p in m.places}:
            only_places = set(f.places)  # "Thermal at POI 1 and POI 2 only": of the whole list
        partners = [frames[j] for pair in reading.relations if i in pair for j in pair if j != i]
        if any(g.places == f.places and g.senses != f.senses and not g.mentions for g in partners):
            continue  # "thermal before visual at poi_1 only": where the order holds, said once for both
        if only_places and set(f.places) - only_places:
            # "Heat-scan POI 1 and POI 2 -- POI 2 only": the same work said of more places than the "only"
            reading.unread.append((f.text, "'only' said of " + ", ".join(pretty(p) for p in sorted(only_places))
                                   + " and other places asked for beside it"))
            continue
        mine = set(of_frame.get(i, []))
        ss = {s for s, _p in mine} or set(f.senses)
        other_places = [t for t in work if t not in mine and t[0] in ss and t[1] not in f.places]
        other_senses = [t for t in work if t not in mine and t[1] in f.places and t[0] not in ss]
        if only_places:
            ruled_out = other_places
        elif not f.mentions and _SENSES_ONLY.search(f.text.lower().strip()):
            ruled_out = other_senses  # "Thermal only." after the work: of the senses
        elif other_places and other_senses:
            ruled_out = other_places + other_senses
        else:
            continue
        if not ruled_out:
            continue
        earlier = {j for j, g in enumerate(frames) if set(of_frame.get(j, [])) & set(ruled_out)}
        # (narrowed only when no work would be left outside what the "only" names)
        outside = [t for t in work if t not in ruled_out and (t[1] not in f.places if only_places else t[0] not in ss)]
        if earlier and all(frames[j].sentence < f.sentence and not frames[j].only for j in earlier) and not outside \
                and mine <= {t for j, g in enumerate(frames) if g.sentence < f.sentence for t in of_frame.get(j, [])}:
            drop.update(ruled_out)
            continue
        reading.unread.append((f.text, "'only' is contradicted by other tasks asked for: "
                               + ", ".join(f"{s} at {pretty(p)}" for s, p in ruled_out)))
    for j in of_frame:
        of_frame[j] = [t for t in of_frame[j] if t not in drop]
    return [t for t in tasks if t not in drop]


def _check_counts(reading: Reading, frames: list[Frame], of_frame: dict[int, list[tuple[str, str]]]) -> None:
    """"Take two photos of POI 1": a task is one sense at one place, so a number of tasks said of
    a frame is checked against what it reads ("two photos of the POIs", "two inspections of POI 1"
    are read), never dropped."""
    # (the copies "the same two checks for POI 2" made share their span: counted together)
    said: dict[tuple[int, int, int], list[int]] = {}
    for i, f in enumerate(frames):
        if f.count and not f.negative and i in of_frame:
            said.setdefault((f.sentence, f.lo, f.hi), []).append(i)
    for ids in said.values():
        f = frames[ids[0]]
        mine = [t for i in ids for t in of_frame[i]]
        have = len(mine) // max(1, len(f.places)) if f.distributive else len(mine)
        if have != f.count:
            reading.unread.append((f.text, f"{f.count} said, {have} read: one task is one sense at one place"))


def _reports(st: ParseState, reading: Reading, base: int) -> None:
    inspected = [i for i in range(base, len(st.ops)) if st.ops[i].kind in ("inspect_visual", "inspect_thermal", "inspect")]
    for f in reading.frames:
        if f.kind != "report":
            continue
        if not f.places:
            st.ops.append(Op("report", target=None, group=st.group, desc="Write the report", after=list(inspected)))
            continue
        for p in f.places:
            mine = [i for i in inspected if st.ops[i].target == p]
            st.ops.append(Op("report", target=p, group=st.group, desc=f"Write the report for {pretty(p)}", after=mine,
                             extra={"own_deps": bool(mine)}))


def _topological(tasks: list[tuple[str, str]], edges: set[tuple[tuple[str, str], tuple[str, str]]]) -> list[tuple[str, str]] | None:
    left = list(tasks)
    out: list[tuple[str, str]] = []
    while left:
        ready = [t for t in left if not any(y == t and x in left for x, y in edges)]
        if not ready:
            return None
        out.append(ready[0])
        left.remove(ready[0])
    return out
