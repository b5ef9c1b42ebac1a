#!/usr/bin/env python3
"""Lists the functions longer than a limit (default 60 lines, signature to closing brace) in the
.cpp/.hpp files of the given folders, longest first, and whether a comment just above the function
says why it is long (a comment line within the three lines above it that says "long", "one
piece", "in one", "kept whole" or "why").

Usage: tools/long_functions.py [--limit N] [FOLDER ...]   (default: formats analysis api core)
Text-based: it follows braces outside strings, characters and comments, namespaces excluded, so a
function is a top-level block whose statement reads as a signature (a name, "(...)" and no "=");
member functions defined inside a class body and lambdas are part of their enclosing block."""
import os
import re
import sys

args = sys.argv[1:]
LIMIT = 60
if args[:1] == ["--limit"]:
    LIMIT, args = int(args[1]), args[2:]
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FOLDERS = args or ["formats", "analysis", "api", "core"]
REASON = re.compile(r"long|one piece|in one|kept whole|why", re.I)
SIGNATURE = re.compile(r"([~\w:]+(?:<[^()]*>)?|operator\W+)\s*\((.|\n)*\)[\w\s&:>\-<]*$")


def strip_code(text):
    """The text with strings, characters and comments blanked (newlines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        two = text[i:i + 2]
        if two == "//":
            while i < n and text[i] != "\n":
                i += 1
        elif two == "/*":
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            out.append("".join(c if c == "\n" else " " for c in text[i:end]))
            i = end
        elif text[i] == '"' and i > 0 and text[i - 1] == "R":
            close = text.find('(', i)
            delim = ")" + text[i + 1:close] + '"'
            end = text.find(delim, close)
            end = n if end < 0 else end + len(delim)
            out.append('""' + "".join("\n" for c in text[i:end] if c == "\n"))
            i = end
        elif text[i] in "\"'":
            q, j = text[i], i + 1
            while j < n and text[j] != q and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(q + q)
            i = j + 1
        else:
            out.append(text[i])
            i += 1
    return "".join(out)


def functions(path):
    with open(path, encoding="utf-8") as f:
        raw = f.read()
    code = strip_code(raw)
    stack, statement, statement_line, line = [], "", 1, 1
    start = None
    for c in code:
        if c == "\n":
            line += 1
        top = all(kind == "ns" for kind in stack)
        if c == "{":
            if top:
                s = statement.strip()
                if re.match(r"(inline\s+)?namespace\b|extern\s+\"", s):
                    stack.append("ns")
                elif (SIGNATURE.search(s) and not re.match(r"(struct|class|enum|union)\b", s)
                      and "=" not in s.split("(")[0]):
                    stack.append("fn")
                    start = (statement_line, SIGNATURE.search(s).group(1))
                else:
                    stack.append("other")
            else:
                stack.append("inner")
            statement = ""
            continue
        if c == "}":
            kind = stack.pop() if stack else "ns"
            if kind == "fn" and start:
                yield start[1], start[0], line
                start = None
            statement = ""
            continue
        if top:
            if c == ";":
                statement = ""
                continue
            if not statement.strip() and not c.isspace():
                statement_line = line
            if c == "#" and not statement.strip():
                statement = "#"
            statement += c
            if statement.startswith("#") and c == "\n":
                statement = ""


def main():
    rows = []
    for folder in FOLDERS:
        for dirpath, _, files in os.walk(os.path.join(ROOT, folder)):
            for f in sorted(files):
                if not f.endswith((".cpp", ".hpp")):
                    continue
                path = os.path.join(dirpath, f)
                with open(path, encoding="utf-8") as fh:
                    lines = fh.read().split("\n")
                for name, a, b in functions(path):
                    if b - a + 1 <= LIMIT:
                        continue
                    above = [l for l in lines[max(0, a - 4):a - 1] if l.strip().startswith("//")]
                    reason = any(REASON.search(l) for l in above)
                    rows.append((b - a + 1, os.path.relpath(path, ROOT), a, name, reason))
    for length, path, a, name, reason in sorted(rows, key=lambda r: (-r[0], r[1])):
        print(f"{length:4d}  {path}:{a}  {name}{'  (reason given)' if reason else ''}")
    print(f"{len(rows)} functions over {LIMIT} lines in {', '.join(FOLDERS)}")


main()
