#pragma once
/// \file energy.hpp
/// Umbrella header of the energy module: assumed-mode work per cycle and aerodynamic damping
/// (theory chapter 4).  Sign conventions are stated in energy/work.hpp: C_w > 0 feeds energy
/// into the vibration, the damping Xi = -C_w / (pi amplitude^2) is positive for stable motion;
/// motion in the Standard-Configuration convention (alpha = -theta, h = y + x c theta).

#include "turboflutter/energy/work.hpp"
#include "turboflutter/energy/damping.hpp"
