"""A run that blows up (non-finite stresses or velocities, overlaps beyond the guard, runaway kinetic energy)
stops with its cause, the step, and the setting to change, and leaves failed.json in its directory: for make the
point is done and failed (the campaign goes on with the other points, and the progress line and the report list it)."""
import time

from common.run_io import atomic_write_json

MARK = 'unstable run'  # every UnstableRun message starts so: YADE re-raises a PyRunner's error as its text
EXIT_UNSTABLE = 3


class UnstableRun(RuntimeError):
    def __init__(self, where, cause, setting):
        super().__init__(f'{MARK} at {where}: {cause}; {setting}')
        self.where, self.cause, self.setting = where, cause, setting


def parse(text):
    """(message, where, cause, setting) of an UnstableRun message found in text (YADE wraps an engine's error
    in its own report, with the traceback), or (text, None, None, None)."""
    import re
    m = re.search(MARK + r' at (.+?): (.+); ([^;\n]+)$', text, re.M)
    return (m.group(0), *m.groups()) if m else (text.strip().splitlines()[0] if text.strip() else text, None, None, None)


def failed(out, err):
    """Write failed.json for the error and stop the process with one line and EXIT_UNSTABLE."""
    from yade import O
    message, where, cause, setting = parse(str(err))
    record = {'error': message, 'where': where, 'cause': cause, 'setting': setting, 'iter': O.iter, 'time': O.time,
              'written': time.strftime('%Y-%m-%dT%H:%M:%S')}
    atomic_write_json(out / 'failed.json', record)
    import os
    import sys
    sys.stdout.flush()
    print(f'ERROR: {message} (step {O.iter}; {out / "failed.json"})', file=sys.stderr, flush=True)
    os._exit(EXIT_UNSTABLE)


def guarded_run(out, steps):
    """O.run(steps, wait) that turns a blow-up, raised here or inside an engine, into failed(); a run that
    succeeds removes an older failed.json (the point was rerun with another setting)."""
    from yade import O
    try:
        O.run(steps, True)
    except Exception as err:  # YADE re-raises an engine's Python error as RuntimeError with its text
        if MARK in str(err):
            failed(out, err)
        raise
    (out / 'failed.json').unlink(missing_ok=True)
