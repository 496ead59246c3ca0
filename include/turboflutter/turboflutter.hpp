#pragma once
/// \file turboflutter.hpp
/// Everything in turboflutter: includes the umbrella header of every module.

#include "turboflutter/core/error.hpp"
#include "turboflutter/core/version.hpp"

#if __has_include("turboflutter/cascade.hpp")
#include "turboflutter/cascade.hpp"
#else
#include "turboflutter/cascade/linsub.hpp"
#endif
#if __has_include("turboflutter/energy.hpp")
#include "turboflutter/energy.hpp"
#endif
#if __has_include("turboflutter/rotor.hpp")
#include "turboflutter/rotor.hpp"
#endif
#if __has_include("turboflutter/flutter.hpp")
#include "turboflutter/flutter.hpp"
#endif
