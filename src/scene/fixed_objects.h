// Expands the composite fixed objects (tray, shelf) into solid box parts and the regions they carry.
#pragma once

#include <vector>

#include "scene/problem.h"

namespace htamp::scene {

// Outer height of a tray from its parameters (floor + walls).
double tray_height(const TrayParams& tray);

// Fills object.parts from its kind, size and parameters, and appends the regions it carries (a tray's
// surface, one region per shelf level) to `regions`, marked generated. Sizes must already be valid
// (validate_fixed_parameters() says why not); throws InputError at object.where otherwise.
void expand_fixed_object(FixedObject& object, std::vector<Region>& regions);

// Checks the kind-specific parameters (positive thicknesses, room left inside, at least one shelf level).
void validate_fixed_parameters(const FixedObject& object);

}  // namespace htamp::scene
