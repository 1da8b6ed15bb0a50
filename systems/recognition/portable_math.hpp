#pragma once
// atan2 and exp from +, -, *, / and sqrt only. libm's transcendentals differ in the last bit
// between libraries; these give the same bits wherever IEEE doubles are used without contraction
// (-ffp-contract=off), so recognition results can be part of the deterministic simulation.
// Both are accurate to a few units in the last place, which is all the recognizer needs.

namespace sks::recognition {

// Like std::atan2: the angle of (x, y) in [-pi, pi]; 0 for (0, 0).
double portable_atan2(double y, double x);

// Like std::exp; 0 below -745, +infinity above 709.8.
double portable_exp(double x);

inline constexpr double pi = 3.14159265358979323846;

}  // namespace sks::recognition
