# A "way" to run the benchmark cell, for the scripts that compare ways in one process (bench/ab_collider.py,
# bench/size_ratio.py): 'grid' (PeriodicGridCollider, the scenes') or 'sweep' (YADE's sweep and prune), either with
# ':ATTR=VALUE,...', attributes set before the first step: the collider's (e.g. 'grid:verletDist=-0.05', the sweep in
# units of the smallest radius), or another engine's by its class (e.g. 'grid:DiskContactLoop.reorderPeriod=500').
from bench.dense_lattice import load_cell, order_disks
from bench.yade_cell import shear_cell
from contact_engines import scene_engines


def parse_way(name, tool):
    """'grid' or 'sweep', with ':ATTR=VALUE,...' or not -> (grid?, {attribute: value as a float})"""
    kind, _, settings = name.partition(':')
    try:
        attributes = {k: float(v) for k, v in (kv.split('=') for kv in settings.split(',') if kv)}
    except ValueError:
        attributes = None
    if kind not in ('sweep', 'grid') or attributes is None:
        raise SystemExit(f"{tool}: way = {name!r}: allowed 'sweep' or 'grid', with ':ATTR=VALUE,...' or not")
    return kind == 'grid', attributes


def shear_scene(n, way, tool):
    """The benchmark cell of n disks in the current scene, run the given way (parse_way's pair)."""
    grid, attributes = way
    cell = load_cell(n)
    order_disks(cell, 'saved')
    shear_cell(cell['L'], cell['H'], cell['xy'], cell['disks'], grid=grid)
    engines = scene_engines()
    for key, value in attributes.items():
        kind, _, attribute = key.rpartition('.')
        engine = next((e for e in engines if (type(e).__name__ == kind if kind else e.label == 'collider')), None)
        if engine is None or not hasattr(engine, attribute):
            raise SystemExit(f'{tool}: {key}: no such engine or attribute in the scene')
        setattr(engine, attribute, type(getattr(engine, attribute))(value))
