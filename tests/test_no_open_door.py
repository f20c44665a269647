"""The project's YADE processes open no listening socket unless asked, and then only on localhost: listed
with `ss` while a scene runs (YADE's own launcher opens a Python prompt and an XMLRPC server on every
interface)."""
import os
import subprocess
import time

import pytest

from conftest import REPO, YADE

SCENE = REPO / 'yade_scripts' / 'plane_shear.py'


def listening(pids):
    """Local addresses of the TCP sockets the processes listen on."""
    out = subprocess.run(['ss', '-ltnpH'], capture_output=True, text=True, check=True).stdout
    return [line.split()[3] for line in out.splitlines() if any(f'pid={p},' in line for p in pids)]


def process_tree(pid):
    out = subprocess.run(['ps', '-e', '-o', 'pid=,ppid='], capture_output=True, text=True).stdout
    children = {}
    for line in out.splitlines():
        p, pp = map(int, line.split())
        children.setdefault(pp, []).append(p)
    tree, todo = [], [pid]
    while todo:
        p = todo.pop()
        tree.append(p)
        todo += children.get(p, [])
    return tree


def sockets_of_a_running_scene(tmp_path, env):
    proc = subprocess.Popen([str(YADE), '-n', '-x', str(SCENE), 'n=400', 'strain=50', f'out={tmp_path / "run"}'],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env, start_new_session=True)
    try:
        deadline = time.time() + 120
        while time.time() < deadline and not (tmp_path / 'run' / 'params.json').exists():
            time.sleep(0.2)  # the scene has started: servers, if any, were started before it
        time.sleep(1)
        assert proc.poll() is None, proc.stdout.read()
        return listening(process_tree(proc.pid))
    finally:
        os.killpg(proc.pid, 9)
        proc.wait()


def test_a_running_scene_listens_on_nothing(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != 'COHESIVE_YADE_SERVERS'}
    assert sockets_of_a_running_scene(tmp_path, env) == []


def test_servers_asked_for_listen_on_localhost_only(tmp_path):
    addresses = sockets_of_a_running_scene(tmp_path, dict(os.environ, COHESIVE_YADE_SERVERS='localhost'))
    assert len(addresses) == 2 and all(a.startswith('127.0.0.1:') for a in addresses), addresses


def test_yade_batch_serves_no_http_page_unless_asked(tmp_path):
    table = tmp_path / 't.table'
    table.write_text(f"I n strain transient_strain out\n0.2 64 0.5 0.1 '{tmp_path / 'a'}'\n")
    proc = subprocess.run([str(REPO / 'bin' / 'yade-batch'), '-j', '1', '--log', str(tmp_path / '%.log'), str(table), str(SCENE)],
                          capture_output=True, text=True, timeout=300, cwd=tmp_path,
                          env={k: v for k, v in os.environ.items() if k != 'COHESIVE_YADE_SERVERS'})
    assert proc.returncode == 0 and 'shows batch summary' not in proc.stdout, proc.stdout[-2000:]
    assert (tmp_path / 'a' / 'summary.json').exists()


@pytest.mark.parametrize('value', ['0.0.0.0', 'yes'])
def test_a_bad_server_setting_is_refused(tmp_path, value):
    proc = subprocess.run([str(YADE), '-n', '-x', str(SCENE), 'n=64', 'strain=0.1', f'out={tmp_path / "run"}'],
                          capture_output=True, text=True, timeout=120, env=dict(os.environ, COHESIVE_YADE_SERVERS=value))
    assert proc.returncode != 0 and 'COHESIVE_YADE_SERVERS' in proc.stderr
