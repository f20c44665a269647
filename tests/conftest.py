"""Runs small YADE scenes in batch mode (bin/yade -n -x) and returns what they print as RESULT."""
import json
import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
YADE = REPO / 'bin' / 'yade'
SCENES = Path(__file__).resolve().parent / 'scenes'


def run_scene(name, params, timeout=600):
    if not YADE.exists():
        pytest.fail(f'{YADE} is missing: run `make setup` first')
    cmd = [str(YADE), '-n', '-x', str(SCENES / name), json.dumps(params)]
    env = dict(os.environ, OMP_NUM_THREADS='1')
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env)
    results = [line[len('RESULT '):] for line in proc.stdout.splitlines() if line.startswith('RESULT ')]
    if proc.returncode != 0 or not results:
        raise AssertionError(f'{name} failed (exit {proc.returncode}):\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}')
    return json.loads(results[-1])


@pytest.fixture
def scene():
    return run_scene
