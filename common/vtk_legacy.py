"""Disks and contacts as legacy VTK polydata (ASCII), which ParaView and VTK's own readers take: one file of points
(the disks' centres, wrapped into the periodic cell, with radius and velocity) and one of lines (the contacts, from a
disk's centre to its partner's image, with the normal force). Plain Python: no VTK needed to write them."""
from common.run_io import atomic_write_text


def _header(title, kind='POLYDATA'):
    return ['# vtk DataFile Version 3.0', title[:250], 'ASCII', f'DATASET {kind}']


def disks_vtk(path, centres, radii, velocities):
    """centres, velocities: [(x, y)]; radii: [r]."""
    n = len(centres)
    lines = _header('disks (cohesive-flows)') + [f'POINTS {n} double']
    lines += [f'{x!r} {y!r} 0' for x, y in centres]
    lines += [f'VERTICES {n} {2 * n}'] + [f'1 {k}' for k in range(n)]
    lines += [f'POINT_DATA {n}', 'SCALARS radius double 1', 'LOOKUP_TABLE default'] + [repr(float(r)) for r in radii]
    lines += ['VECTORS velocity double'] + [f'{vx!r} {vy!r} 0' for vx, vy in velocities]
    atomic_write_text(path, '\n'.join(lines) + '\n')


def contacts_vtk(path, segments, forces):
    """segments: [((x1, y1), (x2, y2))], one line per contact; forces: the normal force of each (> 0 repulsive)."""
    n = len(segments)
    lines = _header('contacts (cohesive-flows)') + [f'POINTS {2 * n} double']
    for (x1, y1), (x2, y2) in segments:
        lines += [f'{x1!r} {y1!r} 0', f'{x2!r} {y2!r} 0']
    lines += [f'LINES {n} {3 * n}'] + [f'2 {2 * k} {2 * k + 1}' for k in range(n)]
    lines += [f'CELL_DATA {n}', 'SCALARS normal_force double 1', 'LOOKUP_TABLE default'] + [repr(float(f)) for f in forces]
    atomic_write_text(path, '\n'.join(lines) + '\n')
