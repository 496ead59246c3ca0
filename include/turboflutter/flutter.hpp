#pragma once
/// \file flutter.hpp
/// Umbrella header of the flutter module: structural model, strips, aerodynamic providers,
/// p-k eigenvalues, mode tracking and flutter boundaries (chapter 6 of the theory).

#include "turboflutter/flutter/aero.hpp"
#include "turboflutter/flutter/boundary.hpp"
#include "turboflutter/flutter/mistuned.hpp"
#include "turboflutter/flutter/pk.hpp"
#include "turboflutter/flutter/strip.hpp"
#include "turboflutter/flutter/structure.hpp"
#include "turboflutter/flutter/tracking.hpp"
