// The start position of a fluid particle whose lattice point is carried by a stream function
// (scene field lattice.stream_function): the lattice bent to follow a curved interface instead
// of cutting it into a staircase, with every particle's area kept.
//
// The point moves for a unit of pseudo-time along u = dpsi/dy, v = -dpsi/dx. That field has no
// divergence, so its flow keeps areas: a lattice cell of area d^2 stays d^2, and the masses
// rho d^2 stay right. Where psi is constant along a wall the flow has no normal component there,
// so no particle is carried through it.
#pragma once

#include "core/scene/expression.hpp"
#include "core/scene/scene.hpp"

namespace fipsph {

// The velocity (dpsi/dy, -dpsi/dx) [m per unit pseudo-time] by central differences, step
// 1e-4 d (its truncation error, 1e-8 d^2 psi''', is far below the rounding of a position).
// Throws ExpressionValueError where psi is not finite.
Point streamFunctionVelocity(const Expression& psi, double x, double y, double d);

// (x, y) carried for unit pseudo-time by classical Runge-Kutta, in steps of at most 0.1 d of
// displacement (4 to 64 of them, four evaluations of psi for each of their four stages).
// An empty psi returns (x, y). Throws ExpressionValueError where psi is not finite.
Point carryAlongStreamFunction(const Expression& psi, double x, double y, double d);

}  // namespace fipsph
