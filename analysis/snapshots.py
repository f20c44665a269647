"""Pictures of the flow: a state's disks (radii to scale, coloured by their velocity fluctuation) with the contact
network (line width as the normal force, repulsion and attraction in two colours), the periodic cell drawn; a run's
space-time map of the local shear rate across the height (a shear band and how it wanders); a movie of frames.

    python3 -m analysis.snapshots state EXPORT_DIR OUT.png      (EXPORT_DIR from yade_scripts/export_state.py)
    python3 -m analysis.snapshots spacetime RUN_DIR OUT.png      (from the run's velocity_profiles.csv)
    python3 -m analysis.snapshots movie EXPORT_DIR OUT.mp4       (its frame_*.npz, through ffmpeg)
    python3 -m analysis.snapshots bands SHEAR_DIR FIG_DIR        (the most banded run and a homogeneous one, for the report)
"""
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from analysis.plotting import save


def draw_state(ax, snap, forces=True):
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection, PatchCollection
    from matplotlib.patches import Circle
    L, H = float(snap['L']), float(snap['H'])
    speed = np.hypot(snap['vx'], snap['vy'])
    disks = PatchCollection([Circle((x, y), r) for x, y, r in zip(snap['x'], snap['y'], snap['r'])], cmap='Greys',
                            linewidths=0.2, edgecolors='0.5')
    disks.set_array(speed)
    disks.set_clim(0, np.percentile(speed, 98) if len(speed) else 1)
    ax.add_collection(disks)
    if forces and len(snap['force']):
        f = snap['force']
        scale = 2.5 / max(np.percentile(np.abs(f), 95), 1e-12)
        for sign, colour in ((1, 'tab:red'), (-1, 'tab:blue')):  # repulsion, attraction
            sel = sign * f > 0
            ax.add_collection(LineCollection(snap['seg'][sel], linewidths=np.minimum(scale * np.abs(f[sel]), 4), colors=colour))
    ax.plot([0, L, L, 0, 0], [0, 0, H, H, 0], 'k--', lw=0.8)  # the periodic cell, its images wrapped into it
    ax.set_xlim(-0.05 * L, 1.05 * L)
    ax.set_ylim(-0.05 * H, 1.05 * H)
    ax.set_aspect('equal')
    ax.set_xticks([]), ax.set_yticks([])
    plt.colorbar(disks, ax=ax, fraction=0.04, label='|v − v_mean flow| (√(P/m) d)')


def state_figure(export_dir, out):
    import matplotlib.pyplot as plt
    snap = dict(np.load(Path(export_dir) / 'state.npz'))
    fig, ax = plt.subplots(figsize=(7, 6))
    draw_state(ax, snap)
    ax.set_title('disks and contacts (red: repulsive, blue: attractive; width: |N|)', fontsize=9)
    return save(fig, Path(out).parent, Path(out).stem)


def local_shear_rate(strain, profiles, every=10):
    """(strain of each block of `every` records, layer mid-heights, d(v/gamma_dot H)/d(y/H) per block and layer:
    1 where the flow is homogeneous)."""
    n = len(strain) // every
    u = profiles[:n * every].reshape(n, every, -1).mean(axis=1)
    layers = u.shape[1]
    y = (np.arange(layers) + 0.5) / layers
    rate = np.gradient(u, y, axis=1)
    return strain[:n * every].reshape(n, every).mean(axis=1), y, rate


def spacetime_figure(run_dir, out, every=10):
    from common.homogeneity import read_profiles
    import matplotlib.pyplot as plt
    got = read_profiles(run_dir)
    if got is None:
        raise SystemExit(f'ERROR: snapshots: {run_dir} has no velocity_profiles.csv')
    strain, profiles, _ = got
    s, y, rate = local_shear_rate(strain, profiles, every)
    fig, ax = plt.subplots(figsize=(8, 3))
    mesh = ax.pcolormesh(s, y, rate.T, shading='nearest', cmap='magma', vmin=0, vmax=max(2.0, np.nanpercentile(rate, 99)))
    fig.colorbar(mesh, ax=ax, label='local shear rate / imposed')
    ax.set_xlabel('strain')
    ax.set_ylabel('y / H')
    ax.set_title(str(Path(run_dir).relative_to(Path(run_dir).parents[1])), fontsize=9)
    return save(fig, Path(out).parent, Path(out).stem)


def movie(export_dir, out, fps=10):
    """The frames as an mp4 (matplotlib draws each, ffmpeg encodes them)."""
    import matplotlib.pyplot as plt
    if not shutil.which('ffmpeg'):
        raise SystemExit('ERROR: snapshots: ffmpeg is missing (Debian: apt-get install ffmpeg; make setup installs it)')
    frames = sorted(Path(export_dir).glob('frame_*.npz'))
    if not frames:
        raise SystemExit(f'ERROR: snapshots: {export_dir} has no frame_*.npz (export_state.py ... frames=K)')
    with tempfile.TemporaryDirectory() as tmp:
        for k, f in enumerate(frames):
            fig, ax = plt.subplots(figsize=(6, 5))
            draw_state(ax, dict(np.load(f)))
            fig.savefig(Path(tmp) / f'{k:04d}.png', dpi=100)
            plt.close(fig)
        subprocess.run(['ffmpeg', '-loglevel', 'error', '-y', '-framerate', str(fps), '-i', str(Path(tmp) / '%04d.png'),
                        '-vf', 'pad=ceil(iw/2)*2:ceil(ih/2)*2', '-pix_fmt', 'yuv420p', str(out)], check=True)
    return Path(out)


def banded_and_homogeneous(shear_dir, out_dir):
    """The space-time maps of the most banded run under shear_dir and of the most homogeneous one at the same
    stiffness (by their summaries' banding index): spacetime_banded.png, spacetime_homogeneous.png."""
    import json
    runs = []
    for f in Path(shear_dir).rglob('summary.json'):
        h = json.loads(f.read_text()).get('homogeneity') or {}
        if h.get('mean_index') is not None:
            runs.append((h['mean_index'], f.parent))
    if not runs:
        return []
    banded = max(runs)[1]
    same = [r for r in runs if r[1].parent == banded.parent] or runs
    calm = min(same)[1]
    return [spacetime_figure(banded, Path(out_dir) / 'spacetime_banded.png'),
            spacetime_figure(calm, Path(out_dir) / 'spacetime_homogeneous.png')]


if __name__ == '__main__':
    kinds = {'state': state_figure, 'spacetime': spacetime_figure, 'movie': movie, 'bands': banded_and_homogeneous}
    if len(sys.argv) != 4 or sys.argv[1] not in kinds:
        sys.exit(__doc__)
    print(kinds[sys.argv[1]](sys.argv[2], sys.argv[3]))
