#pragma once
// Internal to mcop_problem: the check kinds defined outside lesson.cpp, added to the registry
// when it is first built.
#include <map>
#include <sstream>
#include <string>

#include "mcop/contact/contact_model.hpp"
#include "mcop/ocp/action.hpp"
#include "mcop/problem/lesson.hpp"

namespace mcop::problem {

/// The contacts of a running knot (null unless it integrates contact dynamics; checks_contact.cpp).
const std::vector<RigidContact>* contactsOf(const ocp::ActionModel& m);
/// The contacts of a running knot, an impulse knot's included (null for free dynamics).
const std::vector<RigidContact>* knotContactsOf(const ocp::ActionModel& m);

/// A number in the check and figure details: 6 significant digits.
inline std::string fmt(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

inline CheckResult make(const LessonCheck& c, bool pass, double measured, const std::string& detail) {
  return CheckResult{c.kind, pass, measured, detail};
}

/// flight_is_ballistic, aba_matches_crba, energy_error_below (checks_physics.cpp).
void addPhysicsChecks(std::map<std::string, CheckKind>& registry);
/// gauss_principle, contacts_carry_weight, loop_closed, forces_unilateral (checks_contact.cpp).
void addContactChecks(std::map<std::string, CheckKind>& registry);
/// weight, kkt_rows, kkt_rank, delassus_min_eig, kkt_residual, contact_force, loop_gap,
/// frame_position, frame_velocity.
void addContactMeasures(std::map<std::string, FigureMeasure>& measures);
/// com_in_support (checks_floating.cpp).
void addFloatingChecks(std::map<std::string, CheckKind>& registry);
/// com_position, frame_yaw_turn, support_margin (checks_floating.cpp).
void addFloatingMeasures(std::map<std::string, FigureMeasure>& measures);
/// physically_consistent, inconsistent_iterates, same_motion_as_compare (checks_formulation.cpp).
void addFormulationChecks(std::map<std::string, CheckKind>& registry);
/// consistency, outer_rounds, motion_gap_to_compare (checks_formulation.cpp).
void addFormulationMeasures(std::map<std::string, FigureMeasure>& measures);

}  // namespace mcop::problem
