#!/usr/bin/env python3
"""Lists C++ function bodies longer than a limit (docs/architecture.md, "Code
shape": no production function over 120 lines). A small brace scanner, not a
parser: it skips comments, string and character literals (raw strings
included), treats namespace and extern blocks as transparent, descends into
class/struct/union/enum bodies, and counts every other top-level or member
block whose opening brace follows a closing parenthesis (a function, a lambda
at namespace scope, a constructor with an initialiser list) as one function.

Usage: function_lengths.py [--limit N] PATH...   (files or directories)
Exit status: 0 when no function exceeds the limit, 1 otherwise, 2 on bad use.
"""
import os
import re
import sys

SOURCE_EXT = (".cpp", ".hpp", ".h", ".cc")


def strip_code(text):
    """Returns text with comments and literals blanked (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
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
            k = text.find("(", i + 2)
            delim = text[i + 2:k]
            end = text.find(")" + delim + '"', k)
            end = n if end < 0 else end + len(delim) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:end]))
            i = end
        elif c in "\"'":
            # A digit separator (1'000) is not a character literal.
            if c == "'" and i > 0 and text[i - 1].isalnum() and i + 1 < n and text[i + 1].isalnum():
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    """Yields (name, first_line, line_count) for every function body."""
    with open(path, encoding="utf-8", errors="replace") as fh:
        code = strip_code(fh.read())
    stack = []  # kinds of open blocks: "ns", "class", "func", "other"
    start = {}
    line = 1
    last = 0  # index after the previous ; { or }
    for i, c in enumerate(code):
        if c == "\n":
            line += 1
        elif c == "{":
            head = code[last:i]
            head_flat = " ".join(head.split())
            in_func = "func" in stack or "other" in stack
            if in_func:
                kind = "other"
            elif re.search(r"\b(namespace|extern\s+\"?C?\"?)\b[^()]*$", head_flat) or re.search(r"\bnamespace\b", head_flat):
                kind = "ns"
            elif re.search(r"\b(class|struct|union|enum)\b[^()]*$", head_flat):
                kind = "class"
            elif re.search(r"\)[^()]*$", head_flat) and not re.search(r"=\s*$", head_flat):
                kind = "func"
            else:
                kind = "other"
            stack.append(kind)
            if kind == "func":
                m = re.search(r"([~\w:]+(?:<[^()]*>)?)\s*\([^()]*(?:\([^()]*\)[^()]*)*\)[^()]*$", head_flat)
                name = m.group(1) if m else head_flat[-60:]
                start[len(stack)] = (name, line)
            last = i + 1
        elif c == "}":
            if stack:
                depth = len(stack)
                kind = stack.pop()
                if kind == "func" and depth in start:
                    name, first = start.pop(depth)
                    yield name, first, line - first + 1
            last = i + 1
        elif c == ";":
            last = i + 1


def main(argv):
    limit = 120
    paths = []
    args = iter(argv)
    for a in args:
        if a == "--limit":
            try:
                limit = int(next(args))
            except (StopIteration, ValueError):
                print("function_lengths.py: --limit needs a number", file=sys.stderr)
                return 2
        else:
            paths.append(a)
    if not paths:
        print(__doc__, file=sys.stderr)
        return 2
    files = []
    for p in paths:
        if os.path.isdir(p):
            for root, _, names in os.walk(p):
                files += [os.path.join(root, f) for f in sorted(names) if f.endswith(SOURCE_EXT)]
        elif os.path.isfile(p):
            files.append(p)
        else:
            print(f"function_lengths.py: {p}: no such file or directory", file=sys.stderr)
            return 2
    over = []
    for f in sorted(files):
        for name, first, count in functions(f):
            if count > limit:
                over.append((count, f, first, name))
    for count, f, first, name in sorted(over, reverse=True):
        print(f"{f}:{first}: {name}: {count} lines (limit {limit})")
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
