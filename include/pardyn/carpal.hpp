#pragma once
// Everything of the Carpal Wrist family.
#include "pardyn/carpal/dynamics.hpp"
#include "pardyn/carpal/energy.hpp"
#include "pardyn/carpal/kinematics.hpp"
#include "pardyn/carpal/params.hpp"
