// Tests of the pure force kernel, without YADE: each checks a number against theory.
#include "cohesive_tensile_kernel.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ct = cohesive_tensile;

namespace {

// Integrates a binary cohesionless head-on collision, m* h'' = -N(h, h'), with classical RK4 at a
// step far below the contact time, and returns (restitution, duration).
std::pair<double, double> integrate_collision(double kn, double zeta, double mstar)
{
	const double v0 = 1.0;
	const double dt = ct::contact_duration(zeta, kn, mstar) / 20000.0;
	auto acc = [&](double h, double hd) { return -(kn * h + zeta * hd) / mstar; };
	double h = 0, hd = v0, t = 0;
	while (true) {
		const double k1h = hd, k1v = acc(h, hd);
		const double k2h = hd + 0.5 * dt * k1v, k2v = acc(h + 0.5 * dt * k1h, hd + 0.5 * dt * k1v);
		const double k3h = hd + 0.5 * dt * k2v, k3v = acc(h + 0.5 * dt * k2h, hd + 0.5 * dt * k2v);
		const double k4h = hd + dt * k3v, k4v = acc(h + dt * k3h, hd + dt * k3v);
		const double hn = h + dt / 6 * (k1h + 2 * k2h + 2 * k3h + k4h);
		const double hdn = hd + dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
		if (hn <= 0 && t > 0) {
			const double f = h / (h - hn); // linear interpolation of the crossing
			return {-(hd + f * (hdn - hd)) / v0, t + f * dt};
		}
		h = hn, hd = hdn, t += dt;
	}
}

} // namespace

TEST(Kernel, DampingFromRestitutionRoundTrips)
{
	for (double e : {0.05, 0.1, 0.5, 0.9, 0.999}) {
		const double zeta = ct::damping_from_restitution(e, 1e4, 0.37);
		EXPECT_NEAR(ct::restitution_from_damping(zeta, 1e4, 0.37), e, 1e-12 * e) << "e=" << e;
	}
	EXPECT_EQ(ct::damping_from_restitution(1.0, 1e4, 0.5), 0.0);
}

TEST(Kernel, IntegratedCollisionReboundsWithRestitutionE)
{
	// The formula comes from the ODE; check it against the ODE integrated independently, 1e-6.
	for (double e : {0.1, 0.5, 0.9}) {
		for (double mstar : {0.5, 0.8 * 0.8 * 1.2 * 1.2 / (0.8 * 0.8 + 1.2 * 1.2)}) {
			const double kn = 1e4, zeta = ct::damping_from_restitution(e, kn, mstar);
			auto [e_meas, tc_meas] = integrate_collision(kn, zeta, mstar);
			EXPECT_NEAR(e_meas, e, 1e-6) << "e=" << e << " m*=" << mstar;
			EXPECT_NEAR(tc_meas, ct::contact_duration(zeta, kn, mstar), 1e-6 * tc_meas);
		}
	}
}

// The same collision with YADE's leapfrog (velocities half a step behind positions), the viscous force
// taking the overlap rate from overlap_rate_now(); returns the restitution.
namespace {
double leapfrog_restitution(double e, double dt_over_tc, bool extrapolate)
{
	const double kn = 1e4, mstar = 0.5, zeta = ct::damping_from_restitution(e, kn, mstar);
	const double dt = dt_over_tc * ct::contact_duration(zeta, kn, mstar);
	double h = -0.3 * dt, v = 1.0, prev = NAN;
	for (bool touched = false;;) {
		double force = 0;
		if (h > 0) {
			touched = true;
			force = ct::normal_force(kn, zeta, 0, h, extrapolate ? ct::overlap_rate_now(v, prev) : v);
			prev = v;
		} else if (touched)
			return -v;
		v -= force / mstar * dt;
		h += v * dt;
	}
}
} // namespace

TEST(Kernel, ExtrapolatedOverlapRateGivesRestitutionAtDefaultStep)
{
	for (double e : {0.1, 0.5, 0.9}) {
		EXPECT_NEAR(leapfrog_restitution(e, 1.0 / 50, true), e, 2e-3 * e) << "e=" << e;
		// second order: halving dt divides the error by about 4
		const double err50 = std::abs(leapfrog_restitution(e, 1.0 / 50, true) - e);
		const double err100 = std::abs(leapfrog_restitution(e, 1.0 / 100, true) - e);
		EXPECT_GT(err50 / err100, 3.0) << "e=" << e;
	}
	// without it (the lagged rate alone) e = 0.1 is 4 % off at t_c/50
	EXPECT_GT(std::abs(leapfrog_restitution(0.1, 1.0 / 50, false) - 0.1), 0.03 * 0.1);
}

TEST(Kernel, PaperPrintedDampingIsOverdampedAtE01)
{
	// The paper's zeta = sqrt(2 m kn)(-2 ln e)/sqrt(pi^2+ln^2 e), equal masses (m* = m/2), is twice ours;
	// at e = 0.1 it exceeds the critical value 2 sqrt(m* kn): no rebound, so it cannot mean e = 0.1.
	const double m = 1, kn = 1e4, e = 0.1, l = std::log(e);
	const double paper = std::sqrt(2 * m * kn) * (-2 * l) / std::sqrt(ct::pi * ct::pi + l * l);
	EXPECT_NEAR(paper, 2 * ct::damping_from_restitution(e, kn, m / 2), 1e-9 * paper);
	EXPECT_GT(paper / (2 * std::sqrt(m / 2 * kn)), 1.0);
}

TEST(Kernel, PullOffIsLargestAttractionAtHEqualsNcOverKn)
{
	const double kn = 1e4, Nc = 30;
	EXPECT_NEAR(ct::normal_force(kn, 0, Nc, Nc / kn, 0), -Nc, 1e-12 * Nc);
	double fmin = 0;
	for (int i = 1; i < 100000; ++i) fmin = std::min(fmin, ct::normal_force(kn, 0, Nc, i * 1e-7, 0));
	EXPECT_NEAR(fmin, -Nc, 1e-6 * Nc);
	EXPECT_NEAR(ct::normal_force(kn, 0, Nc, 4 * Nc / kn, 0), 0.0, 1e-12 * Nc);
	EXPECT_EQ(ct::normal_force(kn, 0, Nc, 0.0, -3.0), 0.0);
	EXPECT_EQ(ct::normal_force(kn, 5, Nc, -1e-3, 1.0), 0.0);
}

TEST(Kernel, ViscousTermIsNotClipped)
{
	// Cohesionless, separating fast at small overlap: the total normal force pulls.
	EXPECT_LT(ct::normal_force(1e4, 10, 0, 1e-6, -1.0), 0.0);
}

TEST(Kernel, CoulombBoundUsesElasticPartOnly)
{
	const double kn = 1e4, Nc = 2, mu = 0.4, h = 4 * Nc / kn;
	EXPECT_NEAR(ct::coulomb_limit(mu, kn, h), 4 * mu * Nc, 1e-12);
	EXPECT_EQ(ct::coulomb_limit(mu, kn, 0), 0.0);
	EXPECT_EQ(ct::coulomb_scale(0.5 * 0.5, 1.0), 1.0);
	EXPECT_NEAR(ct::coulomb_scale(4.0, 1.0), 0.5, 1e-15);
}

TEST(Kernel, ReducedMassTreatsFixedBodyAsInfinite)
{
	EXPECT_DOUBLE_EQ(ct::reduced_mass(1, 1), 0.5);
	EXPECT_DOUBLE_EQ(ct::reduced_mass(2, 0), 2.0);
	EXPECT_DOUBLE_EQ(ct::reduced_mass(INFINITY, 3), 3.0);
	EXPECT_TRUE(std::isnan(ct::reduced_mass(0, 0)));
}

TEST(Kernel, ContactStepSticksBelowAndSlidesOnTheCoulombBound)
{
	const double kn = 1e4, kt = 5e3, mu = 0.4, h = 1e-3, limit = mu * kn * h; // |T| <= 4
	double prev = NAN;
	// stick: T = T0 - kt inc, inside the bound
	double T[2] = { 1.0, -0.5 };
	const double small[2] = { 1e-5, 2e-5 };
	ct::contact_step<2>(kn, kt, 0, 0, mu, h, 0, prev, false, T, small);
	EXPECT_NEAR(T[0], 1.0 - kt * 1e-5, 1e-14);
	EXPECT_NEAR(T[1], -0.5 - kt * 2e-5, 1e-14);
	// slide: a trial force of norm 10 along (3, 4)/5 comes back to norm 4 along the same direction
	double S[3] = { 0, 0, 0 };
	const double big[3] = { -6.0 / kt, -8.0 / kt, 0 };
	ct::contact_step<3>(kn, kt, 0, 0, mu, h, 0, prev, false, S, big);
	EXPECT_NEAR(std::hypot(S[0], S[1]), limit, 1e-12);
	EXPECT_NEAR(S[0] / S[1], 0.75, 1e-12);
	EXPECT_EQ(S[2], 0.0);
}

TEST(Kernel, ContactStepNormalForceTakesTheRateAndRemembersIt)
{
	const double kn = 1e4, zeta = 30, Nc = 2, h = 5e-4;
	const double zero[2] = { 0, 0 };
	double T[2] = { 0, 0 }, prev = NAN;
	// first step of a contact: no history, the half-step rate itself
	double N = ct::contact_step<2>(kn, 0, zeta, Nc, 0.4, h, 0.2, prev, true, T, zero);
	EXPECT_NEAR(N, kn * h + zeta * 0.2 - std::sqrt(4 * kn * Nc * h), 1e-12);
	EXPECT_EQ(prev, 0.2);
	// next step, extrapolated to the current time: 1.5 * 0.1 - 0.5 * 0.2 = 0.05
	N = ct::contact_step<2>(kn, 0, zeta, Nc, 0.4, h, 0.1, prev, true, T, zero);
	EXPECT_NEAR(N, kn * h + zeta * 0.05 - std::sqrt(4 * kn * Nc * h), 1e-12);
	EXPECT_EQ(prev, 0.1);
	// without extrapolation, the half-step rate
	N = ct::contact_step<2>(kn, 0, zeta, Nc, 0.4, h, -0.3, prev, false, T, zero);
	EXPECT_NEAR(N, kn * h - zeta * 0.3 - std::sqrt(4 * kn * Nc * h), 1e-12);
}

TEST(Kernel, ContactStepInThePlaneEqualsItInSpaceWithZeroZ)
{
	double T2[2] = { 0.3, 1.1 }, T3[3] = { 0.3, 1.1, 0 }, p2 = 0.01, p3 = 0.01;
	const double inc2[2] = { 2e-4, -3e-4 }, inc3[3] = { 2e-4, -3e-4, 0 };
	const double N2 = ct::contact_step<2>(1e4, 5e3, 20, 1, 0.4, 3e-4, -0.02, p2, true, T2, inc2);
	const double N3 = ct::contact_step<3>(1e4, 5e3, 20, 1, 0.4, 3e-4, -0.02, p3, true, T3, inc3);
	EXPECT_EQ(N2, N3);
	EXPECT_EQ(T2[0], T3[0]);
	EXPECT_EQ(T2[1], T3[1]);
	EXPECT_EQ(T3[2], 0.0);
}
