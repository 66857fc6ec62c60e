#!/usr/bin/env python3
"""Checks that every number in the README's "Headline results" table (the needlesteer
column) appears in docs/results.md, the committed report it is taken from, on a line
that shares a word (of four letters or more) with the row's name; exits 1 naming the
first that does not.

    tools/check-headline.py [README.md] [docs/results.md]
"""

import re
import sys


def headline_numbers(readme):
    """(row name, number) for each number in the table's needlesteer column."""
    lines = open(readme, encoding="utf-8").read().split("\n")
    start = next(i for i, l in enumerate(lines) if l.startswith("## Headline results"))
    out = []
    for line in lines[start + 1:]:
        if line.startswith("## "):
            break
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) < 3 or cells[0] in ("result", "") or set(cells[1]) <= set("-: "):
            continue
        for number in re.findall(r"\d+(?:\.\d+)?", cells[1]):
            out.append((cells[0], number))
    return out


def main():
    readme = sys.argv[1] if len(sys.argv) > 1 else "README.md"
    results = sys.argv[2] if len(sys.argv) > 2 else "docs/results.md"
    lines = open(results, encoding="utf-8").read().lower().split("\n")
    numbers = headline_numbers(readme)
    if not numbers:
        print(f"error: {readme} has no headline table", file=sys.stderr)
        return 1
    for row, number in numbers:
        words = set(re.findall(r"[a-z]{4,}", row.lower()))
        found = any(
            re.search(rf"(?<![\d.]){re.escape(number)}(?![\d])", line)
            and words & set(re.findall(r"[a-z]{4,}", line))
            for line in lines
        )
        if not found:
            print(f"error: {readme}: '{row}': {number} is not in {results}", file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
