#pragma once
// Bullet's sequential-impulse solver with Coulomb's bound on every contact's friction.
//
// Bullet solves a contact's friction only while the contact carries normal impulse; a contact whose normal impulse
// falls to zero in an iteration keeps the friction it had (from earlier iterations or the warm start). Where an
// object rests on many redundant contacts (the judge's object is 1000 tetrahedra), the load moves between them from
// one iteration to the next and the friction left behind adds up to more than mu times the load: a 972-triangle
// cube with mu 0.6 stayed on a 50-degree slope (tan 50 = 1.19) on a finely tessellated slab, moving 6 mm in 1 s
// instead of sliding 1.9 m. This solver takes the friction off such contacts after each iteration.
#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolver.h>

namespace settle::physics {

class CoulombSolver : public btSequentialImpulseConstraintSolver {
 protected:
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies,
                                btPersistentManifold** manifolds, int num_manifolds, btTypedConstraint** constraints,
                                int num_constraints, const btContactSolverInfo& info,
                                btIDebugDraw* debug_drawer) override;
};

}  // namespace settle::physics
