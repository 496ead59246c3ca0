#pragma once
/// \file turboflutter.hpp
/// Everything in turboflutter: includes the umbrella header of every module.

#include "turboflutter/core/error.hpp"
#include "turboflutter/core/version.hpp"

#include "turboflutter/cascade.hpp"
#include "turboflutter/energy.hpp"
#include "turboflutter/flutter.hpp"
#include "turboflutter/identification.hpp"
#include "turboflutter/rotor.hpp"
#include "turboflutter/statespace.hpp"
