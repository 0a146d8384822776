#!/usr/bin/env python3
"""The documentation names only what exists (issue 29): README.md and docs/*.md.

- every relative Markdown link or image names a file or folder of the repository, and its #anchor a
  heading of the file it points to (GitHub's anchors);
- every repository path in backticks or in a code block (a token that starts with one of the
  repository's top-level folders, or is a top-level file) exists; a token with * must match a file;
  placeholders (<name>, ...) are skipped;
- every `rosrun omni_gait <program>` names a program the package installs: install(TARGETS ... RUNTIME
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}) or catkin_install_python(PROGRAMS ...) in
  CMakeLists.txt and cmake/*.cmake;
- README.md is the front door: at most 300 lines, its first code block the two set-up commands.

Run: /usr/bin/python3 test/docs/test_docs.py [--text] (catkin: run_tests_omni_gait_pyunit_docs)."""
import glob
import os
import re
import sys
import unittest

REPO = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..'))
FENCE = re.compile(r'^```.*?^```[ \t]*$', re.M | re.S)
INLINE = re.compile(r'`([^`]+)`')
LINK = re.compile(r'!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(([^)\s]+)(?:\s+"[^"]*")?\)')
TOKEN_SPLIT = re.compile(r'[\s=(),;:"\'\[\]{}|\\]+')
BRACES = re.compile(r'(\S*)\{([^{}\s]*)\}(\S*)')  # src/sim/servo.{h,cpp}: both
ROSRUN = re.compile(r'rosrun\s+omni_gait\s+([\w.-]+)')


def docs():
    """The documentation files, as paths relative to the repository."""
    return ['README.md'] + sorted(os.path.relpath(p, REPO) for p in glob.glob(os.path.join(REPO, 'docs', '*.md')))


def read(rel):
    with open(os.path.join(REPO, rel), encoding='utf-8') as f:
        return f.read()


def slug(heading):
    """GitHub's anchor of a heading: lower case, punctuation but - and _ dropped, spaces -> -."""
    text = re.sub(r'!?\[([^\]]*)\]\([^)]*\)', r'\1', heading.strip())  # a link's text
    text = re.sub(r'[^\w\- ]', '', text.lower())
    return text.replace(' ', '-')


def anchors(rel):
    """Every heading's anchor of a Markdown file (repeats get -1, -2, ... as on GitHub)."""
    seen, out = {}, set()
    for line in FENCE.sub('', read(rel)).splitlines():
        m = re.match(r'#{1,6}\s+(.*?)\s*#*\s*$', line)
        if not m:
            continue
        s = slug(m.group(1))
        n = seen.get(s, 0)
        seen[s] = n + 1
        out.add(s if n == 0 else '%s-%d' % (s, n))
    return out


def links(text):
    """The link targets of a Markdown text, outside code blocks and code spans."""
    prose = INLINE.sub('', FENCE.sub('', text))
    return [m.group(1) for m in LINK.finditer(prose)]


def code_tokens(text):
    """The tokens of every code span and code block."""
    spans = [m.group(0).strip('`') for m in FENCE.finditer(text)]
    spans += INLINE.findall(FENCE.sub('', text))
    for span in spans:
        span = BRACES.sub(lambda m: ' '.join(m.group(1) + p + m.group(3) for p in m.group(2).split(',')), span)
        for tok in TOKEN_SPLIT.split(span):
            yield tok.rstrip('.')


def top_level():
    dirs, files = set(), set()
    for e in os.listdir(REPO):
        if e.startswith('.'):
            continue
        (dirs if os.path.isdir(os.path.join(REPO, e)) else files).add(e)
    return dirs, files


def is_repo_path(tok, dirs, files):
    return tok in files or any(tok.startswith(d + '/') for d in dirs)


def path_exists(tok):
    if '<' in tok or '>' in tok or '...' in tok:
        return True  # a placeholder, not a path
    if '*' in tok or '?' in tok:
        return bool(glob.glob(os.path.join(REPO, tok)))
    return os.path.exists(os.path.join(REPO, tok))


def installed_programs():
    """The programs the package installs into its bin folder (what rosrun omni_gait finds)."""
    progs = set()
    for f in [os.path.join(REPO, 'CMakeLists.txt')] + glob.glob(os.path.join(REPO, 'cmake', '*.cmake')):
        with open(f) as fh:
            text = re.sub(r'#[^\n]*', '', fh.read())
        for m in re.finditer(r'install\s*\(\s*TARGETS\s+([^)]*?)\s+RUNTIME\s+DESTINATION\s+'
                             r'\$\{CATKIN_PACKAGE_BIN_DESTINATION\}', text):
            progs.update(m.group(1).split())
        for m in re.finditer(r'catkin_install_python\s*\(\s*PROGRAMS\s+([^)]*?)\s+DESTINATION\s+'
                             r'\$\{CATKIN_PACKAGE_BIN_DESTINATION\}', text):
            progs.update(os.path.basename(p) for p in m.group(1).split())
    return progs


def broken_links(rel):
    """(link, reason) of every relative link of a doc that names nothing."""
    bad = []
    base = os.path.dirname(rel)
    for target in links(read(rel)):
        if re.match(r'[a-z][a-z0-9+.-]*:', target):  # http:, https:, mailto:
            continue
        path, _, anchor = target.partition('#')
        dest = os.path.normpath(os.path.join(base, path)) if path else rel
        if dest.startswith('..'):
            bad.append((target, 'outside the repository'))
        elif not os.path.exists(os.path.join(REPO, dest)):
            bad.append((target, 'no file ' + dest))
        elif anchor and (not dest.endswith('.md') or anchor not in anchors(dest)):
            bad.append((target, 'no heading #%s in %s' % (anchor, dest)))
    return bad


def missing_paths(rel, dirs=None, files=None):
    if dirs is None:
        dirs, files = top_level()
    return sorted({t for t in code_tokens(read(rel)) if is_repo_path(t, dirs, files) and not path_exists(t)})


class Docs(unittest.TestCase):
    def test_docs_exist(self):
        self.assertGreater(len(docs()), 1, 'no docs/*.md')

    def test_every_relative_link_exists(self):
        bad = ['%s: (%s) %s' % (rel, t, why) for rel in docs() for t, why in broken_links(rel)]
        self.assertEqual(bad, [], '\n' + '\n'.join(bad))

    def test_every_repository_path_exists(self):
        bad = ['%s: `%s`' % (rel, t) for rel in docs() for t in missing_paths(rel)]
        self.assertEqual(bad, [], '\n' + '\n'.join(bad))

    def test_every_rosrun_names_an_installed_program(self):
        progs = installed_programs()
        self.assertIn('gait_node', progs, 'the install rules were not parsed')
        self.assertIn('run_scenario', progs, 'the install rules were not parsed')
        bad = ['%s: rosrun omni_gait %s' % (rel, p) for rel in docs() for p in ROSRUN.findall(read(rel))
               if p not in progs]
        self.assertEqual(bad, [], '\n' + '\n'.join(bad) + '\ninstalled: ' + ' '.join(sorted(progs)))

    def test_the_readme_is_the_front_door(self):
        text = read('README.md')
        self.assertLessEqual(len(text.splitlines()), 300, 'README.md: more than 300 lines')
        first = FENCE.search(text)
        self.assertIsNotNone(first, 'README.md: no code block')
        self.assertRegex(first.group(0), r'(?m)^bash scripts/main\.sh\b')
        self.assertRegex(first.group(0), r'(?m)^bash scripts/test\.sh\b')

    # The checks themselves find what they are for.
    def test_slugs_are_githubs(self):
        self.assertEqual(slug('The gait node'), 'the-gait-node')
        self.assertEqual(slug('`gait_pattern`: the pattern as CSV'), 'gait_pattern-the-pattern-as-csv')
        self.assertEqual(slug('Faults and bad input (tested)'), 'faults-and-bad-input-tested')

    def test_links_and_tokens_are_found(self):
        text = 'See [a](docs/x.md#y) and ![f](figures/f.png "t"), not `[c](d.md)`.\n```\nrosrun a config/z.yaml\n```\n'
        self.assertEqual(links(text), ['docs/x.md#y', 'figures/f.png'])
        toks = list(code_tokens(text + 'and `walk_probe --config config/q.yaml:compliant`, `src/a.{h,cpp}`.'))
        self.assertIn('src/a.h', toks)
        self.assertIn('src/a.cpp', toks)
        self.assertIn('config/z.yaml', toks)
        self.assertIn('config/q.yaml', toks)

    def test_a_missing_path_is_missing(self):
        dirs, files = top_level()
        self.assertTrue(is_repo_path('config/no_such_file.yaml', dirs, files))
        self.assertFalse(path_exists('config/no_such_file.yaml'))
        self.assertTrue(path_exists('config/*.yaml'))
        self.assertFalse(path_exists('config/no_such_*.yaml'))
        self.assertFalse(is_repo_path('my_robot.urdf', dirs, files))


if __name__ == '__main__':
    if '--text' in sys.argv or not any(a.startswith('--gtest_output') for a in sys.argv):
        unittest.main(argv=[sys.argv[0]] + [a for a in sys.argv[1:] if a != '--text'])
    else:
        import rosunit
        rosunit.unitrun('omni_gait', 'docs', Docs)
