#pragma once
// Everything of the simulation layer: integrators, actuators, controllers, references,
// sinks and the scenario runner (generic over a family's traits), and the Delta adapters.
#include "pardyn/sim/computed_torque.hpp"
#include "pardyn/sim/dc_motor.hpp"
#include "pardyn/sim/delta.hpp"
#include "pardyn/sim/integrators.hpp"
#include "pardyn/sim/pid.hpp"
#include "pardyn/sim/plant.hpp"
#include "pardyn/sim/reference.hpp"
#include "pardyn/sim/runner.hpp"
#include "pardyn/sim/sinks.hpp"
#include "pardyn/sim/state.hpp"
