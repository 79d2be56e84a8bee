#pragma once
// Static equilibrium with Coulomb friction: whether forces at the contacts, each inside its friction cone, balance an
// object's weight and the weight's torque about the centre of mass. Unlike the support-hull heuristic this needs no
// support plane: an object cradled between rods at different heights, or leaning on a wall, balances or not by the
// same rule, and a contact on the steep flank of a rod carries only what its cone allows.
//
// Each contact's cone is linearised by k edges f_j = n + mu (cos(2 pi j / k) t1 + sin(2 pi j / k) t2), n the unit
// normal from the area toward the object (the way the area pushes). Balance: non-negative weights on the edges with
//   sum f = -g   and   sum (p - com) x f / scale = 0,
// solved as non-negative least squares (Lawson-Hanson); balanced when the residual is below `tolerance` (a share of
// the weight). An equilibrium on a knife edge (a box balanced on one rod, a can on the line of its two contacts) exists
// only for the exact gravity: robustness is asked for by tilting gravity in every direction around it.
#include "settle/contact.h"
#include "settle/types.h"

namespace settle {

struct EquilibriumParams {
  double friction = 0.5;     // Coulomb coefficient mu of every contact
  int cone_edges = 8;        // edges of each linearised friction cone (at least 3)
  int directions = 8;        // azimuths around gravity in which it is tilted (at least 3)
  double tolerance = 1e-4;   // residual, as a share of the weight, that still counts as balanced
};

/// Whether the contacts balance a weight along `gravity` (any length) acting at `com`. scale: the torque arm that
/// makes torque comparable with force (the object's size), metres.
bool balances(const Contacts& contacts, const Vec3& com, const Vec3& gravity, double scale,
              const EquilibriumParams& params = {});

/// Whether they balance it untilted and with gravity tilted by `tilt` (radians) toward each of `directions` azimuths:
/// balanceMargin(..., tilt) >= tilt, without searching for the margin itself.
bool balancesTilted(const Contacts& contacts, const Vec3& com, const Vec3& gravity, double scale, double tilt,
                    const EquilibriumParams& params = {});

/// The least angle (radians, at most `cap`) by which gravity can tilt, over `directions` azimuths, before the contacts
/// no longer balance the weight: a tipping margin with friction and without a support plane. 0 when they do not
/// balance it untilted. weakest, if given, is set to the horizontal direction (perpendicular to gravity) of the
/// azimuth that fails first; zero when none fails below `cap`.
double balanceMargin(const Contacts& contacts, const Vec3& com, const Vec3& gravity, double scale, double cap,
                     const EquilibriumParams& params = {}, Vec3* weakest = nullptr);

}  // namespace settle
