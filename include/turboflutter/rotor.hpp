#pragma once
/// \file rotor.hpp
/// turboflutter::rotor: formulations of a whole blade row (chapter 2 of the theory) — Fourier,
/// standing-wave and permutation matrices, coordinate conversions, influence coefficients from
/// travelling-wave coefficients and back, frozen-frequency eigenvalues of tuned and mistuned
/// rotors, and mistuning tools (patterns, eigenvalue centroid, Monte Carlo).

#include "turboflutter/rotor/coordinates.hpp"
#include "turboflutter/rotor/eigenvalues.hpp"
#include "turboflutter/rotor/fourier.hpp"
#include "turboflutter/rotor/influence.hpp"
#include "turboflutter/rotor/mistuning.hpp"
