#!/usr/bin/env python3
"""Check that every relative link in the given Markdown files points to an existing file.

Usage: tools/check-links.py [--allow-missing PATH]... FILE.md...

Inline links and images `[text](target)` and reference definitions `[name]: target` are
checked, outside fenced code blocks and inline code; URLs (`scheme:`) and in-page anchors
(`#...`) are skipped, and a `#fragment` after a path is ignored. A target is resolved
against the directory of the file that holds it. `--allow-missing PATH` (relative to the
current directory, repeatable) accepts a link to a file that does not exist yet. Prints
one line per broken link, `FILE:LINE: TARGET`, and exits with 1 if there is any.
"""

import argparse
import os
import re
import sys

INLINE = re.compile(r"!?\[(?:[^\]\[]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
REFERENCE = re.compile(r"^\s{0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s+.*)?$")
SCHEME = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*:")
INLINE_CODE = re.compile(r"`+[^`]*`+")


def links(path):
    """(line number, target) of every link in the file at path."""
    fence = None
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            stripped = line.lstrip()
            if fence is None and stripped.startswith(("```", "~~~")):
                fence = stripped[:3]
                continue
            if fence is not None:
                if stripped.startswith(fence):
                    fence = None
                continue
            text = INLINE_CODE.sub("", line)
            for match in INLINE.finditer(text):
                yield number, match.group(1)
            match = REFERENCE.match(text)
            if match:
                yield number, match.group(1)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("files", nargs="+", metavar="FILE.md")
    parser.add_argument("--allow-missing", action="append", default=[], metavar="PATH")
    args = parser.parse_args()
    allowed = {os.path.normpath(os.path.abspath(p)) for p in args.allow_missing}
    broken = 0
    for path in args.files:
        for number, target in links(path):
            if SCHEME.match(target) or target.startswith("#"):
                continue
            relative = target.split("#", 1)[0]
            if not relative:
                continue
            resolved = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(path)), relative))
            if os.path.exists(resolved) or resolved in allowed:
                continue
            print(f"{path}:{number}: {target}")
            broken += 1
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main())
