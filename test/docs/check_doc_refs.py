#!/usr/bin/env python3
"""Check that every section reference of the form  docs/NAME.md "Section"  names a
section of docs/NAME.md.

Usage: check_doc_refs.py SOURCE_ROOT     check the tree, one line per broken reference, exit 1 if any
       check_doc_refs.py --self-test     check the checker on a small tree of its own

A reference is the path of a page under docs/, optionally a comma, white space (a line
break may come between, with the comment leader of the next line: //, #, *, ;), an
optional opening parenthesis, and the section in double quotes. It resolves when the
section, with backticks removed, is a heading of that page (an ATX heading outside
fenced code, backticks removed) or the heading's leading words: "Log" names
"Log (`log:`)", "What the host checks" names "What the host checks, and its messages".
Every text file of the tree is read except hidden folders and build trees (folders
holding a CMakeCache.txt), and this file, whose examples are not references.
"""
import os
import re
import sys
import tempfile

REFERENCE = re.compile(
    r'docs/([A-Za-z0-9_.-]+\.md)'           # the page
    r',?(?:[ \t]+|[ \t]*\n[ \t]*(?:(?://+|#+|\*|;+)[ \t]*)?)'  # separator, maybe across a comment line break
    r'\(?"([^"\n]+)"')                       # the section
HEADING = re.compile(r'^#{1,6}[ \t]+(.*?)[ \t]*#*[ \t]*$')
FENCE = re.compile(r'^[ \t]*(```|~~~)')


def plain(text):
    return text.replace('`', '').strip()


def headings(path):
    """The headings of a Markdown page, backticks removed, fenced code skipped."""
    found, fenced = [], False
    with open(path, encoding='utf-8') as f:
        for line in f:
            if FENCE.match(line):
                fenced = not fenced
                continue
            m = None if fenced else HEADING.match(line)
            if m:
                found.append(plain(m.group(1)))
    return found


def names(section, heads):
    """True if `section` is a heading or its leading words."""
    for h in heads:
        if h == section or (h.startswith(section) and not h[len(section)].isalnum()):
            return True
    return False


def text_files(root):
    for folder, dirs, files in os.walk(root):
        dirs[:] = sorted(d for d in dirs if not d.startswith('.')
                         and not os.path.exists(os.path.join(folder, d, 'CMakeCache.txt')))
        for name in sorted(files):
            path = os.path.join(folder, name)
            if os.path.realpath(path) == os.path.realpath(__file__):
                continue
            try:
                with open(path, encoding='utf-8') as f:
                    yield path, f.read()
            except (UnicodeDecodeError, OSError):
                continue  # not text


def check(root):
    """The broken references under root, as 'FILE:LINE: problem' lines."""
    docs = os.path.join(root, 'docs')
    cache, problems = {}, []
    for path, text in text_files(root):
        for m in REFERENCE.finditer(text):
            page, section = m.group(1), plain(m.group(2))
            where = '%s:%d' % (os.path.relpath(path, root), text.count('\n', 0, m.start()) + 1)
            page_path = os.path.join(docs, page)
            if page not in cache:
                cache[page] = headings(page_path) if os.path.isfile(page_path) else None
            if cache[page] is None:
                problems.append('%s: docs/%s: no such page' % (where, page))
            elif not names(section, cache[page]):
                problems.append('%s: docs/%s has no section "%s"' % (where, page, section))
    return problems


def self_test():
    page = ('# Page\n\n## Log (`log:`)\n\n```sh\n# not a heading\n```\n\n'
            '**Bold lead.** a paragraph, not a heading\n\n### What it checks, and how\n')
    source = ('// docs/a.md "Log" docs/a.md, "What it checks"\n'
              '// (docs/a.md,\n'
              '// "`log:`") docs/a.md "Logs" docs/a.md "not a heading"\n'
              '# docs/a.md "Bold lead" docs/b.md "Log"\n'
              'x = read("docs/a.md").find("nothing")\n')
    expected = ['src.cpp:2: docs/a.md has no section "log:"',
                'src.cpp:3: docs/a.md has no section "Logs"',
                'src.cpp:3: docs/a.md has no section "not a heading"',
                'src.cpp:4: docs/a.md has no section "Bold lead"',
                'src.cpp:4: docs/b.md: no such page']
    with tempfile.TemporaryDirectory() as root:
        os.mkdir(os.path.join(root, 'docs'))
        with open(os.path.join(root, 'docs', 'a.md'), 'w', encoding='utf-8') as f:
            f.write(page)
        with open(os.path.join(root, 'src.cpp'), 'w', encoding='utf-8') as f:
            f.write(source)
        os.mkdir(os.path.join(root, 'build'))
        open(os.path.join(root, 'build', 'CMakeCache.txt'), 'w').close()
        with open(os.path.join(root, 'build', 'generated.txt'), 'w', encoding='utf-8') as f:
            f.write('docs/a.md "Missing"\n')  # a build tree is not read
        got = check(root)
    if got != expected:
        print('self-test: expected\n  %s\ngot\n  %s' % ('\n  '.join(expected), '\n  '.join(got)))
        return 1
    print('self-test: %d broken references found as expected' % len(expected))
    return 0


def main(argv):
    if argv[1:] == ['--self-test']:
        return self_test()
    if len(argv) != 2 or not os.path.isdir(os.path.join(argv[1], 'docs')):
        print('usage: check_doc_refs.py SOURCE_ROOT | --self-test (SOURCE_ROOT holds docs/)', file=sys.stderr)
        return 2
    problems = check(argv[1])
    for p in problems:
        print(p)
    if problems:
        print('%d section references do not resolve' % len(problems))
        return 1
    print('every docs/*.md section reference resolves')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
