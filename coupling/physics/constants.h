// Mathematical constants shared by the physics correlations (C++17 has no std::numbers).
#pragma once

namespace erodem::physics {

constexpr double kPi = 3.14159265358979323846;

} // namespace erodem::physics
