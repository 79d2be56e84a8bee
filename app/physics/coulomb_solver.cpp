// Friction bounded by each contact's own normal impulse, in every iteration (coulomb_solver.h).
#include "physics/coulomb_solver.h"

namespace settle::physics {

btScalar CoulombSolver::solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies,
                                             btPersistentManifold** manifolds, int num_manifolds,
                                             btTypedConstraint** constraints, int num_constraints,
                                             const btContactSolverInfo& info, btIDebugDraw* debug_drawer) {
  const btScalar residual = btSequentialImpulseConstraintSolver::solveSingleIteration(
      iteration, bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info, debug_drawer);
  for (int i = 0; i < m_tmpSolverContactFrictionConstraintPool.size(); ++i) {
    btSolverConstraint& friction = m_tmpSolverContactFrictionConstraintPool[i];
    if (friction.m_appliedImpulse == btScalar(0) ||
        m_tmpSolverContactConstraintPool[friction.m_frictionIndex].m_appliedImpulse > btScalar(0))
      continue;
    // bounds of zero: the row takes back all the friction it applied
    friction.m_lowerLimit = friction.m_upperLimit = 0;
    resolveSingleConstraintRowGeneric(m_tmpSolverBodyPool[friction.m_solverBodyIdA],
                                      m_tmpSolverBodyPool[friction.m_solverBodyIdB], friction);
  }
  return residual;
}

}  // namespace settle::physics
