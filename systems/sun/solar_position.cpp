#include "systems/sun/solar_position.hpp"

#include <cmath>

#include "engine/core/portable_math.hpp"

namespace sks::sun {

namespace {

constexpr double degree = pi / 180.0;

double sin_deg(double a) { return portable_sin(a * degree); }
double cos_deg(double a) { return portable_cos(a * degree); }
double tan_deg(double a) { return sin_deg(a) / cos_deg(a); }
double atan2_deg(double y, double x) { return portable_atan2(y, x) / degree; }
double asin_deg(double x) { return atan2_deg(x, std::sqrt(std::fmax(0.0, 1.0 - x * x))); }

// x mod 360 in [0, 360).
double wrapped(double x) {
  const double r = std::fmod(x, 360.0);
  return r < 0.0 ? r + 360.0 : r;
}

// NOAA's refraction (arc seconds) for a true elevation `e` in degrees.
double refraction_deg(double e) {
  double seconds = 0.0;
  if (e > 85.0) {
    seconds = 0.0;
  } else if (e > 5.0) {
    const double t = tan_deg(e);
    seconds = 58.1 / t - 0.07 / (t * t * t) + 0.000086 / (t * t * t * t * t);
  } else if (e > -0.575) {
    seconds = 1735.0 + e * (-518.2 + e * (103.4 + e * (-12.79 + e * 0.711)));
  } else {
    seconds = -20.772 / tan_deg(e);
  }
  return seconds / 3600.0;
}

}  // namespace

SolarPosition solar_position(double julian_day, const SitePlace& place) {
  const double jc = (julian_day - 2451545.0) / 36525.0;  // Julian centuries since J2000
  const double mean_longitude = wrapped(280.46646 + jc * (36000.76983 + jc * 0.0003032));
  const double mean_anomaly = 357.52911 + jc * (35999.05029 - 0.0001537 * jc);
  const double eccentricity = 0.016708634 - jc * (0.000042037 + 0.0000001267 * jc);
  const double centre = sin_deg(mean_anomaly) * (1.914602 - jc * (0.004817 + 0.000014 * jc)) +
                        sin_deg(2.0 * mean_anomaly) * (0.019993 - 0.000101 * jc) + sin_deg(3.0 * mean_anomaly) * 0.000289;
  const double true_longitude = mean_longitude + centre;
  const double omega = 125.04 - 1934.136 * jc;
  const double apparent_longitude = true_longitude - 0.00569 - 0.00478 * sin_deg(omega);
  const double mean_obliquity = 23.0 + (26.0 + (21.448 - jc * (46.815 + jc * (0.00059 - jc * 0.001813))) / 60.0) / 60.0;
  const double obliquity = mean_obliquity + 0.00256 * cos_deg(omega);
  const double declination = asin_deg(sin_deg(obliquity) * sin_deg(apparent_longitude));

  const double y = tan_deg(obliquity / 2.0) * tan_deg(obliquity / 2.0);
  const double e = eccentricity, m = mean_anomaly, l0 = mean_longitude;
  const double equation_of_time =
      4.0 * (y * sin_deg(2.0 * l0) - 2.0 * e * sin_deg(m) + 4.0 * e * y * sin_deg(m) * cos_deg(2.0 * l0) -
             0.5 * y * y * sin_deg(4.0 * l0) - 1.25 * e * e * sin_deg(2.0 * m)) / degree;

  // True solar time from the UT time of day; the hour angle is 0 at solar noon.
  const double since_midnight = julian_day - 0.5;
  const double ut_minutes = (since_midnight - std::floor(since_midnight)) * 1440.0;
  const double solar_minutes = std::fmod(ut_minutes + equation_of_time + 4.0 * place.longitude_deg + 2880.0, 1440.0);
  const double hour_angle = solar_minutes / 4.0 - 180.0;

  const double lat = place.latitude_deg;
  const double cos_zenith = sin_deg(lat) * sin_deg(declination) + cos_deg(lat) * cos_deg(declination) * cos_deg(hour_angle);
  const double elevation = asin_deg(std::fmax(-1.0, std::fmin(1.0, cos_zenith)));
  // Measured from south (positive west), then turned to north-clockwise.
  const double from_south = atan2_deg(sin_deg(hour_angle), cos_deg(hour_angle) * sin_deg(lat) - tan_deg(declination) * cos_deg(lat));

  SolarPosition out;
  out.azimuth_deg = wrapped(from_south + 180.0);
  out.elevation_deg = elevation + refraction_deg(elevation);
  out.declination_deg = declination;
  out.equation_of_time_min = equation_of_time;
  return out;
}

glm::dvec3 sunlight_direction(const SolarPosition& position, double north_deg) {
  const glm::dvec3 north{sin_deg(north_deg), 0.0, -cos_deg(north_deg)};
  const glm::dvec3 east{cos_deg(north_deg), 0.0, sin_deg(north_deg)};
  const double across = cos_deg(position.elevation_deg);
  const glm::dvec3 to_sun = across * (sin_deg(position.azimuth_deg) * east + cos_deg(position.azimuth_deg) * north) +
                            sin_deg(position.elevation_deg) * glm::dvec3(0.0, 1.0, 0.0);
  return -to_sun;
}

}  // namespace sks::sun
