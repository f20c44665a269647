"""2D disks in YADE: spheres whose mass and inertia are those of disks, moving in the xy plane.

YADE gives a sphere of radius r the mass (4/3) pi r^3 rho; a disk has the areal mass pi r^2 rho and
the moment of inertia m r^2 / 2. Motion is blocked out of the plane (z, and rotations about x, y).
With CohesiveTensileMat's default density 4/pi, a disk of diameter 1 has mass 1.
"""
import math

from yade import O, utils
from yade.minieigenHP import Matrix3, Vector3

PLANE_BLOCKED_DOFS = 'zXY'


def disk_mass(radius, density):
    return density * math.pi * radius ** 2


def disk_inertia(radius, mass):
    return 0.5 * mass * radius ** 2


def disk(center, radius, material, fixed=False, color=None):
    """A disk of the given radius centred at (x, y) (z is set to 0), ready to be appended to O.bodies.
    material: a CohesiveTensileMat or the id of one in O.materials."""
    if isinstance(material, int):
        material = O.materials[material]
    if hasattr(material, 'validate'):
        material.validate()  # the disk's mass needs a valid density
    x, y = center[0], center[1]
    kwargs = {} if color is None else {'color': color}
    b = utils.sphere(Vector3(x, y, 0), radius, material=material, fixed=fixed, **kwargs)
    m = disk_mass(radius, material.density)
    b.state.mass = m
    i = disk_inertia(radius, m)
    b.state.inertia = Vector3(i, i, i)
    if not fixed:  # a fixed body keeps all its degrees of freedom blocked
        b.state.blockedDOFs = PLANE_BLOCKED_DOFS
    return b


def staggered_lattice(n, material, rng, spacing=0.98, y0=None, tilt=0.0):
    """n disks of diameters 1 ± 20 % (uniform) on a square lattice of side ceil(sqrt(n)), every other row shifted by
    a tenth of the spacing so that no contact is exactly vertical: a dense start for a periodic cell (the test
    scenes'). The radii are drawn from rng (random.Random) in order; tilt shears the lattice by that much over its
    height (for a cell with hSize[0, 1] = tilt). Ready for O.bodies.append."""
    side = int(math.ceil(math.sqrt(n)))
    y0 = 0.5 * spacing if y0 is None else y0
    return [disk(((k % side + 0.5 + 0.1 * (k // side % 2)) * spacing + tilt * (k // side + 0.5) / side, y0 + (k // side) * spacing),
                 0.5 * rng.uniform(0.8, 1.2), material) for k in range(n)]


def square_periodic_cell(n, spacing=0.98, tilt=0.0):
    """O's cell made periodic and square around the staggered lattice of n disks (side ceil(sqrt(n)) spacings, 3 deep
    in z), sheared by tilt (hSize[0, 1]) and deforming homogeneously (homoDeform = 1); returns the lattice's side."""
    side = int(math.ceil(math.sqrt(n)))
    O.periodic = True
    O.cell.hSize = Matrix3(side * spacing, tilt, 0, 0, side * spacing, 0, 0, 0, 3)
    O.cell.homoDeform = 1
    return side
