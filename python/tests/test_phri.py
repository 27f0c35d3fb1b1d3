"""phri against Pinocchio's Sawyer reference (tests/reference/pinocchio-sawyer), as the C++ tests."""

import numpy as np
import pytest

import phri
from conftest import source

REF = "tests/reference/pinocchio-sawyer/"


def _csv(name):
    return np.loadtxt(source(REF + name), delimiter=",", skiprows=1)[:, 1:]


@pytest.fixture(scope="module")
def robot():
    return phri.Robot.load(source("models/sawyer/sawyer.urdf"), "base", "right_hand")


def test_forward_kinematics_jacobian_and_rnea_equal_pinocchio(robot):
    q, v, a = _csv("q.csv"), _csv("v.csv"), _csv("a.csv")
    pose, jac, tau = _csv("pose.csv"), _csv("jacobian.csv"), _csv("rnea_tau.csv")
    assert robot.num_joints == 7 and robot.joint_names[0] == "right_j0"
    worst_p = worst_R = worst_J = worst_tau = 0.0
    for k in range(q.shape[0]):
        X = robot.endpoint_pose(q[k])
        worst_p = max(worst_p, np.max(np.abs(X[:3, 3] - pose[k, :3])))
        worst_R = max(worst_R, np.max(np.abs(X[:3, :3].ravel() - pose[k, 3:])))
        worst_J = max(worst_J, np.max(np.abs(robot.jacobian(q[k]).ravel() - jac[k])))
        t = robot.inverse_dynamics(q[k], v[k], a[k])
        worst_tau = max(worst_tau, np.max(np.abs(t - tau[k])) / max(1.0, np.max(np.abs(tau[k]))))
    assert worst_p < 1e-12 and worst_R < 1e-12 and worst_J < 1e-12
    assert worst_tau < 1e-10


def test_damped_least_squares_equals_pinocchio_reference(robot):
    q, xdot, qdot = _csv("q.csv"), _csv("xdot.csv"), _csv("dls_qdot.csv")
    for k in range(q.shape[0]):
        out = phri.damped_least_squares(robot.jacobian(q[k]), xdot[k])
        assert np.max(np.abs(out - qdot[k])) < 1e-10


def test_wrong_sizes_and_files_are_clear_errors(robot, tmp_path):
    with pytest.raises(ValueError, match="7 joints"):
        robot.endpoint_pose(np.zeros(6))
    with pytest.raises(phri.ParseError):
        phri.Robot.load(str(tmp_path / "none.urdf"))


def test_fitts_law_recovers_a_and_b():
    ids = np.array([1.0, 2.0, 3.0, 4.0, 5.0])
    fit = phri.fit_fitts_law(ids, 0.4 + 0.15 * ids)
    assert abs(fit["a"] - 0.4) < 1e-12 and abs(fit["b"] - 0.15) < 1e-12 and abs(fit["r2"] - 1) < 1e-12
    assert phri.index_of_difficulty(0.18, 0.0375) == pytest.approx(np.log2(2 * 0.18 / 0.0375))


def _lai(name):
    return np.loadtxt(source("tests/reference/lai-dmp/" + name), delimiter=",", ndmin=2)


def test_dmp_learning_and_rollout_equal_the_authors_code():
    """tests/reference/lai-dmp case a_example_p5, the tolerance of tests/phri/mp/dmp_test.cpp."""
    demo = _lai("learn_pos.csv")
    dmp = phri.learn_dmp(demo)  # the reference case's settings are the defaults
    rel = lambda a, b: np.max(np.abs(a - b) / np.maximum(np.abs(b), 1.0))
    assert rel(dmp.weights, _lai("cases/a_example_p5/weights.csv")) < 1e-9
    obs, ref = _lai("cases/a_example_p5/obs_pos.csv"), _lai("cases/a_example_p5/ref_pos.csv")
    r = phri.rollout_dmp(dmp, ref.shape[0], obs, ref[-1])
    assert rel(r["position"], _lai("cases/a_example_p5/gen_pos.csv")) < 1e-9
    assert rel(r["velocity"], _lai("cases/a_example_p5/gen_vel.csv")) < 1e-9


def _reach(goal, n, rng, noise=0.5):
    """Minimum-jerk reach from the origin and the handle force m a + b v + bias + noise (as the C++ test)."""
    s = np.linspace(0, 1, n)[:, None]
    T = (n - 1) / 100.0
    pos = (10 * s**3 - 15 * s**4 + 6 * s**5) * goal
    vel = (30 * s**2 - 60 * s**3 + 30 * s**4) / T * goal
    acc = (60 * s - 180 * s**2 + 120 * s**3) / T**2 * goal
    return pos, 3 * acc + 10 * vel + 0.3 + noise * rng.normal(size=(n, 2))


def test_phrip_force_only_inference_tells_two_targets_apart():
    rng = np.random.default_rng(5)
    A, B = np.array([0.25, 0.10]), np.array([0.10, 0.25])
    demos = [_reach((A if j % 2 else B) + 0.01 * rng.normal(size=2), 200, rng) for j in range(30)]
    model = phri.Phrip(demos, dmp=phri.DmpParameters(num_basis=20), force_samples=100)
    assert model.prior_mean.shape == (2 * 100 + 2 * 20 + 2,)
    prior_goal = model.prior_mean[-2:]
    positions, forces = _reach(A, 200, rng)
    reference, _ = _reach(0.5 * (A + B), 200, rng)
    r = model.infer(positions[:60], forces[:60], reference, observation="force", noise_variance=1.0)
    goal = r["theta"][-2:]
    assert np.linalg.norm(goal - A) < 0.5 * np.linalg.norm(prior_goal - A)
    assert 0 < r["phase"] <= 1 and r["trajectory"].shape[1] == 2
    with pytest.raises(ValueError, match="observation"):
        model.infer(positions[:60], forces[:60], reference, observation="telepathy")


def test_lwss_of_a_path_against_itself_and_a_gp_recovers_a_function():
    path = np.column_stack([np.linspace(0, 1, 50), np.sin(np.linspace(0, 3, 50))])
    same = phri.lwss(path, path)
    assert same["rmse"] == 0 and same["dtw_distance"] == 0
    line = np.column_stack([np.linspace(0, 1, 50), np.zeros(50)])
    shifted = phri.lwss(line + [0, 0.05], line, z_normalise=False)  # aligned sample for sample, 5 cm apart
    assert shifted["rmse"] == pytest.approx(0.05, abs=1e-12)
    assert phri.lwss(line + [0, 0.05], line)["rmse"] == pytest.approx(0, abs=1e-12)  # z-normalised (the default): the same shape
    X = np.linspace(0, 6, 40)[:, None]
    gp = phri.fit_gaussian_process(X, np.sin(X[:, 0]), phri.SeKernel(1.0, 1.0, 1e-4))
    mean, var = gp.predict(np.array([[1.3], [4.1]]))
    assert np.max(np.abs(mean - np.sin([1.3, 4.1]))) < 1e-3 and np.all(var >= 0)


def test_damped_least_squares_shapes_are_value_errors(robot):
    J = robot.jacobian(np.zeros(7))
    with pytest.raises(ValueError, match="6 x N"):
        phri.damped_least_squares(J[:5], np.zeros(6))
    with pytest.raises(ValueError, match="6 entries"):
        phri.damped_least_squares(J, np.zeros(5))


def test_admittance_steps_are_the_damped_least_squares_of_the_gain_times_the_push(robot):
    """A constant push at K_a = 0.025 m/(N s): each 10 ms step is q_{k+1} − q_k = dt J*(q_k) K_a F (eq 3.1–3.2)."""
    q0 = np.array([0, -0.9, 0, 1.8, 0, 0.6, 0])
    wrenches = np.tile([4.0, -2.0, 0, 0, 0, 0], (50, 1))
    q = phri.simulate_admittance(robot, q0, wrenches)
    assert q.shape == (51, 7) and np.array_equal(q[0], q0)
    xdot = 0.025 * wrenches[0] * [1, 1, 1, 0, 0, 0]
    for k in range(50):
        step = 0.01 * phri.damped_least_squares(robot.jacobian(q[k]), xdot, 0.1)
        assert np.max(np.abs(q[k + 1] - q[k] - step)) < 1e-12
    moved = robot.endpoint_pose(q[-1])[:3, 3] - robot.endpoint_pose(q0)[:3, 3]
    assert np.dot(moved, xdot[:3]) > 0.8 * np.dot(xdot[:3], xdot[:3]) * 0.5  # along the push, short of it by the damping only
    with pytest.raises(ValueError, match="N x 6"):
        phri.simulate_admittance(robot, q0, np.zeros((50, 3)))


def test_hand_load_equals_phri_robot_hand_load(robot, tool, tmp_path):
    import msk

    handle = source("models/sawyer/handle.json")
    msk.simulate_trial(source("models/mobl_arms/MOBL_ARMS_41.osim"), source("models/sawyer/sawyer.urdf"), handle, str(tmp_path / "trial"))
    joints, wrench = msk.read_sto(str(tmp_path / "trial/robot_joints.sto")), msk.read_sto(str(tmp_path / "trial/wrench.sto"))
    q = np.column_stack([joints.column(n) for n in robot.joint_names])
    readings = np.column_stack([wrench.column(c) for c in ("fx", "fy", "fz", "tx", "ty", "tz")])
    load = phri.hand_load(robot, handle, joints.time, q, wrench.time, readings)
    r = tool("phri-robot", "hand-load", "--robot", source("models/sawyer/sawyer.urdf"), "--handle", handle, "--joints", tmp_path / "trial/robot_joints.sto",
             "--wrench", tmp_path / "trial/wrench.sto", "-o", tmp_path / "load.xml")
    assert r.returncode == 0, r.stderr
    data = msk.read_sto(str(next(p for p in tmp_path.iterdir() if p.suffix in (".mot", ".sto"))))
    assert np.array_equal(data.time, load["time"])
    columns = [c for c in data.labels if c.endswith(("_vx", "_vy", "_vz"))]
    assert np.array_equal(np.column_stack([data.column(c) for c in columns]), load["force"])
    with pytest.raises(ValueError, match="readings must be"):
        phri.hand_load(robot, handle, joints.time, q, wrench.time, readings[:, :3])


def test_intent_evaluation_is_deterministic_and_pairs_the_methods():
    a = phri.evaluate_intent(fractions=[0.3], train_per_label=8, test_per_label=3, seed=4, cv_folds=2, thesis_protocol=False)
    b = phri.evaluate_intent(fractions=[0.3], train_per_label=8, test_per_label=3, seed=4, cv_folds=2, thesis_protocol=False)
    methods = [c["method"] for c in a]
    assert len(set(methods)) == len(methods) >= 4  # the prior mean, IP and both pHRIPs at one fraction
    for x, y in zip(a, b):
        assert x["method"] == y["method"] and np.array_equal(x["rmse"], y["rmse"])
        assert x["rmse"].shape == (6,) and np.all(np.isfinite(x["rmse"])) and np.all(x["rmse"] > 0)
    with pytest.raises(ValueError, match="task"):
        phri.evaluate_intent(task="juggling")
