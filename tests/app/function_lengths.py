#!/usr/bin/env python3
"""Lengths of the function definitions in C++ sources: from the line that opens a
definition at namespace level (a line ending in '{' that is not a namespace, class,
struct, enum or initializer) to its closing '}' at the same indentation.
Usage: function_lengths.py [--over N | --max N] FILE_OR_FOLDER...
--over N lists the functions longer than N lines; --max N lists them too and fails
(exit 1) when there is one (the ctest app_function_lengths: no function in app/ over 80).
A folder stands for every .cpp and .hpp below it."""
import os, re, sys
def sources(args):
    for a in args:
        if os.path.isdir(a):
            for root, _, files in sorted(os.walk(a)):
                yield from (os.path.join(root, f) for f in sorted(files) if f.endswith(('.cpp', '.hpp')))
        else:
            yield a
def main():
    args = sys.argv[1:]
    over, fail = 0, False
    if args[:1] in (['--over'], ['--max']):
        over, fail = int(args[1]), args[0] == '--max'; args = args[2:]
    rows = []
    for path in sources(args):
        lines = open(path).read().split('\n')
        i = 0
        while i < len(lines):
            line = lines[i]
            m = re.match(r'^(\s*)(\S.*)\{\s*$', line)
            if m and '(' in line + ''.join(lines[max(0,i-3):i]) and not re.match(r'^\s*(namespace|class|struct|enum|union|extern)\b', line) \
               and not re.search(r'(=|return|\[\&?\]|\[=\])\s*[^()]*\{\s*$', m.group(2)) and len(m.group(1)) <= 2 \
               and not re.match(r'^\s*(if|for|while|switch|else|do|try|catch)\b', m.group(2)):
                indent = m.group(1)
                # the signature may start a few lines up
                start = i
                while start > 0 and lines[start-1].strip() and not lines[start-1].rstrip().endswith((';', '}', '{')) \
                      and not lines[start-1].lstrip().startswith(('//', '#')):
                    start -= 1
                j = i + 1
                while j < len(lines) and not re.match('^' + indent + r'\}', lines[j]):
                    j += 1
                name = re.sub(r'\s+', ' ', ' '.join(l.strip() for l in lines[start:i+1]))
                name = name.split('(')[0].split()[-1] if '(' in name else name
                rows.append((j - start + 1, path, start + 1, name))
                i = j
            i += 1
    rows.sort(reverse=True)
    long = [r for r in rows if r[0] > over]
    for n, path, line, name in long:
        print(f'{n:5d}  {path}:{line}  {name}')
    if fail:
        print(f'{len(rows)} functions read, {len(long)} over {over} lines')
        sys.exit(1 if long else 0)
main()
