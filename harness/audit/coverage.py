"""Text coverage: which lines and displayed equations of a source text the library's claims cover.

    report = coverage(Path("../shared/seed/goldstein-solutions.txt"), outlines)   # outlines: read_library(...)

The source is an OCR'd text, one paragraph or one piece of a formula per line. It is cut into
pages (the OCR's page markers, "Page 12: ..."), problem regions (one per problem file: from the
problem's header line, found near the file's `source.page`, to the next header or a homework's
heading) and displayed equations (see `is_display`). Every claim's `text` and every `unchecked`
entry's `text` is aligned with the source by fuzzy matching (`Matcher`): first in its problem's
region, then anywhere. A claim may pin itself with `line: N` (the source line where it is printed).
A claim that matches nowhere is listed as unaligned, never dropped: the "(corrected)" claims (not
printed: they are placed with the claim they correct, when that one aligned) and the paraphrases.

Each counted line (not blank, no page marker) gets a status: `claimed` (inside a claim's match),
`unchecked` (inside an unchecked entry's match, and no claim's) or `uncovered`. The result is a plain
dict (JSON-ready; harness/report/source_view.py renders it): the shares per chapter and per problem,
of lines and of displayed equations, the lines themselves, the aligned and unaligned entries, and the
displayed results (displays with a relation sign) that nothing covers.
"""

from __future__ import annotations

import bisect
import re
import unicodedata
from dataclasses import dataclass, field
from pathlib import Path

from rapidfuzz import fuzz
from rapidfuzz.distance import Indel

STATUSES = ("claimed", "unchecked", "uncovered")
PAGE_MARKER = re.compile(r"^\s*Page (\d+):")
# Lines that end a problem's region: a homework's heading, a chapter's heading.
BOUNDARY = re.compile(r"^\s*(Homework \d+:|Goldstein Chapter \d+|Goldstein Classical Mechanics Notes)")
TAG = re.compile(r"^\s*\((corrected|model|check|independent check|not printed)\)\s*", re.IGNORECASE)
PAGE_PENALTY = 4     # a header off its file's page: each line off counts as that many lines into the page
MAX_HEADER_PAGES = 3  # a header farther than this from the file's page is not taken: the page's start is
EXTRA_PIECE, EXTRA_SCORE = 16, 85  # a piece placed apart from the rest of its text: its least length and score
PIECE_GAP = 12        # lines between two pieces of one claim (the OCR puts a blank line between lines)

# -- normalisation -------------------------------------------------------------------------------------------

WORDS = {"alpha": "α", "beta": "β", "gamma": "γ", "delta": "δ", "epsilon": "ε", "eps": "ε", "zeta": "ζ", "eta": "η",
         "theta": "θ", "iota": "ι", "kappa": "κ", "lambda": "λ", "lam": "λ", "mu": "μ", "nu": "ν", "xi": "ξ", "pi": "π",
         "rho": "ρ", "sigma": "σ", "tau": "τ", "upsilon": "υ", "phi": "φ", "chi": "χ", "psi": "ψ", "omega": "ω",
         "sqrt": "√", "sum": "∑", "oint": "∮", "int": "∫", "partial": "∂", "infinity": "∞", "inf": "∞", "nabla": "∇",
         "grad": "∇", "degrees": "o", "deg": "o"}
# A name, not inside a word: "dtheta" is d theta, "between" holds no eta.
_WORD = re.compile(r"(?<![a-ce-z])(" + "|".join(sorted(WORDS, key=len, reverse=True)) + r")(?![a-z])", re.IGNORECASE)
_REPLACE = [("=>", "→"), ("->", "→"), ("⇒", "→"), ("−→", "→"), ("!=", "≠"), ("<=", "≤"), (">=", "≥"),
            ("×", "x"), ("∂", "d"), ("−", "-"), ("–", "-"), ("—", "-")]
_DROP = re.compile(r"[\s'’‘`\"′″^_.,;:()\[\]{}/|*∗·~∼≈\\!?#$&]")
# The OCR of a LaTeX page writes a superscript before the subscript of its symbol: r_ij^2 is "r2ij", l1^2 "l21".
_SUB_SUP = re.compile(r"_(\w{1,3})'*\^(\w{1,3})|(?<=[^\W\d_])(\d{1,2})'*\^(\w{1,3})")


def normalise(text):
    """The text as the matcher compares it: what OCR loses and ASCII spells otherwise taken out.

    Unicode compatibility forms and accents (overdots) go; names become symbols (theta -> θ, sqrt -> √,
    sum -> ∑, int -> ∫, degrees -> o); a sub- and a superscript are swapped as the OCR has them (r_ij^2 ->
    r2ij); ∂ is d, × is x, every dash a hyphen, every arrow →; spaces, primes, quotes,
    sub- and superscript markers (_ ^), brackets, slashes, stars, dots and punctuation are dropped (the
    OCR writes 1/2 as 12, r_i as ri, θ̇ as θ); then lower case.
    """
    text = unicodedata.normalize("NFKC", text)
    text = "".join(ch for ch in unicodedata.normalize("NFD", text) if not unicodedata.combining(ch))
    text = _WORD.sub(lambda m: WORDS[m.group(1).lower()], text)
    text = _SUB_SUP.sub(lambda m: (m.group(2) or m.group(4)) + (m.group(1) or m.group(3)), text)
    for old, new in _REPLACE:
        text = text.replace(old, new)
    return _DROP.sub("", text).lower()


# -- displayed equations -------------------------------------------------------------------------------------

MATH = set("=+−-∫∑∂√×·≈≡→⇒≤≥<>∞∇∮^") | set("αβγδεζηθικλμνξπρστυφχψωΓΔΘΛΞΠΣΦΨΩ")
RELATIONS = set("=≈≡≤≥<>⇒→∝")
FUNCTIONS = {"sin", "cos", "tan", "cot", "sec", "csc", "sinh", "cosh", "tanh", "coth", "exp", "log", "arcsin",
             "arccos", "arctan", "const", "constant", "where", "and", "for", "with"}
MAX_DISPLAY_CHARS = 120


def is_display(line):
    """Whether a line of the OCR is (a piece of) a displayed equation.

    The OCR puts each paragraph on one long line and breaks a display into short pieces ("F =d",
    "dt(mv) = m", "dvdt"). A line counts as display when it is at most MAX_DISPLAY_CHARS long, has a
    letter or digit, holds at most two prose words (runs of four or more letters with a vowel, or of seven or
    more, that are not a function name such as sin or cosh: the OCR joins words, so prose shows as long
    runs, and a fraction's pieces as runs without a vowel, "dvdt"), and has fewer letters in
    prose words than in the rest; and it either holds a math sign (= + - ∫ ∑ ∂ √ × a Greek letter...) or is
    a short fragment (at most 12 characters, no prose word). Page markers are never displays.
    """
    text = line.strip()
    if not text or len(text) > MAX_DISPLAY_CHARS or PAGE_MARKER.match(text) or not any(c.isalnum() for c in text):
        return False
    prose = [w for w in re.findall(r"[A-Za-z’']{4,}", text)
             if w.lower() not in FUNCTIONS and (len(w) >= 7 or re.search(r"[aeiouy]", w, re.IGNORECASE))]
    letters = sum(c.isalpha() for c in text)
    if len(prose) > 2 or 2 * sum(len(w) for w in prose) >= max(letters, 1) + (1 if not prose else 0):
        return False
    return any(c in MATH for c in text) or (len(text) <= 12 and not prose)


def display_runs(lines):
    """[(first, last)] 0-based: each run of display lines, blank lines between them allowed, as one display."""
    runs, start, last = [], None, None
    for i, line in enumerate(lines):
        if not line.strip():
            continue
        if is_display(line):
            start, last = (i if start is None else start), i
        elif start is not None:
            runs.append((start, last))
            start = None
    if start is not None:
        runs.append((start, last))
    return runs


# -- pages and problem regions -------------------------------------------------------------------------------

def page_starts(lines):
    """{page: its marker's line (0-based)} of the pages the OCR marks."""
    found = {}
    for i, line in enumerate(lines):
        m = PAGE_MARKER.match(line)
        if m:
            found.setdefault(int(m.group(1)), i)
    return found


def page_start(pages, page):
    """The line where a page starts: its marker, or between its neighbours' markers (the OCR lost some)."""
    if page in pages or not pages:
        return pages.get(page, 0)
    known = sorted(pages)
    k = bisect.bisect_left(known, page)
    if k == 0:
        return 0
    if k == len(known):
        return pages[known[-1]]
    (p0, p1) = known[k - 1], known[k]
    return pages[p0] + (pages[p1] - pages[p0]) * (page - p0) // (p1 - p0)


def _header_test(problem):
    """A test of a line: is it the header of this problem ("2.13 A heavy...", "13. Rockets...", "3.13")?"""
    label = str(problem).strip()
    m = re.fullmatch(r"(notes\s+)?(\d+)\.(\d+[a-z]?)", label, re.IGNORECASE)
    if m:
        notes, chapter, number = m.groups()
        pattern = rf"^\s*{chapter}\.{number}(?![0-9])" + ("" if notes else rf"|^\s*{number}\.(?![0-9])\s*\S")
        regex = re.compile(pattern, re.IGNORECASE)
        return lambda line: bool(regex.match(line))
    words = re.findall(r"[a-z]{5,}", label.split(":", 1)[-1].lower())
    if not words:
        return lambda line: False
    need = min(2, len(words))
    return lambda line: sum(w in line[:80].lower() for w in words) >= need


@dataclass
class Region:
    start: int
    end: int
    chapter: object
    problem: str
    page: int
    stems: list = field(default_factory=list)


def page_bracket(pages, page, total):
    """(first, end) lines of the part of the text that holds a page: from the marker of the last marked page up
    to it to the marker of the first marked page after it (the OCR lost some markers)."""
    before = [p for p in pages if p <= page]
    after = [p for p in pages if p > page]
    return (pages[max(before)] if before else 0), (pages[min(after)] if after else total)


def header_line(lines, pages, source):
    """The line where a problem file's problem starts: its header in or nearest its page, else the page's start."""
    test, page = _header_test(source.get("problem", "")), int(source.get("page", 1))
    first, end = page_bracket(pages, page, len(lines))
    per_page = max(1, len(lines) // max(1, max(pages, default=1)))
    best, best_cost = None, (end - first) + PAGE_PENALTY * MAX_HEADER_PAGES * per_page
    for i, line in enumerate(lines):
        if not line.strip() or BOUNDARY.match(line) or not test(line):
            continue
        outside = first - i if i < first else i - end + 1 if i >= end else 0
        cost = i - first if not outside else (end - first) + PAGE_PENALTY * outside
        if cost < best_cost:
            best, best_cost = i, cost
    return page_start(pages, page) if best is None else best


def regions(lines, pages, outlines):
    """One Region per header line (files of one problem that start on one line share it), in text order."""
    by_start = {}
    for outline in outlines:
        source = outline.source
        start = header_line(lines, pages, source)
        region = by_start.setdefault(start, Region(start, len(lines), source.get("chapter"),
                                                   str(source.get("problem")), int(source.get("page", 1))))
        region.stems.append(outline.stem)
    ordered = [by_start[s] for s in sorted(by_start)]
    boundaries = [i for i, line in enumerate(lines) if BOUNDARY.match(line)]
    for k, region in enumerate(ordered):
        nxt = ordered[k + 1].start if k + 1 < len(ordered) else len(lines)
        ends = [b for b in boundaries if region.start < b < nxt]
        region.end = ends[0] if ends else nxt
    return ordered


# -- matching ------------------------------------------------------------------------------------------------

def threshold(length):
    """The least similarity (0-100) a match of a normalised text of this length needs: short texts match by chance."""
    return 90 if length < 12 else 80 if length < 25 else 72 if length < 60 else 66


# Where a claim's text is cut into pieces: its clauses, its parenthetical remarks, its ellipses.
_PIECES = re.compile(r";|:\s|\.\.\.|…|,\s|\s\((?=[a-z])|\)\s|\b(?:so|thus|gives|i\.e\.|then|with|becomes|solves|yields)\s")


class Matcher:
    """The normalised text of a range of lines, one string, and the alignment of a needle with it."""

    def __init__(self, normal, start, end):
        self.lines = [i for i in range(start, end) if normal[i]]
        self.offsets, self.text, position = [], [], 0
        for i in self.lines:
            self.offsets.append(position)
            self.text.append(normal[i])
            position += len(normal[i])
        self.text = "".join(self.text)

    def _line(self, offset):
        return self.lines[bisect.bisect_right(self.offsets, offset) - 1]

    def align(self, needle, cutoff):
        """(score, first line, last line) of the best window of the text like the needle, or None."""
        if not needle or not self.text:
            return None
        found = fuzz.partial_ratio_alignment(needle, self.text, score_cutoff=cutoff)
        if found is None:
            return None
        start, end = found.dest_start, found.dest_end
        blocks = [b for b in Indel.opcodes(needle, self.text[start:end]).as_matching_blocks() if b.size >= 3]
        if blocks:  # the window's ragged edges (a few letters of a neighbouring line) are not the match
            start, end = start + blocks[0].b, start + blocks[-1].b + blocks[-1].size
        return found.score, self._line(start), self._line(max(start, end - 1))

    def pieces(self, text, strict=0):
        """[(first, last, length, score)] of the pieces of a text (its clauses) that align on their own."""
        found = []
        for piece in (normalise(p) for p in _PIECES.split(TAG.sub("", text))):
            hit = self.align(piece, min(100, threshold(len(piece)) + 4 + strict)) if len(piece) >= 8 else None
            if hit is not None:
                found.append((hit[1], hit[2], len(piece), hit[0]))
        return found

    def locate(self, text, strict=0):
        """(score, [(first, last)...]) of a text, or None: the whole text's window, else the pieces that lie
        together and make up half of it (a claim quotes lines of a derivation with text between them); and
        the pieces that align elsewhere (a claim that gathers equations printed apart). strict raises every
        threshold."""
        needle = normalise(TAG.sub("", text))
        pieces = self.pieces(text, strict)
        whole = self.align(needle, min(100, threshold(len(needle)) + strict))
        if whole is None:
            whole = _cluster(pieces, len(needle))
        if whole is None:
            return None
        spans = [(whole[1], whole[2])] + [(f, l) for f, l, n, score in pieces
                                          if (l < whole[1] or f > whole[2]) and n >= EXTRA_PIECE and score >= EXTRA_SCORE]
        return whole[0], _merged(spans)


def _merged(spans):
    merged = []
    for first, last in sorted(spans):
        if merged and first <= merged[-1][1] + 1:
            merged[-1] = (merged[-1][0], max(merged[-1][1], last))
        else:
            merged.append((first, last))
    return merged


def _cluster(found, total):
    """(score, first, last) of the pieces that lie together, when they make up at least half of the text."""
    best = None
    for group in _groups(sorted(found)):
        share = sum(g[2] for g in group)
        if 2 * share >= total and (best is None or share > best[0]):
            score = sum(g[3] * g[2] for g in group) / share * min(1.0, share / total)
            best = (share, (round(score, 1), group[0][0], max(g[1] for g in group)))
    return None if best is None else best[1]


def _groups(found):
    group = []
    for hit in found:
        if group and hit[0] - max(g[1] for g in group) > PIECE_GAP:
            yield group
            group = []
        group.append(hit)
    if group:
        yield group


# -- the coverage of a library -------------------------------------------------------------------------------

@dataclass
class Entry:
    """A claim or an unchecked entry of a file, as the coverage sees it."""

    id: str
    stem: str
    kind: str  # "claim" or "unchecked"
    text: str
    reason: str | None = None
    pin: int | None = None  # the claim's `line:` (1-based)
    corrects: str | None = None
    how: str | None = None  # pinned, region, anywhere, corrects; None: unaligned
    score: float | None = None
    spans: list = field(default_factory=list)  # [(first, last)] 0-based: the lines of the match


def entries(outlines):
    """Every claim and unchecked entry of the files, in file order."""
    found = []
    for outline in outlines:
        stem = outline.stem
        for raw in outline.document.get("claims") or []:
            corrects = f"{stem}/{raw['corrects']}" if raw.get("corrects") else None
            found.append(Entry(f"{stem}/{raw['id']}", stem, "claim", str(raw.get("text", "")),
                               pin=raw.get("line"), corrects=corrects))
        for k, raw in enumerate(outline.unchecked, 1):
            found.append(Entry(f"{stem}/unchecked-{k}", stem, "unchecked", str(raw.get("text", "")),
                               reason=raw.get("reason")))
    return found


def _display_end(runs, line):
    """The last line of the display holding this line (the line itself when none does)."""
    for first, last in runs:
        if first <= line <= last:
            return last
    return line


def align(lines, normal, spans, runs, found):
    """Place every entry: at its pin, in its problem's region, anywhere, or with the claim it corrects."""
    whole, by_region = Matcher(normal, 0, len(lines)), {}
    for entry in found:
        hit, how = None, None
        if entry.pin is not None and 1 <= entry.pin <= len(lines):
            start = entry.pin - 1
            hit = Matcher(normal, start, min(len(lines), start + 40)).locate(entry.text)
            hit = (hit[0], _merged([(start, start)] + hit[1])) if hit else (None, [(start, _display_end(runs, start))])
            how = "pinned"
        if hit is None and entry.stem in spans:
            region = spans[entry.stem]
            if region.start not in by_region:
                by_region[region.start] = Matcher(normal, region.start, region.end)
            hit, how = by_region[region.start].locate(entry.text), "region"
        if hit is None:
            hit, how = whole.locate(entry.text, strict=8), "anywhere"
        if hit is not None:
            entry.score, entry.spans, entry.how = hit[0], hit[1], how
    placed = {e.id: e for e in found if e.how}
    for entry in found:
        target = placed.get(entry.corrects) if entry.how is None and entry.corrects else None
        if target is not None:
            entry.spans, entry.how = list(target.spans), "corrects"
    return found


def statuses(lines, found):
    """Each line's status: claimed, unchecked, uncovered; None for a blank line or a page marker."""
    status = [None if not line.strip() or PAGE_MARKER.match(line) else "uncovered" for line in lines]
    for kind in ("unchecked", "claim"):
        for entry in (e for e in found if e.kind == kind and e.how):
            for i in (i for first, last in entry.spans for i in range(first, last + 1)):
                if status[i] is not None:
                    status[i] = "claimed" if kind == "claim" else "unchecked"
    return status


def _counts(items):
    counts = {s: 0 for s in STATUSES}
    for item in items:
        counts[item] += 1
    total = sum(counts.values())
    return {"total": total, **counts,
            "percent": {s: round(100 * counts[s] / total, 1) if total else 0.0 for s in STATUSES}}


def _shares(status, displays, indices):
    indices = set(indices)
    return {"lines": _counts(status[i] for i in indices if status[i]),
            "displays": _counts(d["status"] for d in displays if d["result"] and d["first"] - 1 in indices)}


def _displays(lines, runs, status, region_of, spans_list):
    shown = []
    for first, last in runs:
        inside = {status[i] for i in range(first, last + 1) if status[i]}
        state = next((s for s in STATUSES if s in inside), "uncovered")
        region = spans_list[region_of[first]] if region_of[first] is not None else None
        text = " ".join(lines[i].strip() for i in range(first, last + 1) if lines[i].strip())
        shown.append({"first": first + 1, "last": last + 1, "status": state, "text": text,
                      "result": any(c in RELATIONS for c in text),
                      "problem": region.problem if region else None, "stems": region.stems if region else []})
    return shown


def _entry_record(entry):
    record = {"id": entry.id, "stem": entry.stem, "kind": entry.kind, "text": entry.text}
    if entry.reason:
        record["reason"] = entry.reason
    if entry.how:
        record.update(how=entry.how, score=entry.score, spans=[[first + 1, last + 1] for first, last in entry.spans])
    return record


def coverage(source, outlines):
    """The coverage of the source text (a path) by the problem files (Outlines of read_library), as a dict."""
    lines = Path(source).read_text(encoding="utf-8", errors="replace").split("\n")
    normal = [normalise(line) if not PAGE_MARKER.match(line) else "" for line in lines]
    pages, runs = page_starts(lines), display_runs(lines)
    spans_list = regions(lines, pages, outlines)
    spans = {stem: region for region in spans_list for stem in region.stems}
    region_of = [None] * len(lines)
    for k, region in enumerate(spans_list):
        for i in range(region.start, region.end):
            region_of[i] = k
    found = align(lines, normal, spans, runs, entries(outlines))
    status = statuses(lines, found)
    displays = _displays(lines, runs, status, region_of, spans_list)
    return _assemble(source, lines, status, displays, found, spans_list, region_of)


def _natural(value):
    return [(0, int(p)) if p.isdecimal() else (1, p) for p in re.split(r"(\d+)", str(value))]


def _assemble(source, lines, status, displays, found, spans_list, region_of):
    problems, chapters = [], {}
    for k, region in enumerate(spans_list):
        indices = range(region.start, region.end)
        problems.append({"problem": region.problem, "chapter": region.chapter, "page": region.page,
                         "stems": region.stems, "first": region.start + 1, "last": region.end,
                         **_shares(status, displays, indices)})
        chapters.setdefault(str(region.chapter), []).extend(indices)
    outside = [i for i in range(len(lines)) if region_of[i] is None]
    display_of = {i: k for k, d in enumerate(displays) for i in range(d["first"] - 1, d["last"])}
    index = {e.id: k for k, e in enumerate(found)}
    covering = {}
    for entry in (e for e in found if e.how):
        for i in (i for first, last in entry.spans for i in range(first, last + 1)):
            covering.setdefault(i, []).append(index[entry.id])
    return {
        "version": 1, "source": str(source), "total": _shares(status, displays, range(len(lines))),
        "chapters": [{"chapter": c, **_shares(status, displays, chapters[c])} for c in sorted(chapters, key=_natural)],
        "problems": problems, "outside": _shares(status, displays, outside),
        "entries": [_entry_record(e) for e in found],
        "unaligned": [{"id": e.id, "stem": e.stem, "kind": e.kind, "text": e.text} for e in found if not e.how],
        "displays": displays,
        "uncovered_results": [d for d in displays if d["result"] and d["status"] == "uncovered"],
        "lines": [{"n": i + 1, "text": lines[i], "status": status[i] or "marker", "display": display_of.get(i),
                   "entries": covering.get(i, []), "region": region_of[i]}
                  for i in range(len(lines)) if lines[i].strip()],
    }
