#pragma once
// From a decoded pressure (0..1 of the device's range) to the pressure a stroke gets, as libinput
// does it: the tip is logical, down once pressure reaches 5 % of the range and up again below
// 1 % (hysteresis, so a pen resting at the threshold does not chatter), and the range above the
// release threshold is stretched back to 0..1, so a stroke starts near zero pressure. Then a
// pressure curve with one parameter, softness s in -1..1: the quadratic Bezier from (0,0) to
// (1,1) whose control point is ((1-s)/2, (1+s)/2). s = 0 is linear; s > 0 is softer (a light
// touch gives more), s < 0 firmer; the extremes are 2*sqrt(p) - p (s = 1) and (1 - sqrt(1-p))^2
// (s = -1). It needs only + - * / and sqrt, so every build maps a capture to the same bits.

namespace sks::hid {

struct PressureSettings {
  double softness = 0.0;
  double press = 0.05;    // tip down at this fraction of the range
  double release = 0.01;  // tip up below this one
};

// Throws std::runtime_error "pressure ...: why" unless -1 <= softness <= 1 and
// 0 <= release < press < 1.
void check_pressure_settings(const PressureSettings& settings);

// The curve above, for p in 0..1 (clamped).
double pressure_curve(double p, double softness);

class TipThreshold {
 public:
  explicit TipThreshold(const PressureSettings& settings) : settings_(settings) {}

  // The logical tip after this sample's pressure.
  bool update(double pressure) {
    down_ = down_ ? pressure >= settings_.release : pressure >= settings_.press;
    return down_;
  }
  bool down() const { return down_; }
  void reset() { down_ = false; }

  // The stroke's pressure for a sample's: 0 at the release threshold, through the curve.
  double stroke_pressure(double pressure) const;

 private:
  PressureSettings settings_;
  bool down_ = false;
};

}  // namespace sks::hid
