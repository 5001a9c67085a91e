"""Constraint families of the CP-SAT model, one private function each.

Windows and the release time live in the variables' domains, frozen work in fixed variables
(variables.py). An infeasible mission is blamed on a family by re-solving a copy of the mission
with that family removed (diagnose.py).
"""

from __future__ import annotations

from typing import Any

from ortools.sat.python import cp_model

from fleet.schedulers.cpsat.variables import Lit, Variables


def add_constraints(v: Variables) -> None:
    _precedence(v)
    _robot_overlap(v)
    _resources(v)
    _travel(v)
    _redundant(v)


def _precedence(v: Variables) -> None:
    for t in v.mission.tasks:
        tv = v.tasks[t.id]
        for p in t.after:
            v.model.add(tv.start >= v.tasks[p].end)


def _robot_overlap(v: Variables) -> None:
    for r in v.mission.robot_ids:
        ivs = [tv.intervals[r] for tv in v.tasks.values() if r in tv.intervals]
        if len(ivs) > 1:
            v.model.add_no_overlap(ivs)


def _resources(v: Variables) -> None:
    for res, cap in v.mission.resources.items():
        users = [v.tasks[t.id].master for t in v.mission.tasks if res in t.uses]
        if len(users) <= cap:
            continue
        if cap == 1:
            v.model.add_no_overlap(users)
        else:
            v.model.add_cumulative(users, [1] * len(users), cap)


def _ancestors(v: Variables) -> dict[str, int]:
    """Transitive predecessors of each task as a bit set over topological positions."""
    pos = {tid: i for i, tid in enumerate(v.mission.topological_order)}
    anc: dict[str, int] = {}
    for tid in v.mission.topological_order:
        bits = 0
        for p in v.mission.task(tid).after:
            bits |= anc[p] | (1 << pos[p])
        anc[tid] = bits
    return anc


def travel_robots(v: Variables) -> list[str]:
    """Robots whose routes matter: they may do at least one task with a location."""
    m = v.mission
    if not m.has_travel:
        return []
    return [
        r for r in m.robot_ids
        if any(r in tv.presence and m.task(tid).location is not None for tid, tv in v.tasks.items())
    ]


def _travel(v: Variables) -> None:
    """Exact sequence-dependent travel: one circuit per robot over the tasks it may do.

    Arc i->j means j is the next task of the robot after i (node 0 is its start and route end).
    A located task j needs the robot's idle time since its last located task to cover the leg; a
    task without location leaves the robot where it is, so for those we track the robot's place
    (one Boolean per candidate place) and the idle time gathered since it was last at a place.
    """
    m, g, model = v.mission, v.grid, v.model
    pos = {tid: i for i, tid in enumerate(m.topological_order)}
    anc = _ancestors(v)
    for r in travel_robots(v):
        start_loc = m.robot(r).start
        nodes = [tid for tid in v.tasks if r in v.tasks[tid].presence]
        v.nodes[r] = nodes
        located = {tid for tid in nodes if m.task(tid).location is not None}
        unlocated = [tid for tid in nodes if tid not in located]
        places = sorted({m.task(t).location for t in located}, key=str)  # type: ignore[arg-type]
        place_opts: list[str | None] = [start_loc, *[p for p in places if p != start_loc]]
        at: dict[str, dict[str | None, Lit]] = {}
        idle: dict[str, cp_model.IntVar] = {}
        if located and unlocated:
            for tid in unlocated:
                tv = v.tasks[tid]
                at[tid] = {p: model.new_bool_var(f"at_{tid}_{r}_{p}") for p in place_opts}
                model.add(sum(at[tid].values()) == tv.presence[r])
                idle[tid] = model.new_int_var(0, g.horizon, f"idle_{tid}_{r}")
        arcs: dict[tuple[int, int], Any] = {}  # literals, some negated presences
        empty = model.new_bool_var(f"empty_{r}")
        arcs[(0, 0)] = empty
        for k, tid in enumerate(nodes, start=1):
            lit = v.tasks[tid].presence[r]
            model.add_implication(empty, lit.Not())
            if not v.tasks[tid].frozen:
                arcs[(k, k)] = lit.Not()
        for k, j in enumerate(nodes, start=1):
            tj = v.tasks[j]
            lit = model.new_bool_var("")
            arcs[(0, k)] = lit
            loc_j = m.task(j).location
            if loc_j is not None:
                model.add(tj.start >= g.travel(r, start_loc, loc_j)).only_enforce_if(lit)
            elif at:
                model.add_bool_or([at[j][start_loc]]).only_enforce_if(lit)
                model.add(idle[j] <= tj.start).only_enforce_if(lit)
            arcs[(k, 0)] = model.new_bool_var("")
        for a, i in enumerate(nodes, start=1):
            v.check_clock()
            ti = v.tasks[i]
            loc_i = m.task(i).location
            for b, j in enumerate(nodes, start=1):
                if a == b or (anc[i] >> pos[j]) & 1:
                    continue  # j must end before i starts, so j never directly follows i
                tj = v.tasks[j]
                lit = model.new_bool_var("")
                arcs[(a, b)] = lit
                loc_j = m.task(j).location
                if loc_j is not None and loc_i is not None:
                    model.add(tj.start >= ti.end + g.travel(r, loc_i, loc_j)).only_enforce_if(lit)
                elif loc_j is not None:  # i has no place: the leg starts where the robot was
                    model.add(tj.start >= ti.end).only_enforce_if(lit)
                    for p, here in at[i].items():
                        need = g.travel(r, p, loc_j)
                        if need:
                            model.add(idle[i] + tj.start - ti.end >= need).only_enforce_if([lit, here])
                else:
                    model.add(tj.start >= ti.end).only_enforce_if(lit)
                    if at:
                        if loc_i is not None:
                            model.add_bool_or([at[j][loc_i]]).only_enforce_if(lit)
                            model.add(idle[j] <= tj.start - ti.end).only_enforce_if(lit)
                        else:
                            for p in place_opts:
                                model.add(at[j][p] == at[i][p]).only_enforce_if(lit)
                            model.add(idle[j] <= idle[i] + tj.start - ti.end).only_enforce_if(lit)
        model.add_circuit([(a, b, lit) for (a, b), lit in arcs.items()])
        v.arcs[r] = arcs


#: cap on head/tail load cuts, so large missions do not pay for them in model-building time
MAX_CUTS = 4000
CUT_TASKS = 100  # above this the cuts cost FJSP search more than their bound gives (docs/cpsat.md)


def _heads_tails(v: Variables) -> tuple[dict[str, int], dict[str, int]]:
    """Earliest start (precedence, release) and least remaining work after each task, in ticks."""
    m = v.mission
    head: dict[str, int] = {}
    tail: dict[str, int] = {}
    for tid in m.topological_order:
        tv = v.tasks[tid]
        head[tid] = max([tv.lo, *(head[p] + min(v.tasks[p].durations.values()) for p in m.task(tid).after)])
    for tid in reversed(m.topological_order):
        tail[tid] = max([0, *(tail[q] + min(v.tasks[q].durations.values()) for q in m.successors[tid])])
    return head, tail


def _load_cuts(v: Variables) -> None:
    """For each robot and each (head h, tail q) threshold, the tasks that cannot start before h and
    leave at least q of work after them fit between h and makespan - q."""
    model, mk = v.model, v.makespan
    assert mk is not None
    if len(v.tasks) > CUT_TASKS or not v.options.cuts:
        return
    head, tail = _heads_tails(v)
    budget = MAX_CUTS
    for r in v.mission.robot_ids:
        ts = [tid for tid, tv in v.tasks.items() if r in tv.presence and not tv.frozen]
        hs, qs = sorted({head[t] for t in ts}), sorted({tail[t] for t in ts})
        if len(hs) * len(qs) > budget:
            return
        budget -= len(hs) * len(qs)
        for h in hs:
            for q in qs:
                group = [t for t in ts if head[t] >= h and tail[t] >= q]
                if (h or q) and len(group) > 1:
                    model.add(h + q + sum(v.tasks[t].durations[r] * v.tasks[t].presence[r] for t in group) <= mk)


def _redundant(v: Variables) -> None:
    """Implied constraints that tighten the bound: each robot's load (also between heads and
    tails) and the team's total work fit before the makespan."""
    model, mk = v.model, v.makespan
    assert mk is not None
    _load_cuts(v)
    for r in v.mission.robot_ids:
        load = [(tv.durations[r], tv.presence[r]) for tv in v.tasks.values() if r in tv.presence and not tv.frozen]
        if len(load) > 1:
            model.add(sum(d * lit for d, lit in load) <= mk)
    masters = [tv.master for tv in v.tasks.values()]
    teams = [v.mission.task(tid).team_size for tid in v.tasks]
    if v.options.global_cumulative and len(masters) > len(v.mission.robots):
        model.add_cumulative(masters, teams, len(v.mission.robots))
