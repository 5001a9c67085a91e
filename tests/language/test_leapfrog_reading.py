"""The advance reader (`fleet.language.offline.leapfrog`) on wordings of each part of the frame:
how far, how long a segment or how many, who starts, and alternation or independence."""

from __future__ import annotations

from pathlib import Path

import pytest

from fleet.language import PartialReading, build_mission
from fleet.model import load_team

TEAM = load_team(Path(__file__).resolve().parents[2] / "examples" / "teams" / "leapfrog.yaml")


def _reading(text: str) -> tuple[list[tuple[str, float]], bool]:
    """The legs in task order as (robot, x of the leg's end), and whether they form one chain."""
    p = build_mission(text, TEAM)
    assert p.unparsed == ()
    legs = [(t["id"].removeprefix("advance_").rsplit("_", 1)[0], p.mission.locations[t["location"]][0]) for t in p.task_graph]
    chained = all(nxt["dependencies"] == [prev["id"]] for prev, nxt in zip(p.task_graph, p.task_graph[1:], strict=False))
    return legs, chained


def _alternating(first: str, seg: float, per_robot: int) -> list[tuple[str, float]]:
    other = "spot_b" if first == "spot_a" else "spot_a"
    return [(r, k * seg) for k in range(1, per_robot + 1) for r in (first, other)]


@pytest.mark.parametrize(("text", "seg", "per_robot"), [
    # a count with its qualifier, per robot or in all
    ("Leapfrog the corridor, three hops apiece.", 4, 3),
    ("Take turns down the lane, two bounds for each robot.", 6, 2),
    ("Leapfrog along the lane in six bounds between them.", 4, 3),
    ("Bound to the end of the lane, eight hops in all.", 3, 4),
    ("Cover 8 m in alternating hops, two hops per robot.", 4, 2),
    # the lane divided, each robot's lane in that many legs
    ("Break the corridor up into four equal legs and leapfrog.", 3, 4),
    ("Divide the lane into eight hops in total and take turns.", 3, 4),
    # a segment as a part of the lane
    ("Leapfrog to the far end, every hop a third of the lane.", 4, 3),
    ("Take turns to the end with bounds of half the lane each.", 6, 2),
    ("Go over half the lane by turns, a quarter of the lane per hop.", 3, 2),
    # a length with its manner, and other nouns of a leg
    ("Cover 6 m using 3 m overwatch bounds.", 3, 2),
    ("Go 8 m in 2 m alternating leaps.", 2, 4),
    # the distance said of the robots, of the lane, or by the lane's end
    ("Leapfrog in 3 m hops until the two Spots are 9 m along the lane.", 3, 3),
    ("Leapfrog the whole lane length in 6 m bounds.", 6, 2),
    ("Robots go forward 4 m every time by turn until finish the lane.", 4, 3),
    ("Under overwatch, 2 m a go, to the finish line.", 2, 6),
    ("Each robot should hop 4 m and wait for its teammate to hop 4 m, and so on, to the end.", 4, 3),
    # how far as a bare length, a label, or the middle of the lane
    ("Alternate 4 m hops up to 12 m.", 4, 3),
    ("Take turns, 4 m at a time, and stop at 8 m.", 4, 2),
    ("Distance: 12 m. Hop: 4 m. Leapfrog.", 4, 3),
    ("Leapfrog halfway down the lane in 2 m hops.", 2, 3),
    ("The robots advance until the middle of lane, every hop 3 m, one robot and then the other robot.", 3, 2),
    # a count and the length of each leg, and the whole way in one leg each
    ("Each Spot makes 3 hops of 4 m, taking turns.", 4, 3),
    ("I'd like each robot to do three 4 m hops, alternating between them.", 4, 3),
    ("Get to the end of the lane in one push each, one after the other.", 12, 1),
    # robot dogs, and the other robot said without its article
    ("Both robot dogs leapfrog 12 m, 4 m a go.", 4, 3),
    ("one hops 4 m, other hops 4 m, until 12 m", 4, 3),
    # an advance of a length is how far; a leapfrog word read by any reader still alternates
    ("Carry out a leapfrog advance of 8 m with 4 m hops.", 4, 2),
    ("Split the corridor into three leapfrog legs per robot.", 4, 3),
    ("The Spots take turns hopping 4 m until both reach the 12 m line.", 4, 3),
    ("The robots should alternate advancing by 4 meters until they've gone the length of the lane.", 4, 3),
    ("Alternate the Spots in 4 m bounds over the first 8 m of the lane.", 4, 2),
    ("Each robot leapfrogs the other in 4 m hops to 12 m.", 4, 3),
    # one after the other, said as a manner
    ("Advance 12 m in 4 m steps, in sequence.", 4, 3),
    ("Advance 12 m in 4 m steps, one by one.", 4, 3),
    ("Advance 12 m in 4 m steps, never both moving.", 4, 3),
    ("Move 12 m in 4 m steps, each robot moving only when the other has stopped.", 4, 3),
    ("Hop in 4 m hops. Only one robot moves at any one time. Stop at 8 m.", 4, 2),
    ("Overwatch drill, 4 m legs; while one robot is moving the other must be stationary. Go to the end.", 4, 3),
    # a segment said by where the robots stop
    ("Leapfrog 8 m, stopping every 4 m.", 4, 2),
    ("Leapfrog 8 m, with 4 m between halts.", 4, 2),
    # a count of moves
    ("Leapfrog 12 m, each robot hopping three times.", 4, 3),
])
def test_distance_and_segments_said_many_ways(text: str, seg: float, per_robot: int) -> None:
    legs, chained = _reading(text)
    assert chained
    assert sorted(legs) == sorted(_alternating("spot_a", seg, per_robot))


@pytest.mark.parametrize(("text", "first"), [
    ("Leapfrog 12 m in 4 m bounds; first mover: robot B.", "spot_b"),
    ("Leapfrog 12 m in 4 m bounds, first up is Spot A.", "spot_a"),
    ("Leapfrog 12 m in 4 m bounds with spot_b as the lead.", "spot_b"),
    ("Leapfrog 12 m in 4 m bounds; spot_a is to be the one who goes first.", "spot_a"),
    ("Leapfrog 12 m in 4 m bounds. Spot B kicks things off.", "spot_b"),
    # negated: the other robot starts
    ("Leapfrog 12 m in 4 m bounds, spot_a must not go first.", "spot_b"),
    ("Leapfrog 12 m in 4 m bounds. Don't let Spot B start.", "spot_a"),
    ("Leapfrog 12 m in 4 m bounds, never starting with spot_a.", "spot_b"),
    ("Leapfrog 12 m in 4 m bounds; spot_b shouldn't be the one to lead.", "spot_a"),
    ("Leapfrog 12 m in 4 m bounds, and spot_b should never lead.", "spot_a"),
    ("Leapfrog 12 m in 4 m bounds; spot_a is not allowed to go first.", "spot_b"),
    ("Leapfrog 12 m in 4 m bounds; spot_b first, not spot_a.", "spot_b"),
    ("Leapfrog 12 m in 4 m bounds; not spot_b but spot_a first.", "spot_a"),
    ("Leapfrog 12 m in 4 m bounds; spot_a last.", "spot_b"),
    # described by its lane
    ("Leapfrog 12 m in 4 m bounds. The right-lane robot shouldn't start.", "spot_a"),
    ("Leapfrog 12 m in 4 m bounds, the robot in the right lane goes first.", "spot_b"),
    ("Leapfrog 12 m, 4 m a go, the left dog first.", "spot_a"),
    ("Leapfrog the lane in 4 m hops, beginning from spot_b.", "spot_b"),
    ("Do a leapfrog of 12 m where every hop is 4 m, but don't start with spot_b.", "spot_a"),
    # a robot and its length, in turn
    ("Alternate: spot_b 4 m, spot_a 4 m, and so on to the end.", "spot_b"),
    ("spot_b hops 4 m, then spot_a hops 4 m, and they keep alternating until both are at 12 m.", "spot_b"),
    # one robot before or after the other, a label, a role
    ("Leapfrog 12 m; every hop four metres; robot B should go before robot A.", "spot_b"),
    ("Leapfrog 12 m in 4 m hops. spot_a goes after spot_b.", "spot_b"),
    ("Leapfrog 12 m in 4 m hops and spot_b moves after spot_a every time.", "spot_a"),
    ("Leapfrog along the lane. Hops: 4 m. Lead: spot_b.", "spot_b"),
    ("Leapfrog 12 m in 4 m hops; the opening hop is for spot_b.", "spot_b"),
    ("Cover 12 m by leapfrogging in 4 m hops, the right robot moving off first.", "spot_b"),
    ("Leapfrog, 4 m hops, 12 m total, robot B to lead.", "spot_b"),
    ("Leapfrog 12 m in 4 m hops. Spot B initiates.", "spot_b"),
    ("Walk both Spots up their lanes 4 m at a stretch, alternating, with B opening.", "spot_b"),
    # the order of the moves as a list of names or capitals, the team addressed
    ("Leapfrog 12 m in 4 m hops, alternating robots: spot_b, spot_a, spot_b, spot_a.", "spot_b"),
    ("Leapfrog 12 m in 4 m hops, in the order spot_b then spot_a.", "spot_b"),
    ("Leapfrog: 12 m, 4 m hops, order B-A-B-A.", "spot_b"),
    ("Hop both Spots, each hop 4 m, the lane's whole length, B then A.", "spot_b"),
    ("Spots A and B: alternate 4 m hops to the 12 m mark, B first.", "spot_b"),
    ("Move forward 12 m, four metres per hop, robots alternating, with spot_b going ahead of spot_a.", "spot_b"),
    ("Leapfrog 12 m in 4 m hops without spot_a going first.", "spot_b"),
    ("Leapfrog the entire lane, 4 m hops, and whoever is on the right goes first.", "spot_b"),
    ("Leapfrog 12 m in four-metre hops, spot_b up first.", "spot_b"),
    # what a robot does first is read before "first" is taken as a role of the robot after it
    ("Advance in overwatch: 4 m bounds, 12 m, spot_b moves first, spot_a overwatches.", "spot_b"),
    ("Cover 12 m with 4 m bounds. Spot B moves first while Spot A provides overwatch.", "spot_b"),
    # the robot said holding does not move first
    ("spot_a covers, spot_b moves 4 m, then they swap, to 12 m.", "spot_b"),
    ("Spot B holds, Spot A moves 4 m; swap; to the 12 m mark.", "spot_a"),
    # the robots addressed, the odd and even bounds
    ("Take it in turns to advance 4 m, until you're both at 12 m. spot_b, you go first.", "spot_b"),
    ("spot_b, you start; spot_a, you follow. 4 m bounds to the end.", "spot_b"),
    ("Leapfrog to the end: spot_b does the odd hops, spot_a the even ones, 4 m each.", "spot_b"),
    ("Two Spots, one lane each, 12 m long. Each hop is 4 m. They alternate, right one first.", "spot_b"),
    # waiting for the other to go first, moving only after it
    ("The Spots leapfrog 12 m; 4 m bounds; spot_a must wait for spot_b to move first.", "spot_b"),
    ("Leapfrog 12 m in 4 m bounds. spot_a only moves after spot_b has moved.", "spot_b"),
    ("Over the 12 m lane, leapfrog with 4 m bounds; spot_b shall commence.", "spot_b"),
    ("Complete a 12 m leapfrog with 4 m legs, letting spot_b lead.", "spot_b"),
    ("Spot B, you're first. Leapfrog 12 m in 4 m bounds.", "spot_b"),
    ("Leapfrog 12 m with 4 m legs, spot_b at the front.", "spot_b"),
    ("Make the two Spots leap-frog along the lane: bound length 4 m, first bound by the right-hand robot.", "spot_b"),
    ("Hey team, let's leapfrog to the end of the lane. Keep hops at 4 m and let the right Spot go first, thanks!", "spot_b"),
    ("Spot A and Spot B should alternate; bound size 4 m; finish at the 12 m point; Spot B starts.", "spot_b"),
    # the bounds numbered
    ("Leapfrog 12 m. Hop 1: spot_b. Hop 2: spot_a. Keep alternating, 4 m each.", "spot_b"),
    ("Leapfrog 12 m in 4 m hops; the first hop goes to spot_b.", "spot_b"),
    ("Have them leapfrog in 4-meter bounds till the end; Spot B starts it off.", "spot_b"),
    # a heading, a reason
    ("Job #14. Leapfrog 12 m in 4 m hops, spot_b first.", "spot_b"),
    ("Take turns, 4 m at a time, to 12 m. The one in the left lane should move first because it has a clear view.", "spot_a"),
    # a misspelt robot id or word of the advance, one edit from it
    ("sopt a first, leapfrog in 4m segmnets, up to 12m", "spot_a"),
    ("Leapfrog 12 m in 4 m bounds, spto_b first.", "spot_b"),
    # the letter of its id in the spelling alphabet
    ("Spot Bravo leads; leapfrog 12 m in 4 m hops.", "spot_b"),
    # who starts said by the order of the moves, and the robot that answers
    ("spot_b takes a 4 m bound, and spot_a answers every bound with one of its own, to the 12 m mark.", "spot_b"),
    ("Spot A takes a 4 m bound; then Spot B takes a 4 m bound, and so on to the end.", "spot_a"),
])
def test_who_starts(text: str, first: str) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating(first, 4, 3)


def test_negated_simultaneity_is_alternation() -> None:
    legs, chained = _reading("Both robots go to 12 m in 4 m increments; they must not move at the same time; spot_b goes ahead first.")
    assert chained
    assert legs == _alternating("spot_b", 4, 3)


@pytest.mark.parametrize("text", [
    "Leapfrog 12 m in 4 m hops, whichever robot goes first.",
    "Leapfrog 12 m in 4 m hops; who starts is not important.",
    "Leapfrog 12 m in 4 m hops, no preference who starts.",
    "Leapfrog 12 m in 4 m hops; you pick who starts.",
    "Leapfrog 12 m in 4 m hops; start whichever robot you like.",
])
def test_no_robot_asked_to_start(text: str) -> None:
    legs, chained = _reading(text)
    assert chained
    assert legs == _alternating(legs[0][0], 4, 3)


@pytest.mark.parametrize("text", [
    "Both robots to the end in 4 m hops, same time.",
    "Take the robots to the 12 m mark with 4 m bounds; no alternation needed.",
    "Send both Spots to the end in 4 m legs, each at its own pace.",
    "Advance 12 m in 4 m segments, separately.",
    "Go down the lane 4 m at a time, not in turns.",
])
def test_independence_said_outright(text: str) -> None:
    legs, chained = _reading(text)
    assert not chained
    assert sorted(legs) == sorted(_alternating("spot_a", 4, 3))


@pytest.mark.parametrize("text", [
    # how many legs: neither per robot nor in all, or both
    "Leapfrog the lane in six bounds.",
    "Leapfrog the lane, three bounds each, six in total.",
    "Leapfrog the lane, the robots hopping four times.",
    # how far: each robot's, or all of theirs together?
    "Leapfrog 24 m in total between the two robots, 3 m bounds.",
    "Together the robots cover 24 m, leapfrogging in 3 m bounds.",
    # the whole lane (12 m) and another distance
    "Advance to the end in 3 m bounds, 6 m in total.",
    # who starts, said twice or both ways
    "Leapfrog 12 m in 3 m bounds, spot_a first. Start with spot_b.",
    "Leapfrog 12 m in 3 m bounds; spot_a first, but spot_a should not be the one to start.",
    "Leapfrog 12 m in 3 m bounds; spot_a first, not spot_a.",
    # leave to start is no order to
    "Leapfrog 12 m in 3 m bounds; spot_b is allowed to go first.",
    # a robot said before the first move read, doing what is not read
    "Spot A, 3 m; then Spot B moves 3 m, and so on to the end.",
    # a reason that holds a robot, a number or a constraint word is not passed over
    "Leapfrog 12 m in 4 m hops, spot_b first since spot_a is slower.",
    "Leapfrog 12 m in 4 m hops, because the lane is only 8 m long.",
    # "in order" says no order of the robots
    "Advance 12 m in 3 m steps, in order.",
    # a word two edits from the robot's id is not taken for it
    "Leapfrog 12 m in 3 m bounds, stop b first.",
    # a robot named alone with nothing read of what it does
    "Leapfrog 12 m in 3 m bounds. Pointman: spot_b.",
    # two segment lengths
    "Leapfrog 12 m in 3 m bounds, every bound a third of the lane.",
    # alternation and independence both
    "Leapfrog 12 m in 3 m bounds, each at its own pace.",
])
def test_what_does_not_settle_the_advance_is_refused(text: str) -> None:
    with pytest.raises(PartialReading):
        build_mission(text, TEAM)
