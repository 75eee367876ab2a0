#pragma once
/// \file contact_model.hpp
/// Rigid contacts attached to frames, and the workspace of the contact dynamics.
#include <Eigen/Cholesky>
#include <algorithm>
#include <string>
#include <vector>

#include "mcop/algorithms/rnea_derivatives.hpp"
#include "mcop/multibody/data.hpp"

namespace mcop {

/// Kinds of rigid contact and the frame their rows and forces are expressed in.
enum class ContactType {
  Planar,   ///< 2 rows: x and z of the point's acceleration / force, world axes (planar models)
  Point3D,  ///< 3 rows: point acceleration / force in LOCAL_WORLD_ALIGNED (world axes at the point)
  Flat6D    ///< 6 rows: spatial acceleration / wrench [force; torque] in the LOCAL contact frame
};
/// "planar", "3d", "6d"; parse throws mcop::Error on anything else.
const char* contactTypeName(ContactType t);
ContactType parseContactType(const std::string& name);

/// A rigid contact of a frame with the environment. The constraint on the acceleration is
///   a_c + kd · vel_c + kp · err_c = 0
/// (Baumgarte stabilisation, gains default 0), with a_c the contact-point classical acceleration
/// (Point3D / Planar: a_lin + ω × v_lin) or spatial acceleration (Flat6D), vel_c the contact
/// velocity and err_c the position error to `reference` (Point3D / Planar: p − p_ref in world
/// axes; Flat6D: log6(refᵀ oMf), local).
///
/// A **loop closure** (`isLoop()`) joins frame A (`frame`) to frame B (`frame2`) of the same robot
/// instead of to the environment, the notes' equality constraint J_e λ_e: the same rows with
/// a_c = a_A − a_B (classical accelerations of the two points, world axes), vel_c = v_A − v_B and
/// err_c = (p_A − p_B) − reference.p (makeLoop sets the reference offset to 0: the two points
/// coincide, as a joint's would). Its force λ acts on A and −λ on B (action and reaction inside
/// the mechanism). Planar and Point3D only: a point-on-point loop is a revolute joint in the plane,
/// a spherical joint in 3D.
struct RigidContact {
  std::string frameName;
  ContactType type = ContactType::Point3D;
  int frame = 0;          ///< frame index in the model
  int joint = 0;          ///< joint carrying the frame
  SE3 placement;          ///< frame placement in that joint's frame
  double kp = 0.0;        ///< Baumgarte position gain (1/s²)
  double kd = 0.0;        ///< Baumgarte velocity gain (1/s)
  /// Reference placement of the frame. Unless `hasReference`, the contact's ContactData captures
  /// the frame's placement at the first evaluation (when the contact is made) and keeps it.
  SE3 reference;
  bool hasReference = false;
  /// Loop closures: the second frame (−1: a contact with the environment).
  std::string frame2Name;
  int frame2 = -1;
  int joint2 = 0;
  SE3 placement2;
  bool isLoop() const { return frame2 >= 0; }
  int dim() const { return type == ContactType::Planar ? 2 : type == ContactType::Point3D ? 3 : 6; }
};

/// A contact on frame `frame` of `model`. Throws mcop::Error if the frame does not exist or is
/// attached to the fixed world (it could never move, so the constraint would be empty).
RigidContact makeContact(const Model& model, const std::string& frame, ContactType type,
                         double kp = 0.0, double kd = 0.0);
/// A loop closure between frames `frameA` and `frameB` of `model` (type Planar or Point3D). Throws
/// mcop::Error for a missing frame, the same frame twice, two frames on one body (the constraint
/// would be empty or a weld) or a Flat6D type.
RigidContact makeLoop(const Model& model, const std::string& frameA, const std::string& frameB,
                      ContactType type, double kp = 0.0, double kd = 0.0);
/// Set each contact's reference to the frame's current placement (from data.oMi); sets
/// hasReference.
void setContactReferences(const Model& model, const Data& data, std::vector<RigidContact>& contacts);

/// Outcome of a contact solve (errors are values: the solver raises regularisation instead).
enum class ContactStatus { Ok, RankDeficient };

/// Preallocated workspace of contact and impulse dynamics for one set of contacts. Sizes: nc =
/// Σ dim(contact) rows, nv.
struct ContactData {
  ContactData(const Model& model, const std::vector<RigidContact>& contacts);

  int nc = 0;
  std::vector<int> rowOffset;  ///< first row of each contact
  MatrixX Jc;                  ///< nc × nv contact Jacobian (rows in each contact's frame)
  VectorX gamma;               ///< nc: drift J̇v plus Baumgarte terms
  MatrixX MinvJt;              ///< nv × nc: M⁻¹ Jcᵀ
  MatrixX S;                   ///< nc × nc: Jc M⁻¹ Jcᵀ + damping I (Delassus matrix)
  Eigen::LLT<MatrixX> llt;     ///< Cholesky of S
  VectorX lambda;              ///< nc: contact forces (each in its contact's frame)
  VectorX ddq;                 ///< nv: constrained acceleration
  VectorX ddq_free;            ///< nv: M⁻¹ (τ − h)
  VectorX vplus;               ///< nv: post-impact velocity
  VectorX impulse;             ///< nc: contact impulses
  double damping = 0.0;

  // derivatives (nv columns are tangent directions of q, v or τ)
  MatrixX ddq_dq, ddq_dv, ddq_dtau;              ///< nv × nv
  MatrixX dlambda_dq, dlambda_dv, dlambda_dtau;  ///< nc × nv
  MatrixX dvplus_dq, dvplus_dvminus;             ///< nv × nv
  MatrixX dimpulse_dq, dimpulse_dvminus;         ///< nc × nv

  // workspace
  Matrix6X Jframe;     ///< 6 × nv
  Matrix6X Jframe2;    ///< 6 × nv (loop closures: frame B)
  MatrixX da_dq, da_dv;  ///< nc × nv: derivatives of the constraint residual
  MatrixX Y;           ///< nv × nv
  MatrixX tmp_nc_nv;   ///< nc × nv
  ForceVector fext;    ///< njoints: contact forces as body-fixed external forces
  /// Captured references of the contacts without an explicit one (see RigidContact::reference).
  std::vector<SE3, Eigen::aligned_allocator<SE3>> references;
  std::vector<char> referenceCaptured;
  /// Forget the captured references: the next evaluation takes the current placements.
  void resetReferences() { std::fill(referenceCaptured.begin(), referenceCaptured.end(), 0); }
  /// The reference of contact c: explicit, captured, or (first call) captured now from oMf.
  const SE3& reference(std::size_t c, const RigidContact& k, const SE3& oMf);
  VectorX zero_nv;     ///< nv zeros
  VectorX tmp_nv;      ///< nv
  VectorX tmp_nc;      ///< nc
};

}  // namespace mcop
