#!/usr/bin/env python3
"""longest_functions.py [ROOT] [--limit N]

Lists the functions, member functions and lambdas of the headers under ROOT (default: include/) whose
body is longer than N lines (default 80), longest first, and exits 1 if there is one. A body is
counted from the line of its opening brace to the line of its closing brace, braces matched as text
(the package's headers put no brace in a string or a comment that would unbalance them).
"""
import glob
import os
import re
import sys

SIGNATURE_END = re.compile(r'\)\s*(const)?\s*(noexcept)?\s*(override)?\s*(->.*)?$')
LAMBDA_OPEN = re.compile(r'\[[&=\w, ]*\]\s*\([^)]*\)[^;]*\{\s*$')
CONTROL = re.compile(r'^\s*(\}?\s*else|if|for|while|switch|do|catch|try)\b')


def bodies(lines):
    """(first line, length, text of the signature's last line) of each function body."""
    for i, line in enumerate(lines):
        opens_alone = line.strip() == '{' and i > 0 and SIGNATURE_END.search(lines[i - 1].rstrip())
        if opens_alone and CONTROL.match(lines[i - 1]):
            continue
        if not opens_alone and not LAMBDA_OPEN.search(line):
            continue
        depth = 0
        for j in range(i, len(lines)):
            depth += lines[j].count('{') - lines[j].count('}')
            if depth <= 0:
                break
        yield i + 1, j - i + 1, (lines[i - 1] if opens_alone else line).strip()


def main():
    args = sys.argv[1:]
    limit = 80
    if '--limit' in args:
        at = args.index('--limit')
        limit = int(args[at + 1])
        del args[at:at + 2]
    root = args[0] if args else 'include'
    found = []
    for path in sorted(glob.glob(os.path.join(root, '**', '*.h'), recursive=True)):
        with open(path, encoding='utf-8') as f:
            lines = f.read().split('\n')
        found += [(n, path, at, text) for at, n, text in bodies(lines) if n > limit]
    for n, path, at, text in sorted(found, reverse=True):
        print(f'{n:5d} {path}:{at} {text[:80]}')
    print(f'{len(found)} bodies longer than {limit} lines under {root}')
    return 1 if found else 0


if __name__ == '__main__':
    sys.exit(main())
