#include "DiskNewtonIntegrator.hpp"

#include <core/Scene.hpp>
#include <core/State.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace yade {

YADE_PLUGIN((DiskNewtonIntegrator));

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
	if (periodic && !std::isnan(prevCellSize[0]) && prevCellSize != cell.getSize())
		maxVelocitySq = (prevCellSize - cell.getSize()).squaredNorm() / (dt * dt);
	else
		maxVelocitySq = 0;

	constexpr unsigned disk = State::DOF_Z | State::DOF_RX | State::DOF_RY;
	for (const auto& b : *scene->bodies) {
		if (!b) continue;
		if (b->isClump() || b->isClumpMember()) throw std::runtime_error("DiskNewtonIntegrator: clumps are not supported.");
		State*     s     = b->state.get();
		const bool fixed = s->blockedDOFs == State::DOF_ALL;
		if (!fixed) {
			if (unsigned(s->blockedDOFs) != disk)
				throw std::runtime_error("DiskNewtonIntegrator: body #" + std::to_string(b->getId())
				                         + " must have blockedDOFs 'zXY' (a disk) or all blocked.");
			const Vector3r& f = scene->forces.getForce(b->getId());
			const Vector3r& m = scene->forces.getTorque(b->getId());
			s->vel[0] += dt * (f[0] / s->mass + gravity[0]);
			s->vel[1] += dt * (f[1] / s->mass + gravity[1]);
			s->angVel[2] += dt * m[2] / s->inertia[2];
		}
		if (kick) { // the velocity change of the mean flow at this body
			s->vel[0] += dV(0, 0) * s->pos[0] + dV(0, 1) * s->pos[1] + dV(0, 2) * s->pos[2];
			s->vel[1] += dV(1, 0) * s->pos[0] + dV(1, 1) * s->pos[1] + dV(1, 2) * s->pos[2];
			s->vel[2] += dV(2, 0) * s->pos[0] + dV(2, 1) * s->pos[1] + dV(2, 2) * s->pos[2];
			s->angVel[2] += dSpinZ;
		}
		s->pos += s->vel * dt;
		const Real angle = s->angVel[2] * dt; // rotation about z
		if (angle != 0) {
			s->ori = Quaternionr(std::cos(0.5 * angle), 0, 0, std::sin(0.5 * angle)) * s->ori;
			s->ori.normalize();
		}
		saveMaximaDisplacement(b);
	}
#ifdef YADE_OPENMP
	for (const Real& v : threadMaxVelocitySq)
		maxVelocitySq = math::max(maxVelocitySq, v);
	for (Real& v : threadMaxVelocitySq)
		v = 0;
#endif
	if (periodic) {
		prevCellSize = cell.getSize();
		prevVelGrad = cell.prevVelGrad = cell.velGrad;
	}
}

} // namespace yade
