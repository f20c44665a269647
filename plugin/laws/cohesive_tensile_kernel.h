// The contact law of Rognon, Chevoir, Naaim & Roux (CFM 2007), eq. 1 and the paragraph after it,
// as pure functions of scalars: no YADE types, so it can be tested on its own
// (tests/kernel/test_kernel.cpp) and the YADE classes only translate.
//
//   N = kn h + zeta hdot - sqrt(4 kn Nc h)   for h > 0 (no force at a distance)
//   T = kt delta,  |T| <= mu kn h            (Coulomb bound on the elastic part only)
//
// h is the overlap, hdot its rate, Nc the pull-off force (largest attraction, reached at h = Nc/kn).
#pragma once

#include <cmath>

#include "reduced_mass.h"

namespace cohesive_tensile {

constexpr double pi = 3.14159265358979323846;

using contact::reduced_mass; // (reduced_mass.h: shared by every law)

// Viscous coefficient giving restitution e in a binary cohesionless collision of reduced mass m*:
// the overlap obeys m* h'' + zeta h' + kn h = 0 until h returns to 0, so
// e = exp(-pi g / w), g = zeta/(2 m*), w = sqrt(kn/m* - g^2), hence
// zeta = 2 sqrt(m* kn) (-ln e) / sqrt(pi^2 + ln^2 e).
// The paper prints sqrt(2 m kn)(-2 ln e)/sqrt(pi^2 + ln^2 e) for equal masses (m* = m/2): twice this
// value: for e = 0.1 that is 1.18 times the critical damping, an overdamped contact whose overlap
// never returns to zero, i.e. no rebound at all (see README).
inline double damping_from_restitution(double e, double kn, double mstar)
{
	const double l = std::log(e);
	return 2.0 * std::sqrt(mstar * kn) * (-l) / std::sqrt(pi * pi + l * l);
}

// Inverse of the above: the restitution coefficient a given zeta produces (zeta below critical).
inline double restitution_from_damping(double zeta, double kn, double mstar)
{
	const double g = zeta / (2.0 * mstar);
	const double w = std::sqrt(kn / mstar - g * g);
	return std::exp(-pi * g / w);
}

// Duration of a binary cohesionless collision: half a period of the damped oscillator.
inline double contact_duration(double zeta, double kn, double mstar)
{
	const double g = zeta / (2.0 * mstar);
	return pi / std::sqrt(kn / mstar - g * g);
}

// Overlap rate at the current time from the leapfrog's half-step rates: YADE's velocities lag half a
// step behind the positions, which makes the viscous force, and so e, first-order accurate only (e off
// by 4 % at dt = t_c/50 for e = 0.1). Linear extrapolation from the last two half steps is second order
// (e within 0.2 % at t_c/50) for a binary collision. On the first step of a contact there is no
// history: use the lagged rate. Measured: in a dense packing at t_c/50 the extrapolation drives an
// unstable breathing mode, so the Law2 uses it only on request (extrapolateRate).
inline double overlap_rate_now(double hdot_half, double prev_hdot_half)
{
	if (std::isnan(prev_hdot_half)) return hdot_half;
	return 1.5 * hdot_half - 0.5 * prev_hdot_half;
}

inline double elastic_normal_force(double kn, double h) { return kn * h; }

// The attractive term sqrt(4 kn Nc h); it has its largest net effect, N = -Nc, at h = Nc/kn.
inline double cohesive_attraction(double kn, double pullOff, double h) { return std::sqrt(4.0 * kn * pullOff * h); }

// Total normal force, positive when repulsive. Zero at a distance (h <= 0). The viscous term is not
// clipped: a cohesionless contact may pull at the end of a collision, as the restitution formula assumes.
inline double normal_force(double kn, double zeta, double pullOff, double h, double hdot)
{
	if (!(h > 0)) return 0.0;
	return elastic_normal_force(kn, h) + zeta * hdot - cohesive_attraction(kn, pullOff, h);
}

// Largest tangential force: the Coulomb bound on the elastic part of the normal force only, so a
// contact at total N = 0 (h = 4 Nc/kn) still carries |T| = 4 mu Nc.
inline double coulomb_limit(double mu, double kn, double h) { return h > 0 ? mu * kn * h : 0.0; }

// Factor that brings a trial tangential force of squared norm t2 back onto the Coulomb bound (1 if inside).
inline double coulomb_scale(double t2, double limit)
{
	if (t2 <= limit * limit) return 1.0;
	return limit / std::sqrt(t2);
}

// One step of the law for a contact at overlap h: the normal force N, returned, from the overlap rate half a
// step old (hdot_half; prev_hdot_half is the previous step's, updated here for the next), and the elastic
// tangential force T, given as rotated with the contact, changed by -kt times the shear displacement increment
// inc and brought back onto the Coulomb bound. D components: 2 in the plane, 3 in space. Every caller
// (the 3D Law2 and the lean 2D loop) goes through this function, so the law exists once.
template <int D>
inline double contact_step(
        double kn, double kt, double zeta, double pullOff, double mu, double h, double hdot_half, double& prev_hdot_half,
        bool extrapolate, double (&T)[D], const double (&inc)[D])
{
	const double hdot = extrapolate ? overlap_rate_now(hdot_half, prev_hdot_half) : hdot_half;
	prev_hdot_half    = hdot_half;
	double t2         = 0;
	for (int k = 0; k < D; k++) {
		T[k] -= kt * inc[k];
		t2 += T[k] * T[k];
	}
	const double scale = coulomb_scale(t2, coulomb_limit(mu, kn, h));
	for (int k = 0; k < D; k++)
		T[k] *= scale;
	return normal_force(kn, zeta, pullOff, h, hdot);
}

} // namespace cohesive_tensile
