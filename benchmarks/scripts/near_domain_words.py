"""The English words of a word list that the spelling rules would read as a domain word, and that
fleet.language.offline.english does not list yet: run it after adding domain words, and add what
it prints to NEAR_DOMAIN_WORDS.

    python benchmarks/scripts/near_domain_words.py WORDLIST   # one word a line (Debian: wamerican)
"""

from __future__ import annotations

import re
import sys
import textwrap
from pathlib import Path

from fleet.language.offline.spelling import correction


def main(path: str) -> int:
    words = {w.strip() for w in Path(path).read_text(encoding="utf-8", errors="ignore").splitlines()}
    near = sorted(w for w in words if re.fullmatch(r"[a-z]{4,}", w) and correction(w) is not None)
    print(textwrap.fill(" ".join(near), 110))
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print("usage: python benchmarks/scripts/near_domain_words.py WORDLIST", file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
