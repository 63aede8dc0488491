#include "stt/plant/diff_drive_robot.hpp"

#include <btBulletCollisionCommon.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "stt/demand.hpp"

namespace stt::plant {
namespace {

constexpr double kGravity = 9.81;  // m/s^2

double Toward(double value, double target, double step) {
  return value + std::clamp(target - value, -step, step);
}

}  // namespace

struct DiffDriveRobot::Impl {
  explicit Impl(const DiffDriveRobotParameters& p, const UnicyclePose& pose)
      : params(p),
        dispatcher(&configuration),
        world(&dispatcher, &broadphase, &solver, &configuration),
        ground_shape(btVector3(0, 0, 1), 0),
        chassis_box(btVector3(p.chassis_length / 2, p.chassis_width / 2, p.chassis_height / 2)),
        caster_shape(p.wheel_radius - p.chassis_height / 2),
        wheel_shape(btVector3(p.wheel_radius, 0.015, p.wheel_radius)) {
    if (!(p.wheel_radius > p.chassis_height / 2)) {
      throw std::invalid_argument("diff-drive robot: wheel_radius must exceed chassis_height / 2");
    }
    world.setGravity(btVector3(0, 0, -kGravity));
    // Ground.
    ground = MakeBody(0.0, &ground_shape, btTransform::getIdentity(), 1.0);
    // Chassis: box at the axle height plus a frictionless caster ball behind it.
    chassis_shape.addChildShape(btTransform::getIdentity(), &chassis_box);
    btTransform caster_at = btTransform::getIdentity();
    caster_at.setOrigin(btVector3(-0.4 * p.chassis_length, 0, -p.chassis_height / 2));
    chassis_shape.addChildShape(caster_at, &caster_shape);
    const btQuaternion heading(btVector3(0, 0, 1), pose.theta);
    btTransform chassis_at(heading, btVector3(pose.x, pose.y, p.wheel_radius));
    chassis = MakeBody(p.chassis_mass, &chassis_shape, chassis_at, 0.0);
    // Wheels (cylinder axis = body y) on hinges about the body y axis.
    for (int side = 0; side < 2; ++side) {
      const double y = (side == 0 ? 1.0 : -1.0) * p.track_width / 2;  // 0: left, 1: right
      btTransform wheel_at =
          chassis_at * btTransform(btQuaternion::getIdentity(), btVector3(0, y, 0));
      wheels[side] = MakeBody(p.wheel_mass, &wheel_shape, wheel_at, p.wheel_friction);
      wheels[side]->setRollingFriction(0.0);
      hinges[side] = std::make_unique<btHingeConstraint>(*chassis, *wheels[side],
                                                         btVector3(0, y, 0), btVector3(0, 0, 0),
                                                         btVector3(0, 1, 0), btVector3(0, 1, 0));
      world.addConstraint(hinges[side].get(), true);
    }
    // Contact test world: the chassis box against the obstacles.
    touch_dispatcher = std::make_unique<btCollisionDispatcher>(&touch_configuration);
    touch_world = std::make_unique<btCollisionWorld>(touch_dispatcher.get(), &touch_broadphase,
                                                     &touch_configuration);
    touch_chassis.setCollisionShape(&chassis_box);
    touch_world->addCollisionObject(&touch_chassis);
  }

  ~Impl() {
    for (auto& h : hinges) world.removeConstraint(h.get());
    for (auto& b : bodies) world.removeRigidBody(b.get());
    for (auto& o : touch_balls) touch_world->removeCollisionObject(o.get());
    touch_world->removeCollisionObject(&touch_chassis);
  }

  btRigidBody* MakeBody(double mass, btCollisionShape* shape, const btTransform& at,
                        double friction) {
    btVector3 inertia(0, 0, 0);
    if (mass > 0.0) shape->calculateLocalInertia(mass, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape, inertia);
    info.m_startWorldTransform = at;
    info.m_friction = friction;
    auto body = std::make_unique<btRigidBody>(info);
    body->setActivationState(DISABLE_DEACTIVATION);
    world.addRigidBody(body.get());
    bodies.push_back(std::move(body));
    return bodies.back().get();
  }

  void Step(const UnicycleTwist& command) {
    const double dt = params.physics_dt;
    const double half = params.track_width / 2;
    const double target[2] = {(command.v - command.omega * half) / params.wheel_radius,
                              (command.v + command.omega * half) / params.wheel_radius};
    for (int side = 0; side < 2; ++side) {
      // Velocity controller: ramped target (acceleration limit), impulse limit (torque limit).
      wheel_rate[side] = Toward(wheel_rate[side], target[side], params.wheel_accel_max * dt);
      // A wheel rolling forward turns about the chassis' +y; Bullet's hinge motor velocity is
      // that of A relative to B about the axis, hence the sign (checked by the robot's tests).
      hinges[side]->enableAngularMotor(true, -wheel_rate[side], params.wheel_torque_max * dt);
    }
    world.stepSimulation(dt, 0);
  }

  DiffDriveRobotParameters params;
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world;
  btStaticPlaneShape ground_shape;
  btBoxShape chassis_box;
  btSphereShape caster_shape;
  btCylinderShape wheel_shape;
  btCompoundShape chassis_shape;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  btRigidBody* ground = nullptr;
  btRigidBody* chassis = nullptr;
  btRigidBody* wheels[2] = {nullptr, nullptr};
  std::unique_ptr<btHingeConstraint> hinges[2];
  double wheel_rate[2] = {0.0, 0.0};  // rad/s, ramped targets
  // Contact test.
  btDefaultCollisionConfiguration touch_configuration;
  std::unique_ptr<btCollisionDispatcher> touch_dispatcher;
  btDbvtBroadphase touch_broadphase;
  std::unique_ptr<btCollisionWorld> touch_world;
  btCollisionObject touch_chassis;
  std::vector<std::unique_ptr<btSphereShape>> touch_shapes;
  std::vector<std::unique_ptr<btCollisionObject>> touch_balls;
};

DiffDriveRobot::DiffDriveRobot(const DiffDriveRobotParameters& p, const UnicyclePose& pose)
    : impl_(std::make_unique<Impl>(p, pose)) {}
DiffDriveRobot::~DiffDriveRobot() = default;

void DiffDriveRobot::step(const UnicycleTwist& command, double duration_s) {
  const auto steps = static_cast<long>(std::llround(duration_s / impl_->params.physics_dt));
  for (long i = 0; i < steps; ++i) impl_->Step(command);
}

UnicyclePose DiffDriveRobot::pose() const {
  const btTransform& t = impl_->chassis->getWorldTransform();
  const btVector3 forward = t.getBasis() * btVector3(1, 0, 0);
  return UnicyclePose{t.getOrigin().x(), t.getOrigin().y(), std::atan2(forward.y(), forward.x())};
}

UnicycleTwist DiffDriveRobot::twist() const {
  const btTransform& t = impl_->chassis->getWorldTransform();
  const btVector3 forward = t.getBasis() * btVector3(1, 0, 0);
  const btVector3 v = impl_->chassis->getLinearVelocity();
  return UnicycleTwist{v.x() * forward.x() + v.y() * forward.y(),
                       impl_->chassis->getAngularVelocity().z()};
}

bool DiffDriveRobot::chassis_touches(const std::vector<Ball>& balls) const {
  Impl& m = *impl_;
  m.touch_chassis.setWorldTransform(m.chassis->getWorldTransform());
  const double z = m.chassis->getWorldTransform().getOrigin().z();
  struct Touch : public btCollisionWorld::ContactResultCallback {
    bool touching = false;
    btScalar addSingleResult(btManifoldPoint& point, const btCollisionObjectWrapper*, int, int,
                             const btCollisionObjectWrapper*, int, int) override {
      if (point.getDistance() <= 0.0) touching = true;
      return 0.0;
    }
  };
  for (std::size_t j = 0; j < balls.size(); ++j) {
    STT_DEMAND(balls[j].center.size() == 2);
    if (j >= m.touch_balls.size()) {
      m.touch_shapes.push_back(std::make_unique<btSphereShape>(1.0));
      m.touch_balls.push_back(std::make_unique<btCollisionObject>());
      m.touch_balls.back()->setCollisionShape(m.touch_shapes.back().get());
      m.touch_world->addCollisionObject(m.touch_balls.back().get());
    }
    m.touch_shapes[j]->setUnscaledRadius(balls[j].radius);
    btTransform at = btTransform::getIdentity();
    at.setOrigin(btVector3(balls[j].center[0], balls[j].center[1], z));
    m.touch_balls[j]->setWorldTransform(at);
    Touch touch;
    m.touch_world->contactPairTest(&m.touch_chassis, m.touch_balls[j].get(), touch);
    if (touch.touching) return true;
  }
  return false;
}

}  // namespace stt::plant
