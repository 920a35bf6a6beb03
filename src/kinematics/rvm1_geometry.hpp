#pragma once
// The one place holding the RV-M1-on-a-slide geometry used by the kinematics: the D-H table, the
// tool length, the joint ranges and the slide-redundancy rule constants (see README.md beside this
// file for the interpretation and the checks behind every number).
//
// Inputs : none (constants).
// Outputs: kDhTable (standard D-H rows, SI), kToolLength, link lengths, the slide rule h(z),
//          rvm1_default_limits().
#include <array>
#include <numbers>

#include "kinematics/dh_row.hpp"
#include "kinematics/joint_limits.hpp"

namespace armbench::kinematics::rvm1 {

inline constexpr double kHalfPi = std::numbers::pi / 2.0;

/// Paper Table 1 rows 1-4 verbatim (lengths in m), slide variable taken as a1 (rail along x0).
/// Rows 5-6: the table's 72 mm wrist-to-flange length is placed on the roll axis (d6) and theta5
/// gets +90 deg, because read verbatim (a5 = -72 mm, alpha5 = -90 deg) the roll axis would be
/// perpendicular to the wrist link (README.md, "Rows 5 and 6").
inline constexpr std::array<DhRow, 6> kDhTable = {{
    //  theta offset   d       a       alpha     variable
    {0.0, 0.148, 0.300, 0.0, DhVariable::A},            // J1 slide: a1 = 0.300 + q1
    {kHalfPi, 0.152, 0.0, kHalfPi, DhVariable::Theta},  // J2 waist
    {kHalfPi, 0.0, 0.250, 0.0, DhVariable::Theta},      // J3 shoulder (upper arm 250 mm)
    {-kHalfPi, 0.0, -0.160, 0.0, DhVariable::Theta},    // J4 elbow (forearm 160 mm)
    {kHalfPi, 0.0, 0.0, -kHalfPi, DhVariable::Theta},   // J5 wrist pitch (interpreted)
    {0.0, 0.072, 0.0, 0.0, DhVariable::Theta},          // J6 wrist roll (72 mm to the flange)
}};

/// Tool point beyond the flange along z6: the RV-M1 hand, an estimate (finger tips of the
/// standard motor-operated hand, about 120 mm from the flange).
inline constexpr double kToolLength = 0.120;

/// Height of the shoulder axis above the base frame: d1 + d2.
inline constexpr double kShoulderHeight = 0.148 + 0.152;
inline constexpr double kUpperArm = 0.250;
inline constexpr double kForearm = 0.160;
/// Wrist-pitch axis to the tool point along the (horizontal) tool axis: d6 + tool.
inline constexpr double kWristToTool = 0.072 + kToolLength;
/// Rail position of the waist axis at q1 = 0 (a1 at q1 = 0).
inline constexpr double kSlideOrigin = 0.300;

/// Slide rule (README.md, "Slide redundancy"): the waist axis sits h(z) behind the target along
/// the rail, h(z) = kSlideLeadAtLow - kSlideLeadSlope * (z - kSlideLeadZ0): 430 mm at z = 300 mm
/// (Case 2 start), 0 at z = 570 mm (Case 2 end, waist right opposite the target).
inline constexpr double kSlideLeadAtLow = 0.430;
inline constexpr double kSlideLeadZ0 = 0.300;
inline constexpr double kSlideLeadSlope = 0.430 / 0.270;

/// Slide lead h(z) in m for a target height z in m.
constexpr double slide_lead(double z) { return kSlideLeadAtLow - kSlideLeadSlope * (z - kSlideLeadZ0); }

}  // namespace armbench::kinematics::rvm1

namespace armbench::kinematics {

/// Joint ranges of the shared design (RV-M1 manual figures recalled in docs/references.md section 3, zeros at our
/// D-H zeros; estimates): J1 -500..500 mm, J2 -150..150, J3 -30..100, J4 -100..10,
/// J5 -90..90, J6 -180..180 deg. Must equal the URDF's limits (tests/kinematics checks that).
JointLimits rvm1_default_limits();

}  // namespace armbench::kinematics
