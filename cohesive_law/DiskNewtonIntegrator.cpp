#include "DiskNewtonIntegrator.hpp"

#include "prefetch_bodies.h"

#include <core/Scene.hpp>
#include <core/State.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace yade {

YADE_PLUGIN((DiskNewtonIntegrator));

namespace {
	// cos and sin of a half turn a: by their series where |a| < 0.01 (the error, below a^8/8!, is under 1e-20; a step
	// turns a disk by ~1e-4 rad), else by the library; the library's sincos was 4 % of a step
	void halfTurn(Real a, Real& c, Real& s)
	{
		if (math::abs(a) < 0.01) {
			const Real a2 = a * a;
			c             = 1 - a2 * (1. / 2) * (1 - a2 * (1. / 12) * (1 - a2 * (1. / 30)));
			s             = a * (1 - a2 * (1. / 6) * (1 - a2 * (1. / 20) * (1 - a2 * (1. / 42))));
		} else {
			c = std::cos(a);
			s = std::sin(a);
		}
	}
}

Real DiskNewtonIntegrator::skewGrowthSinceBoxes(const Cell& cell)
{
	// the boxes are made for all bodies at once, by the collider before this engine: the first bounded body tells when
	const Vector3r& cos = cell.getCos();
	for (const auto& b : scene->bodies->body)
		if (b && b->bound) {
			if (b->bound->lastUpdateIter == scene->iter) cosAtBoxes = cos;
			break;
		}
	if (std::isnan(cosAtBoxes[0])) return std::numeric_limits<Real>::infinity(); // boxes of unknown age: run the collider
	Real growth = 0;
	for (int axis = 0; axis < 3; axis++) { // an axis gets 0.5 (1/cos - 1) from each of the two skew cosines not its own
		const int i1 = (axis + 1) % 3, i2 = (axis + 2) % 3;
		growth       = math::max(growth, Real(0.5 * (1 / cos[i1] - 1 / cosAtBoxes[i1] + 1 / cos[i2] - 1 / cosAtBoxes[i2])));
	}
	return growth;
}

void DiskNewtonIntegrator::action()
{
	if (damping != 0) throw std::runtime_error("DiskNewtonIntegrator: damping must be 0 (use NewtonIntegrator for numerical damping).");
	if (scene->trackEnergy) throw std::runtime_error("DiskNewtonIntegrator: energy tracking is not supported (use NewtonIntegrator).");
	scene->forces.sync();
	const Real dt  = scene->dt;
	Cell&      cell = *scene->cell;
	if (cell.velGradChanged || cell.nextVelGrad != Matrix3r::Zero()) { // as NewtonIntegrator: a deferred velGrad takes effect now
		cell.velGrad        = cell.nextVelGrad;
		cell.velGradChanged = 0;
		cell.nextVelGrad    = Matrix3r::Zero();
	}
	const bool periodic = scene->isPeriodic;
	const int  homo     = cell.homoDeform;
	if (periodic && homo > 1 && (cell.velGrad != Matrix3r::Zero() || prevVelGrad != Matrix3r::Zero()))
		throw std::runtime_error("DiskNewtonIntegrator: a deforming cell needs Cell.homoDeform = 0 or 1.");
	const bool     kick = periodic && homo;
	const Matrix3r dV   = cell.velGrad - prevVelGrad;
	const Real     dSpinZ = -0.5 * (dV(0, 1) - dV(1, 0)); // z of the spin change of the mean flow
	// When must the collider run again? It works in unsheared coordinates (Bo1_Sphere_Aabb boxes
	// cell->unshearPt(pos)), where with homoDeform = 1 the cell's affine deformation moves the bodies and the images
	// of their neighbours alike: what the skew changes is each box's enlargement for the sheared geometry,
	// 0.5 r (1/cos - 1) on the two other axes per skew cosine. Its growth since the boxes were made is taken from
	// every body's sweep length below. (A flip invalidates the collider by itself.) Other cells: NewtonIntegrator's
	// rule, the rate of change of the column lengths as a velocity.
	const bool affine = periodic && homo == 1;
	if (periodic && !affine && !std::isnan(prevCellSize[0]) && prevCellSize != cell.getSize())
		maxVelocitySq = (prevCellSize - cell.getSize()).squaredNorm() / (dt * dt);
	else
		maxVelocitySq = 0;
	const Real skewGrowth = affine ? skewGrowthSinceBoxes(cell) : 0;

	constexpr unsigned                   disk   = State::DOF_Z | State::DOF_RX | State::DOF_RY;
	const std::vector<shared_ptr<Body>>& bodies = scene->bodies->body;
	Real                                 maxDisplacementFlag = 0; // as NewtonIntegrator::saveMaximaDisplacement
	for (size_t id = 0; id < bodies.size(); id++) {
		prefetchForIntegration(bodies, id);
		const Body* b = bodies[id].get();
		if (!b) continue;
		if (b->isClump() || b->isClumpMember()) throw std::runtime_error("DiskNewtonIntegrator: clumps are not supported.");
		State*     s     = b->state.get();
		Vector3r&  pos   = s->se3.position; // s->pos, without the load of the reference (prefetch_bodies.h)
		const bool fixed = s->blockedDOFs == State::DOF_ALL;
		if (!fixed) {
			if (unsigned(s->blockedDOFs) != disk)
				throw std::runtime_error("DiskNewtonIntegrator: body #" + std::to_string(b->getId())
				                         + " must have blockedDOFs 'zXY' (a disk) or all blocked.");
			const Vector3r& f = scene->forces.getForce(id);
			const Vector3r& m = scene->forces.getTorque(id);
			s->vel[0] += dt * (f[0] / s->mass + gravity[0]);
			s->vel[1] += dt * (f[1] / s->mass + gravity[1]);
			s->angVel[2] += dt * m[2] / s->inertia[2];
		}
		if (kick) { // the velocity change of the mean flow at this body
			s->vel[0] += dV(0, 0) * pos[0] + dV(0, 1) * pos[1] + dV(0, 2) * pos[2];
			s->vel[1] += dV(1, 0) * pos[0] + dV(1, 1) * pos[1] + dV(1, 2) * pos[2];
			s->vel[2] += dV(2, 0) * pos[0] + dV(2, 1) * pos[1] + dV(2, 2) * pos[2];
			s->angVel[2] += dSpinZ;
		}
		pos[0] += s->vel[0] * dt;
		pos[1] += s->vel[1] * dt;
		pos[2] += s->vel[2] * dt;
		const Real half = 0.5 * s->angVel[2] * dt; // half the rotation about z
		if (half != 0) {
			Real c, sn;
			halfTurn(half, c, sn);
			Quaternionr& q = s->se3.orientation; // (c, 0, 0, sn) * q, normalized
			const Real w = c * q.w() - sn * q.z(), x = c * q.x() - sn * q.y(), y = c * q.y() + sn * q.x(), z = c * q.z() + sn * q.w();
			const Real k = 1.5 - 0.5 * (w * w + x * x + y * y + z * z); // 1/|q| to round-off, |q| being 1 to round-off
			q            = Quaternionr(k * w, k * x, k * y, k * z);
		}
		if (b->bound) { // how far the body is from where the collider last saw it, in units of its sweep length
			const Bound&    bound = *b->bound;
			const Vector3r& ref   = bound.refPos;
			const Real      disp = math::max(math::abs(pos[0] - ref[0]), math::max(math::abs(pos[1] - ref[1]), math::abs(pos[2] - ref[2])));
			// the box's half-width (radius and skew enlargement, without the sweep) bounds the radius from above
			const Real margin = skewGrowth > 0 ? bound.sweepLength - skewGrowth * (0.5 * (bound.max[0] - bound.min[0]) - bound.sweepLength)
			                                   : bound.sweepLength;
			maxDisplacementFlag = math::max(maxDisplacementFlag, (!disp || disp < margin) ? Real(0.5) : Real(2));
		}
	}
	maxVelocitySq = math::max(maxVelocitySq, maxDisplacementFlag);
	if (periodic) {
		prevCellSize = cell.getSize();
		prevVelGrad = cell.prevVelGrad = cell.velGrad;
	}
}

} // namespace yade
