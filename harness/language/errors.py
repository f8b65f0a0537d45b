"""The one error a spec can cause: it names the file, the claim and the field; and the escaping of
user text in every message."""

import re

MAX_PART = 300  # characters of each part of a message (a quoted expression, a field path, a hint)


def cut(text, limit=MAX_PART):
    """Text quoting a spec, cut in the middle to a bounded length (an expression may have 20,000
    characters); the end stays, as it often says what is wrong."""
    text = str(text)
    if len(text) <= limit:
        return text
    return f"{text[:limit // 2]} ...({len(text) - limit} characters)... {text[-(limit // 2):]}"


class SpecError(Exception):
    """An invalid spec. Reported to the user as one line, never as a traceback."""

    def __init__(self, problem, *, file=None, claim=None, field=None, hint=None):
        self.problem = cut(problem, 2 * MAX_PART)
        self.file = file
        self.claim = claim
        self.field = field
        self.hint = hint
        super().__init__(str(self))

    def located(self, *, file=None, claim=None, field=None):
        """Fill in whichever location parts are still unknown."""
        self.file = self.file or file
        self.claim = self.claim or claim
        self.field = self.field or field
        return self

    def __str__(self):
        where = [repr(cut(self.file)) if self.file else "<spec>"]  # quoted: a newline in a name cannot start a line
        if self.claim:
            where.append(f"claim {cut(self.claim)!r}")
        if self.field:
            where.append(f"field {cut(self.field)!r}")
        text = f"{': '.join(where)}: {cut(self.problem, 2 * MAX_PART)}"
        return f"{text} (hint: {cut(self.hint)})" if self.hint else text


_UNPRINTABLE = re.compile("[\x00-\x1f\x7f-\x9f\ud800-\udfff\ufffe\uffff]")


def printable(text, keep="\t\n"):
    """The text with each unsafe character not in keep written as its Python escape (ESC as \\x1b)."""
    def escape(match):
        char = match.group()
        return char if char in keep else char.encode("unicode_escape").decode("ascii")
    return _UNPRINTABLE.sub(escape, str(text))
