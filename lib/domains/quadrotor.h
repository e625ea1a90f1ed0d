// Quadrotor attitude (docs/method.md, section 2.6, after Bouabdallah & Siegwart 2005).
// State (roll, pitch, yaw, rolldot, pitchdot, yawdot); the angles' rates are
// the body rates (the model's small-angle simplification). The actions are
// the differential thrusts and the yaw torque on top of hover thrust
// U1 = mass g:
//
//   u_roll = b_t (W4^2 - W2^2), u_pitch = b_t (W1^2 - W3^2),
//   u_yaw = d_t (-W1^2 + W2^2 - W3^2 + W4^2),
//
// inverted for the rotor speeds W_i (each W_i^2 clipped at 0), whose signed
// sum Wr = -W1 + W2 - W3 + W4 drives the rotors' gyroscopic torque:
//
//   rolldd  = pitchd yawd (Iyy - Izz)/Ixx - (Jr/Ixx) pitchd Wr + (l/Ixx) u_roll
//   pitchdd = rolld yawd (Izz - Ixx)/Iyy + (Jr/Iyy) rolld Wr + (l/Iyy) u_pitch
//   yawdd   = rolld pitchd (Ixx - Iyy)/Izz + u_yaw/Izz
//
// As in docs/method.md, section 2.6, the torques use the actions themselves; the clip only
// changes Wr (when an action exceeds what hovering rotors can deliver).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>
#include <vector>

#include "core/lanes.h"
#include "domains/domain.h"

namespace tadell {

struct Quadrotor {
  static constexpr int kStateDim = 6;   // (roll, pitch, yaw, rolldot, pitchdot, yawdot)
  static constexpr int kActionDim = 3;  // (u_roll, u_pitch, u_yaw)
  static constexpr double kDt = 0.01;
  static constexpr double kGravity = 9.81;
  static constexpr double kMass = 0.65;                        // kg
  static constexpr double kThrustFactor = 3.13e-5;             // b_t
  static constexpr double kDragFactor = 7.5e-7;                // d_t
  static constexpr double kRotorInertia = 6.5e-5;              // Jr
  static constexpr double kHoverThrust = kMass * kGravity;     // U1
  static constexpr double kAngleBound = std::numbers::pi / 2;  // |roll|, |pitch| > pi/2 fail
  // Episodes in lock step (domain_impl.h): 2, not the default 4; the 18 score
  // and 21 x x' accumulators of 4 lanes do not fit the 16 SSE2 registers
  // (measured, docs/performance.md).
  static constexpr int kRolloutLanes = 2;

  struct Params {
    double Ixx;  // [4.5e-3, 6.5e-3]
    double Iyy;  // [4.2e-3, 5.2e-3]
    double Izz;  // [1.5e-2, 2.1e-2]
    double l;    // arm length, [0.27, 0.30]
    // Not a task parameter (the model fixes it); a field so that tests can switch
    // the gyroscopic term off.
    double Jr = kRotorInertia;
  };

  static DomainSpec Spec();
  static Params FromVector(const std::vector<double>& v);
  static Linearization Linearize(const Params& p);

  // Wr = -W1 + W2 - W3 + W4 from the inverse mixing (docs/method.md, Eq. 17), each W_i^2 clipped
  // at 0. Exactly 0 at zero action: the four W_i^2 are then the same number.
  // T is double or lanes (core/lanes.h).
  template <class T>
  static T RotorSpeedSumOf(T u_roll, T u_pitch, T u_yaw) {
    const double hover = kHoverThrust / (4 * kThrustFactor);
    // Multiplications by the constants' reciprocals (no division per stage).
    constexpr double kInvRoll = 1.0 / (2 * kThrustFactor), kInvYaw = 1.0 / (4 * kDragFactor);
    const T roll = u_roll * kInvRoll;
    const T pitch = u_pitch * kInvRoll;
    const T yaw = u_yaw * kInvYaw;
    // sqrt(max(w2, 0)); NaN actions must reach the state (and so the failure
    // rule), which this select, like std::max(NaN, 0), guarantees: NaN < 0 is
    // false, so NaN is kept.
    auto speed = [](T w2) { return Sqrt(Select(w2 < 0.0, T{}, w2)); };
    const T w1 = speed(hover + pitch - yaw);
    const T w2 = speed(hover - roll + yaw);
    const T w3 = speed(hover - pitch - yaw);
    const T w4 = speed(hover + roll + yaw);
    return -w1 + w2 - w3 + w4;
  }
  static double RotorSpeedSum(double u_roll, double u_pitch, double u_yaw) {
    return RotorSpeedSumOf<double>(u_roll, u_pitch, u_yaw);
  }

  template <class S, class A>
  static S Derivative(const Params& p, const S& x, const A& u) {
    using T = std::decay_t<decltype(x[0])>;  // double, or lanes (core/lanes.h)
    const T rolld = x[3], pitchd = x[4], yawd = x[5];
    const T wr = RotorSpeedSumOf<T>(u[0], u[1], u[2]);
    S dx;
    dx[0] = rolld;
    dx[1] = pitchd;
    dx[2] = yawd;
    // The inertia ratios are per-task constants (hoisted out of the episode
    // loop), so each stage multiplies instead of dividing.
    const double roll_coupling = (p.Iyy - p.Izz) / p.Ixx, pitch_coupling = (p.Izz - p.Ixx) / p.Iyy;
    const double yaw_coupling = (p.Ixx - p.Iyy) / p.Izz, inv_izz = 1.0 / p.Izz;
    dx[3] = pitchd * yawd * roll_coupling - (p.Jr / p.Ixx) * pitchd * wr + (p.l / p.Ixx) * u[0];
    dx[4] = rolld * yawd * pitch_coupling + (p.Jr / p.Iyy) * rolld * wr + (p.l / p.Iyy) * u[1];
    dx[5] = rolld * pitchd * yaw_coupling + u[2] * inv_izz;
    return dx;
  }

  template <class S>
  static auto OutOfBounds(const S& x) {
    return Or(Abs(x[0]) > kAngleBound, Abs(x[1]) > kAngleBound);
  }
};

}  // namespace tadell
