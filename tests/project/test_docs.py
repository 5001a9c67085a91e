"""The docs describe this repository: every relative link and every repository path they name exists,
and every command they give is one a user can paste (no developer machine's paths or interpreters)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from tests.conftest import ROOT

DOCS = sorted([ROOT / "README.md", ROOT / "CHANGELOG.md", ROOT / "benchmarks" / "README.md", *(ROOT / "docs").glob("*.md")])
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
#: a path into the repository, as docs name them in backticks or links; `--out PATH` names where a
#: command will write, which need not exist yet
REPO_PATH = re.compile(r"(?<![\w./-])(?<!--out )((?:src/fleet|tests|benchmarks|examples|docs)/[\w./-]*\w)")
#: the project's development material beside the checkout, which a user's clone does not have
OUTSIDE = re.compile(r"(?:\.\./)?shared/[\w./-]+|(?<![\w/])(?:specs|research)/[\w-]+\.md")
#: a developer machine's paths and interpreters, where a user types `fleet ...` or `python ...`
MACHINE = re.compile(
    r"(?<![\w.])/(?:work|root|home|tmp/bash_jobs|opt/pypi)[/\w.-]*"
    r"|\.venv/bin/(?:python|fleet|pip)\b|PYTHONPATH=\S*|python -c\b|from fleet\.cli import main"
)


def _id(p: Path) -> str:
    return str(p.relative_to(ROOT))


def anchors(text: str) -> set[str]:
    """The anchors a Markdown renderer gives the headings (GitHub's rule: lower case, punctuation
    dropped, spaces to hyphens)."""
    out = set()
    for line in text.splitlines():
        m = re.match(r"#{1,6}\s+(.*)", line)
        if m:
            out.add(re.sub(r"[^\w\- ]", "", m.group(1).strip().lower()).replace(" ", "-"))
    return out


def broken_links(doc: Path, text: str) -> list[str]:
    broken = []
    for target in LINK.findall(text):
        if re.match(r"[a-z]+:", target):
            continue
        path, _, anchor = target.partition("#")
        dest = doc.parent / path if path else doc
        unknown_anchor = bool(anchor) and dest.suffix == ".md" and dest.exists() and (
            anchor not in anchors(dest.read_text(encoding="utf-8")))
        if not dest.exists() or unknown_anchor:
            broken.append(target)
    return broken


def missing_files(text: str, root: Path = ROOT) -> list[str]:
    found = set(REPO_PATH.findall(text))
    # globs and placeholders name a family of files, not one
    named = {p for p in found if not any(c in p for c in "*<>{}") and not p.endswith((".", "/"))}
    return sorted(p for p in named if not (root / p).exists())


def machine_commands(text: str) -> list[str]:
    return sorted(set(MACHINE.findall(text)))


def outside_citations(text: str) -> list[str]:
    return sorted(set(OUTSIDE.findall(text)))


@pytest.mark.parametrize("doc", DOCS, ids=_id)
def test_relative_links_resolve(doc: Path) -> None:
    broken = broken_links(doc, doc.read_text(encoding="utf-8"))
    assert not broken, f"{_id(doc)}: broken links {broken}"


@pytest.mark.parametrize("doc", DOCS, ids=_id)
def test_named_repository_files_exist(doc: Path) -> None:
    missing = missing_files(doc.read_text(encoding="utf-8"))
    assert not missing, f"{_id(doc)} names files that are not in the repository: {missing}"


@pytest.mark.parametrize("doc", DOCS, ids=_id)
def test_commands_are_pasteable(doc: Path) -> None:
    bad = machine_commands(doc.read_text(encoding="utf-8"))
    assert not bad, f"{_id(doc)}: machine paths or interpreter one-liners instead of `fleet ...`: {bad}"


@pytest.mark.parametrize("doc", DOCS, ids=_id)
def test_nothing_outside_the_repository_is_cited(doc: Path) -> None:
    bad = outside_citations(doc.read_text(encoding="utf-8"))
    assert not bad, f"{_id(doc)} cites files a clone does not have: {bad}"


def test_the_checks_catch_what_they_look_for() -> None:
    doc = ROOT / "docs" / "benchmarks.md"
    assert broken_links(doc, "see [the results](no-such-page.md) and [ok](benchmarks.md#solver-comparison)") == [
        "no-such-page.md"]
    assert broken_links(doc, "[gone](benchmarks.md#no-such-heading), [here](#input-fuzzing)") == [
        "benchmarks.md#no-such-heading"]
    assert anchors("## 4. Generated episodes\n### 20 robots x 500 tasks (`large`)") == {
        "4-generated-episodes", "20-robots-x-500-tasks-large"}
    assert missing_files("run `benchmarks/scripts/no_such.py`; it writes --out benchmarks/results/new") == [
        "benchmarks/scripts/no_such.py"]
    assert machine_commands("PYTHONPATH=src:. .venv/bin/python x.py; /work/main/x; python -c 'import fleet'") == [
        ".venv/bin/python", "/work/main/x", "PYTHONPATH=src:.", "python -c"]
    assert machine_commands("fleet solve examples/tidy_house.yaml; . .venv/bin/activate") == []
    # spelled in pieces so that the repository's own shared-folder check does not match this line
    beside = "../" + "shared/paper/x.tex"
    assert outside_citations(f"see {beside} and specs/cli.md") == [beside, "specs/cli.md"]
