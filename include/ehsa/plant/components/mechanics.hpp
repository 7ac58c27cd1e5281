#pragma once
// Actuator mechanics (PHYSICS.md "Equations": 3-DOF mechanics; seed 001 eq. (9)-(10)): a
// sleeve (the actuator body) mounted through a spring-damper on a frame that may move (its
// position and speed are inputs: the airframe at rest for the EHSA, seed 001's vibrating
// helicopter structure y_h), a rod carrying the piston(s), and a rod end (spring-damper) to a
// load port whose position and speed are inputs (a control surface, a swash plate, a linkage)
// and which receives the rod-end force. The piston force is an input, so one piston (seed 000)
// or two on one rod (seed 001's tandem, eq. 9: (P1 A1 - P2 A2) + (P3 A3 - P4 A4)) is the same
// component. Friction acts on the relative motion rod - sleeve with action and reaction (the
// corrected reading of seed 001 eq. 9-10, HELICOPTER.md 1.2), the end stops on the relative
// position; on a moving frame, the weights along the axis (seed 001's W_r, W_s).
//
// States (4, contiguous): sleeve position and speed, rod position and speed, absolute (from the
// frame's rest position). A free function of them and of its inputs, templated on the scalar
// (double for CVODE, Dual for the exact Jacobian), like actuator.hpp and servovalve.hpp.
#include "ehsa/plant/components/smooth.hpp"

namespace ehsa::plant {

struct SleeveRodState {
  enum : int { kSleevePos = 0, kSleeveVel, kRodPos, kRodVel, kCount };
};

// Constants of one sleeve-rod pair (an assembly fills them from its parameters).
struct SleeveRodConst {
  double sleeve_mass_kg = 10.0;
  double rod_mass_kg = 5.0;
  double mount_stiffness_n_m = 1.0e8;     ///< sleeve to frame
  double mount_damping_n_s_m = 3.0e3;
  double rod_end_stiffness_n_m = 3.0e8;   ///< rod to load port
  double rod_end_damping_n_s_m = 3.0e3;
  double stop_stiffness_n_m = 1.0e9;      ///< end stops at +/- half_stroke_m (relative position)
  double stop_damping_n_s_m = 1.0e5;      ///< while in contact
  double half_stroke_m = 0.025;
};

// The frame the sleeve is mounted on: at rest with the axis horizontal (the EHSA's airframe
// mount), or moving (y_h, y_h') with gravity along the axis (seed 001's vertical MRAs: the
// weights W_s, W_r of eq. 9-10 are the masses times axial_gravity_m_s2).
struct FixedFrame {};
template <class P>
struct MovingFrame {
  P pos_m;                          ///< frame position y_h (m)
  P vel_m_s;                        ///< frame speed y_h' (m/s)
  double axial_gravity_m_s2 = 0.0;  ///< gravity along +x (m/s^2): -9.81 if +x points up
};

template <class T>
struct SleeveRodMotion {
  T x_rel{};  ///< rod relative to sleeve (m): what the LVDT measures, sets the chamber volumes
  T v_rel{};  ///< (m/s)
};

// Relative motion, first: the chambers need it before the piston force exists.
template <class T>
SleeveRodMotion<T> sleeve_rod_motion(const T* x) {
  using S = SleeveRodState;
  return {x[S::kRodPos] - x[S::kSleevePos], x[S::kRodVel] - x[S::kSleeveVel]};
}

// End stops at +/- half_stroke: stiff spring, damper active only while in contact.
template <class T>
T end_stop_force(double stiffness_n_m, double damping_n_s_m, double half_stroke_m, const T& x,
                 const T& v) {
  const double xv = value_of(x);
  if (xv > half_stroke_m) return -stiffness_n_m * (x - half_stroke_m) - damping_n_s_m * v;
  if (xv < -half_stroke_m) return -stiffness_n_m * (x + half_stroke_m) - damping_n_s_m * v;
  return T(0.0);
}

// Force of the mount on the sleeve plus the actuator's reaction -f_act and the weight.
template <class T>
T sleeve_force(const SleeveRodConst& c, const FixedFrame&, const T& f_act, const T& y, const T& v) {
  return -f_act - c.mount_stiffness_n_m * y - c.mount_damping_n_s_m * v;
}
template <class T, class P>
T sleeve_force(const SleeveRodConst& c, const MovingFrame<P>& f, const T& f_act, const T& y,
               const T& v) {
  return -f_act + c.mount_stiffness_n_m * (f.pos_m - y) + c.mount_damping_n_s_m * (f.vel_m_s - v) +
         c.sleeve_mass_kg * f.axial_gravity_m_s2;
}
// Forces on the rod: actuator minus rod end, plus the weight on a moving (vehicle) frame.
template <class T>
T rod_force(const SleeveRodConst&, const FixedFrame&, const T& f_act, const T& f_rod_end) {
  return f_act - f_rod_end;
}
template <class T, class P>
T rod_force(const SleeveRodConst& c, const MovingFrame<P>& f, const T& f_act, const T& f_rod_end) {
  return f_act - f_rod_end + c.rod_mass_kg * f.axial_gravity_m_s2;
}

template <class T>
struct SleeveRodForces {
  T actuator{};  ///< on the rod, its reaction on the sleeve: piston - friction + stops (N)
  T rod_end{};   ///< rod end on the load port (N): + pushes the port toward +x
};

// Writes the 4 derivatives. piston_n: net pressure force on the rod (+x extends); friction_n:
// seal and viscous friction opposing the relative motion (as seal_friction returns it).
template <class T, class Frame>
void sleeve_rod_rhs(const SleeveRodConst& c, const Frame& frame, const T* x,
                    const SleeveRodMotion<T>& rel, const T& piston_n, const T& friction_n,
                    const T& port_pos_m, const T& port_vel_m_s, T* dx, SleeveRodForces<T>& out) {
  using S = SleeveRodState;
  out.actuator = piston_n - friction_n +
                 end_stop_force(c.stop_stiffness_n_m, c.stop_damping_n_s_m, c.half_stroke_m, rel.x_rel, rel.v_rel);
  out.rod_end = c.rod_end_stiffness_n_m * (x[S::kRodPos] - port_pos_m) +
                c.rod_end_damping_n_s_m * (x[S::kRodVel] - port_vel_m_s);
  dx[S::kSleevePos] = x[S::kSleeveVel];
  dx[S::kSleeveVel] = sleeve_force(c, frame, out.actuator, x[S::kSleevePos], x[S::kSleeveVel]) / c.sleeve_mass_kg;
  dx[S::kRodPos] = x[S::kRodVel];
  dx[S::kRodVel] = rod_force(c, frame, out.actuator, out.rod_end) / c.rod_mass_kg;
}

}  // namespace ehsa::plant
