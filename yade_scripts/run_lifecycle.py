"""One run's directory and its lifecycle, shared by the scenes: a new run, or the continuation of an
unfinished one (checked to be the same run, from a state that loads and that the saved records reach, else
the state before it), checkpoints (series appended and flushed; every `state_every` seconds the state and
the scene's own progress, atomically, each keeping the one before), a blow-up turned into failed.json, and
the summary written last. A directory with summary.json is a finished run and is left alone. A run holds
its directory's lock (.lock) while it lives, so that a second process on the same directory (two campaigns
on one results tree, a job started twice) stops with one line instead of writing the same files.

    run = RunDir(out, p, 'plane shear', kind_key='I', may_differ=RESUME_MAY_DIFFER)
    if run.finished: exit;  run.resume(load, reaches) or build a new scene, run.started()
    run.checkpoint({'timeseries.csv': rows}, progress=..., force_state=...);  run.run(steps);  run.finish(summary)
"""
import json
import os
import pickle
import signal
import sys
import time
from pathlib import Path

from common.run_io import (CsvLog, atomic_save_state, atomic_write_bytes, atomic_write_json, free_space, previous_state,
                          provenance, take_run_lock, verify_state)
from run_failure import guarded_run
from scene_params import BadInput, refuse

STATE, PROGRESS = 'state.yade.gz', 'progress.pkl'
EXIT_CANNOT_WRITE = 4  # a full disk, a file-size limit, a read-only place: the run stopped, its checkpoints intact
PIECE_SECONDS = 1.0  # a run's steps go in pieces of about this much wall time, between which a signal is seen


def check_same_run(out, p, scene, may_differ, kind_key):
    """params.json of the directory against this command: same scene (it has kind_key), and every parameter
    outside may_differ (run length, stopping rule, output path) equal."""
    path = out / 'params.json'
    try:
        saved = json.loads(path.read_text())
    except FileNotFoundError:
        raise BadInput(f'{scene}: {out} holds a state but no params.json: not a run of this project; '
                       'give another out= or remove the directory') from None
    except ValueError:
        raise BadInput(f'{scene}: {path} is damaged (not JSON): remove {out} to start the run again') from None
    if kind_key not in saved:
        raise BadInput(f'{scene}: {out} holds a run of another scene ({path} has no {kind_key!r}): give another out=')
    for k, v in p.items():
        if k not in may_differ and k in saved and saved[k] != v:
            raise BadInput(f'{scene}: {out} was run with {k} = {saved[k]!r}, this command has {k} = {v!r}: '
                           f'use the same value to continue it, or another out= for a new run')


def previous_progress(path):
    return path.with_name(path.name.replace('.pkl', '.prev.pkl'))


class RunDir:
    def __init__(self, out, p, scene, kind_key, may_differ, state_every=60.0):
        self.out, self.p, self.scene, self.state_every = Path(out), p, scene, state_every
        try:  # a file there, a file above it, no permission, a read-only place: one line, before anything runs
            self.out.mkdir(parents=True, exist_ok=True)
            self.lock = hold_lock(self.out, scene)
        except OSError as err:
            where = f' ({err.filename})' if err.filename and str(err.filename) != str(self.out) else ''
            refuse(f'{scene}: out = {self.out}: cannot make or write the run directory: {err.strerror or err}{where}: '
                   'give a directory you can write in')
        self.state, self.progress_file = self.out / STATE, self.out / PROGRESS
        if (self.out / 'params.json').exists() or self.state.exists():  # another run's directory?
            try:
                check_same_run(self.out, p, scene, may_differ, kind_key)
            except BadInput as err:
                refuse(str(err))
        self.finished = (self.out / 'summary.json').exists()
        self.cpu_before = earlier_cpu(self.out / 'cost.json', scene)  # earlier sessions
        self.logs, self.last_state, self.progress = {}, 0.0, None
        # SIGTERM (SLURM's time limit, scancel) and SIGINT: a checkpoint at the end of the step under way, then exit
        self.signal, self.on_signal, self.piece = None, None, 1000
        for sig in (signal.SIGTERM, signal.SIGINT):
            signal.signal(sig, self._note_signal)
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a file-size limit: the write fails (EFBIG) instead of a kill

    def finished_params(self):
        """The parameters the finished run's summary holds, or None when it cannot be read."""
        try:
            return json.loads((self.out / 'summary.json').read_text())['params']
        except (OSError, ValueError, KeyError, TypeError):
            return None

    def reopen(self):
        """A finished run made unfinished, to go on from its end state: its summary kept as summary.prev.json."""
        if not self.has_checkpoint():
            refuse(f'{self.scene}: {self.out} is finished and holds no state to go on from: give another out= for a '
                   'longer run')
        with self.writing():
            os.replace(self.out / 'summary.json', self.out / 'summary.prev.json')
        self.finished = False

    # --- a new run, or a continued one -------------------------------------------------------------------
    def has_checkpoint(self):
        return self.state.exists() or previous_state(self.state).exists()

    def started(self):
        """A new run: its parameters and provenance, written before anything else."""
        with self.writing():
            atomic_write_json(self.out / 'params.json', {**self.p, 'out': str(self.out), **provenance()})

    def resume(self, load, reaches):
        """Load the last checkpoint that can be continued: its state loads (load(path)), its progress (the
        scene's own, pickled with it) belongs to it, and reaches() says the saved records run up to it
        (True, or the reason why not); else the one before. Stops the run with one line when neither can
        be continued. Returns the scene's progress of that checkpoint (None if it saved none)."""
        from yade import O
        problems = []
        for state in (self.state, previous_state(self.state)):
            if not state.exists():
                continue
            damaged = verify_state(state)  # before YADE reads it: a damaged archive can crash the deserialiser
            if damaged:
                problems.append(f'{state.name} {damaged}')
                continue
            try:
                load(state)
            except Exception as err:  # YADE's loader raises RuntimeError, OSError, boost archive errors...
                problems.append(f'{state.name} does not load ({str(err).splitlines()[0] if str(err) else type(err).__name__})')
                continue
            # the progress saved with this state: the one of its step (a crash between the two writes leaves
            # the newer state with the older progress; then the state before it has its own)
            kept = [f for f in (self.progress_file, previous_progress(self.progress_file)) if f.exists()]
            saved = next((x for x in map(read_pickle, kept) if x and x.get('iter') == O.iter), None)
            if kept and saved is None:
                problems.append(f'no {PROGRESS} of step {O.iter}, the step of {state.name}')
                continue
            self.progress = saved['progress'] if saved else None
            verdict = reaches()
            if verdict is True:
                if problems:
                    print(f'{self.scene}: {self.out}: ' + '; '.join(problems) + f'; continuing from {state.name}', flush=True)
                return self.progress
            problems.append(f'{state.name}: {verdict}')
        refuse(f'{self.scene}: cannot continue {self.out}: ' + '; '.join(problems or ['no state']) +
               f': remove {self.out} to start the run again')

    # --- while it runs -----------------------------------------------------------------------------------
    def run(self, steps):
        """steps time steps, in pieces of about PIECE_SECONDS (the same trajectory: the engines keep no state of a
        run's bounds), so that SIGTERM or SIGINT is seen within a piece: then on_signal() (the scene's checkpoint,
        if it set one) and exit 128 + the signal."""
        from yade import O
        left = int(steps)
        while left > 0:
            n = min(left, self.piece)
            start, first = time.monotonic(), O.iter
            guarded_run(self.out, n)
            if O.iter - first < n:  # an engine paused the run (a recorder's guard): the scene looks at why
                return
            left -= n
            if self.signal is not None:
                self._stop_on_signal()
            took = time.monotonic() - start
            if n == self.piece:
                self.piece = max(10, min(10 ** 7, int(n * PIECE_SECONDS / max(took, 1e-3))))

    def _note_signal(self, signum, frame):
        self.signal = signum

    def _stop_on_signal(self):
        from yade import O
        name = signal.Signals(self.signal).name
        if self.on_signal is None:
            where = f'stopped by {name} at step {O.iter}, before its first checkpoint: the same command starts it again'
        else:
            self.on_signal()
            where = f'stopped by {name} at step {O.iter}, checkpointed: the same command continues it'
        sys.stdout.flush()
        print(f'{self.scene}: {self.out}: {where}', file=sys.stderr, flush=True)
        os._exit(128 + self.signal)

    def writing(self):
        """A context in which a failed write (a full disk, a file-size limit, a read-only place) stops the run with one
        line naming the file and the free space; the checkpoints written before are left as they are."""
        return _StopOnWriteError(self)

    def checkpoint(self, series, progress=None, force_state=False):
        """series: {file name: (columns, rows so far)}, appended (each file is rewritten with what the run
        keeps at this session's first checkpoint). Every state_every seconds, or when forced: the state and
        the scene's progress, each atomically and keeping the previous pair; and the cost so far."""
        with self.writing():
            self._checkpoint(series, progress, force_state)

    def _checkpoint(self, series, progress, force_state):
        from yade import O
        for name, (columns, rows) in series.items():
            if name not in self.logs:
                self.logs[name] = CsvLog(self.out / name, columns, rows)
            self.logs[name].append(rows)
        if force_state or time.time() - self.last_state >= self.state_every:
            atomic_save_state(self.state)
            if progress is not None:
                blob = pickle.dumps({'iter': O.iter, 'progress': progress}, protocol=5)
                if self.progress_file.exists():
                    os.replace(self.progress_file, previous_progress(self.progress_file))
                atomic_write_bytes(self.progress_file, blob)
            atomic_write_json(self.out / 'cost.json', {'cpu_s': self.cpu_total(), 'steps': O.iter})
            self.last_state = time.time()

    def cpu_total(self):
        """CPU seconds of every session up to its last checkpoint, and this one's so far."""
        return self.cpu_before + time.process_time()

    # --- the end -----------------------------------------------------------------------------------------
    def finish(self, summary):
        """cost.json, then summary.json, written last: the run is finished."""
        from yade import O
        with self.writing():
            atomic_write_json(self.out / 'cost.json', {'cpu_s': self.cpu_total(), 'steps': O.iter})
            atomic_write_json(self.out / 'summary.json', summary)


class _StopOnWriteError:
    def __init__(self, run):
        self.run = run

    def __enter__(self):
        return self

    def __exit__(self, kind, err, tb):
        if kind is None or not issubclass(kind, OSError):
            return False
        run = self.run
        where = Path(err.filename) if err.filename else run.out
        kept = [f.name for f in (run.state, previous_state(run.state)) if f.exists()]
        sys.stdout.flush()
        print(f'ERROR: {run.scene}: cannot write {where}: {err.strerror or err} ({free_space(where.parent)} free there): '
              f'the run stopped; ' + (f'its checkpoints ({", ".join(kept)}) are intact: ' if kept else '') +
              'free some space (or lift the limit) and rerun the same command to continue', file=sys.stderr, flush=True)
        os._exit(EXIT_CANNOT_WRITE)


def earlier_cpu(cost, scene):
    """CPU seconds of the earlier sessions from cost.json (0 without one); a damaged one is said and counted as 0."""
    if not cost.exists():
        return 0.0
    try:
        return float(json.loads(cost.read_text())['cpu_s'])
    except (OSError, ValueError, KeyError, TypeError):
        print(f'{scene}: {cost} is damaged: the CPU time of earlier sessions is not counted in this run\'s cost',
              flush=True)
        return 0.0


def hold_lock(out, scene):
    """The directory's run lock, held until the process ends; refuses the run when another process holds it."""
    lock, holder = take_run_lock(out)
    if lock is None:
        refuse(f'{scene}: {out} is being run by {holder}: wait for it to end, or give another out=')
    return lock


def read_pickle(path):
    try:
        return pickle.loads(path.read_bytes())
    except Exception:  # truncated, damaged or foreign: not a progress of ours
        return None
