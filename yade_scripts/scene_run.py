"""The lifecycle every scene shares (as MercuryDPM's drivers share DPMBase's): its parameters from the command line
or a yade-batch table line, its run directory, then a new run, a warm start from another run's state, or the
continuation of an unfinished one; the loop, with checkpoints, SIGTERM/SIGINT and the scene's stop rule; the summary,
written last. A scene is a subclass that says its set-up:

    class PlaneShear(SceneRun):
        scene, kind_key, runs_dir = 'plane shear', 'I', 'shear'   # its name in messages, the key only its params have
        parameters, check, may_differ, run_name = ...             # its parameters (a *_params module)
        def build(self): ...        # a new run: bodies, material, engines, preparation
        def warm_start(self): ...   # (optional) from the state of p['start_from']
        def resumed(self): ...      # after its last checkpoint loaded: the recorders from the saved series or progress
        def reaches(self): ...      # True when the saved series run up to the loaded state, else why not
        def advance(self): ...      # one stretch of the run (self.run_steps(n), then checkpoints): a stop reason or None
        def series(self): ...       # {file: (columns, rows so far)} appended at each checkpoint
        def progress(self): ...     # (optional) what the loop carries between records, pickled with each state
        def summary(self, reason): ...   # the summary's scene part; the base adds params, costs, stop reason
        def final_line(self, summary): ...

    PlaneShear().main()

A scene's engines may call Python by name (a PyRunner's 'recorder.record()'): `expose(name=obj)` puts an object where
YADE evaluates those commands.
"""
import os
import sys
import time
from pathlib import Path

from common.run_io import REPO
from run_lifecycle import RunDir
from scene_params import read_params


class Tee:
    """A stream that writes to two: the console (or yade-batch's log) and the run directory's run.log."""

    def __init__(self, first, second):
        self.first, self.second = first, second

    def write(self, text):
        self.first.write(text)
        try:
            self.second.write(text)
        except OSError:  # a full disk: the console still has it, and the run's own writes stop it with one line
            pass
        return len(text)

    def flush(self):
        self.first.flush()
        try:
            self.second.flush()
        except OSError:
            pass

    def __getattr__(self, name):
        return getattr(self.first, name)


def expose(**objects):
    """Names for the commands of PyRunners (YADE evaluates them in __main__)."""
    import __main__
    for name, obj in objects.items():
        setattr(__main__, name, obj)


class SceneRun:
    scene = 'scene'        # its name in messages
    kind_key = None        # a parameter only this scene has: a directory of another scene is refused
    runs_dir = 'runs'      # runs/<runs_dir>/<run_name(p)> when out= is not given
    parameters = {}
    may_differ = ()

    @staticmethod
    def check(params):
        return params

    @staticmethod
    def run_name(p):
        return 'run'

    # settings that make a finished run go on when the same command asks for more: +1 a larger value, -1 a smaller
    # one (0 stands for no bound where `unbounded_at_zero` says so)
    longer = {}
    unbounded_at_zero = ()

    def asks_more(self):
        """What this command asks beyond the finished run's (e.g. 'strain 5 -> 8'), or '' when nothing."""
        saved = self.run.finished_params()
        if saved is None:
            return ''
        asked = []
        for k, sign in self.longer.items():
            old, new = saved.get(k), self.p[k]
            if old is None or old == new:
                continue
            bound = (lambda v: float('inf') if v == 0 else v) if k in self.unbounded_at_zero else (lambda v: v)
            if sign * (bound(new) - bound(old)) > 0:
                asked.append(f'{k} {old:g} -> {new:g}')
        return ', '.join(asked)

    def warning(self):
        """A line to print before the run starts (a setting known to fail late), or None."""
        return None

    # --- the lifecycle -----------------------------------------------------------------------------------------
    def main(self):
        self.p = p = read_params(self.parameters, type(self).check, self.scene)
        warning = self.warning()
        if warning:
            print(warning, flush=True)
        self.out = Path(p['out']).expanduser() if p['out'] else REPO / 'runs' / self.runs_dir / self.run_name(p)
        self.wall_start = time.time()
        self.run = RunDir(self.out, p, self.scene, kind_key=self.kind_key, may_differ=self.may_differ,
                          state_every=p['state_every'])
        if os.environ.get('YADE_BATCH'):  # a yade-batch job: what it prints also goes to its run directory's run.log
            log = open(self.out / 'run.log', 'a', buffering=1)
            sys.stdout, sys.stderr = Tee(sys.stdout, log), Tee(sys.stderr, log)
        if self.run.finished:
            more = self.asks_more()
            if not more:
                print(f'{self.out}: finished already (summary.json exists)')
                sys.exit(0)
            print(f'{self.out}: finished, continued for {more}', flush=True)
            self.run.reopen()
        if self.run.has_checkpoint():
            self.run.resume(self.load_state, self.reaches)
            self.resumed()
        elif p.get('start_from'):
            self.run.started()
            self.warm_start()
        else:
            self.run.started()
            self.build()
        self.run.on_signal = lambda: self.checkpoint(force_state=True)  # SIGTERM, SIGINT: keep what is done
        reason = None
        while reason is None:
            reason = self.advance()
        self.checkpoint(force_state=True)  # the end state: to inspect, or to warm-start another run from
        summary = self.summary(reason)
        summary.setdefault('params', p)
        summary.setdefault('stop_reason', reason)
        summary['wall_time_s'] = time.time() - self.wall_start  # this session's
        summary['cpu_time_total_s'] = self.run.cpu_total()  # every session's, up to its last checkpoint, and this one
        self.run.finish(summary)
        print(self.final_line(summary), flush=True)

    # --- what the scenes share -----------------------------------------------------------------------------
    def load_state(self, path):
        """A saved scene, on the engines asked for (a state saved before the lean path has YADE's)."""
        from yade import O
        from contact_engines import lean_engines, scene_engines, set_engines
        O.load(str(path))
        if self.p.get('engines', 'lean') == 'lean':
            set_engines(lean_engines(scene_engines()))

    def run_steps(self, steps):
        """steps time steps; a blow-up becomes failed.json, a signal a checkpoint (run_lifecycle.RunDir.run)."""
        self.run.run(steps)

    def checkpoint(self, force_state=False):
        self.run.checkpoint(self.series(), progress=self.progress(), force_state=force_state)

    def progress(self):
        return None

    def reaches(self):
        return True

    def warm_start(self):
        raise NotImplementedError(f'{self.scene} has no warm start')

    def final_line(self, summary):
        return f'{self.out.name}: finished ({summary["stop_reason"]})'
