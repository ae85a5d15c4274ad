// Everything in erodem_physics: fluid-force correlations, contact and wear helpers, shapes.
#pragma once

#include "physics/buoyancy.h"
#include "physics/coarse_graining.h"
#include "physics/contact.h"
#include "physics/drag.h"
#include "physics/lift.h"
#include "physics/reynolds.h"
#include "physics/shape.h"
#include "physics/siem.h"
#include "physics/torque.h"
#include "physics/vec3.h"
