#pragma once
// Umbrella header: every robot family.
#include "pardyn/carpal.hpp"
#include "pardyn/core/status.hpp"
#include "pardyn/delta.hpp"
#include "pardyn/rps3.hpp"
#include "pardyn/sim.hpp"
#include "pardyn/version.hpp"
