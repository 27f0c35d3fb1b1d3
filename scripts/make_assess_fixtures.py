#!/usr/bin/env python3
"""Writes the reference numbers of the task-centric assessment tests into tests/fixtures/assess/:
SciPy's linregress and ttest_1samp on noisy Fitts' law data, scikit-learn's GaussianProcessRegressor
(C*RBF + White, optimised) and GaussianProcessClassifier (Laplace, one-vs-rest, fixed kernel).
Needs numpy, scipy and scikit-learn (pip install scipy scikit-learn); the tests only read the CSVs.
Fixed seeds: rerunning gives the same files."""
import json
import pathlib

import numpy as np
import scipy
import scipy.stats as st
import sklearn
from sklearn.gaussian_process import GaussianProcessClassifier, GaussianProcessRegressor
from sklearn.gaussian_process.kernels import RBF, ConstantKernel, WhiteKernel

out = pathlib.Path(__file__).resolve().parent.parent / "tests" / "fixtures" / "assess"
out.mkdir(parents=True, exist_ok=True)
rng = np.random.default_rng(2024)

# Fitts: thesis Table 4.1 coefficients, the Fitts array of §4.1.1 (D = 120/180/240 mm,
# W = 18.75/37.5/56.25 mm), 4 repetitions per condition, Gaussian noise 0.05 s.
a = [0.75, 0.96, 1.41, 0.26, 0.92, 0.92, 1.09, 1.09, 0.79, 0.75]
b = [0.17, 0.02, 0.19, 0.55, 0.15, 0.18, 0.07, 0.07, 0.09, 0.06]
rows, fits, tests = [], [], []
for p in range(10):
    ids, mts = [], []
    for D in (120.0, 180.0, 240.0):
        for W in (18.75, 37.5, 56.25):
            for rep in range(4):
                idx = np.log2(2 * D / W)
                mt = a[p] + b[p] * idx + rng.normal(0, 0.05)
                rows.append((p + 1, D, W, mt))
                ids.append(idx)
                mts.append(mt)
    ids, mts = np.array(ids), np.array(mts)
    r = st.linregress(ids, mts)
    fits.append((p + 1, r.intercept, r.slope, r.rvalue ** 2, r.pvalue, r.stderr))
    for idx in np.unique(ids):
        obs = mts[ids == idx]
        t = st.ttest_1samp(obs, popmean=r.intercept + r.slope * idx)
        tests.append((p + 1, idx, t.statistic, t.pvalue))
np.savetxt(out / "fitts_trials.csv", rows, delimiter=",", header="participant,D,W,movement_time", comments="", fmt="%.17g")
np.savetxt(out / "fitts_scipy_fit.csv", fits, delimiter=",", header="participant,a,b,r2,p_slope,stderr_b", comments="", fmt="%.17g")
np.savetxt(out / "fitts_scipy_ttest.csv", tests, delimiter=",", header="participant,index_of_difficulty,t,p", comments="", fmt="%.17g")

# GP regression: 1-D, 40 noisy samples of a smooth function.
x = np.sort(rng.uniform(0, 10, 40))
y = np.sin(x) + 0.3 * np.cos(2.5 * x) + rng.normal(0, 0.1, x.size)
kernel = ConstantKernel(1.0, (1e-3, 1e3)) * RBF(1.0, (1e-2, 1e2)) + WhiteKernel(0.1, (1e-6, 1e1))
gpr = GaussianProcessRegressor(kernel=kernel, alpha=0.0, n_restarts_optimizer=5, random_state=0, normalize_y=False).fit(x[:, None], y)
xs = np.linspace(-1, 11, 25)
mean, std = gpr.predict(xs[:, None], return_std=True)
k = gpr.kernel_
params = {"signal_variance": k.k1.k1.constant_value, "length_scale": k.k1.k2.length_scale, "noise_variance": k.k2.noise_level,
          "log_marginal_likelihood": gpr.log_marginal_likelihood_value_}
# The LML at a fixed, non-optimal point too (checks the formula, not the optimiser).
fixed = ConstantKernel(2.0) * RBF(0.7) + WhiteKernel(0.05)
params["fixed"] = {"signal_variance": 2.0, "length_scale": 0.7, "noise_variance": 0.05,
                   "log_marginal_likelihood": GaussianProcessRegressor(kernel=fixed, alpha=0.0, optimizer=None).fit(x[:, None], y).log_marginal_likelihood_value_}
np.savetxt(out / "gpr_train.csv", np.c_[x, y], delimiter=",", header="x,y", comments="", fmt="%.17g")
np.savetxt(out / "gpr_sklearn_predict.csv", np.c_[xs, mean, std], delimiter=",", header="x,mean,std", comments="", fmt="%.17g")
(out / "gpr_sklearn_params.json").write_text(json.dumps(params, indent=1))

# GP classification: 3 classes in 2-D, fixed kernel C*RBF (no optimisation), Laplace, one-vs-rest.
centres = np.array([[0, 0], [2.5, 0.5], [1, 2.5]])
X = np.vstack([c + rng.normal(0, 0.7, (20, 2)) for c in centres])
lab = np.repeat([0, 1, 2], 20)
gpc = GaussianProcessClassifier(kernel=ConstantKernel(2.0, "fixed") * RBF(1.0, "fixed"), optimizer=None, multi_class="one_vs_rest").fit(X, lab)
Xs = np.array([[i, j] for i in np.linspace(-1.5, 4, 6) for j in np.linspace(-1.5, 4, 6)])
P = gpc.predict_proba(Xs)
np.savetxt(out / "gpc_train.csv", np.c_[X, lab], delimiter=",", header="x1,x2,label", comments="", fmt="%.17g")
np.savetxt(out / "gpc_sklearn_proba.csv", np.c_[Xs, P], delimiter=",", header="x1,x2,p0,p1,p2", comments="", fmt="%.17g")
# Wilcoxon signed-rank (scipy.stats.wilcoxon defaults): exact small samples, normal approximation, ties.
wrng = np.random.default_rng(7)
cases = []
a = wrng.normal(0, 1, 20); cases.append(("exact20", a, a + wrng.normal(0.3, 0.5, 20)))
a = wrng.normal(0, 1, 96); cases.append(("approx96", a, a + wrng.normal(0.1, 0.5, 96)))
a = np.round(wrng.normal(0, 1, 60), 1); cases.append(("ties60", a, np.round(a + wrng.normal(0.05, 0.3, 60), 1)))
a = wrng.normal(0, 1, 12); cases.append(("exact12", a, a + wrng.normal(-0.4, 0.3, 12)))
with open(out / "wilcoxon_scipy.csv", "w") as f:
    f.write("case,i,x,y\n")
    for name, a, b in cases:
        for i, (u, v) in enumerate(zip(a, b)):
            f.write(f"{name},{i},{u:.17g},{v:.17g}\n")
with open(out / "wilcoxon_scipy_result.csv", "w") as f:
    f.write("case,statistic,pvalue\n")
    for name, a, b in cases:
        r = scipy.stats.wilcoxon(a, b)
        f.write(f"{name},{r.statistic:.17g},{r.pvalue:.17g}\n")
(out / "README.md").write_text(
    "# Assessment fixtures\n\nWritten by `scripts/make_assess_fixtures.py` with NumPy " + np.__version__ + ", SciPy " + scipy.__version__ +
    ", scikit-learn " + sklearn.__version__ + " (fixed seeds). Fitts: thesis Table 4.1 coefficients plus 0.05 s noise, "
    "`scipy.stats.linregress` and `ttest_1samp` (against the fitted line at each index of difficulty). GP regression: "
    "`GaussianProcessRegressor(C*RBF + White, alpha=0, n_restarts_optimizer=5)`, its optimised hyper-parameters, LML and predictions; "
    "LML at a fixed point. GP classification: `GaussianProcessClassifier(C(2)*RBF(1), optimizer=None, one_vs_rest)` probabilities. Wilcoxon: `scipy.stats.wilcoxon(x, y)` with its defaults on four paired samples (exact n = 12 and 20, normal approximation n = 96, rounded data with ties n = 60).\n")
print("wrote", out)
