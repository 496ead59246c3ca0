#pragma once
/// \file statespace.hpp
/// turboflutter::statespace: time-domain aeroelastic models (chapter 7 of the theory) — Roger's
/// rational-function fit of the strips' aerodynamic transfer matrices, the state-space model of a
/// blade (eq. 7.3-7.8), its eigenvalues and free response.  Time factor exp(s t), i lambda =
/// s c / V; conventions of the strips as in flutter/aero.hpp.

#include "turboflutter/statespace/model.hpp"
#include "turboflutter/statespace/roger.hpp"
