#pragma once
/// \file forced.hpp
/// Umbrella header of the forced module: forced response of tuned and mistuned blade rows to
/// wakes and pressure waves, amplification by mistuning (Monte Carlo) and resonance crossings.

#include "turboflutter/forced/crossings.hpp"
#include "turboflutter/forced/montecarlo.hpp"
#include "turboflutter/forced/response.hpp"
