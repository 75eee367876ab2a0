#include "mcop/contact/contact_model.hpp"

#include <cmath>

#include "mcop/error.hpp"

namespace mcop {

const char* contactTypeName(ContactType t) {
  switch (t) {
    case ContactType::Planar: return "planar";
    case ContactType::Point3D: return "3d";
    case ContactType::Flat6D: return "6d";
  }
  return "?";
}

ContactType parseContactType(const std::string& name) {
  if (name == "planar") return ContactType::Planar;
  if (name == "3d" || name == "3D" || name == "point") return ContactType::Point3D;
  if (name == "6d" || name == "6D" || name == "flat") return ContactType::Flat6D;
  throw Error("unknown contact type '" + name + "' (expected planar, 3d or 6d)");
}

namespace {
void requireFrame(const Model& model, const std::string& frame, const char* what) {
  if (!model.existFrame(frame)) {
    std::string known;
    for (const Frame& f : model.frames)
      if (f.type == FrameType::Body || f.type == FrameType::Op)
        known += (known.empty() ? "" : ", ") + f.name;
    throw Error(std::string(what) + " frame '" + frame + "' does not exist (frames: " + known + ")");
  }
}
}  // namespace

namespace {
// The part of a contact or loop that one frame gives: its frame, joint and placement, and the
// Baumgarte gains (checked; `what` names the constraint in the message).
RigidContact onFrame(const Model& model, const std::string& frame, ContactType type, double kp, double kd,
                     const std::string& what) {
  if (!(kp >= 0.0) || !(kd >= 0.0) || !std::isfinite(kp) || !std::isfinite(kd))
    throw Error(what + ": Baumgarte gains must be finite and non-negative");
  RigidContact c;
  c.frameName = frame;
  c.type = type;
  c.frame = model.getFrameId(frame);
  c.joint = model.frames[static_cast<std::size_t>(c.frame)].parentJoint;
  c.placement = model.frames[static_cast<std::size_t>(c.frame)].placement;
  c.kp = kp;
  c.kd = kd;
  return c;
}
}  // namespace

RigidContact makeContact(const Model& model, const std::string& frame, ContactType type, double kp,
                         double kd) {
  requireFrame(model, frame, "contact");
  RigidContact c = onFrame(model, frame, type, kp, kd, "contact '" + frame + "'");
  if (c.joint == 0)
    throw Error("contact frame '" + frame +
                "' is attached to the fixed world: it cannot move, so it cannot be a contact");
  return c;
}

RigidContact makeLoop(const Model& model, const std::string& frameA, const std::string& frameB,
                      ContactType type, double kp, double kd) {
  requireFrame(model, frameA, "loop");
  requireFrame(model, frameB, "loop");
  const std::string name = "loop '" + frameA + "' – '" + frameB + "'";
  if (type == ContactType::Flat6D)
    throw Error(name + ": a loop closure joins two points (planar or 3d), not 6d");
  if (frameA == frameB) throw Error("loop '" + frameA + "': the two frames must differ");
  RigidContact c = onFrame(model, frameA, type, kp, kd, name);
  const RigidContact b = onFrame(model, frameB, type, kp, kd, name);
  c.frame2Name = frameB;
  c.frame2 = b.frame;
  c.joint2 = b.joint;
  c.placement2 = b.placement;
  c.hasReference = true;  // offset 0: the points coincide
  if (c.joint == c.joint2) throw Error(name + ": both frames are on one body, so nothing closes");
  if (c.joint == 0 && c.joint2 == 0) throw Error(name + ": both frames are fixed to the world");
  return c;
}

void setContactReferences(const Model&, const Data& data, std::vector<RigidContact>& contacts) {
  for (RigidContact& c : contacts) {
    c.reference = data.oMi[c.joint] * c.placement;
    if (c.isLoop()) c.reference = SE3(Matrix3::Identity(), c.reference.p - (data.oMi[c.joint2] * c.placement2).p);
    c.hasReference = true;
  }
}

const SE3& ContactData::reference(std::size_t c, const RigidContact& k, const SE3& oMf) {
  if (k.hasReference) return k.reference;
  if (!referenceCaptured[c]) {
    references[c] = oMf;
    referenceCaptured[c] = 1;
  }
  return references[c];
}

ContactData::ContactData(const Model& model, const std::vector<RigidContact>& contacts) {
  for (const RigidContact& c : contacts) {
    rowOffset.push_back(nc);
    nc += c.dim();
  }
  const int nv = model.nv;
  Jc = MatrixX::Zero(nc, nv);
  gamma = VectorX::Zero(nc);
  MinvJt = MatrixX::Zero(nv, nc);
  S = MatrixX::Zero(nc, nc);
  // Sizes the factor and defines its status (Eigen leaves it uninitialised until compute()).
  llt.compute(MatrixX::Identity(nc, nc));
  lambda = VectorX::Zero(nc);
  ddq = VectorX::Zero(nv);
  ddq_free = VectorX::Zero(nv);
  vplus = VectorX::Zero(nv);
  impulse = VectorX::Zero(nc);
  ddq_dq = MatrixX::Zero(nv, nv);
  ddq_dv = MatrixX::Zero(nv, nv);
  ddq_dtau = MatrixX::Zero(nv, nv);
  dlambda_dq = MatrixX::Zero(nc, nv);
  dlambda_dv = MatrixX::Zero(nc, nv);
  dlambda_dtau = MatrixX::Zero(nc, nv);
  dvplus_dq = MatrixX::Zero(nv, nv);
  dvplus_dvminus = MatrixX::Zero(nv, nv);
  dimpulse_dq = MatrixX::Zero(nc, nv);
  dimpulse_dvminus = MatrixX::Zero(nc, nv);
  Jframe = Matrix6X::Zero(6, nv);
  Jframe2 = Matrix6X::Zero(6, nv);
  da_dq = MatrixX::Zero(nc, nv);
  da_dv = MatrixX::Zero(nc, nv);
  Y = MatrixX::Zero(nv, nv);
  tmp_nc_nv = MatrixX::Zero(nc, nv);
  fext.assign(static_cast<std::size_t>(model.njoints), Vector6::Zero());
  references.assign(contacts.size(), SE3());
  referenceCaptured.assign(contacts.size(), 0);
  zero_nv = VectorX::Zero(nv);
  tmp_nv = VectorX::Zero(nv);
  tmp_nc = VectorX::Zero(nc);
}

}  // namespace mcop
