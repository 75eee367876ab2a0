#pragma once
// Internal to mcop_problem: the check kinds defined outside lesson.cpp, added to the registry
// when it is first built.
#include <map>
#include <string>

#include "mcop/problem/lesson.hpp"

namespace mcop::problem {

/// flight_is_ballistic, aba_matches_crba, energy_error_below (checks_physics.cpp).
void addPhysicsChecks(std::map<std::string, CheckKind>& registry);

}  // namespace mcop::problem
