#pragma once
// atan2, exp, sin and cos from +, -, *, / and sqrt only. libm's transcendentals differ in the last
// bit between libraries; these give the same bits wherever IEEE doubles are used without
// contraction (-ffp-contract=off), so what the simulation computes with them (recognition,
// building deformation) replays the same everywhere. All are accurate to a few units in the last
// place.

namespace sks {

// Like std::atan2: the angle of (x, y) in [-pi, pi]; 0 for (0, 0).
double portable_atan2(double y, double x);

// Like std::exp; 0 below -745, +infinity above 709.8.
double portable_exp(double x);

// Like std::sin and std::cos, for |x| up to about a million (radians); beyond, the result loses
// precision but stays in [-1, 1].
double portable_sin(double x);
double portable_cos(double x);

inline constexpr double pi = 3.14159265358979323846;

}  // namespace sks
