#!/usr/bin/env python3
"""Lists the C++ functions longer than a limit (default 80 lines), a line per function: length, file:line,
its first line. Counts from the line with the opening brace to the closing one, braces in comments and
string literals ignored; namespace blocks are not functions. Usage:
    tools/function_lengths.py [--limit N] 'src/tamp/*.cpp' 'src/reasoning/*.cpp' 'src/task/*search*.cpp'
Exit status 1 when a function is over the limit."""
import glob
import re
import sys


def long_functions(path, limit):
    depth, start, first, namespaces = 0, None, "", 0
    for i, line in enumerate(open(path, encoding="utf-8").read().split("\n")):
        code = re.sub(r'"(\\.|[^"\\])*"', '""', re.sub(r"//.*", "", line))
        if re.match(r"\s*namespace[^;]*\{", code):
            namespaces += 1
            continue
        if depth == 0 and namespaces > 0 and start is None and re.match(r"\s*\}\s*(//.*)?$", line):
            namespaces -= 1
            continue
        if depth == 0 and start is None and "{" in code:
            start, first = i, line.strip()[:80]
        depth += code.count("{") - code.count("}")
        if depth == 0 and start is not None:
            if i - start + 1 > limit:
                yield i - start + 1, start + 1, first
            start = None


def main(argv):
    limit = 80
    if len(argv) > 1 and argv[0] == "--limit":
        limit, argv = int(argv[1]), argv[2:]
    found = False
    for pattern in argv:
        for path in sorted(glob.glob(pattern)):
            for n, line, first in long_functions(path, limit):
                print(f"{n:4d} {path}:{line} {first}")
                found = True
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
