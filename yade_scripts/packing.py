"""Random loose 2D packings of polydisperse disks in a periodic box (random sequential addition)."""
import math

import numpy as np


def polydisperse_radii(n, rng, spread=0.2, mean_diameter=1.0):
    """n radii with diameters uniform in d (1 - spread) .. d (1 + spread)."""
    return 0.5 * mean_diameter * rng.uniform(1 - spread, 1 + spread, n)


def random_loose_packing(radii, solid_fraction, rng, aspect=1.0, max_tries=200):
    """Non-overlapping centres in a periodic box of area sum(pi r^2)/solid_fraction, L/H = aspect.
    Returns (centres (n, 2), L, H). Large disks are placed first so that the small ones fill in."""
    if not 0 < solid_fraction <= 0.5:
        raise ValueError(f'solid_fraction = {solid_fraction} is out of range: must be in (0, 0.5] for random addition')
    area = float(np.sum(np.pi * radii ** 2)) / solid_fraction
    H = math.sqrt(area / aspect)
    L = aspect * H
    rmax = float(radii.max())
    cell = 2 * rmax
    nx, ny = max(1, int(L // cell)), max(1, int(H // cell))
    grid = {}
    order = np.argsort(-radii)
    centres = np.zeros((len(radii), 2))
    for k in order:
        r = radii[k]
        for _ in range(max_tries):
            p = rng.uniform((0, 0), (L, H))
            ix, iy = int(p[0] / L * nx) % nx, int(p[1] / H * ny) % ny
            ok = True
            for dx in (-1, 0, 1):
                for dy in (-1, 0, 1):
                    for j in grid.get(((ix + dx) % nx, (iy + dy) % ny), ()):
                        d = p - centres[j]
                        d[0] -= L * round(d[0] / L)
                        d[1] -= H * round(d[1] / H)
                        if d @ d < (r + radii[j]) ** 2:
                            ok = False
                            break
                    if not ok:
                        break
                if not ok:
                    break
            if ok:
                centres[k] = p
                grid.setdefault((ix, iy), []).append(k)
                break
        else:
            raise RuntimeError(f'could not place disk {k} at solid fraction {solid_fraction}: lower it')
    return centres, L, H
