# A saved state (a run directory's state.yade.gz) as data for pictures and ParaView: disks wrapped into the periodic
# cell, their velocity fluctuation (the mean flow of a sheared cell taken off), the contacts with their normal force.
#
#   bin/yade -n -x yade_scripts/export_state.py RUN_DIR OUT_DIR [frames=0 every=200]
#
# Writes OUT_DIR/state.npz (what analysis.snapshots draws), disks.vtk and contacts.vtk (legacy VTK polydata); with
# frames=K, K more snapshots every `every` steps, continuing the state (frame_000.npz ...), for a movie.
import math
import sys
from pathlib import Path

import numpy as np
from yade import O

from common.run_io import verify_state
from common.vtk_legacy import contacts_vtk, disks_vtk
from contact_engines import lean_engines, scene_engines, set_engines
from scene_params import refuse


def snapshot():
    """{'L', 'H', 'shift', 'x', 'y', 'r', 'vx', 'vy', 'seg', 'force'} of the scene now, positions in the cell."""
    h = O.cell.hSize
    L, H, shift = h[0, 0], h[1, 1], h[0, 1]  # Lees-Edwards: the image above is moved by shift along x
    rate = O.cell.velGrad[0, 1]
    x, y, r, vx, vy = [], [], [], [], []
    for b in O.bodies:
        px, py = b.state.pos[0], b.state.pos[1]
        k = math.floor(py / H)  # the period it is in, counted in heights: its image in the cell
        px, py = px - k * shift, py - k * H
        px -= math.floor(px / L) * L
        x.append(px), y.append(py), r.append(b.shape.radius)
        vx.append(b.state.vel[0] - rate * b.state.pos[1]), vy.append(b.state.vel[1])  # the fluctuation
    seg, force = [], []
    for i in O.interactions:
        if not i.isReal:
            continue
        a = (x[i.id1], y[i.id1])
        d = O.bodies[i.id2].state.pos + O.cell.hSize * i.cellDist - O.bodies[i.id1].state.pos  # the branch, unwrapped
        seg.append((a, (a[0] + d[0], a[1] + d[1])))
        force.append(i.phys.totalNormalForce)
    return {'L': L, 'H': H, 'shift': shift, 'x': np.array(x), 'y': np.array(y), 'r': np.array(r), 'vx': np.array(vx),
            'vy': np.array(vy), 'seg': np.array(seg).reshape(-1, 2, 2), 'force': np.array(force)}


def save(out, name, snap):
    np.savez_compressed(out / f'{name}.npz', **snap)


def main(argv):
    args = [a for a in argv if '=' not in a]
    opts = dict(a.split('=', 1) for a in argv if '=' in a)
    if len(args) != 2 or set(opts) - {'frames', 'every'}:
        refuse('export_state: give RUN_DIR OUT_DIR [frames=K every=N]')
    run, out = Path(args[0]), Path(args[1])
    state = run / 'state.yade.gz'
    damaged = verify_state(state) if state.exists() else 'does not exist'
    if damaged:
        refuse(f'export_state: {state} {damaged}')
    try:
        frames, every = int(opts.get('frames', 0)), int(opts.get('every', 200))
    except ValueError:
        refuse(f"export_state: frames = {opts.get('frames')!r}, every = {opts.get('every')!r}: must be integers")
    if not (0 <= frames <= 1000 and 1 <= every <= 10 ** 7):
        refuse('export_state: frames must be in [0, 1000], every in [1, 1e7]')
    out.mkdir(parents=True, exist_ok=True)
    O.load(str(state))
    set_engines(lean_engines(scene_engines()))
    snap = snapshot()
    save(out, 'state', snap)
    disks_vtk(out / 'disks.vtk', list(zip(snap['x'], snap['y'])), snap['r'], list(zip(snap['vx'], snap['vy'])))
    contacts_vtk(out / 'contacts.vtk', [tuple(map(tuple, s)) for s in snap['seg']], snap['force'])
    set_engines([e for e in scene_engines() if e.label != 'recording'])  # no recorder: nothing of the run is written
    for k in range(frames):
        O.run(every, True)
        save(out, f'frame_{k:03d}', snapshot())
    print(f'RESULT {out}: {len(snap["x"])} disks, {len(snap["force"])} contacts, {frames} frames')


main(sys.argv[1:])
