#!/usr/bin/env python3
"""Lists functions longer than 120 lines and source files longer than 600 lines in render/,
app/, widgets/ and bench/ (the limits of the code's layout; see README "Code layout"). A file
may state a reason at its top in a comment line starting with "Length:"; it is then listed as
excused. Exit code 1 when something is over a limit without a reason.

Usage: scripts/check-lengths.py [ROOT]"""
import os
import re
import sys

FUNC_LIMIT, FILE_LIMIT = 120, 600
DIRS = ("render", "app", "widgets", "bench")
EXTS = (".cpp", ".h", ".frag", ".vert", ".glsl")
# A definition's head: a name, a parameter list, optional qualifiers, then "{" ending the line
# (or a constructor's initializer list ending in "{").
HEAD = re.compile(r"^\s*[A-Za-z_~][\w:<>,*&\s~]*\([^;]*\)\s*(const)?\s*(noexcept)?\s*(override)?\s*(->\s*[\w:<>]+)?\s*\{\s*$")
CTRL = re.compile(r"^\s*(if|for|while|switch|catch|else|do)\b")


def strip(line):
    line = re.sub(r'"(\\.|[^"\\])*"', '""', line)
    line = re.sub(r"'(\\.|[^'\\])*'", "''", line)
    return line.split("//")[0]


def functions(lines):
    i = 0
    while i < len(lines):
        text = strip(lines[i])
        if HEAD.match(text) and not CTRL.match(text) and "=" not in text.split("(")[0]:
            depth, j = 0, i
            while j < len(lines):
                t = strip(lines[j])
                depth += t.count("{") - t.count("}")
                if depth <= 0 and j > i or (depth == 0 and j == i and "}" in t):
                    break
                j += 1
            name = text.strip().split("(")[0].split()[-1] if text.strip().split("(")[0].split() else "?"
            yield name, i + 1, j - i + 1
            i = j + 1
            continue
        i += 1


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
    bad = 0
    for d in DIRS:
        for base, _, files in os.walk(os.path.join(root, d)):
            for f in sorted(files):
                if not f.endswith(EXTS):
                    continue
                path = os.path.join(base, f)
                rel = os.path.relpath(path, root)
                lines = open(path, encoding="utf-8", errors="replace").read().split("\n")
                reason = next((l for l in lines[:15] if "Length:" in l), None)
                if len(lines) > FILE_LIMIT:
                    print(f"{rel}: {len(lines)} lines" + (" (excused: " + reason.split("Length:")[1].strip() + ")" if reason else ""))
                    bad += reason is None
                for name, line, n in functions(lines):
                    if n > FUNC_LIMIT:
                        print(f"{rel}:{line}: {name} is {n} lines" + (" (excused)" if reason else ""))
                        bad += reason is None
    print(f"{bad} over the limits without a reason" if bad else "every function and file within the limits (or excused)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
