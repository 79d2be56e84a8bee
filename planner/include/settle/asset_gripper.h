#pragma once
// The project's own gripper (assets/grippers/settle_hand/), made by its own code like the other bundled assets.
#include "settle/gripper.h"

namespace settle {

/// A three-finger hand modelled on the Schunk SDH, in metres: a cylindrical palm (radius 0.055, 0.075 high, its
/// face at z = 0.075, the approach direction +z); a fixed thumb at x = -0.038 and two fingers at x = 0.019,
/// y = +-0.033 that turn about the palm normal through one positioning joint (finger_1_knuckle_joint, 0 to 90
/// degrees; finger_2_knuckle_joint mimics it about -z, so the two move symmetrically: 0 faces both towards the
/// thumb, 60 degrees spaces the three fingers evenly, 90 degrees makes the two face each other). Each finger has a
/// knuckle and two closing joints about its own y axis (proximal and distal, -90 to 90 degrees, positive closes),
/// with segments 0.0865 and 0.069 long, 0.028 thick, rounded about the joint axes. Every link mesh is a closed,
/// outward-oriented solid of at most a few hundred triangles; links that share a shape share a mesh name
/// ("palm", "knuckle", "proximal", "distal"). The hand: palm frame at the palm face, normal -y, sliding +x (from
/// the thumb towards the fingers), approach +z; the hand open with proximal joints at -45 degrees and distal at 0;
/// presets "cylindrical" (0), "spherical" (60 degrees) and "parallel" (90 degrees). Finalized.
Gripper makeSettleHand();

}  // namespace settle
