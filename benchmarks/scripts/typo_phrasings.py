"""Read the phrasings of a trial corpus with one typo typed into one domain word, and count how
each reading goes (the verdicts of `fleet bench phrasings`), beside the phrasings as written.

Each phrasing the parser reads correctly as written gets, for each of its words of 5+ letters
that the spelling rules correct to (`spelling.targets`), one variant per kind of slip: two
neighbouring letters swapped, a letter dropped, a letter doubled. A silent misread here is a typo
read as another word.

    python benchmarks/scripts/typo_phrasings.py benchmarks/data/language/trials/heldout9.yaml ...
    python benchmarks/scripts/typo_phrasings.py -v FILE.yaml   # ... and each typo not read correctly
"""

from __future__ import annotations

import re
import sys
from collections import Counter
from pathlib import Path

from fleet.bench.readings import VERDICTS, judge, load_corpus
from fleet.language.offline.spelling import targets
from fleet.model import load_team

ROOT = Path(__file__).resolve().parents[2]


def slips(word: str) -> list[str]:
    """The same word mistyped three ways, each in its middle (the first letter is rarely wrong)."""
    k = len(word) // 2
    return [word[:k] + word[k + 1] + word[k] + word[k + 2:], word[:k] + word[k + 1:], word[:k] + word[k] + word[k:]]


def main(files: list[str]) -> int:
    counts: Counter[str] = Counter()
    silent: list[str] = []
    for f in files:
        for item in load_corpus(Path(f)):
            team = load_team(str(ROOT / item["team"]))
            if judge(item, team, f).verdict != "correct":
                continue
            for m in re.finditer(r"(?<![\w'-])[a-z]{5,}(?![\w'-])", item["text"]):
                if m.group(0) not in targets():
                    continue
                for slip in slips(m.group(0)):
                    typed = dict(item, text=item["text"][:m.start()] + slip + item["text"][m.end():])
                    verdict = judge(typed, team, f).verdict
                    counts[verdict] += 1
                    if verdict != "correct" and "-v" in sys.argv:
                        print(verdict, item["id"], repr(slip), "for", repr(m.group(0)))
                    if verdict == "silent_misread":
                        silent.append(f"{item['id']}: {slip!r} for {m.group(0)!r}")
    total = sum(counts.values())
    print(f"{total} phrasings with one typo: " + ", ".join(f"{v} {counts[v]}" for v in VERDICTS))
    for line in silent:
        print("silent misread:", line)
    return 0


if __name__ == "__main__":
    if len(sys.argv) < 2:
        print("usage: python benchmarks/scripts/typo_phrasings.py CORPUS.yaml ...", file=sys.stderr)
        sys.exit(2)
    sys.exit(main([a for a in sys.argv[1:] if a != "-v"]))
