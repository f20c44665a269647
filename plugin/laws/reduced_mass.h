// The reduced mass of a contact's pair, for every law's kernel (pure: no YADE types).
#pragma once

#include <cmath>

namespace contact {

// A non-positive or infinite mass stands for a fixed body (infinite mass); NaN for two fixed bodies.
inline double reduced_mass(double m1, double m2)
{
	const bool fixed1 = !(m1 > 0) || std::isinf(m1);
	const bool fixed2 = !(m2 > 0) || std::isinf(m2);
	if (fixed1 && fixed2) return std::nan("");
	if (fixed1) return m2;
	if (fixed2) return m1;
	return m1 * m2 / (m1 + m2);
}

} // namespace contact
