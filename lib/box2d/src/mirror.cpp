// The Box2D mirror of a planar Model (mirror.hpp has the mapping of coordinates).
#include "mcop/box2d/mirror.hpp"

#include <box2d/box2d.h>

#include <cmath>
#include <sstream>

#include "mcop/algorithms/kinematics.hpp"
#include "mcop/multibody/data.hpp"

namespace mcop::box2d {

namespace {

constexpr double kTol = 1e-9;
constexpr uint16 kGroundBits = 0x0001;
constexpr uint16 kRobotBits = 0x0002;

b2Vec2 to2(const Vector3& v) { return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.z())); }
Vector3 to3(const b2Vec2& v) { return Vector3(v.x, 0.0, v.y); }

/// θ of a rotation about +y, R = R_y(θ) (R(0,2) = sin θ, R(0,0) = cos θ).
double pitchOf(const Matrix3& R) { return std::atan2(R(0, 2), R(0, 0)); }
Matrix3 rotY(double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Matrix3 R;
  R << c, 0, s, 0, 1, 0, -s, 0, c;
  return R;
}
bool isRotationAboutY(const Matrix3& R) { return std::abs(R(1, 1) - 1.0) < kTol; }

/// The link whose body a moving joint carries (the first Body frame on it).
std::string linkOf(const Model& m, int joint) {
  for (const auto& f : m.frames)
    if (f.type == FrameType::Body && f.parentJoint == joint) return f.name;
  return m.names[static_cast<std::size_t>(joint)];
}

}  // namespace

std::string notPlanarReason(const Model& model) {
  for (int i = 1; i < model.njoints; ++i) {
    const auto& j = model.joints[static_cast<std::size_t>(i)];
    const std::string name = "joint '" + model.names[static_cast<std::size_t>(i)] + "'";
    if (!isRotationAboutY(model.jointPlacements[static_cast<std::size_t>(i)].R))
      return name + " has a frame turned about an axis other than y";
    switch (j.type) {
      case JointType::FreeFlyer:
        return name + " is a free flyer (root free): Box2D mirrors planar models only (root fixed "
                      "or planar)";
      case JointType::Planar:
        if (model.parents[static_cast<std::size_t>(i)] != 0)
          return name + " is a planar joint below another joint (only a planar root is mirrored)";
        break;
      case JointType::Revolute:
      case JointType::RevoluteUnbounded:
        if (std::abs(std::abs(j.axis.y()) - 1.0) > kTol) {
          std::ostringstream os;
          os << name << " turns about (" << j.axis.x() << ", " << j.axis.y() << ", " << j.axis.z()
             << "), not about y";
          return os.str();
        }
        break;
      case JointType::Prismatic:
        if (std::abs(j.axis.y()) > kTol) {
          std::ostringstream os;
          os << name << " slides along (" << j.axis.x() << ", " << j.axis.y() << ", " << j.axis.z()
             << "), out of the x–z plane";
          return os.str();
        }
        break;
    }
  }
  return "";
}

namespace {

/// Contact listener: exact friction / restitution per contact frame (PreSolve), impulses on the
/// robot summed per frame (PostSolve: the step's accumulated impulses).
class Listener : public b2ContactListener {
 public:
  std::vector<ContactSpec>* specs = nullptr;
  float restitutionThreshold = 0.1f;
  std::vector<b2Vec2> impulses;
  std::vector<b2Vec2> points;
  std::vector<bool> active;

  /// Contact index of the robot fixture of a contact (−1 if neither is a contact circle), and
  /// whether it is fixture A.
  static int index(b2Contact* c, bool& isA) {
    const auto a = c->GetFixtureA()->GetUserData().pointer;
    const auto b = c->GetFixtureB()->GetUserData().pointer;
    if (a > 0) {
      isA = true;
      return static_cast<int>(a) - 1;
    }
    isA = false;
    return b > 0 ? static_cast<int>(b) - 1 : -1;
  }
  void PreSolve(b2Contact* c, const b2Manifold*) override {
    bool isA = false;
    const int k = index(c, isA);
    if (k < 0) return;
    const ContactSpec& s = (*specs)[static_cast<std::size_t>(k)];
    c->SetFriction(static_cast<float>(s.mu));
    c->SetRestitution(static_cast<float>(s.restitution));
    c->SetRestitutionThreshold(restitutionThreshold);
  }
  void PostSolve(b2Contact* c, const b2ContactImpulse* imp) override {
    bool isA = false;
    const int k = index(c, isA);
    if (k < 0) return;
    b2WorldManifold wm;
    c->GetWorldManifold(&wm);
    const b2Vec2 n = wm.normal;  // from A to B
    const b2Vec2 t = b2Cross(n, 1.0f);
    b2Vec2 P(0.0f, 0.0f);  // impulse on B
    bool any = false;
    for (int32 p = 0; p < imp->count; ++p) {
      P += imp->normalImpulses[p] * n + imp->tangentImpulses[p] * t;
      if (imp->normalImpulses[p] > 0.0f) any = true;
      points[static_cast<std::size_t>(k)] = wm.points[p];
    }
    if (isA) P = -P;
    impulses[static_cast<std::size_t>(k)] += P;
    if (any) active[static_cast<std::size_t>(k)] = true;
  }
  void clear() {
    for (auto& i : impulses) i.SetZero();
    for (std::size_t k = 0; k < active.size(); ++k) active[k] = false;
  }
};

}  // namespace

struct Mirror::Impl {
  std::shared_ptr<const Model> model;
  MirrorOptions opt;
  std::unique_ptr<Data> data;
  b2World world{b2Vec2(0.0f, 0.0f)};
  b2Body* ground = nullptr;
  std::vector<b2Body*> bodies;              ///< per joint (ground for the universe)
  std::vector<b2Joint*> joints;             ///< per joint (nullptr: universe, planar root)
  std::vector<double> placementAngle;       ///< Box2D angle of each joint placement (−θ_p)
  std::vector<std::string> links;
  std::vector<int> contactJoint;            ///< joint carrying each contact circle
  std::vector<Vector3> contactLocal;        ///< circle centre in that joint's frame
  Listener listener;
  MatrixX S;
  VectorX tau;
  long steps = 0;
  double lastDt = 1e-3;

  b2Body* body(int joint) const { return bodies[static_cast<std::size_t>(joint)]; }
  double angle(int joint) const { return joint == 0 ? 0.0 : body(joint)->GetAngle(); }
};

Mirror::Mirror(std::shared_ptr<const Model> model, const MirrorOptions& options,
               std::vector<std::string>* warnings)
    : impl_(std::make_unique<Impl>()) {
  Impl& I = *impl_;
  if (!model) throw MirrorError("Box2D mirror: no model");
  I.model = model;
  I.opt = options;
  const Model& m = *model;
  const std::string reason = notPlanarReason(m);
  if (!reason.empty())
    throw MirrorError("the model '" + m.name + "' is not planar: " + reason);
  if (!(options.dt > 0.0) || !std::isfinite(options.dt) || options.dt > 0.1)
    throw MirrorError("Box2D mirror: dt must be in (0, 0.1] s");
  if (options.velocityIterations < 1 || options.positionIterations < 0)
    throw MirrorError("Box2D mirror: velocity iterations ≥ 1 and position iterations ≥ 0");
  if (!(options.contactRadius > 0.0) || !std::isfinite(options.contactRadius))
    throw MirrorError("Box2D mirror: the contact radius must be positive");
  if (!std::isfinite(options.groundHeight))
    throw MirrorError("Box2D mirror: the ground height must be finite");
  for (const auto& c : options.contacts)
    if (!(c.mu >= 0.0) || !std::isfinite(c.mu) || !(c.restitution >= 0.0) || c.restitution > 1.0)
      throw MirrorError("Box2D mirror: contact '" + c.frame + "' needs μ ≥ 0 and e in [0, 1]");
  if (options.actuation.size() == 0) {
    I.S = MatrixX::Identity(m.nv, m.nv);
  } else {
    if (options.actuation.rows() != m.nv)
      throw MirrorError("Box2D mirror: the actuation matrix needs nv = " + std::to_string(m.nv) +
                        " rows");
    I.S = options.actuation;
  }
  I.tau = VectorX::Zero(m.nv);
  I.data = std::make_unique<Data>(m);

  I.world.SetGravity(b2Vec2(static_cast<float>(m.gravity[0]), static_cast<float>(m.gravity[2])));
  I.world.SetAllowSleeping(false);
  I.world.SetSubStepping(false);
  I.world.SetContinuousPhysics(false);
  I.world.SetWarmStarting(true);

  b2BodyDef gd;
  gd.type = b2_staticBody;
  I.ground = I.world.CreateBody(&gd);

  // Bodies at the neutral configuration (joints are defined there; reset() moves them).
  const VectorX q0 = VectorX::Zero(m.nq);
  VectorX qn = q0;
  for (int i = 1; i < m.njoints; ++i) {
    const auto& j = m.joints[static_cast<std::size_t>(i)];
    if (j.type == JointType::RevoluteUnbounded) qn[j.idx_q] = 1.0;
    if (j.type == JointType::Planar) qn[j.idx_q + 2] = 1.0;
  }
  forwardKinematics(m, *I.data, qn);

  I.bodies.assign(static_cast<std::size_t>(m.njoints), nullptr);
  I.joints.assign(static_cast<std::size_t>(m.njoints), nullptr);
  I.placementAngle.assign(static_cast<std::size_t>(m.njoints), 0.0);
  I.links.assign(static_cast<std::size_t>(m.njoints), "");
  I.bodies[0] = I.ground;
  I.links[0] = "universe";
  for (int i = 1; i < m.njoints; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    I.links[ui] = linkOf(m, i);
    const SE3& oMi = I.data->oMi[ui];
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position = to2(oMi.p);
    bd.angle = static_cast<float>(-pitchOf(oMi.R));
    bd.allowSleep = false;
    I.bodies[ui] = I.world.CreateBody(&bd);
    I.placementAngle[ui] = -pitchOf(m.jointPlacements[ui].R);
  }

  // Fixtures: contact circles (collide with the ground only, never with each other).
  I.listener.specs = &I.opt.contacts;
  I.listener.restitutionThreshold = static_cast<float>(options.restitutionThreshold);
  const std::size_t nc = options.contacts.size();
  I.listener.impulses.assign(nc, b2Vec2(0.0f, 0.0f));
  I.listener.points.assign(nc, b2Vec2(0.0f, 0.0f));
  I.listener.active.assign(nc, false);
  for (std::size_t k = 0; k < nc; ++k) {
    const auto& c = options.contacts[k];
    if (!m.existFrame(c.frame))
      throw MirrorError("Box2D mirror: no contact frame '" + c.frame + "' in the model");
    const Frame& f = m.frames[static_cast<std::size_t>(m.getFrameId(c.frame))];
    if (f.parentJoint == 0)
      throw MirrorError("Box2D mirror: contact frame '" + c.frame + "' is welded to the world");
    I.contactJoint.push_back(f.parentJoint);
    I.contactLocal.push_back(f.placement.p);
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(options.contactRadius);
    circle.m_p = to2(f.placement.p);
    b2FixtureDef fd;
    fd.shape = &circle;
    fd.density = 0.0f;
    fd.friction = static_cast<float>(c.mu);
    fd.restitution = static_cast<float>(c.restitution);
    fd.restitutionThreshold = static_cast<float>(options.restitutionThreshold);
    fd.filter.categoryBits = kRobotBits;
    fd.filter.maskBits = kGroundBits;
    fd.filter.groupIndex = -1;
    fd.userData.pointer = k + 1;
    I.body(f.parentJoint)->CreateFixture(&fd);
  }

  // Link collision shapes (optional): boxes, cylinders, spheres, capsules in the x–z plane.
  if (options.linkCollisions) {
    for (const auto& g : m.collisions) {
      if (g.parentJoint == 0) continue;
      const std::string where = "link '" + g.link + "'";
      if (g.shape == GeometryObject::Shape::Mesh) {
        if (warnings)
          warnings->push_back(where + ": a mesh collision shape cannot be represented in Box2D; "
                                      "not mirrored (the link does not collide)");
        continue;
      }
      b2FixtureDef fd;
      fd.density = 0.0f;
      fd.friction = 1.0f;
      fd.filter.categoryBits = kRobotBits;
      fd.filter.maskBits = kGroundBits;
      fd.filter.groupIndex = -1;
      const Vector3 axis = g.placement.R.col(2);  // local z of the shape
      const b2Vec2 centre = to2(g.placement.p);
      b2PolygonShape poly;
      b2CircleShape circle;
      const bool inPlane = isRotationAboutY(g.placement.R);
      switch (g.shape) {
        case GeometryObject::Shape::Sphere:
          circle.m_radius = static_cast<float>(g.size.x());
          circle.m_p = centre;
          fd.shape = &circle;
          break;
        case GeometryObject::Shape::Box: {
          // the x–z section of the box (its bounding rectangle when turned out of the plane)
          const Vector3 h = 0.5 * g.size;
          const Matrix3 A = g.placement.R.cwiseAbs();
          const double hx = (A * h).x(), hz = (A * h).z();
          if (!inPlane && warnings)
            warnings->push_back(where + ": a box turned out of the x–z plane is mirrored as its "
                                        "bounding rectangle");
          const double ang = inPlane ? -pitchOf(g.placement.R) : 0.0;
          const double bx = inPlane ? h.x() : hx, bz = inPlane ? h.z() : hz;
          poly.SetAsBox(static_cast<float>(bx), static_cast<float>(bz), centre,
                        static_cast<float>(ang));
          fd.shape = &poly;
          break;
        }
        case GeometryObject::Shape::Cylinder:
        case GeometryObject::Shape::Capsule: {
          const double r = g.size.x(), len = g.size.y();
          if (std::abs(axis.y()) > 1.0 - 1e-9) {  // along y: a disc in the plane
            circle.m_radius = static_cast<float>(r);
            circle.m_p = centre;
            fd.shape = &circle;
          } else {
            const double ang = std::atan2(axis.z(), axis.x());  // direction of the axis in x–z
            const double half = 0.5 * len * std::hypot(axis.x(), axis.z()) +
                                (g.shape == GeometryObject::Shape::Capsule ? r : 0.0);
            poly.SetAsBox(static_cast<float>(half), static_cast<float>(r), centre,
                          static_cast<float>(ang));
            fd.shape = &poly;
          }
          break;
        }
        case GeometryObject::Shape::Mesh: break;
      }
      I.body(g.parentJoint)->CreateFixture(&fd);
    }
  }

  // Mass data after the fixtures (CreateFixture resets it). b2MassData::I is about the body
  // origin: I_yy(com) + m (cx² + cz²).
  for (int i = 1; i < m.njoints; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const Inertia& in = m.inertias[ui];
    double scale = 1.0;
    for (const auto& [link, s] : options.massScale)
      if (link == I.links[ui]) scale = s;
    const std::string who = "link '" + I.links[ui] + "' (moved by joint '" + m.names[ui] + "')";
    if (!(in.mass > 0.0))
      throw MirrorError("Box2D mirror: " + who +
                        " has no mass; Box2D would make it 1 kg. Give it an <inertial> or join it "
                        "to its parent with a fixed joint");
    if (!(in.inertia(1, 1) > 0.0))
      throw MirrorError("Box2D mirror: " + who + " has no rotational inertia about y");
    b2MassData md;
    md.mass = static_cast<float>(scale * in.mass);
    md.center = to2(in.lever);
    md.I = static_cast<float>(scale * (in.inertia(1, 1) + in.mass * (in.lever.x() * in.lever.x() +
                                                                     in.lever.z() * in.lever.z())));
    I.bodies[ui]->SetMassData(&md);
  }

  // Joints, defined at the neutral configuration.
  for (int i = 1; i < m.njoints; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const auto& j = m.joints[ui];
    const int parent = m.parents[ui];
    const SE3& P = m.jointPlacements[ui];
    b2Body* A = I.body(parent);
    b2Body* B = I.bodies[ui];
    const auto lo = m.lowerPositionLimit, hi = m.upperPositionLimit;
    switch (j.type) {
      case JointType::Planar: break;  // a free body
      case JointType::Revolute:
      case JointType::RevoluteUnbounded: {
        b2RevoluteJointDef d;
        d.bodyA = A;
        d.bodyB = B;
        d.localAnchorA = to2(P.p);
        d.localAnchorB.SetZero();
        d.referenceAngle = static_cast<float>(I.placementAngle[ui]);
        d.collideConnected = false;
        if (options.jointLimits && j.type == JointType::Revolute) {
          // Box2D's angle is −s q: the limits negate (and swap when s = +1)
          const double s = j.axis.y() > 0 ? 1.0 : -1.0;
          const double a = -s * lo[j.idx_q], b = -s * hi[j.idx_q];
          d.enableLimit = true;
          d.lowerAngle = static_cast<float>(std::min(a, b));
          d.upperAngle = static_cast<float>(std::max(a, b));
        }
        I.joints[ui] = I.world.CreateJoint(&d);
        break;
      }
      case JointType::Prismatic: {
        b2PrismaticJointDef d;
        d.bodyA = A;
        d.bodyB = B;
        d.localAnchorA = to2(P.p);
        d.localAnchorB.SetZero();
        b2Vec2 ax = to2(P.R * j.axis);
        ax.Normalize();
        d.localAxisA = ax;
        d.referenceAngle = static_cast<float>(I.placementAngle[ui]);
        d.collideConnected = false;
        if (options.jointLimits) {
          d.enableLimit = true;
          d.lowerTranslation = static_cast<float>(lo[j.idx_q]);
          d.upperTranslation = static_cast<float>(hi[j.idx_q]);
        }
        I.joints[ui] = I.world.CreateJoint(&d);
        break;
      }
      case JointType::FreeFlyer: break;  // refused above
    }
  }

  // Loop closures: a revolute joint between the bodies of the two frames, anchored at each frame
  // (the anchors meet when reset() puts the bodies at an assembled configuration).
  for (const auto& [fa, fb] : options.loops) {
    for (const std::string* f : {&fa, &fb})
      if (!m.existFrame(*f)) throw MirrorError("Box2D mirror: no loop frame '" + *f + "' in the model");
    const Frame& a = m.frames[static_cast<std::size_t>(m.getFrameId(fa))];
    const Frame& b = m.frames[static_cast<std::size_t>(m.getFrameId(fb))];
    if (a.parentJoint == b.parentJoint)
      throw MirrorError("Box2D mirror: loop '" + fa + "' – '" + fb + "' joins a body to itself");
    b2RevoluteJointDef d;
    d.bodyA = I.body(a.parentJoint);
    d.bodyB = I.body(b.parentJoint);
    d.localAnchorA = to2(a.placement.p);
    d.localAnchorB = to2(b.placement.p);
    d.collideConnected = false;
    I.world.CreateJoint(&d);
  }

  // The ground: a static box whose skin-inflated surface is where a circle centre touches at
  // groundHeight (box top = groundHeight − radius − b2_polygonRadius).
  if (options.ground) {
    const double top = options.groundHeight - options.contactRadius - b2_polygonRadius;
    b2PolygonShape box;
    box.SetAsBox(1000.0f, 1.0f, b2Vec2(0.0f, static_cast<float>(top - 1.0)), 0.0f);
    b2FixtureDef fd;
    fd.shape = &box;
    fd.friction = options.contacts.empty() ? 1.0f : static_cast<float>(options.contacts[0].mu);
    fd.filter.categoryBits = kGroundBits;
    fd.filter.maskBits = kRobotBits;
    I.ground->CreateFixture(&fd);
  }
  I.world.SetContactListener(&I.listener);
  reset([&] {
    VectorX x = VectorX::Zero(m.nq + m.nv);
    x.head(m.nq) = qn;
    return x;
  }());
}

Mirror::~Mirror() = default;

int Mirror::nq() const { return impl_->model->nq; }
int Mirror::nv() const { return impl_->model->nv; }
int Mirror::nu() const { return static_cast<int>(impl_->S.cols()); }
double Mirror::dt() const { return impl_->opt.dt; }
long Mirror::steps() const { return impl_->steps; }
const Model& Mirror::model() const { return *impl_->model; }
const MirrorOptions& Mirror::options() const { return impl_->opt; }
const std::vector<std::string>& Mirror::bodyLinks() const { return impl_->links; }

void Mirror::reset(RefConstVector x) {
  Impl& I = *impl_;
  const Model& m = *I.model;
  if (x.size() != m.nq + m.nv)
    throw Error("Box2D mirror: the state needs nq + nv = " + std::to_string(m.nq + m.nv) +
                " entries, got " + std::to_string(x.size()));
  if (!x.allFinite()) throw Error("Box2D mirror: the state is not finite");
  forwardKinematics(m, *I.data, x.head(m.nq), x.tail(m.nv));
  // Box2D angles accumulated along the tree (unwrapped, as our joint angles are).
  std::vector<double> phi(static_cast<std::size_t>(m.njoints), 0.0);
  for (int i = 1; i < m.njoints; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const auto& j = m.joints[ui];
    double a = phi[static_cast<std::size_t>(m.parents[ui])] + I.placementAngle[ui];
    const double s = j.axis.y() > 0 ? 1.0 : -1.0;
    switch (j.type) {
      case JointType::Revolute: a += -s * x[j.idx_q]; break;
      case JointType::RevoluteUnbounded: a += -s * std::atan2(x[j.idx_q + 1], x[j.idx_q]); break;
      case JointType::Planar: a += -std::atan2(x[j.idx_q + 3], x[j.idx_q + 2]); break;
      default: break;
    }
    phi[ui] = a;
    const SE3& oMi = I.data->oMi[ui];
    const Vector6& vb = I.data->v[ui];  // [v; ω] of the body origin, body axes
    const Vector3 vcom = oMi.R * (vb.head<3>() + vb.tail<3>().cross(m.inertias[ui].lever));
    const double wy = (oMi.R * vb.tail<3>()).y();
    b2Body* b = I.bodies[ui];
    b->SetTransform(to2(oMi.p), static_cast<float>(a));
    b->SetLinearVelocity(to2(vcom));
    b->SetAngularVelocity(static_cast<float>(-wy));
    b->SetAwake(true);
  }
  I.listener.clear();
  I.steps = 0;
  I.lastDt = I.opt.dt;
}

VectorX Mirror::state() const {
  const Impl& I = *impl_;
  const Model& m = *I.model;
  VectorX x(m.nq + m.nv);
  auto q = x.head(m.nq);
  auto v = x.tail(m.nv);
  for (int i = 1; i < m.njoints; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const auto& j = m.joints[ui];
    const int parent = m.parents[ui];
    const b2Body* A = I.body(parent);
    const b2Body* B = I.bodies[ui];
    const double s = j.axis.y() > 0 ? 1.0 : -1.0;
    const double rel = B->GetAngle() - I.angle(parent) - I.placementAngle[ui];
    const double wrel = B->GetAngularVelocity() - A->GetAngularVelocity();
    switch (j.type) {
      case JointType::Revolute:
        q[j.idx_q] = -s * rel;
        v[j.idx_v] = -s * wrel;
        break;
      case JointType::RevoluteUnbounded:
        q[j.idx_q] = std::cos(-s * rel);
        q[j.idx_q + 1] = std::sin(-s * rel);
        v[j.idx_v] = -s * wrel;
        break;
      case JointType::Prismatic: {
        const auto* pj = static_cast<const b2PrismaticJoint*>(I.joints[ui]);
        q[j.idx_q] = pj->GetJointTranslation();
        v[j.idx_v] = pj->GetJointSpeed();
        break;
      }
      case JointType::Planar: {
        // origin in the placement frame P: p = P.p + P.R (x, 0, z); θ = −(φ − φ_P)
        const SE3& P = m.jointPlacements[ui];
        const Vector3 p = P.R.transpose() * (to3(B->GetPosition()) - P.p);
        const double theta = -rel;
        q[j.idx_q] = p.x();
        q[j.idx_q + 1] = p.z();
        q[j.idx_q + 2] = std::cos(theta);
        q[j.idx_q + 3] = std::sin(theta);
        // origin velocity in the root's local axes (R = R_y(−φ))
        const Vector3 vo = to3(B->GetLinearVelocityFromLocalPoint(b2Vec2(0.0f, 0.0f)));
        const Vector3 vl = rotY(-static_cast<double>(B->GetAngle())).transpose() * vo;
        v[j.idx_v] = vl.x();
        v[j.idx_v + 1] = vl.z();
        v[j.idx_v + 2] = -B->GetAngularVelocity();
        break;
      }
      case JointType::FreeFlyer: break;
    }
  }
  return x;
}

void Mirror::step(RefConstVector u) { stepControl(u, impl_->opt.dt); }

void Mirror::stepControl(RefConstVector u, double dt) {
  Impl& I = *impl_;
  if (u.size() != I.S.cols())
    throw Error("Box2D mirror: the control needs nu = " + std::to_string(I.S.cols()) +
                " entries, got " + std::to_string(u.size()));
  I.tau.noalias() = I.S * u;
  stepTau(I.tau, dt);
}

void Mirror::stepTau(RefConstVector tau, double dt) {
  Impl& I = *impl_;
  const Model& m = *I.model;
  if (tau.size() != m.nv)
    throw Error("Box2D mirror: τ needs nv = " + std::to_string(m.nv) + " entries");
  if (!tau.allFinite()) throw Error("Box2D mirror: τ is not finite");
  // Generalised forces as body forces (Box2D has no joint-torque input and clears forces after
  // each step): equal and opposite torques on the two bodies of a revolute joint, equal and
  // opposite forces at one point for a prismatic joint, a wrench on a planar root.
  for (int i = 1; i < m.njoints; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const auto& j = m.joints[ui];
    b2Body* A = I.body(m.parents[ui]);
    b2Body* B = I.bodies[ui];
    const bool parentMoves = m.parents[ui] != 0;
    switch (j.type) {
      case JointType::Revolute:
      case JointType::RevoluteUnbounded: {
        const double s = j.axis.y() > 0 ? 1.0 : -1.0;
        const float t = static_cast<float>(-s * tau[j.idx_v]);
        B->ApplyTorque(t, true);
        if (parentMoves) A->ApplyTorque(-t, true);
        break;
      }
      case JointType::Prismatic: {
        const auto* pj = static_cast<const b2PrismaticJoint*>(I.joints[ui]);
        const b2Vec2 axis = A->GetWorldVector(pj->GetLocalAxisA());
        const b2Vec2 f = static_cast<float>(tau[j.idx_v]) * axis;
        const b2Vec2 at = B->GetPosition();
        B->ApplyForce(f, at, true);
        if (parentMoves) A->ApplyForce(-f, at, true);
        break;
      }
      case JointType::Planar: {
        const Matrix3 R = rotY(-static_cast<double>(B->GetAngle()));
        const Vector3 f = R * Vector3(tau[j.idx_v], 0.0, tau[j.idx_v + 1]);
        B->ApplyForce(to2(f), B->GetPosition(), true);
        B->ApplyTorque(static_cast<float>(-tau[j.idx_v + 2]), true);
        break;
      }
      case JointType::FreeFlyer: break;
    }
  }
  I.listener.clear();
  const double h = dt > 0.0 ? dt : I.opt.dt;
  I.lastDt = h;
  I.world.Step(static_cast<float>(h), I.opt.velocityIterations, I.opt.positionIterations);
  ++I.steps;
}

Vector3 Mirror::bodyPoint(int joint, const Vector3& local) const {
  const Impl& I = *impl_;
  if (joint < 0 || joint >= I.model->njoints) throw Error("Box2D mirror: no joint " + std::to_string(joint));
  Vector3 p = to3(I.body(joint)->GetWorldPoint(to2(local)));
  p.y() = local.y();
  return p;
}

void Mirror::push(const std::string& link, const Vector3& impulse) {
  Impl& I = *impl_;
  const Model& m = *I.model;
  int joint = -1;
  for (const auto& f : m.frames)
    if (f.type == FrameType::Body && f.name == link) joint = f.parentJoint;
  if (joint < 0) throw Error("Box2D mirror: no link '" + link + "'");
  if (joint == 0) throw Error("Box2D mirror: link '" + link + "' is welded to the world");
  if (!impulse.allFinite()) throw Error("Box2D mirror: the push is not finite");
  I.body(joint)->ApplyLinearImpulseToCenter(to2(impulse), true);
}

std::vector<Vector3> Mirror::lastImpulses() const {
  std::vector<Vector3> out;
  for (const auto& p : impl_->listener.impulses) out.push_back(to3(p));
  return out;
}

std::vector<bool> Mirror::lastActive() const { return impl_->listener.active; }

std::vector<mpc::ContactForceSample> Mirror::contactForces() const {
  const Impl& I = *impl_;
  std::vector<mpc::ContactForceSample> out;
  for (std::size_t k = 0; k < I.opt.contacts.size(); ++k) {
    mpc::ContactForceSample s;
    s.frame = I.opt.contacts[k].frame;
    s.active = I.listener.active[k];
    s.force = to3(I.listener.impulses[k]) / I.lastDt;
    const b2Body* b = I.body(I.contactJoint[k]);
    s.point = to3(b->GetWorldPoint(to2(I.contactLocal[k])));
    out.push_back(s);
  }
  return out;
}

}  // namespace mcop::box2d
