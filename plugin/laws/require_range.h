// One wording for every out-of-range parameter: "<Class>.<name> = <value> is out of range: must be <range>".
#pragma once

#include <sstream>
#include <stdexcept>

namespace checks {

inline void require_range(bool ok, const char* owner, const char* name, double value, const char* range)
{
	if (ok) return;
	std::ostringstream msg;
	msg << owner << "." << name << " = " << value << " is out of range: must be " << range;
	throw std::invalid_argument(msg.str()); // ValueError in Python
}

} // namespace checks
