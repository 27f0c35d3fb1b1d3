#pragma once
/// @file
/// Two-sided tail probability of Student's t, for the p-values of the assessment statistics:
/// P(|T| > |t|) = I_{ν/(ν+t²)}(ν/2, 1/2), the regularised incomplete beta function evaluated by
/// its continued fraction [Abramowitz & Stegun 26.5.8] (libphri keeps its own copy; it does not
/// depend on libmsk).

namespace phri {

double StudentTTwoSided(double t, double dof);

}  // namespace phri
