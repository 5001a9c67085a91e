"""The frame reader for work at a team's own places (no world): inspections, trips and reports.

Each sentence is read for frames, wherever their parts stand: an action (a verb, "inspect", or a
noun, "a thermal reading"), a sense or an instrument ("thermally", "with the heat camera", "a
colour photo", "each robot's camera", a robot named by id or by what it carries), the places
(quantified, coordinated or referred back to: "both POIs", "every point of interest", "POI 2
only", "each one", "there"), a negation ("no visual characterization today"), and how frames are
ordered ("then", "before you ...", "after the thermal inspection", "once a POI has been
photographed", "the thermal one first", "no visual work may start until ..."). Capacity
statements (`constraints.read_capacity`) are cut out first.

The reading is a set of (sense, place) tasks with an order between them; a (sense, place) said
twice is one task. Every word a reader uses is marked (`words.Words`); a meaningful word left
unused is an unread span, so nothing is dropped in silence.

Modules: `reader` (the sentences, one by one), `items` (what each word says), `clauses` (pieces,
frames and the relations between them), `references` (what the frames refer to), `tasks` (the
reading as operations), `team_facts` (what the speaker says the team is), `model` (items, frames,
the reading), `lexicon` (the words).
"""

from __future__ import annotations

from fleet.language.offline.frames.lexicon import HOUSEHOLD
from fleet.language.offline.frames.model import Frame, Reading
from fleet.language.offline.frames.reader import applies, read
from fleet.language.offline.frames.tasks import emit

__all__ = ["HOUSEHOLD", "Frame", "Reading", "applies", "emit", "read"]
