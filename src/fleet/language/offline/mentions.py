"""Objects the instruction names but no step handles: a move list that lost an item ("the lamp
on the table the vase on the table") must be reported, not dropped."""

from __future__ import annotations

import re

from fleet.language.offline.state import ParseState

#: an object named to pick out a place ("the table where the teapot is", "the couch with the
#: cushions") or as a tool, not as something to handle
_DESCRIBES = re.compile(r"\b(?:with|has|have|holds?|holding|contains?|containing|where)\s+(?:the |a |an |my |some )?(?:[a-z]+ ){0,2}$"
                        # the second of two references: "next to the lamp and the cellphone"
                        r"|\b(?:next to|near|beside|close to|by)\s+(?:[a-z-]+ ){1,4}(?:and|or) (?:the |a |an |my )?(?:[a-z-]+ ){0,2}$")
#: a sentence of the user's own doing ("I'll wipe the table with the sponge")
_OWN = re.compile(r"(?:^|[.!;]\s*)(?:i|we)(?:'ll|'m|'d| will| am| can| shall| should| would| need to)?\s[^.!;]*$")


def unhandled(st: ParseState, instruction: str) -> list[str]:
    """The object phrases of `instruction` (longest first, each span once) whose class no step
    moves, acts on or places beside, that no warning names (a no-op or a framing sentence
    already says what became of them), and that are not said to describe a place or of the
    user's own doing."""
    if st.scene is None:
        return []
    handled = {x for op in st.ops for x in (op.obj, op.target, op.next_to) if x}
    handled_cls = {st.scene.object_index[x].cls for x in handled if x in st.scene.object_index}
    said = " ".join(st.warnings).lower()
    low = instruction.lower()
    taken = [False] * len(low)
    for span in st.unparsed:  # already reported whole
        for m in re.finditer(re.escape(span.lower()), low):
            taken[m.start():m.end()] = [True] * (m.end() - m.start())
    out: list[str] = []
    for phrase in sorted(st.world.object_phrases, key=len, reverse=True):
        for m in re.finditer(r"\b" + re.escape(phrase) + r"\b", low):
            if any(taken[m.start():m.end()]):
                continue
            taken[m.start():m.end()] = [True] * (m.end() - m.start())
            cls = st.world.object_phrases[phrase]
            before = low[: m.start()]
            if cls not in handled_cls and phrase not in said and not _DESCRIBES.search(before) and not _OWN.search(before):
                out.append(instruction[m.start():m.end()])
    return list(dict.fromkeys(out))
