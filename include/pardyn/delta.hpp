#pragma once
// Everything of the Delta robot family.
#include "pardyn/delta/dynamics.hpp"
#include "pardyn/delta/kinematics.hpp"
#include "pardyn/delta/params.hpp"
