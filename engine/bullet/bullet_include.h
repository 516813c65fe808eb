// The only place that includes Bullet headers (private to engine/bullet). Bullet's precision is an
// ABI switch (BT_USE_DOUBLE_PRECISION): linking float libraries against double headers links in some
// cases and corrupts memory silently (shared/reference/dependencies.md, section 3), hence the guard.
#pragma once

#include <btBulletDynamicsCommon.h>
#include <BulletCollision/CollisionDispatch/btCompoundCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCompoundCompoundCollisionAlgorithm.h>
#include <BulletSoftBody/btDeformableBodySolver.h>
#include <BulletSoftBody/btDeformableGravityForce.h>
#include <BulletSoftBody/btDeformableMultiBodyConstraintSolver.h>
#include <BulletSoftBody/btDeformableMultiBodyDynamicsWorld.h>
#include <BulletSoftBody/btDeformableNeoHookeanForce.h>
#include <BulletSoftBody/btSoftBody.h>
#include <BulletSoftBody/btSoftBodyHelpers.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>
#include <LinearMath/btScalar.h>

static_assert(sizeof(btScalar) == 8, "pedimpact needs double-precision Bullet (pkg-config bullet-float64)");
