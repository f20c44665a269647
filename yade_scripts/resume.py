"""Continuing an unfinished run: the directory must hold a run of this scene with the same physics, and a
state that loads and that the saved series reach. Each save keeps the state before it (state.prev.yade.gz),
so a damaged last state falls back to the one before; a run that cannot be continued stops with one line
naming the file and what to do. A damaged state is never resumed silently."""
import json

from scene_params import BadInput

STATE, PREVIOUS = 'state.yade.gz', 'state.prev.yade.gz'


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


def load_checkpoint(out, scene, load, reaches):
    """Load the last state that loads and that the saved series reach (reaches(): True or the reason why
    not), else the one before; BadInput when neither can be continued. Returns the file used."""
    problems = []
    for name in (STATE, PREVIOUS):
        path = out / name
        if not path.exists():
            continue
        try:
            load(path)
        except Exception as err:  # YADE's loader raises RuntimeError, OSError, boost archive errors...
            problems.append(f'{name} does not load ({str(err).splitlines()[0] if str(err) else type(err).__name__})')
            continue
        verdict = reaches()
        if verdict is True:
            if problems:
                print(f'{scene}: {out}: ' + '; '.join(problems) + f'; continuing from {name}', flush=True)
            return path
        problems.append(f'{name}: {verdict}')
    raise BadInput(f'{scene}: cannot continue {out}: ' + '; '.join(problems or ['no state']) +
                   f': remove {out} to start the run again')
