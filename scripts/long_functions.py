#!/usr/bin/env python3
"""Product functions longer than a limit (default 80 lines, CONTRIBUTING.md), found by a brace
counter: comments, strings and preprocessor lines are blanked, then every `{` at namespace or
class scope whose statement looks like a function head (`...) const {`, `...) : init {`) opens
a function whose length runs from its head's first line to its closing `}`.

  scripts/long_functions.py [--limit N] [paths...]    (default: the product floors)

Prints "lines  file:line  name", longest first; exits 1 when any function is over the limit.
Tests, bench and fuzz are not product code. Lambdas and local classes count towards the
function they are in."""
import argparse
import os
import re
import sys

PRODUCT = ["core", "body", "kinematics", "calib", "retarget", "io", "batch", "workflows", "app"]


def blank(text):
    """The text with comments, string/char literals and preprocessor lines replaced by
    spaces (newlines kept, so that offsets keep their line numbers)."""
    out = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c == "#":  # a preprocessor line, with its continuations
            j = i
            while j < n and not (text[j] == "\n" and text[j - 1] != "\\"):
                j += 1
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
            continue
        if c == "\n":
            line_start = True
            out.append(c)
            i += 1
            continue
        if not c.isspace():
            line_start = False
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == "R" and text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            if not m:
                out.append(c)
                i += 1
                continue
            end = text.find(")" + m.group(1) + '"', i)
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append('""' + re.sub(r"[^\n]", " ", text[i + 2 : j]))
            i = j
        elif c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():  # digit separator 1'000
                out.append(c)
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + " " * (j - i - 1) + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


HEAD = re.compile(r"\)\s*(?:const|noexcept|override|final|mutable|&|&&|\s)*(?:->[^{;]*)?(?::[^{;]*)?$")
NOT_FUNCTION = re.compile(r"^\s*(?:template\s*<.*>\s*)?(?:namespace|class|struct|enum|union|extern)\b", re.S)
CONTROL = re.compile(r"^\s*(?:if|for|while|switch|catch|do|else)\b")


def function_name(head):
    head = re.sub(r"operator\s*(\(\)|[^\s(]+)", "operator", head)
    depth = 0
    for k, ch in enumerate(head):
        if ch == "(":
            names = re.findall(r"[~\w:]+", head[:k])
            return names[-1] if names else "?"
    return "?"


def functions(path):
    text = blank(open(path, encoding="utf-8", errors="replace").read())
    line_of = [0] * (len(text) + 1)
    line = 1
    for k, ch in enumerate(text):
        line_of[k] = line
        if ch == "\n":
            line += 1
    scopes = []  # for each open brace: "function" or "scope" (namespace, class) or "other"
    stmt_start = 0
    found = []
    for k, ch in enumerate(text):
        if ch in ";":
            if not scopes or scopes[-1][0] == "scope":
                stmt_start = k + 1
        elif ch == "{":
            inside_function = any(s[0] == "function" for s in scopes)
            kind = "other"
            if not inside_function:
                head = text[stmt_start:k]
                flat = " ".join(head.split())
                if NOT_FUNCTION.match(flat) and "(" not in flat.split("{")[0].split(":")[0]:
                    kind = "scope"
                elif "(" in flat and HEAD.search(flat) and not CONTROL.match(flat):
                    no_ops = re.sub(r"operator\s*\S+?\s*\(", "operator(", flat)
                    before_paren = no_ops.split("(")[0]
                    if "=" not in before_paren:
                        kind = "function"
                elif not flat.strip():
                    kind = "scope" if not scopes or scopes[-1][0] == "scope" else "other"
            first = stmt_start + len(text[stmt_start:k]) - len(text[stmt_start:k].lstrip())
            scopes.append((kind, first, text[stmt_start:k]))
            if kind == "scope":
                stmt_start = k + 1
        elif ch == "}":
            if not scopes:
                continue
            kind, first, head = scopes.pop()
            if kind == "function":
                found.append((line_of[k] - line_of[first] + 1, line_of[first], function_name(" ".join(head.split()))))
            if not scopes or scopes[-1][0] == "scope":
                stmt_start = k + 1
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--limit", type=int, default=80)
    parser.add_argument("paths", nargs="*")
    args = parser.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    paths = args.paths or [os.path.join(root, p) for p in PRODUCT]
    files = []
    for p in paths:
        if os.path.isfile(p):
            files.append(p)
            continue
        for folder, _, names in os.walk(p):
            files += [os.path.join(folder, f) for f in names if f.endswith((".h", ".cc", ".cpp", ".hpp"))]
    long = []
    for f in sorted(files):
        for lines, line, name in functions(f):
            if lines > args.limit:
                long.append((lines, os.path.relpath(f, root), line, name))
    for lines, f, line, name in sorted(long, reverse=True):
        print(f"{lines:5d}  {f}:{line}  {name}")
    return 1 if long else 0


if __name__ == "__main__":
    sys.exit(main())
