"""The engine loop every scene of this project shares, and the time step that resolves a contact."""
import math

from yade.minieigenHP import Vector3
from yade.wrapper import (Bo1_Sphere_Aabb, ForceResetter, Ig2_Sphere_Sphere_ScGeom, InsertionSortCollider,
                          InteractionLoop, Ip2_CohesiveTensileMat_CohesiveTensileMat_CohesiveTensilePhys,
                          Law2_ScGeom_CohesiveTensilePhys_Basic, NewtonIntegrator)


def contact_loop(label='contacts'):
    return InteractionLoop([Ig2_Sphere_Sphere_ScGeom()],
                           [Ip2_CohesiveTensileMat_CohesiveTensileMat_CohesiveTensilePhys()],
                           [Law2_ScGeom_CohesiveTensilePhys_Basic()], label=label)


def cohesive_engines(gravity=(0, 0, 0), verlet_distance=-0.1, extra=()):
    """ForceResetter, collider, contact loop, any extra engines (before integration), Newton without damping."""
    return [ForceResetter(),
            InsertionSortCollider([Bo1_Sphere_Aabb()], verletDist=verlet_distance, label='collider'),
            contact_loop(),
            *extra,
            NewtonIntegrator(damping=0, gravity=Vector3(*gravity), label='newton')]


def collision_time(kn, restitution, reduced_mass):
    """Duration of a binary cohesionless collision (half period of the damped oscillator)."""
    l = math.log(restitution)
    # zeta/(2 m*) over the undamped frequency, from zeta = 2 sqrt(m* kn)(-ln e)/sqrt(pi^2 + ln^2 e)
    ratio = -l / math.sqrt(math.pi ** 2 + l ** 2)
    return math.pi * math.sqrt(reduced_mass / kn) / math.sqrt(1 - ratio ** 2)
