// Mathematical constants of erodem (C++17 has no std::numbers). The one definition of pi: every
// C++ part (coupling/, plugin styles, foam2h5, tests) uses erodem::physics::kPi, never M_PI or a
// literal.
#pragma once

namespace erodem::physics {

constexpr double kPi = 3.14159265358979323846;

} // namespace erodem::physics
