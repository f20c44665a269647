"""Bad input, tried as a user would: each case must stop before anything runs, with one line that names the
parameter (or variable) and what is allowed, a non-zero exit status and no traceback. The cases and what
each gets are the table docs/bad_inputs.md; this test remakes it and fails when the committed one differs
(`make bad-input-table` writes it)."""
import os
import subprocess
from concurrent.futures import ThreadPoolExecutor

import pytest

from conftest import REPO, YADE

TABLE = REPO / 'docs' / 'bad_inputs.md'
SHEAR, INCLINE = REPO / 'yade_scripts' / 'plane_shear.py', REPO / 'yade_scripts' / 'incline.py'

# (what is run, arguments, a word the message must contain)
SCENE_CASES = [
    (SHEAR, 'I0.1', "'I0.1' is not key=value"),
    (SHEAR, 'I=abc', 'I = '),
    (SHEAR, 'L=wide', 'unknown parameter(s) L'),
    (SHEAR, 'n=100.5', 'n = '),
    (SHEAR, 'n=many', 'n = '),
    (SHEAR, 'n=10', 'n = 10'),
    (SHEAR, 'I=-0.1', 'I = -0.1'),
    (SHEAR, 'I=0', 'I = 0'),
    (SHEAR, 'I=2', 'I = 2'),
    (SHEAR, 'I=nan', 'I = nan'),
    (SHEAR, 'I=inf', 'I = inf'),
    (SHEAR, 'I=0.1 I=0.2', 'I is given twice'),
    (SHEAR, '=5', "'=5' is not key=value"),
    (SHEAR, 'eta=-1', 'eta = -1'),
    (SHEAR, 'kappa=5', 'kappa = 5'),
    (SHEAR, 'kappa=1e3 eta=30', 'kappa must be above'),
    (SHEAR, 'e=0', 'e = 0'),
    (SHEAR, 'e=1.5', 'e = 1.5'),
    (SHEAR, 'mu=-1', 'mu = -1'),
    (SHEAR, 'kt_over_kn=-0.1', 'kt_over_kn = -0.1'),
    (SHEAR, 'gp=0', 'gp = 0'),
    (SHEAR, 'gp=0.5', 'gp must be at least 0.7'),
    (SHEAR, 'e=0.001', 'gp must be at least 1.1'),
    (SHEAR, 'dt_fraction=0.6', 'dt_fraction = 0.6'),
    (SHEAR, 'dt_fraction=1/0', 'dt_fraction = '),
    (SHEAR, 'verlet=0.6', 'verlet = 0.6'),
    (SHEAR, 'seed=-1', 'seed = -1'),
    (SHEAR, 'seed=1.5', 'seed = '),
    (SHEAR, 'strain=0', 'strain = 0'),
    (SHEAR, 'strain=10 transient_strain=20', 'transient_strain = 20'),
    (SHEAR, 'target_error=1', 'target_error = 1'),
    (SHEAR, 'target_rel_error=2', 'target_rel_error = 2'),
    (SHEAR, 'max_steps=-1', 'max_steps = -1'),
    (SHEAR, 'max_steps=1.5', 'max_steps = '),
    (SHEAR, 'record_strain=2', 'record_strain = 2'),
    (SHEAR, 'checkpoint_strain=0', 'checkpoint_strain = 0'),
    (SHEAR, 'aspect=20', 'aspect = 20'),
    (SHEAR, 'engines=fast', "engines = 'fast'"),
    (SHEAR, 'start_from=/nonexistent', 'start_from'),
    (SHEAR, 'kappa=10^4', '^ is not a power'),
    (SHEAR, 'n=2^10', '^ is not a power'),
    (SHEAR, 'I=abs(0.1)', 'I = '),
    (SHEAR, 'I=0.1.2', 'I = '),
    (SHEAR, 'min_window_strain=-1', 'min_window_strain = -1'),
    (SHEAR, 'strain=0.005 transient_strain=0', 'too few for a mean'),
    (SHEAR, 'n=16 aspect=0.1', 'aspect = 0.1'),
    (INCLINE, 'theta', "'theta' is not key=value"),
    (INCLINE, 'theta=90', 'theta = 90'),
    (INCLINE, 'theta=-1', 'theta = -1'),
    (INCLINE, 'theta=steep', 'theta = '),
    (INCLINE, 'Bo=-5', 'Bo = -5'),
    (INCLINE, 'H=2', 'H = 2'),
    (INCLINE, 'L=3', 'L = 3'),
    (INCLINE, 'protocol=fast', "protocol = 'fast'"),
    (INCLINE, 'ramp_rate=0', 'ramp_rate = 0'),
    (INCLINE, 'ramp_window=0', 'ramp_window = 0'),
    (INCLINE, 'duration=0', 'duration = 0'),
    (INCLINE, 'duration=600 transient=700', 'transient = 700'),
    (INCLINE, 'record_time=0', 'record_time = 0'),
    (INCLINE, 'stress_every=0', 'stress_every = 0'),
    (INCLINE, 'stress_every=2.5', "stress_every = '2.5' is not an integer"),
    (INCLINE, 'kappa=1e8', 'kappa = '),
    (INCLINE, 'theta=2^4', '^ is not a power'),
    (INCLINE, 'Bo=200 kappa=100', 'kappa must be above'),
]
MAKE_CASES = [
    ('ETA=0 abc', 'ETA'), ('I=0.1 -0.2', 'I = '), ('KAPPA=5', 'KAPPA'), ('N=100.5', 'N'), ('N=many', 'N'),
    ('STRAIN=0', 'STRAIN'), ('TRANSIENT=3000', 'TRANSIENT'), ('TOL_REL=2', 'TOL_REL'), ('MAX_STEPS=-5', 'MAX_STEPS'),
    ('KAPPA=1e3 ETA=60 I=0.1', 'KAPPA'), ('SHEAR_OPTS=seed', 'SHEAR_OPTS'), ('SHEAR_OPTS=foo=1', 'SHEAR_OPTS'),
    ('INCLINE=0:21 50', 'INCLINE'), ('INCLINE=0:95', 'INCLINE'), ('INCLINE=x:20', 'INCLINE'),
    ('RAMP=0:21:3', 'RAMP'), ('RAMP_RATE=0', 'RAMP_RATE'), ('H=1', 'H'), ('LENGTH=-4', 'LENGTH'),
    ('DURATION=100 TRANSIENT_TIME=200', 'TRANSIENT_TIME'), ('REPLICAS=0', 'REPLICAS'), ('REPLICAS=two', 'REPLICAS'),
    ('REPLICAS=2.5', 'REPLICAS'), ('REPLICAS=2 SHEAR_OPTS=seed=3', 'REPLICAS'), ('LAUNCH=cluster', 'LAUNCH'),
    ('KAPPA=10^4', '^ is not a power'), ('SHEAR_POINTS=1e4:ten:0.1', 'SHEAR_POINTS'), ('MIN_WINDOW=-1', 'MIN_WINDOW'),
    ('SHEAR_OPTS=n=300', 'SHEAR_OPTS'), ('SHEAR_OPTS=out=/tmp/x', 'SHEAR_OPTS'), ('INCLINE_OPTS=theta=30', 'INCLINE_OPTS'),
]
# the material's attributes (CohesiveTensileMat): ValueError at construction, naming the attribute
MATERIAL_CASES = [('kn', -1.0), ('kn', 0.0), ('restitution', 0.0), ('restitution', 1.5), ('frictionCoeff', -0.1),
                  ('ktOverKn', -1.0), ('pullOff', -1.0), ('density', 0.0)]


def run_scene_case(script, args, tmp):
    out = tmp / 'out'
    proc = subprocess.run([str(YADE), '-n', '-x', str(script), *args.split(), f'out={out}'], capture_output=True, text=True,
                          timeout=120, env=dict(os.environ, OMP_NUM_THREADS='1'))
    return proc, out


def run_make_case(assignments):
    words = [a for a in assignments.split(' ') if a]
    # a variable's value may hold spaces: "ETA=0 abc" is ETA="0 abc"
    merged = []
    for w in words:
        if '=' in w and w.split('=', 1)[0].isupper():
            merged.append(w)
        else:
            merged[-1] += ' ' + w
    return subprocess.run(['make', '--no-print-directory', 'check-vars', *merged], cwd=REPO, capture_output=True,
                          text=True, timeout=60)


def one_line(proc):
    """The refusal: the ERROR line of the output (YADE's banner and make's line around it aside)."""
    lines = [l for l in (proc.stderr + proc.stdout).splitlines() if l.startswith('ERROR: ')]
    return lines[0][len('ERROR: '):] if lines else None


@pytest.fixture(scope='module')
def outcomes(tmp_path_factory):
    """Every case run (scenes two at a time): [(kind, input, exit status, message, traceback?, out dir made?)]."""
    def scene(case, tmp):
        script, args, _ = case
        proc, out = run_scene_case(script, args, tmp)
        return (script.stem, args, proc.returncode, one_line(proc), 'Traceback' in proc.stdout + proc.stderr, out.exists())
    tmps = [tmp_path_factory.mktemp('bad') for _ in SCENE_CASES]  # here: mktemp is not thread-safe
    with ThreadPoolExecutor(2) as pool:
        rows = list(pool.map(scene, SCENE_CASES, tmps))
    for assignments, _ in MAKE_CASES:
        proc = run_make_case(assignments)
        rows.append(('make', assignments, proc.returncode, one_line(proc), 'Traceback' in proc.stderr, False))
    from conftest import run_scene
    for name, value, messages in run_scene('bad_parameters.py', [[n, v] for n, v in MATERIAL_CASES]):
        rows.append(('CohesiveTensileMat', f'{name}={value:g}', None, messages[0], False, False))
    return rows


def table(rows):
    lines = ['# Bad input and what it gets', '',
             'Made by `tests/test_bad_input.py` (`make bad-input-table`): each input is run as a user would run it '
             '(`bin/yade -n -x yade_scripts/<scene>.py ...`, `make check-vars ...`, or the material built from Python), '
             'and stops before anything is built or written: exit status 2, one line, no traceback. '
             'Material attributes raise `ValueError` with the message shown.', '',
             '| scene | input | exit | message |', '|---|---|---|---|']
    for kind, args, code, message, _, _ in rows:
        shown = (message or '').replace('|', '\\|')  # a message's |mu*| must not end the cell
        lines.append(f"| {kind} | `{args}` | {'' if code is None else code} | {shown} |")
    return '\n'.join(lines) + '\n'


def test_every_bad_input_stops_with_one_line_naming_the_parameter(outcomes):
    expected = [w for _, _, w in SCENE_CASES] + [w for _, w in MAKE_CASES] + [n for n, _ in MATERIAL_CASES]
    assert len(outcomes) >= 40
    for (kind, args, code, message, traceback, made), word in zip(outcomes, expected):
        assert message is not None and word in message, (kind, args, message)
        assert not traceback, (kind, args)
        if code is not None:
            assert code == 2, (kind, args, code)
        assert not made, f'{kind} {args}: the run directory was created'


def test_bad_input_table_in_docs_is_what_the_cases_give(outcomes):
    made = table(outcomes)
    if os.environ.get('WRITE_BAD_INPUT_TABLE'):
        TABLE.parent.mkdir(exist_ok=True)
        TABLE.write_text(made)
    assert TABLE.exists() and TABLE.read_text() == made, 'run `make bad-input-table` and commit docs/bad_inputs.md'


def test_a_batch_table_with_a_bad_cell_fails_that_job_with_one_line(tmp_path):
    table_file = tmp_path / 'bad.table'
    table_file.write_text(f"I eta n strain out\nabc 0 64 0.3 '{tmp_path / 'a'}'\n")
    proc = subprocess.run([str(REPO / 'bin' / 'yade-batch'), '-j', '1', '--log', str(tmp_path / '%.log'), str(table_file),
                           str(SHEAR)], capture_output=True, text=True, timeout=300, cwd=tmp_path)
    log = next(tmp_path.glob('*.log')).read_text()
    assert log.count("ERROR: plane shear: I = 'abc' is not a number") == 1 and 'Traceback' not in log
    # YADE's yade-batch exits 0 when a job fails; ours exits 1 and says how many failed
    assert 'FAILED' in proc.stdout and not (tmp_path / 'a').exists()
    assert proc.returncode == 1 and '1 job(s) failed' in proc.stderr, (proc.returncode, proc.stderr[-1000:])



def test_overlap_advice_names_kappa_alone_when_the_contacts_are_soft():
    """A run whose mean overlap is a tenth of the 0.1 d limit (cohesion holds contacts at 4 eta/kappa d) is told to
    raise kappa: a smaller time step did not keep such runs from failing. Otherwise either may help."""
    import sys
    sys.path.insert(0, str(REPO / 'yade_scripts'))
    from shear_params import overlap_advice
    assert overlap_advice(0.028) == 'raise kappa (the mean overlap is 0.028 d: the contacts are too soft for this flow)'
    assert overlap_advice(0.004) == 'raise kappa or lower dt_fraction'


def test_a_run_as_soft_as_those_that_failed_is_warned_before_it_starts():
    """4 eta/kappa = 0.028 d (eta = 70, kappa = 1e4: the campaign's failures) gets a warning naming a stiffness that
    ran at every I; 0.012 d (eta = 30, kappa = 1e4, which did) gets none."""
    import sys
    sys.path.insert(0, str(REPO / 'yade_scripts'))
    from shear_params import softness_warning
    line = softness_warning({'eta': 70.0, 'kappa': 1e4})
    assert line.startswith('WARNING: plane shear: 4 eta/kappa = 0.028 d') and 'kappa >= 2.33e+04' in line
    assert softness_warning({'eta': 30.0, 'kappa': 1e4}) is None


@pytest.mark.parametrize('where', ['a_file', 'a_file/below', 'read_only/run'])
def test_an_out_that_cannot_be_a_run_directory_is_refused_in_one_line(tmp_path, where):
    (tmp_path / 'a_file').write_text('not a directory')
    if where.startswith('read_only'):
        (tmp_path / 'read_only').mkdir()
        if subprocess.run(['mount', '-t', 'tmpfs', '-o', 'size=64k,ro', 'tmpfs', str(tmp_path / 'read_only')],
                          capture_output=True).returncode:
            pytest.skip('cannot mount a read-only tmpfs here (needs root)')
    try:
        proc = subprocess.run([str(YADE), '-n', '-x', str(SHEAR), 'n=100', f'out={tmp_path / where}'], capture_output=True,
                              text=True, timeout=120)
    finally:
        subprocess.run(['umount', '-l', str(tmp_path / 'read_only')], capture_output=True)
    assert proc.returncode == 2 and 'Traceback' not in proc.stdout + proc.stderr
    assert 'cannot make or write the run directory' in one_line(proc), proc.stderr[-1000:]
