"""The frame reader's words by meaning class, each with its inflections.

A class lists base forms only; `verb_forms` and `noun_forms` give the forms people write
("document", "documents", "documented", "documenting"; "scan", "scans"; British "-ise" spellings),
so a word of the class is read in every form.
"""

from __future__ import annotations

import re

_VOWELS = "aeiou"


def verb_forms(base: str) -> set[str]:
    """A verb's base, -s, -ed and -ing forms (and the -ise spelling of an -ize verb)."""
    if " " in base:  # "look over": the first word inflects
        head, rest = base.split(" ", 1)
        return {f"{f} {rest}" for f in verb_forms(head)}
    out = {base}
    if base.endswith("e"):
        out |= {base + "s", base + "d", base[:-1] + "ing"}
    elif base.endswith("y") and base[-2:-1] not in _VOWELS:
        out |= {base[:-1] + "ies", base[:-1] + "ied", base + "ing"}
    elif base.endswith(("s", "sh", "ch", "x", "z")):
        out |= {base + "es", base + "ed", base + "ing"}
    else:
        # a short verb ending consonant-vowel-consonant doubles its last letter ("scan", "scanned")
        double = len(base) <= 4 and base[-1] not in _VOWELS + "wxy" and base[-2] in _VOWELS and base[-3] not in _VOWELS
        stem = base + base[-1] if double else base
        out |= {base + "s", stem + "ed", stem + "ing"}
    return out | {re.sub(r"iz(e|es|ed|ing)$", r"is\1", f) for f in out}


def noun_forms(noun: str) -> set[str]:
    """A noun and its plural (and the -isation spelling of an -ization noun)."""
    if noun.endswith("sis"):
        out = {noun, noun[:-3] + "ses"}
    elif noun.endswith("y") and noun[-2:-1] not in _VOWELS:
        out = {noun, noun[:-1] + "ies"}
    elif noun.endswith(("s", "sh", "ch", "x", "z")):
        out = {noun, noun + "es"}
    else:
        out = {noun, noun + "s"}
    return out | {f.replace("ization", "isation") for f in out}


def alternation(words: set[str]) -> str:
    """A regex alternation of words, longest first (so "looked at" wins over "look")."""
    return "|".join(re.escape(w).replace(r"\ ", r"\s+") for w in sorted(words, key=len, reverse=True))


#: verbs of inspecting, imaging and measuring (the work an inspection robot does)
INSPECT_VERBS = (
    "inspect", "characterize", "check", "scan", "examine", "survey", "analyze", "analyse", "assess", "image",
    "observe", "investigate", "measure", "capture", "study", "evaluate", "monitor", "sense", "view", "document",
    "review", "map", "record", "profile", "appraise", "audit", "scrutinize", "probe", "sample", "screen", "test",
    "gauge", "quantify", "detect", "photograph", "film", "video", "videotape", "visualize", "catalogue", "catalog",
    "log", "sweep", "verify", "diagnose", "explore", "assay", "watch", "qa", "look at", "look over", "look into",
    "go over", "check out", "check over", "inventory", "register", "read", "describe",
)
#: irregular forms of those verbs
_IRREGULAR = ("saw", "seen", "see", "sees", "seeing", "read", "reread")

#: nouns of an inspection or of what it yields ("a scan", "imagery", "a thermogram")
INSPECT_NOUNS = (
    "inspection", "characterization", "check", "checkup", "check-up", "scan", "scanning", "examination", "exam", "survey",
    "analysis", "assessment", "image", "imaging", "imagery", "observation", "investigation", "measurement",
    "capture", "study", "evaluation", "monitoring", "sensing", "view", "documentation", "review", "map", "mapping",
    "record", "recording", "profile", "profiling", "appraisal", "audit", "scrutiny", "probe", "sample", "sampling",
    "screening", "test", "testing", "reading", "read", "picture", "photo", "photograph", "photography", "snapshot", "snap",
    "shot", "footage", "video", "film", "visualization", "catalogue", "log", "sweep", "pass", "verification",
    "diagnosis", "diagnostic", "exploration", "assay", "look", "glance", "peek", "data", "info", "information",
    "signature", "description", "qa", "pic", "heatmap", "thermogram", "thermograph",
    "work", "task", "job", "one", "characterisation", "detection", "side", "part", "aspect", "half", "portion",
    "coverage", "once-over", "look-see", "walkthrough", "walk-through", "question", "question answering", "result",
    "readout", "treatment", "confirmation", "collection", "acquisition", "rundown", "report-out",
    "recon", "reconnaissance", "thermography", "activity",
    # a film set's and an airfield's words for a take ("a beauty shot of the bucket")
    "beauty shot",
)


def inspect_verb_forms() -> set[str]:
    out = set(_IRREGULAR)
    for v in INSPECT_VERBS:
        out |= verb_forms(v)
    return out


def inspect_noun_forms() -> set[str]:
    out: set[str] = set()
    for n in INSPECT_NOUNS:
        out |= noun_forms(n)
    return out
