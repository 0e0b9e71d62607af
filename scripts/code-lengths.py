#!/usr/bin/env python3
"""Prints the longest functions and files of render/, app/, widgets/, bench/, shaders/ and tests/
for the reviewer (README "Code layout": functions of about 120 lines at most, files of about 600).

Functions come from universal-ctags (Debian package universal-ctags) with --fields=+ne: each
definition's line and the line of its closing brace, so heads over several lines, constructors'
initializer lists and GLSL functions (read as C) are all counted; a lambda counts as part of the
function it is in; GoogleTest's TEST/TEST_F/TEST_P bodies count as functions. A function's
length runs from the line of its name to its closing brace.

This is a report, not a limit a file is written to: it exits 1 only on something egregious
outside tests/ (a function over --fail-function lines, 250 by default, or a file over
--fail-file, 1000; a test's table of cases may be long), and 2 when ctags is missing.

Usage: scripts/code-lengths.py [ROOT] [--top N] [--fail-function L] [--fail-file L]"""
import argparse
import os
import shutil
import subprocess
import sys

DIRS = ("render", "app", "widgets", "bench", "shaders", "tests")
EXTS = (".cpp", ".h", ".frag", ".vert", ".glsl")
# GoogleTest's test bodies, as functions named Suite_Name for ctags.
MACROS = [f"{m}(a,b)=void a##_##b()" for m in ("TEST", "TEST_F", "TEST_P", "TYPED_TEST")]


def sources(root):
    for d in DIRS:
        for base, dirs, files in os.walk(os.path.join(root, d)):
            dirs.sort()
            for f in sorted(files):
                if f.endswith(EXTS):
                    yield os.path.relpath(os.path.join(base, f), root)


def functions(root, files):
    """(length, path, line, name) of every function definition ctags finds."""
    cmd = ["ctags", "--fields=+ne", "--kinds-C++=f", "--kinds-C=f", "--languages=C,C++",
           "--langmap=C:+.frag.vert.glsl", "--langmap=C++:+.h", "-f", "-", "-L", "-"]
    for m in MACROS:
        cmd += ["-D", m]
    out = subprocess.run(cmd, cwd=root, input="\n".join(files), capture_output=True, text=True, check=True).stdout
    found = []
    for row in out.splitlines():
        cols = row.split("\t")
        if len(cols) < 4 or cols[0].startswith("__anon"):  # lambdas: inside their function
            continue
        fields = dict(c.split(":", 1) for c in cols[3:] if ":" in c)
        if "line" not in fields or "end" not in fields:
            continue
        start, end = int(fields["line"]), int(fields["end"])
        scope = next((fields[k] for k in ("class", "struct", "namespace") if k in fields), "")
        name = cols[0] if not scope or scope.startswith("__anon") else scope.split("::")[-1] + "::" + cols[0]
        found.append((end - start + 1, cols[1], start, name))
    return found


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("root", nargs="?", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    ap.add_argument("--top", type=int, default=15, help="how many functions and files to list (15)")
    ap.add_argument("--fail-function", type=int, default=250)
    ap.add_argument("--fail-file", type=int, default=1000)
    a = ap.parse_args()
    if not shutil.which("ctags"):
        print("code-lengths: ctags not found (apt-get install universal-ctags)", file=sys.stderr)
        return 2
    root = os.path.abspath(a.root)
    files = list(sources(root))
    funcs = sorted(functions(root, files), key=lambda f: (-f[0], f[1], f[2]))
    sizes = []
    for f in files:
        with open(os.path.join(root, f), encoding="utf-8", errors="replace") as h:
            sizes.append((sum(1 for _ in h), f))
    sizes.sort(key=lambda s: (-s[0], s[1]))
    print(f"Longest functions ({len(funcs)} in {len(files)} files; about 120 lines is the guide):")
    for n, path, line, name in funcs[:a.top]:
        print(f"  {n:5d}  {path}:{line}  {name}")
    print(f"Longest files (about 600 lines is the guide):")
    for n, path in sizes[:a.top]:
        print(f"  {n:5d}  {path}")
    gated = lambda path: not path.startswith("tests" + os.sep)
    over = [f for f in funcs if f[0] > a.fail_function and gated(f[1])] + \
           [s for s in sizes if s[0] > a.fail_file and gated(s[1])]
    for o in over:
        print(f"code-lengths: {o[1]}{':' + str(o[2]) + ' ' + o[3] if len(o) > 2 else ''} is {o[0]} lines, "
              f"over the {a.fail_function if len(o) > 2 else a.fail_file}-line limit of what a reviewer accepts",
              file=sys.stderr)
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main())
