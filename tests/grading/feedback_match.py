"""Recognising the catalog's messages in a report: which mistake a feedback text names.

A message of :mod:`lab.locale` is found in a text by its template, its fields as wildcards, so
"the Korean feedback names the same mistake as the English one" means: the Korean feedback holds
the Korean template of the very key whose English template the English feedback holds.
"""

from __future__ import annotations

import re
import string

from lab.locale import catalog

#: The areas whose messages name a mistake: the diagnosis, the frame-assignment verdicts, the
#: checks' notes.
FINDINGS = ("diagnose.", "assignment.", "checks.", "checks_ex2.")


def _literal(template: str) -> str:
    return "".join(literal for literal, _, _, _ in string.Formatter().parse(template))


def template_regex(template: str) -> re.Pattern:
    """A message's template as a regular expression: its text literal (a capital first letter
    allowed: the diagnosis capitalizes a finding that starts a sentence), each field ``.+?``."""
    out = []
    for literal, name, _, _ in string.Formatter().parse(template):
        out.append(re.escape(literal))
        if name is not None:
            out.append(".+?")
    return re.compile("".join(out), re.DOTALL | re.IGNORECASE)


def findings(feedback: str, lang: str) -> set[str]:
    """The keys of the mistake-naming areas (:data:`FINDINGS`) whose template occurs in
    ``feedback`` (templates of at least 12 literal characters: not a bare "{a}; {b}")."""
    return {key for key, text in catalog(lang).items()
            if key.startswith(FINDINGS) and len(_literal(text).strip()) >= 12
            and template_regex(text).search(feedback)}
