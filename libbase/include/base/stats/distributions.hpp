#pragma once
/// @file
/// Tail probabilities of the t and F distributions, for the p-values of correlations, ANOVA,
/// regression (libmsk's emg/) and the assessment statistics (libphri's assess/), through the
/// regularised incomplete beta function I_x(a, b).

namespace base {

/// I_x(a, b) = B(x; a, b) / B(a, b), evaluated by the continued fraction of
/// [Abramowitz & Stegun 26.5.8] with the modified Lentz algorithm, using the symmetry
/// I_x(a, b) = 1 − I_{1−x}(b, a) where the fraction converges slowly (x > (a + 1)/(a + b + 2)).
double RegularizedIncompleteBeta(double a, double b, double x);

/// P(T > t) for Student's t with `dof` degrees of freedom: ½ I_{ν/(ν+t²)}(ν/2, ½) for t ≥ 0.
double StudentTSurvival(double t, double dof);

/// P(|T| > |t|) = I_{ν/(ν+t²)}(ν/2, ½), the two-sided p-value; NaN for a NaN t (0/0: no
/// spread and no difference, the test is undefined), 0 for an infinite one.
double StudentTTwoSided(double t, double dof);

/// P(F > f) for the F distribution with (d1, d2) degrees of freedom: I_{d2/(d2 + d1 f)}(d2/2, d1/2).
double FSurvival(double f, double d1, double d2);

}  // namespace base
