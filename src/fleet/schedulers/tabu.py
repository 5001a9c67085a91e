"""Tabu search over critical-path neighbourhoods for flexible job shops.

A solution is a machine (robot) per operation and an order on every machine; start times are the
heads of the disjunctive graph (precedence arcs plus one arc between consecutive operations on a
machine), the makespan its longest path. Only operations on a critical path can shorten it, so
each iteration looks at one critical path, cut into blocks (runs of consecutive operations on one
machine), and two kinds of moves:

- sequencing: an operation of a block moves to the block's first or last place, or the first or
  last operation moves inside its block (the N7 neighbourhood of Zhang et al. 2007, which
  contains the adjacent swaps at block ends of Nowicki & Smutnicki);
- reassignment: a critical operation moves to another eligible machine, at the place in that
  machine's order where the longest path through it is shortest (Mastrolilli & Gambardella 2000).

Moves are ranked by an estimate of the longest path through the operations they touch, computed
from the current heads and tails (in the manner of Dell'Amico & Trubian's approximation);
the best move that is not tabu (or that beats the best schedule: aspiration) is made and the graph
re-timed exactly, which also rejects a move that would close a cycle. A move forbids putting back
the machine-order pairs it reversed, and a reassigned operation its old machine, for a random
tenure. After RESTART_AFTER iterations without a new best, the search restarts from the best
schedule, moved by KICK random critical-path moves.

Applies to missions without travel, resources, windows, teams or frozen work (what
`cpsat/dispatch.py` handles) with a pure makespan objective: CP-SAT runs it beside its own search
on those (cpsat/solver.py). Pure Python on integer-indexed lists; one iteration on a 240-operation
shop takes a few milliseconds.
"""

from __future__ import annotations

import bisect
import itertools
import random
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from fleet.model.mission import Mission
from fleet.model.schedule import Assignment
from fleet.schedulers.base import SolveParams

#: tenure (iterations a move stays forbidden) is drawn from [TENURE_MIN, TENURE_MIN + TENURE_SPAN)
TENURE_MIN = 8
TENURE_SPAN = 12
#: iterations without a new best schedule before the search restarts from the best one
RESTART_AFTER = 1000
#: random moves from the best schedule at a restart
KICK = 8
#: admissible moves re-timed per iteration when none improves; the best of them is made
TRY = 3
#: iterations between looks at a schedule found elsewhere (`fetch`)
FETCH_EVERY = 50


@dataclass
class Shop:
    """The mission as arrays: operation i is ids[i] (topological order), machine k is robots[k]."""

    ids: list[str]
    robots: list[str]
    preds: list[list[int]]
    succs: list[list[int]]
    dur: list[dict[int, float]]  # operation -> {eligible machine: duration}
    release: float
    npred: list[int] = field(default_factory=list)  # len(preds[o])

    def __post_init__(self) -> None:
        self.npred = [len(p) for p in self.preds]


def shop_of(mission: Mission, params: SolveParams) -> Shop:
    ids = list(mission.topological_order)
    index = {t: i for i, t in enumerate(ids)}
    robots = list(mission.robot_ids)
    rindex = {r: i for i, r in enumerate(robots)}
    return Shop(
        ids=ids,
        robots=robots,
        preds=[[index[p] for p in mission.task(t).after] for t in ids],
        succs=[[index[s] for s in mission.successors[t]] for t in ids],
        dur=[{rindex[r]: mission.duration(t, r) for r in mission.eligible_robots(t)} for t in ids],
        release=params.release_time,
    )


#: heads, tails, precedence heads and tails, makespan, critical operations (_Graph.timing)
_Timing = tuple[list[float], list[float], list[float], list[float], float, int]


class _Graph:
    """One solution with its heads (r), tails (q, without the operation itself), machine
    neighbours (mp, ms), the ends of its precedence predecessors (jh), the longest precedence tail
    after it (jt) and the makespan."""

    def __init__(self, shop: Shop, mach: list[int], seq: list[list[int]]) -> None:
        self.shop = shop
        self.mach = mach
        self.seq = seq
        n = len(shop.ids)
        self.pos = [0] * n
        # machine neighbours and durations, kept up to date by move()
        self.mp: list[int] = [-1] * n
        self.ms: list[int] = [-1] * n
        for s in seq:
            for i, o in enumerate(s):
                self.pos[o] = i
                if i:
                    self.mp[o], self.ms[s[i - 1]] = s[i - 1], o
        self.p: list[float] = [shop.dur[o][mach[o]] for o in range(n)]
        self.r: list[float] = []
        self.q: list[float] = []
        self.jh: list[float] = []
        self.jt: list[float] = []
        self.cmax = 0.0
        self.ncrit = 0  # operations on some critical path: the tie-break between equal makespans

    def copy(self) -> tuple[list[int], list[list[int]]]:
        return list(self.mach), [list(s) for s in self.seq]

    def move(self, v: int, k: int, at: int) -> tuple[int, int]:
        """Put v on machine k at index `at` of its order (without v); returns how to undo it (v's
        machine and index before). The caller re-times."""
        m, i = self.mach[v], self.pos[v]
        mp, ms, pos = self.mp, self.ms, self.pos
        s = self.seq[m]
        s.pop(i)
        for x in range(i, len(s)):
            pos[s[x]] = x
        a, b = mp[v], ms[v]  # close the gap v leaves
        if a >= 0:
            ms[a] = b
        if b >= 0:
            mp[b] = a
        t = self.seq[k]
        t.insert(at, v)
        for x in range(at, len(t)):
            pos[t[x]] = x
        a = t[at - 1] if at else -1
        b = t[at + 1] if at + 1 < len(t) else -1
        mp[v], ms[v] = a, b
        if a >= 0:
            ms[a] = v
        if b >= 0:
            mp[b] = v
        self.mach[v] = k
        self.p[v] = self.shop.dur[v][k]
        return m, i

    def time(self) -> bool:
        """Re-time the graph; False (heads, tails and makespan unchanged) when the orders form a cycle."""
        shop, mach = self.shop, self.mach
        n = len(mach)
        succs = shop.succs
        p, mp, ms = self.p, self.mp, self.ms
        indeg = [a + (b >= 0) for a, b in zip(shop.npred, mp, strict=True)]
        stack = [o for o in range(n) if indeg[o] == 0]
        jh = [shop.release] * n
        r = [shop.release] * n
        order: list[int] = []
        push, add = stack.append, order.append
        while stack:
            o = stack.pop()
            add(o)
            e = r[o] + p[o]
            for x in succs[o]:
                if e > jh[x]:
                    jh[x] = e
                if e > r[x]:
                    r[x] = e
                indeg[x] -= 1
                if not indeg[x]:
                    push(x)
            x = ms[o]
            if x >= 0:
                if e > r[x]:
                    r[x] = e
                indeg[x] -= 1
                if not indeg[x]:
                    push(x)
        if len(order) < n:
            return False
        q = [0.0] * n
        jt = [0.0] * n
        cmax = max(r[o] + p[o] for o in range(n)) if n else 0.0
        low = cmax - 1e-9 * max(1.0, cmax)
        ncrit = 0
        for o in reversed(order):
            t = 0.0
            for x in succs[o]:
                v = p[x] + q[x]
                if v > t:
                    t = v
            jt[o] = t
            x = ms[o]
            if x >= 0:
                v = p[x] + q[x]
                if v > t:
                    t = v
            q[o] = t
            if r[o] + p[o] + t >= low:
                ncrit += 1
        self.r, self.q, self.jh, self.jt, self.cmax, self.ncrit = r, q, jh, jt, cmax, ncrit
        return True

    def timing(self) -> _Timing:
        """Heads, tails and makespan, to restore() after trying a move and undoing it."""
        return self.r, self.q, self.jh, self.jt, self.cmax, self.ncrit

    def restore(self, timing: _Timing) -> None:
        self.r, self.q, self.jh, self.jt, self.cmax, self.ncrit = timing

    def critical_path(self, rng: random.Random) -> list[int]:
        """A critical path from a first to a last operation, ties broken at random."""
        r, p, q, cmax = self.r, self.p, self.q, self.cmax
        eps = 1e-9 * max(1.0, cmax)
        release = self.shop.release
        starts = [o for o in range(len(r)) if r[o] <= release + eps and r[o] + p[o] + q[o] >= cmax - eps]
        cur = rng.choice(starts)
        path = [cur]
        while q[cur] > eps:
            end = r[cur] + p[cur]
            nxt = [x for x in (*self.shop.succs[cur], self.ms[cur]) if x >= 0
                   and abs(r[x] - end) <= eps and abs(p[x] + q[x] - q[cur]) <= eps]
            cur = rng.choice(nxt)
            path.append(cur)
        return path

    def segment(self, order: Sequence[int], before: int, after: int) -> float:
        """Estimated longest path through a machine segment re-ordered as `order`, between the
        unchanged machine neighbours `before` and `after` (-1: none)."""
        p, jh, jt = self.p, self.jh, self.jt
        heads = []
        t = self.r[before] + p[before] if before >= 0 else self.shop.release
        for o in order:
            h = jh[o]
            if t > h:
                h = t
            heads.append(h)
            t = h + p[o]
        t = p[after] + self.q[after] if after >= 0 else 0.0
        best = 0.0
        for i in range(len(order) - 1, -1, -1):
            o = order[i]
            tail = jt[o]
            if t > tail:
                tail = t
            t = p[o] + tail
            if heads[i] + t > best:
                best = heads[i] + t
        return best


#: A move: (estimate, operation, target machine, index in the target's order once the operation is
#: taken out, the (a, b) pairs whose order on the machine it reverses: after it b precedes a)
_Move = tuple[float, int, int, int, tuple[tuple[int, int], ...]]


def _blocks(g: _Graph, path: list[int]) -> list[list[int]]:
    blocks = [[path[0]]]
    for a, b in itertools.pairwise(path):
        if g.mach[a] == g.mach[b] and g.ms[a] == b:
            blocks[-1].append(b)
        else:
            blocks.append([b])
    return blocks


def _sequencing(g: _Graph, block: list[int]) -> list[_Move]:
    """N7: interior operations to the block's ends, the end operations into the block."""
    out: list[_Move] = []
    k = len(block) - 1
    if k < 1:
        return out
    m = g.mach[block[0]]
    before, after = g.mp[block[0]], g.ms[block[-1]]
    first = g.pos[block[0]]
    seg = g.segment
    for i in range(1, k + 1):  # block[i] to the front
        v = block[i]
        flips = tuple((x, v) for x in block[:i])
        out.append((seg([v, *block[:i], *block[i + 1:]], before, after), v, m, first, flips))
    for i in range(0, k):  # block[i] to the back
        if i == 0 and k == 1:
            continue  # the same swap as block[1] to the front
        v = block[i]
        flips = tuple((v, x) for x in block[i + 1:])
        out.append((seg([*block[:i], *block[i + 1:], v], before, after), v, m, first + k, flips))
    v = block[0]
    for i in range(2, k):  # the first operation to just before block[i]
        flips = tuple((v, x) for x in block[1:i])
        out.append((seg([*block[1:i], v, *block[i:]], before, after), v, m, first + i - 1, flips))
    v = block[-1]
    for i in range(1, k - 1):  # the last operation to just before block[i]
        flips = tuple((x, v) for x in block[i:-1])
        out.append((seg([*block[:i], v, *block[i:-1]], before, after), v, m, first + i, flips))
    return out


def _reassignments(g: _Graph, v: int) -> list[_Move]:
    """v on each other eligible machine, at the place that minimises the path through it."""
    r, p, q = g.r, g.p, g.q
    rj, qj = g.jh[v], g.jt[v]
    release = g.shop.release
    out: list[_Move] = []
    for k, pk in g.shop.dur[v].items():
        if k == g.mach[v]:
            continue
        s = g.seq[k]
        # Ends grow and tails shrink along a machine: of the places after operations that end by
        # rj, the last is best, so the scan starts there.
        lo = bisect.bisect_right(s, rj, key=lambda u: r[u] + p[u])
        best, at = float("inf"), lo
        prev = release
        for i in range(lo, len(s) + 1):
            if i:
                u = s[i - 1]
                prev = r[u] + p[u]
                if prev + qj >= best:
                    break  # heads only grow along the machine: no later place does better
            h = rj if rj > prev else prev
            t = qj
            if i < len(s):
                w = s[i]
                if p[w] + q[w] > t:
                    t = p[w] + q[w]
            if h + t < best:
                best, at = h + t, i
        out.append((best + pk, v, k, at, ()))
    return out


def _first(move: _Move) -> float:
    return move[0]


class _Search:
    def __init__(self, shop: Shop, rng: random.Random) -> None:
        self.shop, self.rng = shop, rng
        # (a, b): putting a before b on a machine again is tabu; (v, -1 - k): v on machine k is tabu
        self.tabu: dict[tuple[int, int], int] = {}

    def kick(self, g: _Graph, moves: int) -> None:
        """A few random critical-path moves (those that would close a cycle are skipped)."""
        for _ in range(moves):
            path = g.critical_path(self.rng)
            options = [mv for b in _blocks(g, path) for mv in _sequencing(g, b)]
            options.extend(mv for v in path if len(self.shop.dur[v]) > 1 for mv in _reassignments(g, v))
            if not options:
                return
            _, v, k, at, _ = self.rng.choice(options)
            undo = g.move(v, k, at)
            if not g.time():
                g.move(v, *undo)
                g.time()

    def step(self, g: _Graph, it: int, best: float, best_n: int = 0) -> bool:
        """One tabu iteration; False when no move could be made."""
        rng, tabu = self.rng, self.tabu
        eps = 1e-9 * max(1.0, best)
        path = g.critical_path(rng)
        moves: list[_Move] = []
        for block in _blocks(g, path):
            moves.extend(_sequencing(g, block))
        for v in path:
            if len(self.shop.dur[v]) > 1:
                moves.extend(_reassignments(g, v))
        moves.sort(key=_first)
        tie = 1
        while tie < len(moves) and moves[tie][0] == moves[0][0]:
            tie += 1
        if tie > 1:  # the best estimates in a random order
            head = moves[:tie]
            rng.shuffle(head)
            moves[:tie] = head
        before = g.timing()
        tried: list[tuple[float, int, int, _Move, _Timing]] = []  # re-timed, not improving
        for est, v, k, at, flips in moves:
            forbidden = tabu.get((v, -1 - k), 0) > it or any(tabu.get((b, a), 0) > it for a, b in flips)
            if forbidden and est > best + eps:
                continue
            m, i = g.move(v, k, at)
            # A tabu move is made only when it really beats the best schedule (aspiration): the
            # estimate covers the touched operations alone, so it must be checked exactly.
            if g.time() and not (forbidden and not _beats(g, best, best_n, eps)):
                if TRY == 1 or _beats(g, before[4], before[5], eps):
                    self._forbid(v, m, k, flips, it)
                    return True
                tried.append((g.cmax, g.ncrit, len(tried), (est, v, k, at, flips), g.timing()))
            g.move(v, m, i)  # undo (it closed a cycle, or another may do better)
            g.restore(before)
            if len(tried) >= TRY:
                break
        if not tried:
            return False
        # None of the first TRY admissible moves improves: the best of them.
        *_, (_, v, k, at, flips), timing = min(tried, key=lambda t: t[:3])
        m, _ = g.move(v, k, at)
        g.restore(timing)
        self._forbid(v, m, k, flips, it)
        return True

    def _forbid(self, v: int, m: int, k: int, flips: tuple[tuple[int, int], ...], it: int) -> None:
        expiry = it + TENURE_MIN + self.rng.randrange(TENURE_SPAN)
        for a, b in flips:
            self.tabu[(a, b)] = expiry  # a preceded b: putting it back is tabu
        if k != m:
            self.tabu[(v, -1 - m)] = expiry


def _beats(g: _Graph, best: float, best_n: int, eps: float) -> bool:
    """g's schedule is better than (best, best_n): shorter, or as short with fewer critical operations."""
    return g.cmax < best - eps or (g.cmax <= best + eps and g.ncrit < best_n)


def improve(
    mission: Mission,
    params: SolveParams,
    start: Sequence[Assignment],
    deadline: float,
    on_improve: Callable[[list[Assignment], float], None] | None = None,
    bound: float = 0.0,
    stop: threading.Event | None = None,
    fetch: Callable[[], tuple[float, Sequence[Assignment]] | None] | None = None,
) -> tuple[list[Assignment], float] | None:
    """The best schedule found from `start` (one assignment per task) by `deadline`
    (time.perf_counter()), with its makespan; None when nothing shorter than `start` was found.
    Stops early at `bound` (a proven lower bound) or when `stop` is set. `fetch` offers a schedule
    found elsewhere (CP-SAT's), with its makespan: the search moves to it when it is shorter than
    its own best."""
    shop = shop_of(mission, params)
    g = _graph(shop, start)
    if g is None:
        return None
    rng = random.Random(params.seed)
    search = _Search(shop, rng)
    start_span = g.cmax
    best, best_n, best_sol = g.cmax, g.ncrit, g.copy()
    it = stale = 0
    eps = 1e-9 * max(1.0, best)
    while best > bound + eps and time.perf_counter() < deadline and not (stop is not None and stop.is_set()):
        it += 1
        if fetch is not None and it % FETCH_EVERY == 0:
            offer = fetch()
            if offer is not None and offer[0] < best - eps:
                other = _graph(shop, offer[1])
                if other is not None and other.cmax < best - eps:
                    g, best, best_n, best_sol, stale = other, other.cmax, other.ncrit, other.copy(), 0
                    search.tabu.clear()
                    continue
        if not search.step(g, it, best, best_n):
            stale = RESTART_AFTER
        elif _beats(g, best, best_n, eps):
            shorter = g.cmax < best - eps
            best, best_n, best_sol, stale = g.cmax, g.ncrit, g.copy(), 0
            if shorter and on_improve is not None:
                on_improve(_assignments(g), best)
            continue
        stale += 1
        if stale >= RESTART_AFTER:
            g = _Graph(shop, list(best_sol[0]), [list(s) for s in best_sol[1]])
            g.time()
            search.tabu.clear()
            search.kick(g, KICK)
            stale = 0
    if best >= start_span - eps:
        return None
    g = _Graph(shop, best_sol[0], best_sol[1])
    g.time()
    return _assignments(g), best


def _graph(shop: Shop, schedule: Sequence[Assignment]) -> _Graph | None:
    """The graph of a schedule: its machines, and on each machine its operations by start time."""
    index = {t: i for i, t in enumerate(shop.ids)}
    rindex = {r: i for i, r in enumerate(shop.robots)}
    n = len(shop.ids)
    mach = [-1] * n
    first = [0.0] * n
    for a in schedule:
        i = index.get(a.task)
        if i is None or rindex.get(a.robot, -1) not in shop.dur[i]:
            return None
        mach[i] = rindex[a.robot]
        first[i] = a.start
    if min(mach, default=0) < 0:
        return None
    seq: list[list[int]] = [[] for _ in shop.robots]
    for o in sorted(range(n), key=lambda o: (first[o], o)):
        seq[mach[o]].append(o)
    g = _Graph(shop, mach, seq)
    return g if g.time() else None


def _assignments(g: _Graph) -> list[Assignment]:
    shop = g.shop
    return [
        Assignment(shop.ids[o], shop.robots[g.mach[o]], g.r[o], g.r[o] + g.p[o]) for o in range(len(shop.ids))
    ]
