#pragma once
/// @file
/// The Thelen 2003 muscle-tendon unit at rest (thelen_curves.hpp for the curves): the fibre,
/// pennated at constant thickness h = l_opt sin α_opt, in series with the elastic tendon;
/// static equilibrium F0 [a f_L(l̃) + f_PE(l̃)] cos α = F0 f_T((l_MT − l cos α)/l_Ts − 1).

#include "msk/muscle/millard_muscle.hpp"
#include "msk/muscle/thelen_curves.hpp"

namespace msk {

/// The equilibrium fibre state at MTU length l_MT and activation a with the fibre at rest,
/// solved as for the Millard muscle (bracketed Newton, |residual| < 1e-12 F0); the fibre is
/// held at 1 % of l_opt along the tendon if the path is shorter than that.
MuscleState SolveStaticEquilibrium(const ThelenParameters& p, double mtu_length, double activation);

}  // namespace msk
