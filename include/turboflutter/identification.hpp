#pragma once
/// \file identification.hpp
/// turboflutter::identification: aerodynamic responses identified from sampled signals, as from
/// CFD or a test (chapter 8 of the theory) — amplitude and phase of periodic signals, work per
/// cycle, frequency response from transient (step) signals.  Time factor exp(+i w t).

#include "turboflutter/identification/signals.hpp"
