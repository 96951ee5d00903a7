#!/usr/bin/env python3
"""Fails if a C++ function body outside tests is longer than the limit (150 lines by default).

usage: check_function_length.py SOURCE_DIR [--limit N]
A function body is a brace block opened right after a parameter list `) {` (also `) const {`,
`) override {`, `noexcept`, `-> T {`, constructor initialiser lists) at namespace or class
level; lambdas inside a body count towards that body. Test folders (test/, tests/) are skipped.
"""
import os
import re
import sys

SKIP_DIRS = {"test", "tests", "build", ".git", "examples_build"}
HEAD = re.compile(r"\)\s*(const\s*)?(noexcept\s*)?(override\s*)?(final\s*)?(->\s*[\w:<>,\s*&]+)?\s*$")


def strip(text):
    """Blanks comments, strings and character literals, keeping newlines (line numbers)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + (m.group(1) if m else "") + '"', i)
            end = n if end < 0 else end + len(m.group(1) if m else "") + 2
            out.append('""' + "\n" * text.count("\n", i, end))
            i = end
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def long_functions(path, limit):
    with open(path, encoding="utf-8", errors="replace") as handle:
        text = strip(handle.read())
    found = []
    depth = 0
    body_depth = None  # depth at which the current function body opened
    start_line = 0
    line = 1
    name = ""
    for index, c in enumerate(text):
        if c == "\n":
            line += 1
        elif c == "{":
            if body_depth is None:
                before = text[max(0, index - 400):index]
                # Skip constructor initialiser lists: `) : a_(x), b_{y} {`.
                head = re.sub(r"\)\s*:\s*[^;{}]*$", ")", before) if re.search(r"\)\s*:[^:;{}]*$", before) else before
                if HEAD.search(head) and not re.search(r"\b(if|for|while|switch|catch)\s*\([^;{}]*\)\s*$", head):
                    match = re.search(r"([~\w:]+)\s*\([^;{}]*\)[^(){};]*$", head)
                    name = match.group(1) if match else "?"
                    if name not in ("if", "for", "while", "switch", "catch") and not name.endswith("]"):
                        body_depth = depth
                        start_line = line
            depth += 1
        elif c == "}":
            depth -= 1
            if body_depth is not None and depth == body_depth:
                length = line - start_line - 1
                if length > limit:
                    found.append((start_line, name, length))
                body_depth = None
    return found


def main():
    args = sys.argv[1:]
    if not args:
        print(__doc__)
        return 2
    root = args[0]
    limit = int(args[args.index("--limit") + 1]) if "--limit" in args else 150
    problems = []
    for directory, subdirs, files in os.walk(root):
        subdirs[:] = sorted(d for d in subdirs if d not in SKIP_DIRS and not d.startswith("build"))
        for file in sorted(files):
            if file.endswith((".cpp", ".hpp", ".cc", ".h")):
                path = os.path.join(directory, file)
                for start, name, length in long_functions(path, limit):
                    problems.append(f"{os.path.relpath(path, root)}:{start}: {name}: body of {length} lines (limit {limit})")
    for problem in problems:
        print(problem)
    if problems:
        print(f"function length: {len(problems)} function(s) over {limit} lines")
        return 1
    print(f"function length: every function body outside tests is at most {limit} lines")
    return 0


if __name__ == "__main__":
    sys.exit(main())
