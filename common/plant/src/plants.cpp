// The simulated "unknown" plants: one Bullet rigid body each, in its own dynamics world.
//
// Bullet facts this file relies on (checked in Bullet 3.24's btDiscreteDynamicsWorld.cpp):
// - stepSimulation(dt, 0) takes the "variable timestep" branch: exactly one internal step of
//   dt (none if dt is below machine epsilon, which step() rejects), no interpolation.
// - Gravity is added to the body's force accumulator once per stepSimulation call, and
//   clearForces() runs at the end of every call, so forces applied with applyCentralForce /
//   applyTorque before a call act on exactly that one step.
// - Forces and torques are turned into velocity changes in the constraint solver (even with
//   no contacts), then the transform is integrated with the new velocities: semi-implicit
//   Euler, so positions carry an O(dt) error (x_N = a dt^2 N (N + 1) / 2 under constant a).
// - The gyroscopic term omega x J omega is only present if a BT_ENABLE_GYROSCOPIC_FORCE_* flag
//   is set on the body; see Spacecraft for the choice.
#include <btBulletCollisionCommon.h>
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "stt/plant/plant.hpp"

namespace stt::plant {
namespace {

constexpr double kGravity = 9.81;  // m/s^2, quadrotor only
// Radius of the robot's sphere in the contact test, configuration units (m or rad): small
// enough to act as a point, non-zero so Bullet's sphere-sphere test is well-posed.
constexpr double kRobotRadius = 1e-3;
// Radius of the dynamics body's collision shape [m]. It never collides (mask 0, no other
// bodies); Bullet just requires a shape for a body to be simulated.
constexpr double kBodyShapeRadius = 0.1;

std::string Number(double value) {
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}

[[noreturn]] void Fail(const std::string& message) { throw std::invalid_argument(message); }

void RequireVector(const Vec& v, int n, const char* name) {
  if (v.size() != n) {
    Fail(std::string("plant ") + name + " must have " + std::to_string(n) + " entries, got " +
         std::to_string(v.size()));
  }
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v(i))) {
      Fail(std::string("plant ") + name + "[" + std::to_string(i) + "] must be finite, got " +
           Number(v(i)));
    }
  }
}

btVector3 ToBullet(const Vec& v) {
  btVector3 out(0.0, 0.0, 0.0);
  for (int i = 0; i < v.size() && i < 3; ++i) out[i] = v(i);
  return out;
}

btVector3 ToBullet(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

Eigen::Vector3d ToEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

// Bullet's own collision detection between a tiny sphere at the configuration and the balls,
// in a collision world separate from the dynamics. Objects are created once and moved.
class ContactChecker {
 public:
  explicit ContactChecker(int dimension)
      : dimension_(dimension),
        dispatcher_(&configuration_),
        world_(&dispatcher_, &broadphase_, &configuration_),
        robot_shape_(kRobotRadius) {
    robot_.setCollisionShape(&robot_shape_);
    world_.addCollisionObject(&robot_);
  }
  ContactChecker(const ContactChecker&) = delete;
  ContactChecker& operator=(const ContactChecker&) = delete;

  ~ContactChecker() {
    for (auto& ball : balls_) world_.removeCollisionObject(ball.object.get());
    world_.removeCollisionObject(&robot_);
  }

  bool Touches(const Vec& x, const std::vector<Ball>& balls) {
    Place(robot_, x);
    for (std::size_t j = 0; j < balls.size(); ++j) {
      const Ball& ball = balls[j];
      if (ball.center.size() != dimension_) {
        Fail("in_contact: ball " + std::to_string(j) + " has " +
             std::to_string(ball.center.size()) + " coordinates, the plant has " +
             std::to_string(dimension_));
      }
      if (!ball.center.allFinite() || !std::isfinite(ball.radius) || ball.radius < 0.0) {
        Fail("in_contact: ball " + std::to_string(j) + " is not finite or has radius " +
             Number(ball.radius));
      }
      if (j >= balls_.size()) AddBall();
      BallObject& object = balls_[j];
      object.shape->setUnscaledRadius(ball.radius);
      Place(*object.object, ball.center);
      TouchCallback callback;
      world_.contactPairTest(&robot_, object.object.get(), callback);
      if (callback.touching) return true;
    }
    return false;
  }

 private:
  struct BallObject {
    std::unique_ptr<btSphereShape> shape;
    std::unique_ptr<btCollisionObject> object;
  };

  // Reports touching for any contact point at distance <= 0 (Bullet also reports points
  // closer than the callback's threshold, which is 0 here, so this is belt and braces).
  struct TouchCallback : public btCollisionWorld::ContactResultCallback {
    bool touching = false;
    btScalar addSingleResult(btManifoldPoint& point, const btCollisionObjectWrapper*, int, int,
                             const btCollisionObjectWrapper*, int, int) override {
      if (point.getDistance() <= 0.0) touching = true;
      return 0.0;
    }
  };

  void Place(btCollisionObject& object, const Vec& x) {
    btTransform transform;
    transform.setIdentity();
    transform.setOrigin(ToBullet(x));  // 2-D: z = 0
    object.setWorldTransform(transform);
  }

  void AddBall() {
    BallObject ball;
    ball.shape = std::make_unique<btSphereShape>(1.0);
    ball.object = std::make_unique<btCollisionObject>();
    ball.object->setCollisionShape(ball.shape.get());
    world_.addCollisionObject(ball.object.get());
    balls_.push_back(std::move(ball));
  }

  int dimension_;
  btDefaultCollisionConfiguration configuration_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btCollisionWorld world_;
  btSphereShape robot_shape_;
  btCollisionObject robot_;
  std::vector<BallObject> balls_;
};

// One rigid body in its own btDiscreteDynamicsWorld, and what every plant shares: command
// checking, disturbance, time, contact test.
class BulletPlant : public Plant {
 public:
  BulletPlant(const BulletPlant&) = delete;
  BulletPlant& operator=(const BulletPlant&) = delete;

  ~BulletPlant() override {
    if (body_) world_.removeRigidBody(body_.get());
  }

  int dimension() const final { return dimension_; }
  PlantState state() const final { return state_; }
  long rejected_commands() const final { return rejected_; }

  void step(const Vec& tau, double dt) final {
    // Bullet skips the step entirely for dt below machine epsilon; time would then drift.
    if (!std::isfinite(dt) || !(dt > 1e-12))
      Fail("plant step: dt must be > 1e-12 s, got " + Number(dt));
    Vec force = Vec::Zero(dimension_);
    if (tau.size() == dimension_ && tau.allFinite()) {
      force = tau;
    } else {
      ++rejected_;
    }
    force += disturbance_(state_.t);  // evaluated at the step's start time
    ApplyGeneralizedForce(force);
    world_.stepSimulation(dt, 0);
    state_.t += dt;
    ReadState();
  }

  bool in_contact(const std::vector<Ball>& obstacles) const final {
    return contact_.Touches(state_.x, obstacles);
  }

 protected:
  BulletPlant(const PlantConfig& config, int dimension)
      : dimension_(dimension),
        dispatcher_(&configuration_),
        world_(&dispatcher_, &broadphase_, &solver_, &configuration_),
        body_shape_(kBodyShapeRadius),
        contact_(dimension) {
    if (config.disturbance.bound.size() == 0) {
      disturbance_ = Disturbance(Vec::Zero(dimension), 0);
    } else {
      RequireVector(config.disturbance.bound, dimension, "disturbance.bound");
      disturbance_ = Disturbance(config.disturbance.bound, config.disturbance.seed);
    }
    damping_ = config.damping;
    state_.x = config.x0;
    state_.v = config.v0.size() == 0 ? Vec(Vec::Zero(dimension)) : config.v0;
  }

  // Creates the body; called by the derived constructor once it knows mass and inertia.
  // The world's gravity must be set before, as addRigidBody copies it into the body.
  void CreateBody(double mass, const btVector3& local_inertia, const btTransform& start) {
    btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, &body_shape_, local_inertia);
    info.m_startWorldTransform = start;
    info.m_linearDamping = 0.0;  // damping is ours (a viscous force), not Bullet's
    info.m_angularDamping = 0.0;
    info.m_friction = 0.0;
    info.m_restitution = 0.0;
    body_ = std::make_unique<btRigidBody>(info);
    body_->setDamping(0.0, 0.0);
    body_->setActivationState(DISABLE_DEACTIVATION);  // never freeze a slow body
    body_->setCollisionFlags(body_->getCollisionFlags() |
                             btCollisionObject::CF_NO_CONTACT_RESPONSE);
    // Filter mask 0: the body never pairs with anything in the dynamics world.
    world_.addRigidBody(body_.get(), btBroadphaseProxy::DefaultFilter, 0);
  }

  virtual void ApplyGeneralizedForce(const Vec& force) = 0;
  virtual void ReadState() = 0;

  int dimension_;
  btDefaultCollisionConfiguration configuration_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btDiscreteDynamicsWorld world_;
  btSphereShape body_shape_;
  std::unique_ptr<btRigidBody> body_;
  Disturbance disturbance_;
  PlantState state_;
  long rejected_ = 0;
  double damping_ = 0.0;
  mutable ContactChecker contact_;
};

// planar_body (n = 2) and quadrotor (n = 3): M = m I, configuration = position.
class TranslationalPlant final : public BulletPlant {
 public:
  TranslationalPlant(const PlantConfig& config, int dimension, double gravity)
      : BulletPlant(config, dimension) {
    world_.setGravity(btVector3(0.0, 0.0, -gravity));
    btTransform start;
    start.setIdentity();
    start.setOrigin(ToBullet(state_.x));
    // Rotation is locked (angular factor 0), so the inertia only has to be valid.
    CreateBody(config.mass, btVector3(1.0, 1.0, 1.0), start);
    body_->setAngularFactor(btVector3(0.0, 0.0, 0.0));
    body_->setLinearFactor(dimension == 2 ? btVector3(1.0, 1.0, 0.0) : btVector3(1.0, 1.0, 1.0));
    body_->setFlags(0);  // no gyroscopic term: the body cannot turn
    body_->setLinearVelocity(ToBullet(state_.v));
  }

 private:
  void ApplyGeneralizedForce(const Vec& force) override {
    // Viscous damping from the velocity at the step's start (explicit in v).
    body_->applyCentralForce(ToBullet(Vec(force - damping_ * state_.v)));
  }

  void ReadState() override {
    const btVector3& p = body_->getCenterOfMassPosition();
    const btVector3& v = body_->getLinearVelocity();
    for (int i = 0; i < dimension_; ++i) {
      state_.x(i) = p[i];
      state_.v(i) = v[i];
    }
  }
};

// spacecraft (n = 3): rigid body, J = diag(inertia), q = Euler angles (see euler.cpp).
class Spacecraft final : public BulletPlant {
 public:
  Spacecraft(const PlantConfig& config, int dimension) : BulletPlant(config, dimension) {
    world_.setGravity(btVector3(0.0, 0.0, 0.0));
    const Eigen::Matrix3d r = EulerRotation(state_.x);
    btTransform start;
    start.setIdentity();
    start.setBasis(btMatrix3x3(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0),
                               r(2, 1), r(2, 2)));
    // The mass only matters for the (locked) translation.
    CreateBody(1.0, ToBullet(config.inertia), start);
    body_->setLinearFactor(btVector3(0.0, 0.0, 0.0));
    // Gyroscopic term: BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY (one Newton step of implicit
    // Euler on J w_dot + w x J w = 0 in the body frame). Without any flag Bullet keeps the
    // world angular velocity constant: |L| and E then stay exact, but the world vector L
    // turns (by 29 % in 20 s for J = diag(1.5, 1.2, 1.0), w = (0.4, 0.6, 0.5) rad/s). Measured
    // at dt = 1e-3 s over 20 s for that case: implicit (body or world) keeps L within 1.7e-4
    // relative and loses 3.1e-4 of E; explicit gains 3.2e-4 of E and is clamped by the
    // solver's m_maxGyroscopicForce. Dissipative and unclamped is the safer choice.
    body_->setFlags(BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
    inertia_ = config.inertia;
    const Eigen::Vector3d omega_body = EulerRateMatrix(state_.x) * state_.v;
    body_->setAngularVelocity(ToBullet(Eigen::Vector3d(r * omega_body)));
    ReadState();
  }

 private:
  void ApplyGeneralizedForce(const Vec& force) override {
    const Eigen::Matrix3d r = EulerRotation(state_.x);
    // Torque allocation: tau_body = J T(q) J^-1 tau, so that q_ddot = J^-1 tau + V_M(q, q_dot)
    // with V_M = -T^-1 (J^-1 (w x J w) + T_dot q_dot): each Euler-angle axis answers its own
    // command with authority 1/J_i (Assumption 2 holds with m = 1/max J everywhere). With the
    // generalized force of M = T^T J T instead (tau_body = T^-T tau), M^-1 = T^-1 J^-1 T^-T has
    // entries up to ~190 at the paper's q_d and Assumption 2 fails on its way there. |T_ij| <= 1,
    // so |tau_body| stays within max(J)/min(J) * sqrt(3) of |tau|.
    Eigen::Vector3d torque_body = AllocatedBodyTorque(inertia_, state_.x, force);
    const Eigen::Vector3d omega_body = EulerRateMatrix(state_.x) * Eigen::Vector3d(state_.v);
    torque_body -= damping_ * omega_body;
    // Exactly at the singularity the solve is not finite; apply nothing rather than NaN,
    // which would poison the Bullet state for good.
    if (!torque_body.allFinite()) return;
    body_->applyTorque(ToBullet(Eigen::Vector3d(r * torque_body)));
  }

  void ReadState() override {
    const btQuaternion o = body_->getOrientation();
    const Eigen::Matrix3d r =
        Eigen::Quaterniond(o.w(), o.x(), o.y(), o.z()).normalized().toRotationMatrix();
    const Vec q = UnwrapEuler(EulerFromRotation(r), state_.x);
    // Bullet's angular velocity is in the world frame.
    const Eigen::Vector3d omega_body = r.transpose() * ToEigen(body_->getAngularVelocity());
    state_.x = q;
    state_.v = InverseEulerRateMatrix(q) * omega_body;
  }

  Vec inertia_;  // principal moments J (kg m^2), for the torque allocation
};

}  // namespace

std::unique_ptr<Plant> MakePlant(const PlantConfig& config, int dimension) {
  const char* name = ToString(config.model);
  int expected = 0;
  switch (config.model) {
    case PlantModel::kPlanarBody:
      expected = 2;
      break;
    case PlantModel::kQuadrotor:
    case PlantModel::kSpacecraft:
      expected = 3;
      break;
  }
  if (expected == 0)
    Fail("plant model " + std::to_string(static_cast<int>(config.model)) + " is unknown");
  if (dimension != expected) {
    Fail(std::string("plant ") + name + " needs dimension " + std::to_string(expected) + ", got " +
         std::to_string(dimension));
  }
  if (!std::isfinite(config.damping) || config.damping < 0.0) {
    Fail("plant damping must be finite and >= 0, got " + Number(config.damping));
  }
  RequireVector(config.x0, dimension, "x0");
  if (config.v0.size() != 0) RequireVector(config.v0, dimension, "v0");

  if (config.model == PlantModel::kSpacecraft) {
    RequireVector(config.inertia, 3, "inertia");
    const Vec& j = config.inertia;
    for (int i = 0; i < 3; ++i) {
      if (!(j(i) > 0.0)) {
        Fail("plant inertia[" + std::to_string(i) + "] must be > 0 kg m^2, got " + Number(j(i)));
      }
    }
    // Principal moments of a real body obey the triangle inequality.
    for (int i = 0; i < 3; ++i) {
      const double others = j((i + 1) % 3) + j((i + 2) % 3);
      if (j(i) > others * (1.0 + 1e-12)) {
        Fail("plant inertia[" + std::to_string(i) + "] = " + Number(j(i)) +
             " kg m^2 exceeds the sum of the other two (" + Number(others) + "): not a rigid body");
      }
    }
    if (std::abs(std::cos(config.x0(2))) < 1e-9) {
      Fail("plant x0 psi = " + Number(config.x0(2)) +
           " rad is at the Euler-angle singularity psi = +-pi/2");
    }
    return std::make_unique<Spacecraft>(config, dimension);
  }

  if (!std::isfinite(config.mass) || !(config.mass > 0.0)) {
    Fail(std::string("plant mass of ") + name + " must be finite and > 0 kg, got " +
         Number(config.mass));
  }
  const double gravity = config.model == PlantModel::kQuadrotor ? kGravity : 0.0;
  return std::make_unique<TranslationalPlant>(config, dimension, gravity);
}

}  // namespace stt::plant
