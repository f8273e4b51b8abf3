#pragma once
// Everything of the 3-RPS parallel robot family.
#include "pardyn/rps3/dynamics.hpp"
#include "pardyn/rps3/energy.hpp"
#include "pardyn/rps3/kinematics.hpp"
#include "pardyn/rps3/lagrange.hpp"
#include "pardyn/rps3/params.hpp"
#include "pardyn/rps3/virtual_work.hpp"
