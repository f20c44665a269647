"""Run directories: atomic writes, provenance. A file that exists is complete (written then renamed)."""
import csv
import io
import json
import os
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent


def atomic_write_text(path, text):
    path = Path(path)
    tmp = path.with_name(path.name + '.tmp')
    with open(tmp, 'w') as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def atomic_write_json(path, data):
    atomic_write_text(path, json.dumps(data, indent=2, sort_keys=True) + '\n')


def atomic_write_csv(path, columns, rows):
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(columns)
    w.writerows(rows)
    atomic_write_text(path, buf.getvalue())


def read_csv(path):
    """Columns of a CSV written by atomic_write_csv, as a dict of float lists."""
    with open(path) as f:
        r = csv.reader(f)
        columns = next(r)
        data = {c: [] for c in columns}
        for row in r:
            for c, v in zip(columns, row):
                data[c].append(float(v))
    return data


def atomic_save_state(path):
    """O.save to a temporary name, then rename: a state file that exists is complete."""
    from yade import O
    path = Path(path)
    tmp = path.with_name(path.name + '.tmp.yade.gz')
    O.save(str(tmp))
    os.replace(tmp, path)


def provenance():
    """YADE version and git revision of this checkout (with a -dirty mark)."""
    try:
        rev = subprocess.run(['git', '-C', str(REPO), 'describe', '--always', '--dirty'], capture_output=True,
                             text=True, timeout=10).stdout.strip() or 'unknown'
    except (OSError, subprocess.SubprocessError):
        rev = 'unknown'
    try:
        from yade import config
        yade_version = config.version
    except ImportError:
        yade_version = 'unknown'
    return {'git_revision': rev, 'yade_version': yade_version, 'plugin': 'libcohesive_law.so'}
