"""Files of the tools (run_scenario, tune_gait): text and YAML files read with one error line naming
the file and the problem, output files and folders checked before a run, and the number checks of
the scenario's validation. Every error is a ScenarioError (one line)."""
import math
import os
import tempfile

import yaml


class ScenarioError(Exception):
    pass


def _is_num(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _num(v, where, lo=None, hi=None, lo_open=False):
    if not _is_num(v):
        raise ScenarioError('%s: expected a finite number, got %r' % (where, v))
    v = float(v)
    if lo is not None and (v < lo or (lo_open and v == lo)):
        raise ScenarioError('%s: must be %s %g, got %g' % (where, '>' if lo_open else '>=', lo, v))
    if hi is not None and v > hi:
        raise ScenarioError('%s: must be <= %g, got %g' % (where, hi, v))
    return v


def _vec(v, where, n=3):
    if not isinstance(v, list) or len(v) != n:
        raise ScenarioError('%s: expected a list of %d numbers, got %r' % (where, n, v))
    return [_num(x, '%s[%d]' % (where, i)) for i, x in enumerate(v)]


def _map(v, where, allowed):
    if not isinstance(v, dict):
        raise ScenarioError('%s: expected a mapping, got %r' % (where, v))
    for k in v:
        if k not in allowed:
            raise ScenarioError('%s: unknown field %r (allowed: %s)' % (where + '.' + str(k) if where else k,
                                                                     k, ', '.join(allowed)))
    return v



MAX_TEXT_FILE = 64 << 20   # [bytes], as the C++ tools' readTextFile


def read_text(path, label):
    """The text of file `path`; ScenarioError with one line naming it (`label`, e.g. 'the
    scenario' or '--config F') and the problem: a directory, cannot be read (permissions, I/O
    error), empty, binary (a NUL byte), not UTF-8, larger than 64 MB."""
    if os.path.isdir(path):
        raise ScenarioError('cannot read %s: it is a directory' % label)
    try:
        with open(path, 'rb') as f:
            data = f.read(MAX_TEXT_FILE + 1)
    except (IOError, OSError) as e:
        raise ScenarioError('cannot read %s: %s' % (label, e.strerror or e))
    if len(data) > MAX_TEXT_FILE:
        raise ScenarioError('%s is too large (more than 64 MB), not a YAML file' % label)
    nul = data.find(b'\0')
    if nul >= 0:
        raise ScenarioError('%s is a binary file (a NUL byte at offset %d), not text' % (label, nul))
    try:
        text = data.decode('utf-8')
    except UnicodeDecodeError as e:
        line = data.count(b'\n', 0, e.start) + 1
        col = e.start - (data.rfind(b'\n', 0, e.start) + 1) + 1
        raise ScenarioError('%s is not UTF-8 text (byte 0x%02x at line %d, column %d)' % (
            label, data[e.start], line, col))
    if not text.strip():
        raise ScenarioError('%s is empty' % label)
    return text


def read_yaml(path, label):
    """read_text, parsed as YAML (ScenarioError naming `label` when it is not YAML)."""
    text = read_text(path, label)
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as e:
        raise ScenarioError('%s is not valid YAML: %s' % (label, str(e).replace('\n', ' ')))


def check_output_file(path, label):
    """ScenarioError unless `path` can be written (created, or its folders created) at the end of
    a run: not a directory, its nearest existing ancestor a directory in which files can be
    created. Creates nothing that stays (a probe file or folder, removed at once)."""
    path = os.path.abspath(path)
    if os.path.isdir(path):
        raise ScenarioError('%s %s is a directory, not a file' % (label, path))
    parent = os.path.dirname(path)
    anc = _existing_ancestor(parent)
    if not os.path.isdir(anc):
        raise ScenarioError('%s %s cannot be written: %s is not a directory' % (label, path, anc))
    try:
        if os.path.exists(path):
            with open(path, 'a'):
                pass
        elif anc == parent:
            _probe_file(parent)
        else:
            os.rmdir(tempfile.mkdtemp(dir=anc, prefix='.omni_gait_probe_'))
    except (IOError, OSError) as e:
        raise ScenarioError('%s %s cannot be written: %s' % (label, path, e.strerror or e))


def _existing_ancestor(path):
    """`path` itself or its nearest ancestor that exists."""
    while not os.path.lexists(path):
        path = os.path.dirname(path)
    return path


def _probe_file(folder):
    """Creates and removes a file in `folder` (OSError when files cannot be created there)."""
    fd, probe = tempfile.mkstemp(dir=folder, prefix='.omni_gait_probe_')
    os.close(fd)
    os.remove(probe)


def check_output_dir(path, label):
    """ScenarioError unless `path` is (or can be created as) a directory in which files can be
    written; creates nothing that stays."""
    path = os.path.abspath(path)
    if os.path.lexists(path) and not os.path.isdir(path):
        raise ScenarioError('%s %s is not a directory' % (label, path))
    anc = _existing_ancestor(path)
    if not os.path.isdir(anc):
        raise ScenarioError('%s %s cannot be created: %s is not a directory' % (label, path, anc))
    try:
        _probe_file(anc)
    except (IOError, OSError) as e:
        raise ScenarioError('%s %s cannot be written: %s' % (label, path, e.strerror or e))

