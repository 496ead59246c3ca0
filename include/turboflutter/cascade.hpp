#pragma once
/// \file cascade.hpp
/// turboflutter::cascade: Smith's linearized subsonic flat-plate cascade theory as in
/// Whitehead's LINSUB (chapter 3 of the theory) — the 5 x 5 coefficient matrix, resonance IBPAs,
/// IBPA x frequency grids and the conventional aerodynamic matrix of eq. 4.14.  Conventions
/// (time factor exp(+i w t), IBPA sign, pitch positive anticlockwise about `pitch_axis`, LINSUB
/// normalisation) are stated in cascade/linsub.hpp.

#include "turboflutter/cascade/linsub.hpp"
