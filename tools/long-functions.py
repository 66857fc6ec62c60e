#!/usr/bin/env python3
"""Lists the Rust functions longer than a limit (80 lines by default), counted from the
line of `fn` to the line of its closing brace, in every `.rs` file under the given
directories (`target/` skipped); exits 1 when it finds any.

    tools/long-functions.py [--max N] DIR...
"""

import argparse
import os
import sys


def code_only(text):
    """`text` with comments, string and char literals blanked (newlines kept), so that
    braces and the `fn` keyword are only found in code."""
    out = []
    i, n = 0, len(text)

    def blank(s):
        out.append("".join(c if c == "\n" else " " for c in s))

    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            blank(text[i:j])
            i = j
        elif text.startswith("/*", i):
            depth, j = 1, i + 2
            while j < n and depth:
                if text.startswith("/*", j):
                    depth, j = depth + 1, j + 2
                elif text.startswith("*/", j):
                    depth, j = depth - 1, j + 2
                else:
                    j += 1
            blank(text[i:j])
            i = j
        elif c in "rb" and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            # Raw and byte strings: r"..", r#".."#, b"..", br#".."#.
            j = i + 1
            if c == "b" and j < n and text[j] == "r":
                j += 1
            raw = text[j - 1] == "r"
            hashes = 0
            while raw and j < n and text[j] == "#":
                hashes, j = hashes + 1, j + 1
            if j < n and text[j] == '"' and (raw or c == "b"):
                if raw:
                    end = text.find('"' + "#" * hashes, j + 1)
                    end = n if end < 0 else end + 1 + hashes
                else:
                    end = string_end(text, j)
                blank(text[i:end])
                i = end
            else:
                out.append(c)
                i += 1
        elif c == '"':
            end = string_end(text, i)
            blank(text[i:end])
            i = end
        elif c == "'":
            # A char literal ('x', '\n', '\u{7f}') or a lifetime ('a).
            if i + 1 < n and text[i + 1] == "\\":
                end = text.find("'", i + 3)
                end = n if end < 0 else end + 1
            elif i + 2 < n and text[i + 2] == "'":
                end = i + 3
            else:
                end = i + 1
            blank(text[i:end])
            i = end
        else:
            out.append(c)
            i += 1
    return "".join(out)


def string_end(text, i):
    """The index just past the string literal opening at `text[i] == '"'`."""
    j = i + 1
    while j < len(text):
        if text[j] == "\\":
            j += 2
        elif text[j] == '"':
            return j + 1
        else:
            j += 1
    return len(text)


def is_ident(c):
    return c.isalnum() or c == "_"


def functions(code):
    """(name, first line, last line) of every function with a body in `code`."""
    found = []
    i, n = 0, len(code)
    while True:
        i = code.find("fn", i)
        if i < 0:
            return found
        start = i
        i += 2
        if (start > 0 and is_ident(code[start - 1])) or (i < n and is_ident(code[i])):
            continue
        j = i
        while j < n and code[j].isspace():
            j += 1
        k = j
        while k < n and is_ident(code[k]):
            k += 1
        if k == j:
            continue  # a function pointer type: `fn(f64) -> f64`
        name = code[j:k]
        # The body opens at the first `{` outside the signature's brackets; a `;` first
        # means a declaration without a body.
        depth, m = 0, k
        while m < n:
            ch = code[m]
            if ch in "([<" and not (ch == "<" and code[m - 1] == "-"):
                depth += 1
            elif ch in ")]>" and not (ch == ">" and code[m - 1] in "-="):
                depth -= 1
            elif ch == ";" and depth <= 0:
                m = -1
                break
            elif ch == "{" and depth <= 0:
                break
            m += 1
        if m < 0 or m >= n:
            continue
        braces, e = 0, m
        while e < n:
            if code[e] == "{":
                braces += 1
            elif code[e] == "}":
                braces -= 1
                if braces == 0:
                    break
            e += 1
        first = code.count("\n", 0, start) + 1
        last = code.count("\n", 0, e) + 1
        found.append((name, first, last))


def rust_files(root):
    if os.path.isfile(root):
        yield root
        return
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames[:] = sorted(d for d in dirnames if d != "target" and not d.startswith("."))
        for f in sorted(filenames):
            if f.endswith(".rs"):
                yield os.path.join(dirpath, f)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max", type=int, default=80, help="most lines allowed")
    parser.add_argument("dirs", nargs="+", help="directories (or files) to check")
    args = parser.parse_args()
    long = 0
    for root in args.dirs:
        for path in rust_files(root):
            with open(path, encoding="utf-8") as f:
                code = code_only(f.read())
            for name, first, last in functions(code):
                lines = last - first + 1
                if lines > args.max:
                    long += 1
                    print(f"{path}:{first}: fn {name} is {lines} lines (> {args.max})")
    return 1 if long else 0


if __name__ == "__main__":
    sys.exit(main())
