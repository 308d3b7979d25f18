#pragma once
/// @file constants.hpp
/// Physical constants. Units: km, s, kg. Every entry point that uses one takes it as a defaulted
/// argument, so the caller can override it.

namespace cw {

/// Earth's gravitational parameter (km^3/s^2), the value of EGM96/WGS-84 used by both seed documents.
inline constexpr double kMuEarth = 398600.4418;
/// Earth's equatorial radius (km), WGS-84.
inline constexpr double kEarthRadiusWgs84 = 6378.137;
/// Earth's radius (km) used by the dissertation (R_T = 6378 km); its printed counts need this value.
inline constexpr double kEarthRadiusDissertation = 6378.0;
/// Standard gravity (km/s^2), for Isp <-> exhaust velocity (dissertation eq. 7).
inline constexpr double kStandardGravity = 9.80665e-3;
/// pi to double precision.
inline constexpr double kPi = 3.14159265358979323846;

}  // namespace cw
