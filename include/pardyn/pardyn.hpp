#pragma once
// Umbrella header: every robot family.
#include "pardyn/core/status.hpp"
#include "pardyn/delta.hpp"
#include "pardyn/version.hpp"
