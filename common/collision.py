"""The binary collision of the contact law (plain Python: the scenes, the benchmarks and LAMMPS's scripts share it).
The same formula as cohesive_tensile::contact_duration with damping_from_restitution (the kernel's, in C++)."""
import math


def damping_ratio(restitution):
    """zeta / (2 sqrt(m* kn)), the contact's damping against the critical one, from zeta = 2 sqrt(m* kn)(-ln e)/sqrt(pi^2 + ln^2 e)."""
    l = math.log(restitution)
    return -l / math.sqrt(math.pi ** 2 + l ** 2)


def collision_time(kn, restitution, reduced_mass):
    """Duration of a binary cohesionless collision (half period of the damped oscillator)."""
    ratio = damping_ratio(restitution)
    return math.pi * math.sqrt(reduced_mass / kn) / math.sqrt(1 - ratio ** 2)
